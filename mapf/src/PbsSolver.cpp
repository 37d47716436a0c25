#include "ompl_cdr/mapf/PbsSolver.h"

#include <algorithm>
#include <chrono>
#include <memory>
#include <random>
#include <stdexcept>

#include "SolverSupport.h"
#include "ompl_cdr/mapf/AgentSet.h"
#include "ompl_cdr/mapf/ConflictDetector.h"
#include "ompl_cdr/mapf/FeasibilityProver.h"
#include "ompl_cdr/mapf/SpaceTimeAStar.h"

namespace ompl_cdr::mapf
{
namespace
{
using PathPtr = std::shared_ptr<const Path>;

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
          table_(graph_.numVertices(), graph_.numEdges())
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
    std::uint64_t costOf(const std::vector<PathPtr>& paths) const;
    std::vector<Conflict> detect(const std::vector<PathPtr>& paths);
    /// Makes table_ hold exactly \a paths, touching only the agents whose path object changed.
    void syncTable(const std::vector<PathPtr>& paths);
    void replaceInTable(std::uint32_t agent, const PathPtr& path);
    /// The constraints on \a agent: the caller's, plus joint constraints whose other agents all have
    /// higher priority (their paths decide when the agent's part is forbidden).
    void buildTable(const AgentSet& above, const std::vector<PathPtr>& paths, std::uint32_t agent,
                    ConstraintTable& table) const;
    /// Adds hi before lo and re-plans lo and every agent below it that no longer fits.
    Replan prioritize(PbsNode& node, std::uint32_t hi, std::uint32_t lo);

    /// The improvement phase (PbsOptions::improveIterations): large neighbourhood search on a solution.
    /// \a paths is replaced by a solution whose objective is no worse; returns a summary for the message.
    std::string improve(std::vector<PathPtr>& paths);
    /// Neighbourhood choices of improve(); each appends distinct agents to \a out (at most \a size).
    void delayedAgentNeighborhood(const std::vector<PathPtr>& paths, std::vector<std::uint32_t>& out);
    void intersectionNeighborhood(std::vector<std::uint32_t>& out);
    void randomNeighborhood(std::vector<std::uint32_t>& out);
    /// Adds \a agent to \a out unless already there; true when \a out is full.
    bool addMember(std::uint32_t agent, std::vector<std::uint32_t>& out);
    /// The agents occupying \a v at \a t according to table_.
    void agentsAt(VertexId v, Time t, std::vector<std::uint32_t>& out) const;
    std::uint64_t draw(std::uint64_t bound) { return bound == 0 ? 0 : rng_() % bound; }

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
    std::vector<PathPtr> tablePaths_;  ///< what table_ holds
    ConstraintTable constraints_;
    std::uint64_t lowLevelCalls_{0};
    std::uint64_t generated_{0};

