#pragma once

#include <string>
#include <vector>

#include "ompl_cdr/Scenario.h"

namespace ompl_cdr
{
/// \brief Provable lower bounds on a scenario's makespan and sum of costs.
///
/// Per robot: the length of the shortest path of that robot alone from its start to within the goal
/// tolerance of its goal, divided by its top speed (turning time is ignored, which only lowers it). The
/// robot is replaced by the largest disc (3D: ball) it contains, so a plan the validator accepts can
/// never be faster. 2D: a visibility graph over the obstacles grown by that radius, corners replaced by
/// polygons inscribed in the arcs (a subset of the true configuration-space obstacles). 3D: a search over
/// the cells of a superset of the free space (box obstacles grown by boxes inscribed in the ball). When
/// neither can be finished in time: the straight-line distance.
///
/// Team: a straight corridor too narrow for two robots to pass, which every path of some robots must cross
/// from end to end, is crossed in one direction at a time; the least makespan of that schedule (release:
/// reaching the entry, tail: from the exit to the goal) bounds the makespan too. A robot that must cross
/// several such corridors one after the other (a chain of runs joined by rooms or turns, where it may pass
/// others) reaches each no sooner than it can cross the ones before it and go from each to the next.
/// docs/foundation.md gives the argument and its assumptions.
struct LowerBound
{
    struct Options
    {
        double timeLimit{2.0};       ///< seconds for the whole computation; then straight lines
        double arcStep{M_PI / 8.0};  ///< rad of arc per inscribed chord at a grown corner
        /// Corridors a robot crosses one after the other: each release (tail) includes the crossings and the
        /// ways between the ones before (after) it; false: every corridor on its own
        bool chainCorridors{true};
    };

    std::vector<double> robotSeconds;  ///< per robot, in the scenario's order
    std::vector<std::string> method;   ///< per robot: "visibility", "cells" or "straight_line"
    double makespan{0.0};              ///< max over robots and the corridor bound
    double corridorMakespan{0.0};      ///< the best single-file corridor bound (0: none applies)
    std::size_t corridorRobots{0};     ///< robots in that corridor's schedule
    double sumOfCosts{0.0};            ///< sum over robots
    double seconds{0.0};               ///< time taken to compute it

    /// \brief The bounds for \a scenario.
    static LowerBound compute(const Scenario& scenario, const Options& options);
    static LowerBound compute(const Scenario& scenario) { return compute(scenario, Options{}); }
};
}  // namespace ompl_cdr
