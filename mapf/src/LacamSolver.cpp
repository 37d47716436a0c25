#include "ompl_cdr/mapf/LacamSolver.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>
#include <unordered_map>

#include "JointStepRules.h"
#include "PibtGenerator.h"
#include "SolverSupport.h"
#include "ompl_cdr/mapf/FeasibilityProver.h"
#include "ompl_cdr/mapf/NeighborhoodImprover.h"
#include "ompl_cdr/mapf/SolutionChecker.h"

namespace ompl_cdr::mapf
{
namespace
{
using detail::AgentStep;
using detail::Configuration;

/// "Agent order[depth - 1] takes step": one node of a configuration's lazily grown constraint tree;
/// the constraints of a node are those on the way to the tree's root.
struct StepConstraint
{
    std::int32_t parent;
    std::uint32_t depth;
    AgentStep step;
};

/// A sequence of configurations and the edges each agent takes between consecutive ones (kNoEdge: wait).
struct JointPlan
{
    std::vector<Configuration> configs;
    std::vector<std::vector<EdgeId>> edges;
};

/// A configuration reached by the search, with what it needs while it may still be expanded.
struct SearchNode
{
    Configuration config;
    std::vector<EdgeId> via;  ///< edges taken from the parent (kept only with parallel edges)
    Time t{0};
    std::uint32_t parent{0};
    std::vector<float> priority;
    std::vector<std::uint32_t> order;  ///< agents by decreasing priority
    std::vector<StepConstraint> tree;  ///< breadth-first: tree[next..] are still to be tried
    std::size_t next{0};
};

class LacamSearch
{
public:
    /// \a expansionCap: this attempt's own limit on high-level steps (restarts, see capped()).
    LacamSearch(const Problem& problem, DistanceCache& cache, const LacamOptions& options,
                SearchBudget& budget, std::uint64_t seed, std::uint64_t expansionCap);
    Result run();
    /// Whether run() stopped at the attempt's own cap (not at the caller's limits).
    bool capped() const { return capped_; }

private:
    static constexpr std::uint32_t kRoot = UINT32_MAX;

    std::uint32_t addNode(Configuration config, const std::vector<AgentStep>* steps, Time t,
                          std::uint32_t parent);
    std::uint64_t hashOf(const Configuration& c, Time t) const;
    std::uint32_t find(const Configuration& c, Time t) const;
    /// Takes the node's next constraint, grows the tree below it and asks PIBT for a successor; the
    /// successor's index when it is valid, kRoot otherwise.
    std::uint32_t tryNextSuccessor(std::uint32_t index);
    void collectConstraints(const SearchNode& node, std::int32_t constraint);
    JointPlan planTo(std::uint32_t goal) const;
    /// Skips configurations that can be reached directly from an earlier one.
    JointPlan shortcut(const JointPlan& plan);
    /// Whether \a from -> \a to is one valid joint step (through \a edges, or the lowest-index edges);
    /// \a reached is \a to with the flags that step gives. The steps are left in steps_.
    bool directStep(const Configuration& from, const Configuration& to, const std::vector<EdgeId>* edges,
                    Configuration& reached);
    std::vector<Path> pathsOf(const JointPlan& plan) const;
    Result finish(Result& result);
    /// The paths to \a goal, shortcut and optionally improved.
    Result solution(std::uint32_t goal, Result& result);

