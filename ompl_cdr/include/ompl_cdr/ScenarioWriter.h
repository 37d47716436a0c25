#pragma once

#include <string>

#include "ompl_cdr/Scenario.h"

namespace ompl_cdr
{
/// \brief \a scenario in the fixed (non-family) scenario YAML format: bounds, every obstacle and every
/// robot written out (a family's generated team, a URDF robot's collision shape), numbers with 17
/// significant digits so that loadScenario() of the text gives the same doubles. A precomputed skeleton
/// is referred to by its absolute path.
std::string scenarioYaml(const Scenario& scenario);

/// \brief Writes scenarioYaml(\a scenario) to \a path; throws ScenarioError naming the file on failure.
void writeScenario(const Scenario& scenario, const std::string& path);
}  // namespace ompl_cdr
