#include "ompl_cdr/mapf/NeighborhoodImprover.h"

#include <algorithm>
#include <chrono>
#include <random>
#include <stdexcept>
#include <utility>

#include "SolverSupport.h"
#include "ompl_cdr/mapf/AgentSet.h"
#include "ompl_cdr/mapf/ConflictDetector.h"
#include "ompl_cdr/mapf/SpaceTimeAStar.h"

namespace ompl_cdr::mapf
{
namespace
{
using detail::PathPtr;

/// One improve() call: the search state of the large neighbourhood search.
class ImproveRun
{
public:
    ImproveRun(const Problem& problem, const NeighborhoodImproverOptions& options, DistanceCache& cache,
               OccupancyTable& table, SearchBudget& budget)
        : problem_(problem),
          options_(options),
          graph_(*problem.graph),
          cache_(cache),
          budget_(budget),
          callers_(problem, false),
          detector_(problem),
          astar_(graph_, cache),
          makespan_(problem.objective == Objective::Makespan),
          table_(table),
          loaded_(problem, table)
    {
    }

    /// \a paths must be what the table holds; they are replaced by a solution no worse.
    ImprovementReport run(std::vector<PathPtr>& paths);

private:
    /// Neighbourhood choices; each appends distinct agents to \a out (at most targetSize_).
    void delayedAgentNeighborhood(const std::vector<PathPtr>& paths, std::vector<std::uint32_t>& out);
    void intersectionNeighborhood(std::vector<std::uint32_t>& out);
    void randomNeighborhood(std::vector<std::uint32_t>& out);
    /// Adds \a agent to \a out unless already there; true when \a out is full.
    bool addMember(std::uint32_t agent, std::vector<std::uint32_t>& out);
    /// The agents occupying \a v at \a t according to table_.
    void agentsAt(VertexId v, Time t, std::vector<std::uint32_t>& out) const;
    std::uint64_t draw(std::uint64_t bound) { return bound == 0 ? 0 : rng_() % bound; }

