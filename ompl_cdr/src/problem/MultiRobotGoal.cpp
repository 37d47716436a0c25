#include "ompl_cdr/MultiRobotGoal.h"

#include <ompl/base/SpaceInformation.h>
#include <algorithm>

namespace ob = ompl::base;

namespace ompl_cdr
{
MultiRobotGoal::MultiRobotGoal(const ob::SpaceInformationPtr& si, MultiRobotSpacePtr space,
                               const Scenario& scenario, double angleTolerance)
    : ob::GoalSampleableRegion(si), space_(std::move(space)), angleTolerance_(angleTolerance)
{
    setThreshold(scenario.goalTolerance);
    goal_ = space_->allocState();
    space_->setGoalState(goal_, scenario);
    for (const Robot& r : scenario.robots)
    {
        orientationMatters_.push_back(!r.geometry.rotationInvariant(scenario.dimension));
        reach_.push_back(r.geometry.boundingRadius(scenario.dimension));
    }
}

MultiRobotGoal::~MultiRobotGoal()
{
    space_->freeState(goal_);
}

double MultiRobotGoal::robotError(const ob::State* st, unsigned int robot) const
{
    double error = space_->translation(st, goal_, robot);
    if (orientationMatters_[robot])
    {
        const double excess = space_->rotation(st, goal_, robot) - angleTolerance_;
        if (excess > 0.0)
            error += excess * reach_[robot];
    }
    return error;
}

double MultiRobotGoal::distanceGoal(const ob::State* st) const
{
    double worst = 0.0;
    for (unsigned int i = 0; i < space_->robotCount(); ++i)
        worst = std::max(worst, robotError(st, i));
    return worst;
}

bool MultiRobotGoal::robotSatisfied(const ob::State* st, unsigned int robot) const
{
    if (space_->translation(st, goal_, robot) > threshold_)
        return false;
    return !orientationMatters_[robot] || space_->rotation(st, goal_, robot) <= angleTolerance_;
}

bool MultiRobotGoal::isSatisfied(const ob::State* st) const
{
    for (unsigned int i = 0; i < space_->robotCount(); ++i)
        if (!robotSatisfied(st, i))
            return false;
    return true;
}

bool MultiRobotGoal::isSatisfied(const ob::State* st, double* distance) const
{
    if (distance != nullptr)
        *distance = distanceGoal(st);
    return isSatisfied(st);
}

void MultiRobotGoal::sampleGoal(ob::State* st) const
{
    space_->copyState(st, goal_);
}
}  // namespace ompl_cdr
