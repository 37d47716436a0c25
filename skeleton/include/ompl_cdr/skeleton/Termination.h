#pragma once

#include <functional>
#include <stdexcept>
#include <string>

namespace ompl_cdr::skeleton
{
/// \brief Asked between the steps of a skeleton computation; returning true stops it. The skeleton library
/// has no OMPL: callers wrap a planner termination condition or a deadline in it.
using TerminationCheck = std::function<bool()>;

/// \brief Thrown when a TerminationCheck stopped a skeleton computation.
class SkeletonTerminated : public std::runtime_error
{
public:
    explicit SkeletonTerminated(const std::string& stage)
        : std::runtime_error("the skeleton computation was stopped (time limit) during " + stage)
    {
    }
};

/// \brief Throws SkeletonTerminated naming \a stage if \a terminate is set and returns true.
inline void checkTermination(const TerminationCheck& terminate, const char* stage)
{
    if (terminate && terminate())
        throw SkeletonTerminated(stage);
}
}  // namespace ompl_cdr::skeleton
