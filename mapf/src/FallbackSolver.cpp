#include "ompl_cdr/mapf/FallbackSolver.h"

#include <stdexcept>

namespace ompl_cdr::mapf
{
FallbackSolver::FallbackSolver(std::unique_ptr<Solver> first, std::unique_ptr<Solver> second)
    : first_(std::move(first)), second_(std::move(second))
{
    if (!first_ || !second_)
        throw std::invalid_argument("mapf::FallbackSolver: both solvers are required");
}

Result FallbackSolver::solve(const Problem& problem, const Limits& limits)
{
    Result a = first_->solve(problem, limits);
    if (a.status != Status::GaveUp || a.reason != StopReason::SearchExhausted)
    {
        a.message = first_->name() + (a.message.empty() ? "" : ": " + a.message);
        a.solver = first_->name();
        return a;
    }
    // The second solver gets the rest of the budget.
    Limits rest = limits;
    rest.timeSeconds = limits.timeSeconds - a.runtimeSeconds;
    if (limits.maxHighLevelExpansions != Limits{}.maxHighLevelExpansions)
        rest.maxHighLevelExpansions -= std::min(rest.maxHighLevelExpansions, a.highLevelExpanded);
    if (limits.maxLowLevelExpansions != Limits{}.maxLowLevelExpansions)
        rest.maxLowLevelExpansions -= std::min(rest.maxLowLevelExpansions, a.lowLevelExpanded);
    Result b = second_->solve(problem, rest);
    b.highLevelExpanded += a.highLevelExpanded;
    b.highLevelGenerated += a.highLevelGenerated;
    b.lowLevelExpanded += a.lowLevelExpanded;
    b.lowLevelCalls += a.lowLevelCalls;
    b.runtimeSeconds += a.runtimeSeconds;
    b.message = first_->name() + " gave up (" + a.message + "); " + second_->name() +
                (b.message.empty() ? "" : ": " + b.message);
    b.solver = second_->name();
    return b;
}
}  // namespace ompl_cdr::mapf
