#include "ompl_cdr/mapf/Objective.h"

namespace ompl_cdr::mapf
{
std::string toString(Objective objective)
{
    return objective == Objective::SumOfCosts ? "soc" : "makespan";
}

std::optional<Objective> parseObjective(const std::string& text)
{
    if (text == "soc" || text == "sum-of-costs")
        return Objective::SumOfCosts;
    if (text == "makespan")
        return Objective::Makespan;
    return std::nullopt;
}
}  // namespace ompl_cdr::mapf
