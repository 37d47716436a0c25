#include "ompl_cdr/mapf/PbsSolver.h"

#include <algorithm>
#include <memory>
#include <stdexcept>

#include "SolverSupport.h"
#include "ompl_cdr/mapf/AgentSet.h"
#include "ompl_cdr/mapf/ConflictDetector.h"
#include "ompl_cdr/mapf/FeasibilityProver.h"
#include "ompl_cdr/mapf/NeighborhoodImprover.h"
#include "ompl_cdr/mapf/SpaceTimeAStar.h"

namespace ompl_cdr::mapf
{
namespace
{
using detail::PathPtr;

/// A PBS node: a partial priority order (for each agent, the set of agents with higher priority,
/// transitively closed) and paths consistent with it.
struct PbsNode
{
    std::vector<AgentSet> higher;
    std::vector<PathPtr> paths;
    std::uint64_t cost{0};
};

class PbsSearch
{
public:
    PbsSearch(const Problem& problem, const PbsOptions& options, DistanceCache& cache, SearchBudget& budget)
        : problem_(problem),
          options_(options),
          graph_(*problem.graph),
          cache_(cache),
          budget_(budget),
          callers_(problem, false),
          detector_(problem),
          astar_(graph_, cache),
          makespan_(problem.objective == Objective::Makespan),
          table_(graph_.numVertices(), graph_.numEdges()),
          loaded_(problem, table_)
    {
    }

    Result run();

private:
    enum class Replan
    {
        Ok,
        Failed,
        Aborted
    };
    std::uint64_t costOf(const std::vector<PathPtr>& paths) const
    {
        const detail::PathCosts c = detail::costsOf(paths);
        return makespan_ ? c.makespan : c.sumOfCosts;
    }
    /// Adds hi before lo and re-plans lo and every agent below it that no longer fits.
    Replan prioritize(PbsNode& node, std::uint32_t hi, std::uint32_t lo);

