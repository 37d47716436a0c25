#pragma once

#include <ompl/base/OptimizationObjective.h>
#include <ompl/geometric/PathGeometric.h>
#include <memory>
#include <vector>

#include "ompl_cdr/MultiRobotSpace.h"
#include "ompl_cdr/Scenario.h"

namespace ompl_cdr
{
/// \brief Time taken by composite motions when every robot moves at its own top speed.
///
/// All robots start and finish a composite segment together (they move in lockstep along OMPL's
/// interpolation), so a segment lasts max over robots of max(distance / speed, angle / angularSpeed) and a
/// path lasts the sum of its segments: its makespan. Rotation does not count for robots whose rotation
/// cannot change what they occupy (discs, spheres, 2D cylinders), nor at all when angularSpeed is
/// infinite or not positive.
class MakespanMetric
{
public:
    /// \brief Speeds from the scenario's robots; \a angularSpeed in rad/s for every robot.
    MakespanMetric(const Scenario& scenario, double angularSpeed = 1.0);

    /// \brief Time robot \a robot needs to move from \a a to \a b.
    double robotDuration(std::size_t robot, double translation, double rotation) const;
    /// \brief Time robot \a robot needs to move from pose \a a to pose \a b.
    double robotDuration(std::size_t robot, const Pose& a, const Pose& b) const;
    /// \brief Duration of the composite segment from \a a to \a b.
    double segmentDuration(const MultiRobotSpace& space, const ompl::base::State* a,
                           const ompl::base::State* b) const;
    /// \brief Makespan of \a path: the sum of its segment durations.
    double pathMakespan(const MultiRobotSpace& space, const ompl::geometric::PathGeometric& path) const;

    /// \brief Top speed of robot \a robot, m/s.
    double speed(std::size_t robot) const { return speeds_[robot]; }
    /// \brief Angular speed, rad/s (infinite: rotation is free).
    double angularSpeed() const { return angularSpeed_; }
    /// \brief True if robot \a robot's rotation takes time.
    bool countsRotation(std::size_t robot) const { return countsRotation_[robot]; }
    std::size_t robotCount() const { return speeds_.size(); }

private:
    int dimension_;
    std::vector<double> speeds_;
    std::vector<bool> countsRotation_;
    double angularSpeed_;
};

/// \brief OMPL optimisation objective: the makespan (MakespanMetric) of a path. Costs add up along a
/// path; the cost-to-go heuristic is the straight composite segment's duration, a lower bound.
class MakespanObjective : public ompl::base::OptimizationObjective
{
public:
    MakespanObjective(const ompl::base::SpaceInformationPtr& si, MultiRobotSpacePtr space,
                      MakespanMetric metric);

    ompl::base::Cost stateCost(const ompl::base::State* s) const override;
    ompl::base::Cost motionCost(const ompl::base::State* s1, const ompl::base::State* s2) const override;
    ompl::base::Cost motionCostHeuristic(const ompl::base::State* s1,
                                         const ompl::base::State* s2) const override;

    const MakespanMetric& metric() const { return metric_; }

private:
    MultiRobotSpacePtr space_;
    MakespanMetric metric_;
};
}  // namespace ompl_cdr
