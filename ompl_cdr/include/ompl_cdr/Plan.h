#pragma once

#include <ompl/geometric/PathGeometric.h>
#include <string>
#include <vector>

#include "ompl_cdr/Angles.h"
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

/// \brief An execution constraint: the robot leaves its waypoint \a waypoint only once robot \a robot (index
/// in Plan::robots) has reached its waypoint \a reached.
struct Precedence
{
    std::size_t waypoint{0};
    std::size_t robot{0};
    std::size_t reached{0};
    bool operator==(const Precedence& o) const
    {
        return waypoint == o.waypoint && robot == o.robot && reached == o.reached;
    }
};

/// \brief One robot's timed trajectory: between consecutive waypoints the robot moves linearly in position
/// and along the shortest rotation; after its last waypoint it stays put.
struct RobotPlan
{
    std::string name;
    std::vector<Waypoint> waypoints;
    /// Empty for a plan without a temporal plan graph; else every execution that honours these (with any
    /// delays) is as collision-free as the plan (TemporalPlanGraph).
    std::vector<Precedence> precedences{};

    /// \brief The pose at time \a t (the first pose before 0, the last after the last waypoint).
    Pose poseAt(double t, int dimension) const;
    /// \brief The pose a fraction \a s of the way from \a a to \a b: linear in position, shortest rotation.
    static Pose interpolate(const Pose& a, const Pose& b, double s, int dimension);
    /// \brief interpolate() in 2D without the orientation (left at its default): the position and the yaw
    /// only, bit for bit as interpolate() has them, for callers that set millions of poses and read no
    /// quaternion.
    static Pose interpolatePositionYaw(const Pose& a, const Pose& b, double s)
    {
        Pose p;
        p.position = a.position + s * (b.position - a.position);
        p.yaw = wrapToPi(a.yaw + s * wrapToPi(b.yaw - a.yaw));  // std::remainder(., 2 pi), cheaper
        return p;
    }
};

/// \brief A timed multi-robot plan: one trajectory per robot, in the scenario's robot order.
struct Plan
{
    std::string scenario;  ///< the scenario's name
    int dimension{2};
    std::vector<RobotPlan> robots;
    double makespan{0.0};  ///< time at which the last robot arrives

    /// \brief Time from which robot \a robot stays at its final pose (the last time it arrives there).
    double arrivalTime(std::size_t robot) const;
    /// \brief Sum over robots of arrivalTime(): the plan's sum of costs.
    double sumOfCosts() const;
    /// \brief The latest waypoint time of any robot (0 without waypoints): the makespan of a plan that
    /// ends at its last waypoints.
    double lastWaypointTime() const;

    /// \brief Times a composite path: robots move in lockstep, each segment lasting as long as its slowest
    /// robot needs (MakespanMetric). Every robot gets one waypoint per path state.
    static Plan fromPath(const Scenario& scenario, const MultiRobotSpace& space, const MakespanMetric& metric,
                         const ompl::geometric::PathGeometric& path);
};
}  // namespace ompl_cdr
