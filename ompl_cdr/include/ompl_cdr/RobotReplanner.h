#pragma once

#include <cstdint>
#include <functional>
#include <optional>

#include "ompl_cdr/CollisionChecker.h"
#include "ompl_cdr/FreeSpaceGraph.h"
#include "ompl_cdr/Makespan.h"
#include "ompl_cdr/Plan.h"

namespace ompl_cdr
{
class TimedObstacles;

/// \brief Re-plans one sphere-like robot of a timed plan as early as possible among the other robots'
/// fixed timed trajectories (prioritized planning in space-time, as in Silver 2005 and the critical-agent
/// step of anytime MAPF improvement).
///
/// A* over (graph vertex, time): each step moves along a FreeSpaceGraph edge at the robot's top speed or
/// waits waitStep seconds; cost is the arrival time, the heuristic the graph distance to the goal at top
/// speed (admissible), and states whose optimistic arrival is not before the deadline are cut. Every move
/// and wait is checked exactly against every other robot (closest approach of two linear motions between
/// consecutive event times); obstacles are the graph's (edges passed the exact swept test). The goal is
/// accepted once the robot can rest there for good. The found trajectory is then straightened by
/// shortcuts that keep the times of its other waypoints (go at once then wait, or wait then go), checked
/// the same way, so a later retiming can move it earlier.
class RobotReplanner
{
public:
    struct Options
    {
        /// Seconds of one wait; <= 0: half the time the robot needs for one lattice step.
        double waitStep{0.0};
        /// Metres kept between the robot and the others beyond contact; <= 0: 5% of the robot's bounding
        /// radius. A gap lets the temporal plan graph order robots that pass each other at the same time
        /// (with pieces shorter than the gap), which it cannot at contact distance.
        double clearance{0.0};
        /// Shortcut tries on the found trajectory at most.
        unsigned int shortcutTries{2000};
        /// When it returns true the search gives up (nothing).
        std::function<bool()> stop;
    };

    RobotReplanner(CollisionCheckerPtr checker, MakespanMetric metric, Options options);

    /// \brief A new trajectory of robot \a robot of \a plan (its first and last poses kept) over \a graph
    /// that reaches the last pose before \a deadline and stays clear of the obstacles and of every other
    /// robot of \a plan, also while resting there afterwards; nothing if the search finds none within
    /// \a expansions (the expansions spent are subtracted from it). Adds and removes the query's start
    /// and goal vertices of \a graph.
    std::optional<RobotPlan> replan(const Plan& plan, std::size_t robot, FreeSpaceGraph& graph,
                                    double deadline, std::uint64_t& expansions) const;

    /// \brief A lower bound on the arrival of every replan() of robot \a robot over \a graph: its graph
    /// distance from its first to its last pose at top speed, alone (infinity if not within \a horizon
    /// seconds or a pose has no vertex). Adds and removes the query's vertices of \a graph.
    double earliestArrival(const Plan& plan, std::size_t robot, FreeSpaceGraph& graph, double horizon) const;

private:
    std::optional<std::vector<Waypoint>> search(const TimedObstacles& others, const FreeSpaceGraph& graph,
                                                std::size_t start, std::size_t goal, double deadline,
                                                std::uint64_t& expansions) const;
    void straighten(const TimedObstacles& others, std::vector<Waypoint>& path) const;
    bool stopped() const { return options_.stop && options_.stop(); }

    CollisionCheckerPtr checker_;
    /// The checker with every robot grown by half the clearance: the others' checks.
    CollisionCheckerPtr apart_;
    MakespanMetric metric_;
    Options options_;
};
}  // namespace ompl_cdr