    const Problem& problem_;
    const PbsOptions& options_;
    const Graph& graph_;
    DistanceCache& cache_;
    SearchBudget& budget_;
    detail::CallerIndex callers_;
    ConflictDetector detector_;
    SpaceTimeAStar astar_;
    bool makespan_;
    OccupancyTable table_;
    detail::LoadedPaths loaded_;  ///< keeps table_ equal to the paths last synced
    ConstraintTable constraints_;
    std::uint64_t lowLevelCalls_{0};
    std::uint64_t generated_{0};
};

PbsSearch::Replan PbsSearch::prioritize(PbsNode& node, std::uint32_t hi, std::uint32_t lo)
{
    const std::size_t n = problem_.agents.size();
    AgentSet gained = node.higher[hi];
    gained.insert(hi);
    std::vector<std::uint32_t> affected;
    for (std::uint32_t y = 0; y < n; ++y)
        if (y == lo || node.higher[y].contains(lo))
        {
            node.higher[y].unite(gained);
            affected.push_back(y);
        }
    // Higher agents have strictly fewer agents above them: this is a topological order.
    std::vector<std::size_t> rank(n);
    for (std::uint32_t y : affected)
        rank[y] = node.higher[y].count();
    std::stable_sort(affected.begin(), affected.end(),
                     [&](std::uint32_t a, std::uint32_t b) { return rank[a] < rank[b]; });

    loaded_.sync(node.paths);
    for (std::uint32_t x : affected)
    {
        callers_.fillGiven(x, node.higher[x], node.paths, constraints_);
        const LowLevelQuery q = detail::queryFor(problem_, x, constraints_, table_, &node.higher[x]);
        if (astar_.satisfies(q, *node.paths[x]))
            continue;
        ++lowLevelCalls_;
        LowLevelResult r = astar_.search(q, budget_);
        if (r.outcome == LowLevelResult::Outcome::Aborted)
            return Replan::Aborted;
        if (!r.found())
            return Replan::Failed;
        node.paths[x] = std::make_shared<const Path>(std::move(r.path));
        loaded_.replace(x, node.paths[x]);
    }
    node.cost = costOf(node.paths);
    return Replan::Ok;
}

Result PbsSearch::run()
{
    Result result;
    const std::size_t n = problem_.agents.size();
    const auto finish = [&](Result& r) -> Result
    {
        r.lowLevelCalls = lowLevelCalls_;
        r.highLevelGenerated = generated_;
        detail::recordBudget(r, budget_);
        return r;
    };
    const auto verdict = FeasibilityProver::prove(problem_, cache_, options_.proverStates, budget_);
    if (verdict.infeasible)
    {
        result.status = Status::NoSolution;
        result.message = verdict.reason;
        return finish(result);
    }

    // Root: no priorities; each agent's shortest path, avoiding the earlier ones when that costs nothing.
    auto root = std::make_unique<PbsNode>();
    root->higher.assign(n, AgentSet(n));
    root->paths.resize(n);
    loaded_.clear();
    for (std::uint32_t i = 0; i < n; ++i)
    {
        callers_.fillGiven(i, root->higher[i], root->paths, constraints_);
        const LowLevelQuery q = detail::queryFor(problem_, i, constraints_, table_, nullptr);
        ++lowLevelCalls_;
        LowLevelResult r = astar_.search(q, budget_);
        if (r.outcome == LowLevelResult::Outcome::Aborted)
        {
            detail::gaveUp(result, budget_);
            return finish(result);
        }
        if (!r.found())
        {
            result.message = "agent " + std::to_string(i) + " has no path under the caller's constraints";
            if (callers_.conservative(i))
            {
                // Its forbidden goal wait was imposed for all time, which is stricter than asked.
                result.status = Status::GaveUp;
                result.reason = StopReason::SearchExhausted;
                result.message += " as PBS imposes them";
            }
            else
                result.status = Status::NoSolution;
            return finish(result);
        }
        root->paths[i] = std::make_shared<const Path>(std::move(r.path));
        loaded_.replace(i, root->paths[i]);
    }
    root->cost = costOf(root->paths);
    result.lowerBound = static_cast<double>(root->cost);
    ++generated_;

    std::vector<std::unique_ptr<PbsNode>> stack;
    stack.push_back(std::move(root));
    while (!stack.empty())
    {
        std::unique_ptr<PbsNode> node = std::move(stack.back());
        stack.pop_back();
        if (!budget_.chargeHighLevel())
        {
            const double bound = result.lowerBound;
            detail::gaveUp(result, budget_);
            result.lowerBound = bound;
            return finish(result);
        }
        const std::vector<Conflict> conflicts = loaded_.detect(detector_, node->paths);
        if (conflicts.empty())
        {
            result.status = Status::Solved;
            if (options_.improveIterations > 0)
            {
                result.message = "pbs cost " + std::to_string(costOf(node->paths));
                // table_ holds the node's paths (detect() synced it): the improver continues on it.
                NeighborhoodImprover improver(problem_, cache_,
                                              {options_.improveIterations, options_.improveSeconds,
                                               options_.neighborhoodSize, options_.seed});
                const ImprovementReport report = improver.improve(node->paths, table_, budget_);
                loaded_.adopt(node->paths);
                lowLevelCalls_ += report.lowLevelCalls;
                result.message += "; " + report.summary();
            }
            for (const auto& p : node->paths)
                result.paths.push_back(*p);
            detail::computeCosts(result);
            result.optimal =
                static_cast<double>(makespan_ ? result.makespan : result.sumOfCosts) <= result.lowerBound;
            return finish(result);
        }
        // The earliest conflict that still has two agents without an order between them.
        std::uint32_t a = 0, b = 0;
        bool found = false;
        for (const Conflict& c : conflicts)
        {
            for (std::size_t i = 0; i < c.agents.size() && !found; ++i)
                for (std::size_t j = i + 1; j < c.agents.size() && !found; ++j)
                {
                    const std::uint32_t x = c.agents[i], y = c.agents[j];
                    if (!node->higher[x].contains(y) && !node->higher[y].contains(x))
                    {
                        a = x;
                        b = y;
                        found = true;
                    }
                }
            if (found)
                break;
        }
        if (!found)
            continue;  // every conflict is between ordered agents: this order cannot be completed

        std::unique_ptr<PbsNode> children[2];
        const std::uint32_t order[2][2] = {{a, b}, {b, a}};
        for (int k = 0; k < 2; ++k)
        {
            auto child = std::make_unique<PbsNode>(*node);
            const Replan outcome = prioritize(*child, order[k][0], order[k][1]);
            if (outcome == Replan::Aborted)
            {
                const double bound = result.lowerBound;
                detail::gaveUp(result, budget_);
                result.lowerBound = bound;
                return finish(result);
            }
            if (outcome == Replan::Ok)
            {
                children[k] = std::move(child);
                ++generated_;
            }
        }
        // Depth-first: the cheaper child goes on top.
        if (children[0] && children[1] && children[1]->cost < children[0]->cost)
            std::swap(children[0], children[1]);
        for (int k = 1; k >= 0; --k)
            if (children[k])
                stack.push_back(std::move(children[k]));
    }
    result.status = Status::GaveUp;
    result.reason = StopReason::SearchExhausted;
    result.message = "the priority search found no consistent order (PBS is incomplete)";
    return finish(result);
}
}  // namespace

Result PbsSolver::solve(const Problem& problem, const Limits& limits)
{
    const std::string error = problem.validationError();
    if (!error.empty())
        throw std::invalid_argument("mapf::PbsSolver: " + error);
    SearchBudget budget(limits);
    PbsSearch search(problem, options_, distanceCache(problem), budget);
    return search.run();
}
}  // namespace ompl_cdr::mapf
