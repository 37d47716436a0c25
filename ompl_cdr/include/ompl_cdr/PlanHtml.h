#pragma once

#include <iosfwd>
#include <string>

#include "ompl_cdr/Plan.h"
#include "ompl_cdr/Scenario.h"
#include "ompl_cdr/skeleton/Skeleton.h"

namespace ompl_cdr
{
/// \brief Options of the animated HTML viewer of a plan.
struct PlanHtmlOptions
{
    std::string title;                            ///< caption above the view (default: the scenario's name)
    const skeleton::Skeleton* skeleton{nullptr};  ///< optional overlay: the workspace skeleton
    double positionQuantum{1e-3};                 ///< metres; coordinates are stored as multiples of it
    double timeQuantum{1e-3};                     ///< seconds; times are stored as multiples of it
};

/// \brief Writes one self-contained HTML file (inline script, no network) that plays \a plan on
/// \a scenario: the robots as their shapes moving in time, play/pause, a time slider, speed and trail
/// controls, names on hover; 3D scenarios in an orbit/zoom view with semi-transparent obstacles.
///
/// Only the plan's own waypoints are stored (the page interpolates them as the plan does: linearly in
/// position, along the shortest rotation), without waypoints that lie on the motion between their
/// neighbours, quantised and delta-coded, with one time table shared by all robots. The page exposes
/// window.viewer (setTime, robotScreenPositions, worldToScreen, ...) for tests; a URL fragment #t=SECONDS
/// opens it at that time, #play starts it playing.
/// Throws std::invalid_argument if the plan's robots are not the scenario's (names, order, dimension) or a
/// robot has no waypoint.
void writePlanHtml(const Scenario& scenario, const Plan& plan, std::ostream& out,
                   const PlanHtmlOptions& options = {});
/// \brief Writes the viewer to \a path; throws std::runtime_error if the file cannot be written.
void writePlanHtml(const Scenario& scenario, const Plan& plan, const std::string& path,
                   const PlanHtmlOptions& options = {});
}  // namespace ompl_cdr
