#include "ompl_cdr/Makespan.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ob = ompl::base;

namespace ompl_cdr
{
MakespanMetric::MakespanMetric(const Scenario& scenario, double angularSpeed)
    : dimension_(scenario.dimension), angularSpeed_(angularSpeed)
{
    if (!(angularSpeed_ > 0.0))
        angularSpeed_ = std::numeric_limits<double>::infinity();
    for (const Robot& r : scenario.robots)
    {
        if (!(r.maxSpeed > 0.0) || !std::isfinite(r.maxSpeed))
            throw std::invalid_argument("MakespanMetric: robot '" + r.name +
                                        "' has no positive finite speed");
        speeds_.push_back(r.maxSpeed);
        countsRotation_.push_back(!r.geometry.rotationInvariant(dimension_) && std::isfinite(angularSpeed_));
    }
}

double MakespanMetric::robotDuration(std::size_t robot, double translation, double rotation) const
{
    const double move = translation / speeds_[robot];
    return countsRotation_[robot] ? std::max(move, rotation / angularSpeed_) : move;
}

double MakespanMetric::robotDuration(std::size_t robot, const Pose& a, const Pose& b) const
{
    const double rotation = countsRotation_[robot] ? rotationAngle(a, b, dimension_) : 0.0;
    return robotDuration(robot, (b.position - a.position).norm(), rotation);
}

double MakespanMetric::segmentDuration(const MultiRobotSpace& space, const ob::State* a,
                                       const ob::State* b) const
{
    double longest = 0.0;
    for (unsigned int i = 0; i < space.robotCount(); ++i)
    {
        const double rotation = countsRotation_[i] ? space.rotation(a, b, i) : 0.0;
        longest = std::max(longest, robotDuration(i, space.translation(a, b, i), rotation));
    }
    return longest;
}

double MakespanMetric::pathMakespan(const MultiRobotSpace& space,
                                    const ompl::geometric::PathGeometric& path) const
{
    double total = 0.0;
    for (std::size_t k = 1; k < path.getStateCount(); ++k)
        total += segmentDuration(space, path.getState(k - 1), path.getState(k));
    return total;
}

MakespanObjective::MakespanObjective(const ob::SpaceInformationPtr& si, MultiRobotSpacePtr space,
                                     MakespanMetric metric)
    : ob::OptimizationObjective(si), space_(std::move(space)), metric_(std::move(metric))
{
    description_ = "Makespan";
}

ob::Cost MakespanObjective::stateCost(const ob::State* /*s*/) const
{
    return identityCost();
}

ob::Cost MakespanObjective::motionCost(const ob::State* s1, const ob::State* s2) const
{
    return ob::Cost(metric_.segmentDuration(*space_, s1, s2));
}

ob::Cost MakespanObjective::motionCostHeuristic(const ob::State* s1, const ob::State* s2) const
{
    return motionCost(s1, s2);
}
}  // namespace ompl_cdr
