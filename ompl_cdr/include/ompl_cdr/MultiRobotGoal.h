#pragma once

#include <ompl/base/goals/GoalSampleableRegion.h>

#include "ompl_cdr/MultiRobotSpace.h"
#include "ompl_cdr/Scenario.h"

namespace ompl_cdr
{
/// \brief The team's goal: every robot within the scenario's position tolerance of its own goal (and, for
/// robots whose rotation matters, within an angular tolerance of its goal orientation).
///
/// Unlike a GoalState, whose threshold applies to the composite (summed) distance, the tolerance holds per
/// robot whatever the team size. Sampleable, so stock planners (RRT, RRTConnect, PRM) accept it: a sample
/// is the exact composite goal.
class MultiRobotGoal : public ompl::base::GoalSampleableRegion
{
public:
    MultiRobotGoal(const ompl::base::SpaceInformationPtr& si, MultiRobotSpacePtr space,
                   const Scenario& scenario, double angleTolerance = 0.1);
    ~MultiRobotGoal() override;

    /// \brief The largest per-robot position error (metres); robots whose rotation matters add their angular
    /// error beyond the tolerance times their bounding radius.
    double distanceGoal(const ompl::base::State* st) const override;
    bool isSatisfied(const ompl::base::State* st) const override;
    bool isSatisfied(const ompl::base::State* st, double* distance) const override;

    void sampleGoal(ompl::base::State* st) const override;
    unsigned int maxSampleCount() const override { return 1; }

    /// \brief True if robot \a robot of \a st is within tolerance of its goal.
    bool robotSatisfied(const ompl::base::State* st, unsigned int robot) const;
    /// \brief The exact composite goal state.
    const ompl::base::State* goalState() const { return goal_; }
    double positionTolerance() const { return threshold_; }
    double angleTolerance() const { return angleTolerance_; }

private:
    double robotError(const ompl::base::State* st, unsigned int robot) const;

    MultiRobotSpacePtr space_;
    ompl::base::State* goal_;
    std::vector<bool> orientationMatters_;
    std::vector<double> reach_;
    double angleTolerance_;
};
}  // namespace ompl_cdr
