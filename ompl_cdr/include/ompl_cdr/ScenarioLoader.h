#pragma once

#include <optional>
#include <string>

#include "ompl_cdr/Scenario.h"

namespace ompl_cdr
{
/// \brief Loads a scenario YAML file. For a family file, \a robots picks the team size (the family's
/// default when absent). Throws ScenarioError naming the file, the key and the line on any bad input.
Scenario loadScenario(const std::string& path, std::optional<int> robots = std::nullopt);
}  // namespace ompl_cdr
