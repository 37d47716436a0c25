#pragma once

#include <utility>

#include <ompl/base/MotionValidator.h>

namespace ompl_cdr
{
/// \brief A motion validator that only decides whole motions (the roadmaps' single-robot checks): the
/// last-valid-state query, which PRM and SPARStwo never ask, answers conservatively with the start.
class WholeMotionValidator : public ompl::base::MotionValidator
{
public:
    using ompl::base::MotionValidator::checkMotion;
    using ompl::base::MotionValidator::MotionValidator;

    bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                     std::pair<ompl::base::State*, double>& lastValid) const override
    {
        const bool valid = checkMotion(s1, s2);
        if (!valid)
        {
            if (lastValid.first)
                si_->copyState(lastValid.first, s1);
            lastValid.second = 0.0;
        }
        return valid;
    }
};
}  // namespace ompl_cdr
