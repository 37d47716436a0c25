#pragma once

#include <optional>
#include <string>

namespace ompl_cdr::mapf
{
/// \brief What an optimal solver minimises. An agent's cost is the time of its final arrival at its goal
/// (the time after which it never leaves); sum of costs adds them, makespan takes the largest.
enum class Objective
{
    SumOfCosts,
    Makespan
};

/// \brief "soc" or "makespan".
std::string toString(Objective objective);
/// \brief Parses "soc" / "makespan"; nullopt otherwise.
std::optional<Objective> parseObjective(const std::string& text);
}  // namespace ompl_cdr::mapf
