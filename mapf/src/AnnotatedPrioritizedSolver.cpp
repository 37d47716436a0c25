#include "ompl_cdr/mapf/AnnotatedPrioritizedSolver.h"

#include <algorithm>
#include <numeric>
#include <random>
#include <stdexcept>

#include "AnnotatedLowLevel.h"
#include "ompl_cdr/mapf/DistanceCache.h"
#include "ompl_cdr/mapf/SearchBudget.h"

namespace ompl_cdr::mapf
{
Result AnnotatedPrioritizedSolver::solve(const AnnotatedProblem& problem, const Limits& limits) const
{
    if (const std::string error = problem.validationError(); !error.empty())
        throw std::invalid_argument("AnnotatedProblem: " + error);
    const std::size_t n = problem.numAgents();
    SearchBudget budget(limits);
    const AnnotatedLowLevel lowLevel(problem, 1.0);
    DistanceCache cache(problem.graph);
    std::vector<std::vector<std::uint32_t>> distances;
    for (const Agent& agent : problem.agents)
        distances.push_back(cache.distancesTo(agent.goal, 0.0));
    const std::vector<AnnotatedConstraint> none;
    std::vector<AgentConstraintTable> tables;
    for (std::size_t i = 0; i < n; ++i)
        tables.emplace_back(none, i, problem.agents[i].goal);

    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) {
                         return distances[a][problem.agents[a].start] < distances[b][problem.agents[b].start];
                     });
    std::mt19937_64 rng(options_.seed);
    Result result;
    for (std::size_t attempt = 0; attempt <= options_.maxRestarts; ++attempt)
    {
        std::vector<Path> paths(n);
        std::size_t failed = n;
        for (std::size_t i : order)
        {
            ++result.lowLevelCalls;
            auto planned = lowLevel.plan(i, distances[i], tables[i], paths, budget, true);
            if (!planned)
            {
                failed = i;
                break;
            }
            paths[i] = std::move(planned->path);
        }
        result.highLevelExpanded = attempt + 1;
        result.lowLevelExpanded = budget.lowLevelExpanded();
        result.runtimeSeconds = budget.elapsedSeconds();
        if (budget.exhausted() || !budget.check())
        {
            result.reason = budget.reason();
            result.message = "limit hit after " + std::to_string(attempt + 1) + " priority orders";
            return result;
        }
        if (failed == n)
        {
            result.status = Status::Solved;
            for (const Path& p : paths)
            {
                result.sumOfCosts += static_cast<std::uint64_t>(p.cost());
                result.makespan = std::max<std::uint64_t>(result.makespan, p.cost());
            }
            result.paths = std::move(paths);
            result.message = std::to_string(attempt + 1) + " priority orders";
            return result;
        }
        order.erase(std::find(order.begin(), order.end(), failed));
        std::shuffle(order.begin(), order.end(), rng);
        order.insert(order.begin(), failed);
    }
    result.reason = StopReason::SearchExhausted;
    result.message = "no order of " + std::to_string(options_.maxRestarts + 1) + " worked";
    return result;
}
}  // namespace ompl_cdr::mapf
