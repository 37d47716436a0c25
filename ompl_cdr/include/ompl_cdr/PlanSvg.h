#pragma once

#include <iosfwd>
#include <string>

#include "ompl_cdr/Plan.h"
#include "ompl_cdr/Scenario.h"

namespace ompl_cdr
{
/// \brief Options of the SVG picture of a plan.
struct PlanSvgOptions
{
    double pixelsPerMetre{0.0};  ///< 0: fit the workspace into about 1000 px
    bool showFootprints{true};   ///< draw each robot's outline at its start (solid) and goal (dashed)
    std::string title;           ///< optional caption
};

/// \brief Draws the workspace, the obstacles and, for each robot in its own colour, its start, its goal
/// and its path. 3D scenarios are drawn from the top (x right, y up); boxes are shaded by their height.
/// The plan may be empty (no robots): then only the scenario is drawn.
void writePlanSvg(const Scenario& scenario, const Plan& plan, std::ostream& out,
                  const PlanSvgOptions& options = {});
/// \brief Writes the picture to \a path; throws std::runtime_error if the file cannot be written.
void writePlanSvg(const Scenario& scenario, const Plan& plan, const std::string& path,
                  const PlanSvgOptions& options = {});
}  // namespace ompl_cdr