    // Improvement phase.
    std::mt19937_64 rng_;
    std::vector<Time> shortest_;       ///< each agent's individual shortest path length (delay = cost - it)
    std::vector<char> tabu_;           ///< delayed agents already used as a neighbourhood seed
    std::vector<char> member_;         ///< membership of the neighbourhood being built
    std::vector<VertexId> junctions_;  ///< vertices of degree >= 3
    std::size_t targetSize_{0};
};

std::uint64_t PbsSearch::costOf(const std::vector<PathPtr>& paths) const
{
    std::uint64_t soc = 0, makespan = 0;
    for (const auto& p : paths)
    {
        soc += static_cast<std::uint64_t>(p->cost());
        makespan = std::max(makespan, static_cast<std::uint64_t>(p->cost()));
    }
    return makespan_ ? makespan : soc;
}

void PbsSearch::replaceInTable(std::uint32_t agent, const PathPtr& path)
{
    if (tablePaths_[agent] == path)
        return;
    if (tablePaths_[agent])
        table_.removePath(agent, *tablePaths_[agent]);
    table_.addPath(agent, *path, problem_.agents[agent].size, problem_.exemptStartAndGoalOccupancy);
    tablePaths_[agent] = path;
}

void PbsSearch::syncTable(const std::vector<PathPtr>& paths)
{
    for (std::uint32_t i = 0; i < paths.size(); ++i)
        replaceInTable(i, paths[i]);
}

std::vector<Conflict> PbsSearch::detect(const std::vector<PathPtr>& paths)
{
    syncTable(paths);
    std::vector<const Path*> raw(paths.size());
    for (std::size_t i = 0; i < paths.size(); ++i)
        raw[i] = paths[i].get();
    return detector_.detectFilled(raw, table_);
}

void PbsSearch::buildTable(const AgentSet& above, const std::vector<PathPtr>& paths, std::uint32_t agent,
                           ConstraintTable& table) const
{
    table.clear();
    callers_.addTo(agent, table);
    const auto& cc = problem_.constraints;
    for (std::size_t k : callers_.jointMovesOf(agent))
    {
        const ForbiddenJointMove& c = cc.jointMoves[k];
        const AgentMove* mine = nullptr;
        Time last = 0;
        bool ready = true;
        for (const AgentMove& m : c.moves)
        {
            if (m.agent == agent)
                mine = &m;
            else if (!above.contains(m.agent))
                ready = false;
            else
                last = std::max(last, paths[m.agent]->cost());
        }
        if (!ready || !mine)
            continue;
        const auto othersTake = [&](Time t)
        {
            for (const AgentMove& m : c.moves)
            {
                if (m.agent == agent)
                    continue;
                const Path& p = *paths[m.agent];
                if (p.at(t) != m.from || p.at(t + 1) != m.to ||
                    (m.from != m.to && m.edge != kAnyEdge && p.edgeAt(t) != m.edge))
                    return false;
            }
            return true;
        };
        const EdgeId edge = mine->from == mine->to ? kAnyEdge : mine->edge;
        if (c.time != kAnyTime)
        {
            if (othersTake(c.time))
                table.forbidStep(mine->from, mine->to, edge, c.time);
            continue;
        }
        for (Time t = 0; t < last; ++t)
            if (othersTake(t))
                table.forbidStep(mine->from, mine->to, edge, t);
        // From `last` on the others wait at their goals for ever (conservative for an all-wait tuple).
        if (othersTake(last))
            table.forbidStepFrom(mine->from, mine->to, edge, last);
    }
    for (std::size_t k : callers_.jointPositionsOf(agent))
    {
        const ForbiddenJointPosition& c = cc.jointPositions[k];
        const AgentPosition* mine = nullptr;
        Time last = 0;
        bool ready = true;
        for (const AgentPosition& q : c.positions)
        {
            if (q.agent == agent)
                mine = &q;
            else if (!above.contains(q.agent))
                ready = false;
            else
                last = std::max(last, paths[q.agent]->cost());
        }
        if (!ready || !mine)
            continue;
        const auto othersThere = [&](Time t)
        {
            for (const AgentPosition& q : c.positions)
                if (q.agent != agent && paths[q.agent]->at(t) != q.vertex)
                    return false;
            return true;
        };
        if (c.time != kAnyTime)
        {
            if (othersThere(c.time))
                table.forbidPresence(mine->vertex, c.time);
            continue;
        }
        for (Time t = 0; t < last; ++t)
            if (othersThere(t))
                table.forbidPresence(mine->vertex, t);
        if (othersThere(last))
            table.forbidPresenceFrom(mine->vertex, last);
    }
}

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

    syncTable(node.paths);
    for (std::uint32_t x : affected)
    {
        buildTable(node.higher[x], node.paths, x, constraints_);
        LowLevelQuery q;
        q.agent = x;
        q.start = problem_.agents[x].start;
        q.goal = problem_.agents[x].goal;
        q.size = problem_.agents[x].size;
        q.exempt = problem_.exemptStartAndGoalOccupancy;
        q.constraints = &constraints_;
        q.occupancy = &table_;
        q.hardAgents = &node.higher[x];
        if (astar_.satisfies(q, *node.paths[x]))
            continue;
        ++lowLevelCalls_;
        LowLevelResult r = astar_.search(q, budget_);
        if (r.outcome == LowLevelResult::Outcome::Aborted)
            return Replan::Aborted;
        if (!r.found())
            return Replan::Failed;
        node.paths[x] = std::make_shared<const Path>(std::move(r.path));
        replaceInTable(x, node.paths[x]);
    }
    node.cost = costOf(node.paths);
    return Replan::Ok;
}

bool PbsSearch::addMember(std::uint32_t agent, std::vector<std::uint32_t>& out)
{
    if (out.size() < targetSize_ && !member_[agent])
    {
        member_[agent] = 1;
        out.push_back(agent);
    }
    return out.size() >= targetSize_;
}

void PbsSearch::agentsAt(VertexId v, Time t, std::vector<std::uint32_t>& out) const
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

