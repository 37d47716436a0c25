#pragma once

#include <optional>
#include <string>

#include "ompl_cdr/Scenario.h"
#include "ompl_cdr/ScenarioFamilies.h"

namespace ompl_cdr
{
/// \brief Loads a scenario YAML file. For a family file, \a robots picks the team size (the family's
/// default when absent). Throws ScenarioError naming the file, the key and the line on any bad input.
Scenario loadScenario(const std::string& path, std::optional<int> robots = std::nullopt);

/// \brief The team sizes a scenario file offers without generating it: a family's range, or
/// {n, n, 1, n} for a file listing n robots. Throws ScenarioError like loadScenario().
TeamSizeRange scenarioTeamSizes(const std::string& path);
}  // namespace ompl_cdr
