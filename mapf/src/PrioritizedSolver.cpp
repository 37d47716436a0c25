#include "ompl_cdr/mapf/PrioritizedSolver.h"

#include <algorithm>
#include <numeric>
#include <random>
#include <stdexcept>

#include "SolverSupport.h"
#include "ompl_cdr/mapf/AgentSet.h"
#include "ompl_cdr/mapf/FeasibilityProver.h"
#include "ompl_cdr/mapf/SpaceTimeAStar.h"

namespace ompl_cdr::mapf
{
namespace
{
class PrioritizedSearch
{
public:
    PrioritizedSearch(const Problem& problem, DistanceCache& cache, const PrioritizedOptions& options,
                      SearchBudget& budget)
        : problem_(problem),
          cache_(cache),
          options_(options),
          budget_(budget),
          callers_(problem, false),
          astar_(*problem.graph, cache),
          table_(problem.graph->numVertices(), problem.graph->numEdges()),
          rng_(options.seed)
    {
    }

    Result run();

private:
    enum class Attempt
    {
        Solved,
        Failed,
        Aborted
    };
    /// Plans the agents in \a order; on failure \a failed is the agent without a path.
    Attempt plan(const std::vector<std::uint32_t>& order, std::uint32_t& failed);
    std::vector<std::uint32_t> firstOrder();

    const Problem& problem_;
    DistanceCache& cache_;
    const PrioritizedOptions& options_;
    SearchBudget& budget_;
    detail::CallerIndex callers_;
    SpaceTimeAStar astar_;
    OccupancyTable table_;
    ConstraintTable constraints_;
    std::vector<detail::PathPtr> paths_;
    std::mt19937_64 rng_;
    std::uint64_t lowLevelCalls_{0};
};

std::vector<std::uint32_t> PrioritizedSearch::firstOrder()
{
    std::vector<std::uint32_t> order(problem_.numAgents());
    std::iota(order.begin(), order.end(), 0U);
    std::vector<std::uint32_t> distance(order.size());
    for (std::uint32_t i : order)
        distance[i] =
            cache_.distancesTo(problem_.agents[i].goal, problem_.agents[i].size)[problem_.agents[i].start];
    std::stable_sort(order.begin(), order.end(),
                     [&](std::uint32_t a, std::uint32_t b) { return distance[a] < distance[b]; });
    return order;
}

PrioritizedSearch::Attempt PrioritizedSearch::plan(const std::vector<std::uint32_t>& order,
                                                   std::uint32_t& failed)
{
    const std::size_t n = problem_.numAgents();
    table_.clear();
    paths_.assign(n, nullptr);
    AgentSet planned(n);
    for (std::uint32_t agent : order)
    {
        callers_.fillGiven(agent, planned, paths_, constraints_);
        const LowLevelQuery q = detail::queryFor(problem_, agent, constraints_, table_, &planned);
        ++lowLevelCalls_;
        LowLevelResult r = astar_.search(q, budget_);
        if (r.outcome == LowLevelResult::Outcome::Aborted)
            return Attempt::Aborted;
        if (!r.found())
        {
            failed = agent;
            return Attempt::Failed;
        }
        paths_[agent] = std::make_shared<const Path>(std::move(r.path));
        table_.addPath(agent, *paths_[agent], problem_.agents[agent].size,
                       problem_.exemptStartAndGoalOccupancy);
        planned.insert(agent);
    }
    return Attempt::Solved;
}

Result PrioritizedSearch::run()
{
    Result result;
    const auto finish = [&]() -> Result
    {
        detail::recordBudget(result, budget_);
        result.lowLevelCalls = lowLevelCalls_;
        result.lowerBound = detail::independentLowerBound(problem_, cache_);
        return result;
    };
    const FeasibilityProver::Verdict verdict = FeasibilityProver::prove(problem_, cache_, 0, budget_);
    if (verdict.infeasible)
    {
        result.status = Status::NoSolution;
        result.message = verdict.reason;
        return finish();
    }
    std::vector<std::uint32_t> order = firstOrder();
    for (std::uint64_t attempt = 0; attempt < std::max<std::uint64_t>(options_.maxRestarts, 1); ++attempt)
    {
        if (!budget_.chargeHighLevel())
        {
            detail::gaveUp(result, budget_);
            return finish();
        }
        std::uint32_t failed = 0;
        const Attempt outcome = plan(order, failed);
        if (outcome == Attempt::Aborted)
        {
            detail::gaveUp(result, budget_);
            return finish();
        }
        if (outcome == Attempt::Solved)
        {
            result.status = Status::Solved;
            for (const auto& p : paths_)
                result.paths.push_back(*p);
            detail::computeCosts(result);
            result.message = "order " + std::to_string(attempt + 1);
            return finish();
        }
        // Restart: a random order with the agent that failed first.
        std::shuffle(order.begin(), order.end(), rng_);
        std::iter_swap(order.begin(), std::find(order.begin(), order.end(), failed));
    }
    result.status = Status::GaveUp;
    result.reason = StopReason::SearchExhausted;
    result.message = "no path for some agent in " + std::to_string(options_.maxRestarts) + " priority orders";
    return finish();
}
}  // namespace

Result PrioritizedSolver::solve(const Problem& problem, const Limits& limits)
{
    const std::string error = problem.validationError();
    if (!error.empty())
        throw std::invalid_argument("mapf::PrioritizedSolver: " + error);
    SearchBudget budget(limits);
    PrioritizedSearch search(problem, distanceCache(problem), options_, budget);
    return search.run();
}
}  // namespace ompl_cdr::mapf
