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
/// polygons inscribed in the arcs (a subset of the true configuration-space obstacles). 3D, or when the
/// graph cannot be finished in time: the straight-line distance.
struct LowerBound
{
    struct Options
    {
        double timeLimit{2.0};       ///< seconds for the whole computation; then straight lines
        double arcStep{M_PI / 8.0};  ///< rad of arc per inscribed chord at a grown corner
    };

    std::vector<double> robotSeconds;  ///< per robot, in the scenario's order
    std::vector<std::string> method;   ///< per robot: "visibility" or "straight_line"
    double makespan{0.0};              ///< max over robots
    double sumOfCosts{0.0};            ///< sum over robots
    double seconds{0.0};               ///< time taken to compute it

    /// \brief The bounds for \a scenario.
    static LowerBound compute(const Scenario& scenario, const Options& options);
    static LowerBound compute(const Scenario& scenario) { return compute(scenario, Options{}); }
};
}  // namespace ompl_cdr