    const Problem& problem_;
    const NeighborhoodImproverOptions& options_;
    const Graph& graph_;
    DistanceCache& cache_;
    SearchBudget& budget_;
    detail::CallerIndex callers_;
    ConflictDetector detector_;
    SpaceTimeAStar astar_;
    bool makespan_;
    OccupancyTable& table_;
    detail::LoadedPaths loaded_;
    ConstraintTable constraints_;
    ImprovementReport report_;
    std::mt19937_64 rng_;
    std::vector<Time> shortest_;       ///< each agent's individual shortest path length (delay = cost - it)
    std::vector<char> tabu_;           ///< delayed agents already used as a neighbourhood seed
    std::vector<char> member_;         ///< membership of the neighbourhood being built
    std::vector<VertexId> junctions_;  ///< vertices of degree >= 3
    std::size_t targetSize_{0};
};

bool ImproveRun::addMember(std::uint32_t agent, std::vector<std::uint32_t>& out)
{
    if (out.size() < targetSize_ && !member_[agent])
    {
        member_[agent] = 1;
        out.push_back(agent);
    }
    return out.size() >= targetSize_;
}

void ImproveRun::agentsAt(VertexId v, Time t, std::vector<std::uint32_t>& out) const
{
    for (const OccupancyTable::Entry& e : table_.vertexEntries(v))
        if (e.time == t)
            out.push_back(e.agent);
        else if (e.time > t)
            break;
    for (const OccupancyTable::Entry& e : table_.parkedEntries(v))
        if (e.time <= t)
            out.push_back(e.agent);
}

void ImproveRun::delayedAgentNeighborhood(const std::vector<PathPtr>& paths, std::vector<std::uint32_t>& out)
{
    // The most delayed agent not used recently, and the agents in the way of a shorter path for it: random
    // walks in space-time from points of its path, keeping to states from which it could still arrive
    // earlier than now, collect whoever occupies them (MAPF-LNS's agent-based neighbourhood).
    const std::size_t n = paths.size();
    std::uint32_t seed = 0;
    Time worst = 0;
    for (int pass = 0; pass < 2 && worst == 0; ++pass)
    {
        for (std::uint32_t i = 0; i < n; ++i)
        {
            const Time delay = paths[i]->cost() - shortest_[i];
            if (!tabu_[i] && delay > worst)
            {
                worst = delay;
                seed = i;
            }
        }
        if (worst == 0)
            std::fill(tabu_.begin(), tabu_.end(), 0);
    }
    if (worst == 0)
        return;  // nobody is delayed
    tabu_[seed] = 1;
    addMember(seed, out);
    // Whoever passes its goal after it could have arrived holds it back directly (it must not park
    // before the last such visit): the latest visitors first.
    const VertexId goal = problem_.agents[seed].goal;
    const auto& visits = table_.vertexEntries(goal);
    for (auto it = visits.rbegin(); it != visits.rend() && it->time >= shortest_[seed]; ++it)
        if (addMember(it->agent, out) || out.size() * 2 >= targetSize_)
            break;
    const Path& path = *paths[seed];
    const Time cost = path.cost();
    const auto& distances = cache_.distancesTo(problem_.agents[seed].goal, problem_.agents[seed].size);
    std::vector<std::uint32_t> found;
    std::vector<VertexId> options;
    for (int walk = 0; walk < 16 && out.size() < targetSize_; ++walk)
    {
        Time t = static_cast<Time>(draw(static_cast<std::uint64_t>(cost)));
        VertexId v = path.vertices[t];
        while (t + 1 < cost && out.size() < targetSize_)
        {
            options.clear();
            if (static_cast<Time>(distances[v]) + t + 1 < cost)
                options.push_back(v);
            for (const Adjacent& a : graph_.neighbors(v))
                if (distances[a.vertex] != DistanceCache::kUnreachable &&
                    static_cast<Time>(distances[a.vertex]) + t + 1 < cost)
                    options.push_back(a.vertex);
            if (options.empty())
                break;
            v = options[draw(options.size())];
            ++t;
            found.clear();
            agentsAt(v, t, found);
            for (std::uint32_t a : found)
                if (addMember(a, out))
                    break;
        }
    }
}

void ImproveRun::intersectionNeighborhood(std::vector<std::uint32_t>& out)
{
    // Agents that pass through the junctions nearest to a random junction (breadth-first): they compete
    // for the same crossings, so re-planning them together can reorder who goes first.
    if (junctions_.empty())
        return;
    const VertexId centre = junctions_[draw(junctions_.size())];
    std::vector<VertexId> queue{centre};
    std::vector<char> seen(graph_.numVertices(), 0);
    seen[centre] = 1;
    std::vector<std::uint32_t> found;
    for (std::size_t head = 0; head < queue.size() && out.size() < targetSize_; ++head)
    {
        const VertexId v = queue[head];
        if (graph_.neighbors(v).size() >= 3)
        {
            found.clear();
            for (const OccupancyTable::Entry& e : table_.vertexEntries(v))
                found.push_back(e.agent);
            for (const OccupancyTable::Entry& e : table_.parkedEntries(v))
                found.push_back(e.agent);
            std::sort(found.begin(), found.end());
            found.erase(std::unique(found.begin(), found.end()), found.end());
            // Partial Fisher-Yates: a random subset when more agents pass than fit.
            for (std::size_t k = 0; k < found.size() && out.size() < targetSize_; ++k)
            {
                std::swap(found[k], found[k + draw(found.size() - k)]);
                addMember(found[k], out);
            }
        }
        for (const Adjacent& a : graph_.neighbors(v))
            if (!seen[a.vertex])
            {
                seen[a.vertex] = 1;
                queue.push_back(a.vertex);
            }
    }
}

void ImproveRun::randomNeighborhood(std::vector<std::uint32_t>& out)
{
    const std::size_t n = problem_.agents.size();
    while (out.size() < targetSize_)
        addMember(static_cast<std::uint32_t>(draw(n)), out);
}

ImprovementReport ImproveRun::run(std::vector<PathPtr>& paths)
{
    const std::size_t n = paths.size();
    const auto begin = std::chrono::steady_clock::now();
    const auto overCap = [&]
    {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count() >
               options_.seconds;
    };
    rng_.seed(options_.seed);
    targetSize_ = std::min(std::max<std::size_t>(options_.neighborhoodSize, 2), n);
    shortest_.assign(n, 0);
    for (std::uint32_t i = 0; i < n; ++i)
    {
        const auto& d = cache_.distancesTo(problem_.agents[i].goal, problem_.agents[i].size);
        shortest_[i] = static_cast<Time>(d[problem_.agents[i].start]);
    }
    tabu_.assign(n, 0);
    member_.assign(n, 0);
    junctions_.clear();
    for (VertexId v = 0; v < graph_.numVertices(); ++v)
        if (graph_.neighbors(v).size() >= 3)
            junctions_.push_back(v);

    const std::vector<PathPtr> initial = paths;
    const auto objective = [&](const std::vector<PathPtr>& ps)
    {
        const detail::PathCosts c = detail::costsOf(ps);
        // Makespan first when it is the objective; sum of costs always breaks ties.
        return makespan_ ? std::make_pair(c.makespan, c.sumOfCosts)
                         : std::make_pair(c.sumOfCosts, std::uint64_t{0});
    };
    const auto initialCost = objective(paths);
    loaded_.adopt(paths);
    AgentSet fixed(n);
    for (std::uint32_t i = 0; i < n; ++i)
        fixed.insert(i);

    // Adaptive choice among the neighbourhoods (ALNS): weights follow the improvement each one brings.
    double weights[3] = {1.0, 1.0, 1.0};
    constexpr double kReaction = 0.1;
    std::vector<std::uint32_t> hood;
    std::vector<PathPtr> previous;
    std::uint64_t iterations = 0, accepted = 0, tried[3] = {0, 0, 0}, gained[3] = {0, 0, 0};
    bool stopped = false;
    for (; iterations < options_.iterations && !stopped; ++iterations)
    {
        if (overCap() || !budget_.check())
            break;
        // Roulette wheel on the weights, drawn in integer units for a platform-independent sequence.
        const double total = weights[0] + weights[1] + weights[2];
        const double pick = static_cast<double>(draw(1u << 30)) / static_cast<double>(1u << 30) * total;
        const int kind = pick < weights[0] ? 0 : pick < weights[0] + weights[1] ? 1 : 2;
        ++tried[kind];
        hood.clear();
        if (kind == 0)
            delayedAgentNeighborhood(paths, hood);
        else if (kind == 1)
            intersectionNeighborhood(hood);
        randomNeighborhood(hood);  // tops up a neighbourhood the other choices could not fill
        for (std::uint32_t a : hood)
            member_[a] = 0;
        // A random priority order among the removed agents.
        for (std::size_t k = hood.size(); k > 1; --k)
            std::swap(hood[k - 1], hood[draw(k)]);

        const auto before = objective(paths);
        std::uint64_t oldSum = 0, lowerRest = 0;
        for (std::uint32_t a : hood)
        {
            oldSum += static_cast<std::uint64_t>(paths[a]->cost());
            lowerRest += static_cast<std::uint64_t>(shortest_[a]);
        }
        if (oldSum == lowerRest)
        {
            // Nobody in it is delayed: re-planning cannot shorten anything.
            weights[kind] *= 1.0 - kReaction;
            continue;
        }
        // (Keeping the removed agents' old paths as soft loads, for the low level's conflict-avoiding
        // tie-break, gave no better solutions per second of CPU on the benchmark maps and doubled the
        // cost per iteration on warehouse: they are removed.)
        previous.clear();
        for (std::uint32_t a : hood)
        {
            previous.push_back(paths[a]);
            loaded_.remove(a);
            fixed.erase(a);
        }
        // Prioritized planning of the removed agents against everybody else's paths, all of them hard.
        std::size_t planned = 0;
        std::uint64_t newSum = 0;
        bool ok = true;
        for (; planned < hood.size(); ++planned)
        {
            const std::uint32_t x = hood[planned];
            lowerRest -= static_cast<std::uint64_t>(shortest_[x]);
            callers_.fillGiven(x, fixed, paths, constraints_);
            LowLevelQuery q = detail::queryFor(problem_, x, constraints_, table_, &fixed);
            // A longer path cannot be part of an improvement.
            const std::uint64_t spare =
                makespan_ ? before.first : oldSum - std::min(oldSum, newSum + lowerRest);
            if (spare < static_cast<std::uint64_t>(shortest_[x]))
            {
                ok = false;
                break;
            }
            q.costLimit = static_cast<Time>(spare);
            ++report_.lowLevelCalls;
            LowLevelResult r = astar_.search(q, budget_);
            if (r.outcome == LowLevelResult::Outcome::Aborted)
                stopped = true;
            if (!r.found())
            {
                ok = false;
                break;
            }
            paths[x] = std::make_shared<const Path>(std::move(r.path));
            loaded_.replace(x, paths[x]);
            fixed.insert(x);
            newSum += static_cast<std::uint64_t>(paths[x]->cost());
            // Sum of costs: stop as soon as the rest cannot make it an improvement any more.
            if (!makespan_ && newSum + lowerRest > oldSum)
            {
                ++planned;
                ok = planned == hood.size() && newSum <= oldSum;
                break;
            }
        }
        const bool keep = ok && planned == hood.size() && objective(paths) <= before;
        if (keep)
        {
            ++accepted;
            const auto after = objective(paths);
            // Makespan: the primary gain, or the sum-of-costs gain when the makespan stayed.
            const double gain = static_cast<double>(before.first - after.first) +
                                (before.first == after.first && before.second > after.second
                                     ? static_cast<double>(before.second - after.second)
                                     : 0.0);
            weights[kind] = (1.0 - kReaction) * weights[kind] + kReaction * gain;
            gained[kind] += static_cast<std::uint64_t>(gain);
        }
        else
        {
            weights[kind] = (1.0 - kReaction) * weights[kind];
            for (std::size_t k = 0; k < hood.size(); ++k)
            {
                paths[hood[k]] = previous[k];
                loaded_.replace(hood[k], previous[k]);
                fixed.insert(hood[k]);
            }
        }
        // Keep every choice possible: a neighbourhood that stopped paying still gets tried now and then.
        for (double& w : weights)
            w = std::max(w, 0.05);
    }
    // Re-planning kept to the hard constraints a valid solution satisfies; the check is a guard against
    // returning anything invalid should that ever not hold.
    report_.iterations = iterations;
    report_.accepted = accepted;
    for (int k = 0; k < 3; ++k)
    {
        report_.tried[k] = tried[k];
        report_.gained[k] = gained[k];
    }
    report_.initialCost = initialCost.first;
    if (!loaded_.detect(detector_, paths).empty())
    {
        paths = initial;
        loaded_.sync(paths);
        report_.discarded = true;
        report_.finalCost = initialCost.first;
        return report_;
    }
    report_.finalCost = objective(paths).first;
    return report_;
}
}  // namespace

std::string ImprovementReport::summary() const
{
    if (discarded)
        return "improvement discarded (its solution had conflicts)";
    return "improved " + std::to_string(initialCost) + " -> " + std::to_string(finalCost) + " in " +
           std::to_string(iterations) + " iterations (" + std::to_string(accepted) +
           " accepted; neighbourhoods tried/gain: delayed agent " + std::to_string(tried[0]) + "/" +
           std::to_string(gained[0]) + ", junctions " + std::to_string(tried[1]) + "/" +
           std::to_string(gained[1]) + ", random " + std::to_string(tried[2]) + "/" +
           std::to_string(gained[2]) + ")";
}

NeighborhoodImprover::NeighborhoodImprover(const Problem& problem, DistanceCache& distances,
                                           NeighborhoodImproverOptions options)
    : problem_(problem), distances_(distances), options_(options)
{
}

void NeighborhoodImprover::checkCount(std::size_t numPaths) const
{
    if (numPaths != problem_.agents.size())
        throw std::invalid_argument("mapf::NeighborhoodImprover: " + std::to_string(numPaths) +
                                    " paths for " + std::to_string(problem_.agents.size()) + " agents");
}

ImprovementReport NeighborhoodImprover::improve(std::vector<Path>& paths, SearchBudget& budget)
{
    checkCount(paths.size());
    std::vector<PathPtr> shared;
    shared.reserve(paths.size());
    for (Path& p : paths)
        shared.push_back(std::make_shared<const Path>(std::move(p)));
    const Graph& graph = *problem_.graph;
    OccupancyTable table(graph.numVertices(), graph.numEdges());
    detail::LoadedPaths loaded(problem_, table);
    loaded.clear();
    loaded.sync(shared);
    const ImprovementReport report = improve(shared, table, budget);
    for (std::size_t i = 0; i < paths.size(); ++i)
        paths[i] = *shared[i];
    return report;
}

ImprovementReport NeighborhoodImprover::improve(std::vector<std::shared_ptr<const Path>>& paths,
                                                OccupancyTable& table, SearchBudget& budget)
{
    checkCount(paths.size());
    ImproveRun run(problem_, options_, distances_, table, budget);
    return run.run(paths);
}
}  // namespace ompl_cdr::mapf