    const Problem& problem_;
    const Graph& graph_;
    DistanceCache& cache_;
    const LacamOptions& options_;
    SearchBudget& budget_;
    detail::JointStepRules rules_;
    std::vector<const std::vector<std::uint32_t>*> distances_;
    detail::PibtGenerator pibt_;
    std::mt19937_64 rng_;
    bool keepEdges_{false};
    std::vector<SearchNode> nodes_;
    std::unordered_multimap<std::uint64_t, std::uint32_t> explored_;
    std::uint64_t storedPositions_{0};
    std::uint64_t expansionCap_;
    std::uint64_t expansions_{0};
    bool capped_{false};
    std::uint64_t chargedSteps_{0};
    std::vector<AgentStep> fixed_;
    std::vector<char> isFixed_;
    std::vector<AgentStep> steps_;
};

LacamSearch::LacamSearch(const Problem& problem, DistanceCache& cache, const LacamOptions& options,
                         SearchBudget& budget, std::uint64_t seed, std::uint64_t expansionCap)
    : problem_(problem),
      graph_(*problem.graph),
      cache_(cache),
      options_(options),
      budget_(budget),
      rules_(problem),
      distances_(
          [&]
          {
              std::vector<const std::vector<std::uint32_t>*> d;
              for (const Agent& a : problem.agents)
                  d.push_back(&cache.distancesTo(a.goal, a.size));
              return d;
          }()),
      pibt_(rules_, distances_),
      rng_(seed),
      expansionCap_(expansionCap),
      fixed_(problem.numAgents()),
      isFixed_(problem.numAgents(), 0)
{
    for (EdgeId e = 0; e < graph_.numEdges() && !keepEdges_; ++e)
        keepEdges_ = graph_.countEdges(graph_.edgeSource(e), graph_.edgeTarget(e)) > 1;
}

std::uint64_t LacamSearch::hashOf(const Configuration& c, Time t) const
{
    std::uint64_t h = 1469598103934665603ULL ^ static_cast<std::uint64_t>(rules_.clamp(t));
    for (VertexId v : c.at)
        h = (h ^ v) * 1099511628211ULL;
    for (std::uint8_t f : c.flags)
        h = (h ^ f) * 1099511628211ULL;
    return h;
}

std::uint32_t LacamSearch::find(const Configuration& c, Time t) const
{
    const auto range = explored_.equal_range(hashOf(c, t));
    for (auto it = range.first; it != range.second; ++it)
    {
        const SearchNode& n = nodes_[it->second];
        if (rules_.clamp(n.t) == rules_.clamp(t) && n.config == c)
            return it->second;
    }
    return kRoot;
}

std::uint32_t LacamSearch::addNode(Configuration config, const std::vector<AgentStep>* steps, Time t,
                                   std::uint32_t parent)
{
    const auto index = static_cast<std::uint32_t>(nodes_.size());
    const std::size_t n = problem_.numAgents();
    SearchNode node;
    node.config = std::move(config);
    node.t = t;
    node.parent = parent;
    if (steps && keepEdges_)
        for (const AgentStep& s : *steps)
            node.via.push_back(s.edge);
    // PIBT's priorities: agents away from their goal gain one per step, those at it drop back to their
    // fractional part, so that long-delayed agents go first.
    node.priority.resize(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        const bool atGoal = node.config.at[i] == problem_.agents[i].goal;
        if (parent == kRoot)
        {
            const std::uint32_t d = (*distances_[i])[problem_.agents[i].start];
            node.priority[i] = d == DistanceCache::kUnreachable
                                   ? 0.0F
                                   : static_cast<float>(d) / static_cast<float>(graph_.numVertices() + 1);
        }
        else
        {
            const float p = nodes_[parent].priority[i];
            node.priority[i] = atGoal ? p - std::floor(p) : p + 1.0F;
        }
    }
    node.order.resize(n);
    std::iota(node.order.begin(), node.order.end(), 0U);
    std::stable_sort(node.order.begin(), node.order.end(),
                     [&](std::uint32_t a, std::uint32_t b) { return node.priority[a] > node.priority[b]; });
    node.tree.push_back(StepConstraint{-1, 0, AgentStep{}});
    explored_.emplace(hashOf(node.config, t), index);
    storedPositions_ += n;
    nodes_.push_back(std::move(node));
    return index;
}

void LacamSearch::collectConstraints(const SearchNode& node, std::int32_t constraint)
{
    std::fill(isFixed_.begin(), isFixed_.end(), 0);
    for (std::int32_t c = constraint; c >= 0 && node.tree[c].depth > 0; c = node.tree[c].parent)
    {
        const std::uint32_t agent = node.order[node.tree[c].depth - 1];
        fixed_[agent] = node.tree[c].step;
        isFixed_[agent] = 1;
    }
}

std::uint32_t LacamSearch::tryNextSuccessor(std::uint32_t index)
{
    const auto c = static_cast<std::int32_t>(nodes_[index].next++);
    {
        // Grow the tree lazily: the children fix the next agent in priority order to each of its steps.
        SearchNode& node = nodes_[index];
        const StepConstraint constraint = node.tree[c];
        if (constraint.depth < problem_.numAgents())
        {
            const std::uint32_t agent = node.order[constraint.depth];
            const std::size_t first = node.tree.size();
            rules_.forEachStep(agent, node.config, node.t,
                               [&](const AgentStep& s) {
                                   node.tree.push_back(StepConstraint{c, constraint.depth + 1, s});
                               });
            std::shuffle(node.tree.begin() + static_cast<std::ptrdiff_t>(first), node.tree.end(), rng_);
        }
    }
    const SearchNode& node = nodes_[index];
    collectConstraints(node, c);
    const bool proposed = pibt_.propose(node.config, node.t, node.order, fixed_, isFixed_, rng_, steps_);
    for (; chargedSteps_ < pibt_.considered(); ++chargedSteps_)
        if (!budget_.chargeLowLevel())
            return kRoot;
    if (!proposed)
        return kRoot;
    Configuration next;
    next.at.resize(steps_.size());
    for (std::size_t i = 0; i < steps_.size(); ++i)
        next.at[i] = steps_[i].to;
    if (rules_.exempt())
        for (std::size_t i = 0; i < steps_.size(); ++i)
            next.flags.push_back(rules_.flagsAfter(i, node.config, steps_[i]));
    if (!rules_.stepValid(node.config, steps_, next, node.t))
        return kRoot;
    const Time t = node.t + 1;
    const std::uint32_t known = find(next, t);
    if (known != kRoot)
        return known;
    return addNode(std::move(next), &steps_, t, index);
}

JointPlan LacamSearch::planTo(std::uint32_t goal) const
{
    std::vector<std::uint32_t> chain;
    for (std::uint32_t k = goal; k != kRoot; k = nodes_[k].parent)
        chain.push_back(k);
    std::reverse(chain.begin(), chain.end());
    JointPlan plan;
    for (std::size_t k = 0; k < chain.size(); ++k)
    {
        const SearchNode& node = nodes_[chain[k]];
        if (k > 0)
        {
            const Configuration& before = plan.configs.back();
            std::vector<EdgeId> edges(before.at.size(), kNoEdge);
            for (std::size_t i = 0; i < edges.size(); ++i)
                if (before.at[i] != node.config.at[i])
                    edges[i] = keepEdges_ ? node.via[i] : graph_.findEdge(before.at[i], node.config.at[i]);
            plan.edges.push_back(std::move(edges));
        }
        plan.configs.push_back(node.config);
    }
    return plan;
}

bool LacamSearch::directStep(const Configuration& from, const Configuration& to,
                             const std::vector<EdgeId>* edges, Configuration& reached)
{
    const std::size_t n = problem_.numAgents();
    steps_.assign(n, AgentStep{});
    reached.at = to.at;
    reached.flags.clear();
    for (std::size_t i = 0; i < n; ++i)
    {
        AgentStep wanted{to.at[i], kNoEdge, false};
        if (from.at[i] != to.at[i])
        {
            wanted.edge = edges ? (*edges)[i] : graph_.findEdge(from.at[i], to.at[i]);
            if (wanted.edge == kNoEdge)
                return false;
        }
        wanted.park =
            (rules_.flagsOf(to, i) & detail::kParked) && !(rules_.flagsOf(from, i) & detail::kParked);
        bool allowed = false;
        rules_.forEachStep(
            i, from, 0,
            [&](const AgentStep& s)
            { allowed = allowed || (s.to == wanted.to && s.edge == wanted.edge && s.park == wanted.park); });
        if (!allowed)
            return false;
        steps_[i] = wanted;
        if (rules_.exempt())
            reached.flags.push_back(rules_.flagsAfter(i, from, wanted));
    }
    return rules_.stepValid(from, steps_, reached, 0);
}

JointPlan LacamSearch::shortcut(const JointPlan& plan)
{
    // Without time-specific constraints a joint step is valid at any time, so a configuration may be
    // reached earlier whenever it is one joint step away (every agent on it or next to it).
    constexpr std::size_t kWindow = 16;
    if (rules_.horizon() > 0 || plan.configs.size() < 3)
        return plan;
    JointPlan out;
    out.configs.push_back(plan.configs.front());
    for (std::size_t i = 0; i + 1 < plan.configs.size();)
    {
        std::size_t j = std::min(i + kWindow, plan.configs.size() - 1);
        Configuration reached;
        for (; j > i; --j)
            if (directStep(out.configs.back(), plan.configs[j], j == i + 1 ? &plan.edges[i] : nullptr,
                           reached))
                break;
        if (j == i)
            return plan;  // the original step no longer fits the changed exemption flags: keep the plan
        std::vector<EdgeId> edges(steps_.size());
        for (std::size_t a = 0; a < steps_.size(); ++a)
            edges[a] = steps_[a].edge;
        out.edges.push_back(std::move(edges));
        out.configs.push_back(std::move(reached));
        i = j;
    }
    return out;
}

std::vector<Path> LacamSearch::pathsOf(const JointPlan& plan) const
{
    const std::size_t n = problem_.numAgents();
    std::vector<Path> paths(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        Path& p = paths[i];
        for (std::size_t k = 0; k < plan.configs.size(); ++k)
        {
            if (k > 0)
                p.edges.push_back(plan.edges[k - 1][i]);
            p.vertices.push_back(plan.configs[k].at[i]);
        }
        // Paths end at the final arrival.
        while (p.vertices.size() > 1 && p.edges.back() == kNoEdge &&
               p.vertices[p.vertices.size() - 2] == p.vertices.back())
        {
            p.vertices.pop_back();
            p.edges.pop_back();
        }
    }
    return paths;
}

Result LacamSearch::finish(Result& result)
{
    detail::recordBudget(result, budget_);
    result.highLevelGenerated = nodes_.size();
    result.lowLevelCalls = result.highLevelExpanded;
    result.lowerBound = detail::independentLowerBound(problem_, cache_);
    return result;
}

Result LacamSearch::run()
{
    Result result;
    const FeasibilityProver::Verdict verdict = FeasibilityProver::prove(problem_, cache_, 0, budget_);
    if (verdict.infeasible)
    {
        result.status = Status::NoSolution;
        result.message = verdict.reason;
        return finish(result);
    }
    Configuration start = rules_.start();
    if (!rules_.startValid(start))
    {
        result.status = Status::NoSolution;
        result.message = "the start configuration breaks a capacity or a caller constraint";
        return finish(result);
    }
    std::vector<std::uint32_t> open{addNode(std::move(start), nullptr, 0, kRoot)};
    std::uint32_t goal = rules_.finished(nodes_[0].config, 0) ? 0 : kRoot;
    while (goal == kRoot && !open.empty())
    {
        const std::uint32_t index = open.back();
        if (nodes_[index].next == nodes_[index].tree.size())
        {
            // Every successor has been generated: only the configuration is still needed (for paths).
            SearchNode& done = nodes_[index];
            std::vector<float>().swap(done.priority);
            std::vector<std::uint32_t>().swap(done.order);
            std::vector<StepConstraint>().swap(done.tree);
            done.next = 0;
            open.pop_back();
            continue;
        }
        if (++expansions_ > expansionCap_)
        {
            capped_ = true;
            result.status = Status::GaveUp;
            result.reason = StopReason::HighLevelLimit;
            result.message = "attempt capped at " + std::to_string(expansionCap_) + " steps";
            return finish(result);
        }
        if (!budget_.chargeHighLevel())
        {
            detail::gaveUp(result, budget_);
            return finish(result);
        }
        if (storedPositions_ > options_.maxStoredPositions)
        {
            result.status = Status::GaveUp;
            result.reason = StopReason::HighLevelLimit;
            result.message = "stopped: stored configurations reached the memory cap";
            return finish(result);
        }
        const std::size_t before = nodes_.size();
        const std::uint32_t successor = tryNextSuccessor(index);
        if (budget_.exhausted())
        {
            detail::gaveUp(result, budget_);
            return finish(result);
        }
        if (successor == kRoot)
            continue;
        // A configuration seen before goes back on top too (LaCAM's re-insertion): its remaining
        // successors are tried from there, which leaves dead ends faster.
        open.push_back(successor);
        if (nodes_.size() > before && rules_.finished(nodes_[successor].config, nodes_[successor].t))
            goal = successor;
    }
    if (goal == kRoot)
    {
        result.status = Status::NoSolution;
        result.message = "every reachable configuration was explored (" + std::to_string(nodes_.size()) + ")";
        return finish(result);
    }
    return solution(goal, result);
}

Result LacamSearch::solution(std::uint32_t goal, Result& result)
{
    result.status = Status::Solved;
    const JointPlan found = planTo(goal);
    result.paths = pathsOf(shortcut(found));
    if (!SolutionChecker::check(problem_, result.paths).valid)  // a guard: not expected to happen
        result.paths = pathsOf(found);
    if (options_.improveIterations > 0 && !budget_.exhausted())
    {
        NeighborhoodImprover improver(problem_, cache_,
                                      {options_.improveIterations, std::numeric_limits<double>::infinity(),
                                       options_.neighborhoodSize, options_.seed});
        const ImprovementReport report = improver.improve(result.paths, budget_);
        result.message = report.summary();
    }
    detail::computeCosts(result);
    result.message = "LaCAM: " + std::to_string(nodes_.size()) + " configurations" +
                     (result.message.empty() ? "" : "; " + result.message);
    return finish(result);
}
}  // namespace

Result LacamSolver::solve(const Problem& problem, const Limits& limits)
{
    const std::string error = problem.validationError();
    if (!error.empty())
        throw std::invalid_argument("mapf::LacamSolver: " + error);
    SearchBudget budget(limits);
    // Restarts with doubling caps and fresh seeds: run lengths vary a lot with the seed on puzzles
    // (junction rooms), and a cap that keeps doubling keeps the search complete.
    std::uint64_t cap =
        options_.restartSteps == 0 ? std::numeric_limits<std::uint64_t>::max() : options_.restartSteps;
    for (std::uint64_t attempt = 0;; ++attempt)
    {
        LacamSearch search(problem, distanceCache(problem), options_, budget, options_.seed + attempt, cap);
        Result r = search.run();
        if (!search.capped())
        {
            if (attempt > 0)
                r.message += " (attempt " + std::to_string(attempt + 1) + ")";
            return r;
        }
        cap = cap > std::numeric_limits<std::uint64_t>::max() / 2 ? std::numeric_limits<std::uint64_t>::max()
                                                                  : 2 * cap;
    }
}
}  // namespace ompl_cdr::mapf
