#pragma once

#include <ompl/geometric/PathGeometric.h>
#include <string>
#include <vector>

#include "ompl_cdr/Makespan.h"
#include "ompl_cdr/MultiRobotSpace.h"
#include "ompl_cdr/Scenario.h"

namespace ompl_cdr
{
/// \brief A robot's pose at a time.
struct Waypoint
{
    double time{0.0};  ///< seconds from the plan's start
    Pose pose;
};

/// \brief One robot's timed trajectory: between consecutive waypoints the robot moves linearly in position
/// and along the shortest rotation; after its last waypoint it stays put.
struct RobotPlan
{
    std::string name;
    std::vector<Waypoint> waypoints;
};

/// \brief A timed multi-robot plan: one trajectory per robot, in the scenario's robot order.
struct Plan
{
    std::string scenario;  ///< the scenario's name
    int dimension{2};
    std::vector<RobotPlan> robots;
    double makespan{0.0};  ///< time at which the last robot arrives

    /// \brief Times a composite path: robots move in lockstep, each segment lasting as long as its slowest
    /// robot needs (MakespanMetric). Every robot gets one waypoint per path state.
    static Plan fromPath(const Scenario& scenario, const MultiRobotSpace& space, const MakespanMetric& metric,
                         const ompl::geometric::PathGeometric& path);
};
}  // namespace ompl_cdr