void PbsSearch::delayedAgentNeighborhood(const std::vector<PathPtr>& paths, std::vector<std::uint32_t>& out)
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

void PbsSearch::intersectionNeighborhood(std::vector<std::uint32_t>& out)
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

void PbsSearch::randomNeighborhood(std::vector<std::uint32_t>& out)
{
    const std::size_t n = problem_.agents.size();
    while (out.size() < targetSize_)
        addMember(static_cast<std::uint32_t>(draw(n)), out);
}

std::string PbsSearch::improve(std::vector<PathPtr>& paths)
{
    const std::size_t n = paths.size();
    const auto begin = std::chrono::steady_clock::now();
    const auto overCap = [&]
    {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count() >
               options_.improveSeconds;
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
        std::uint64_t soc = 0, makespan = 0;
        for (const auto& p : ps)
        {
            soc += static_cast<std::uint64_t>(p->cost());
            makespan = std::max(makespan, static_cast<std::uint64_t>(p->cost()));
        }
        // Makespan first when it is the objective; sum of costs always breaks ties.
        return makespan_ ? std::make_pair(makespan, soc) : std::make_pair(soc, std::uint64_t{0});
    };
    const auto initialCost = objective(paths);
    syncTable(paths);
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
    for (; iterations < options_.improveIterations && !stopped; ++iterations)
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
            table_.removePath(a, *tablePaths_[a]);
            tablePaths_[a] = nullptr;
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
            buildTable(fixed, paths, x, constraints_);
            LowLevelQuery q;
            q.agent = x;
            q.start = problem_.agents[x].start;
            q.goal = problem_.agents[x].goal;
            q.size = problem_.agents[x].size;
            q.exempt = problem_.exemptStartAndGoalOccupancy;
            q.constraints = &constraints_;
            q.occupancy = &table_;
            q.hardAgents = &fixed;
            // A longer path cannot be part of an improvement.
            const std::uint64_t spare =
                makespan_ ? before.first : oldSum - std::min(oldSum, newSum + lowerRest);
            if (spare < static_cast<std::uint64_t>(shortest_[x]))
            {
                ok = false;
                break;
            }
            q.costLimit = static_cast<Time>(spare);
            ++lowLevelCalls_;
            LowLevelResult r = astar_.search(q, budget_);
            if (r.outcome == LowLevelResult::Outcome::Aborted)
                stopped = true;
            if (!r.found())
            {
                ok = false;
                break;
            }
            paths[x] = std::make_shared<const Path>(std::move(r.path));
            replaceInTable(x, paths[x]);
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
                replaceInTable(hood[k], previous[k]);
                fixed.insert(hood[k]);
            }
        }
        // Keep every choice possible: a neighbourhood that stopped paying still gets tried now and then.
        for (double& w : weights)
            w = std::max(w, 0.05);
    }
    // The repair used the same hard constraints as PBS; the check is a guard against returning anything
    // invalid should that ever not hold.
    if (!detect(paths).empty())
    {
        paths = initial;
        return "; improvement discarded (its solution had conflicts)";
    }
    const auto finalCost = objective(paths);
    return "; improved " + std::to_string(initialCost.first) + " -> " + std::to_string(finalCost.first) +
           " in " + std::to_string(iterations) + " iterations (" + std::to_string(accepted) +
           " accepted; neighbourhoods tried/gain: delayed agent " + std::to_string(tried[0]) + "/" +
           std::to_string(gained[0]) + ", junctions " + std::to_string(tried[1]) + "/" +
           std::to_string(gained[1]) + ", random " + std::to_string(tried[2]) + "/" +
           std::to_string(gained[2]) + ")";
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
    table_.clear();
    tablePaths_.assign(n, nullptr);
    for (std::uint32_t i = 0; i < n; ++i)
    {
        buildTable(root->higher[i], root->paths, i, constraints_);
        LowLevelQuery q;
        q.agent = i;
        q.start = problem_.agents[i].start;
        q.goal = problem_.agents[i].goal;
        q.size = problem_.agents[i].size;
        q.exempt = problem_.exemptStartAndGoalOccupancy;
        q.constraints = &constraints_;
        q.occupancy = &table_;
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
        replaceInTable(i, root->paths[i]);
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
        const std::vector<Conflict> conflicts = detect(node->paths);
        if (conflicts.empty())
        {
            result.status = Status::Solved;
            if (options_.improveIterations > 0)
            {
                result.message = "pbs cost " + std::to_string(costOf(node->paths));
                result.message += improve(node->paths);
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
