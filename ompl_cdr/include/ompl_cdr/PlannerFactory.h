#pragma once

#include <ompl/base/Planner.h>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "ompl_cdr/ProblemFactory.h"

namespace ompl_cdr
{
/// \brief Planners by name, for the executables and the benchmarks.
///
/// Built-in entries (in PlannerFactory.cpp): "RRT" -> "Composite RRT", "RRTConnect" -> "Composite
/// RRTConnect", "PRM" -> "Composite PRM" (OMPL's planners on the composite space, RRT-family ones with the
/// problem's `range`). A new planner is one line in registerBuiltinPlanners(): \code factory.add("DRRRT",
/// "DR-RRT", [](const MultiRobotProblem& p) { return std::make_shared<DRRRT>(p); }); \endcode
class PlannerFactory
{
public:
    /// \brief Makes a planner for \a problem (its SpaceInformation, its options).
    using Allocator = std::function<ompl::base::PlannerPtr(const MultiRobotProblem& problem)>;

    /// \brief The factory with every built-in planner registered.
    static PlannerFactory& instance();

    /// \brief Registers (or replaces) planner \a name; created planners get \a displayName as their OMPL name
    /// (what Benchmark logs show).
    void add(const std::string& name, const std::string& displayName, Allocator allocator);
    bool has(const std::string& name) const { return entries_.count(name) > 0; }
    /// \brief Registered names, sorted.
    std::vector<std::string> names() const;
    /// \brief The display name of \a name; throws std::invalid_argument if unknown.
    const std::string& displayName(const std::string& name) const;
    /// \brief A new planner \a name for \a problem; throws std::invalid_argument if unknown.
    ompl::base::PlannerPtr create(const std::string& name, const MultiRobotProblem& problem) const;

private:
    struct Entry
    {
        std::string displayName;
        Allocator allocator;
    };
    PlannerFactory() = default;
    std::map<std::string, Entry> entries_;
};
}  // namespace ompl_cdr
