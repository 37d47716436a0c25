#include "ompl_cdr/planners/MotionConstraints.h"

#include <algorithm>
#include <cmath>

namespace ompl_cdr
{
void MotionConstraints::add(const MotionConstraint& constraint)
{
    constraints_.push_back(constraint);
    const MotionConstraint& c = constraint;
    ghosts_.push_back(c.from == c.to ? TimedPath{c.other, {c.from}, {c.moveBegin}}
                                     : TimedPath{c.other, {c.from, c.to}, {c.moveBegin, c.moveEnd}});
    // A window open for good (a robot resting at its goal) has no end to wait for.
    if (!std::isfinite(constraint.end))
    {
        lastTime_ = std::max(lastTime_, constraint.begin);
        return;
    }
    releases_.insert(std::upper_bound(releases_.begin(), releases_.end(), constraint.end), constraint.end);
    lastTime_ = std::max(lastTime_, constraint.end);
}
}  // namespace ompl_cdr
