#include "ompl_cdr/mapf/FeasibilityProver.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <unordered_set>
#include <vector>

namespace ompl_cdr::mapf
{
namespace
{
using Verdict = FeasibilityProver::Verdict;

Verdict infeasible(std::string reason)
{
    return Verdict{true, std::move(reason)};
}

/// Breadth-first search over joint configurations (one vertex per agent) of the relaxed problem.
class JointSearch
{
public:
    JointSearch(const Problem& problem, std::size_t maxStates, SearchBudget& budget)
        : problem_(problem), graph_(*problem.graph), maxStates_(maxStates), budget_(budget)
    {
        const std::size_t n = problem.agents.size();
        // Successor enumeration is the real cost: bound it too.
        maxWork_ = 20 * maxStates;
        unlimited_.assign(graph_.numVertices(), 0);
        vertexLoad_.assign(graph_.numVertices(), 0.0);
        edgeLoad_.assign(graph_.numEdges(), 0.0);
        if (problem.exemptStartAndGoalOccupancy)
            for (const Agent& a : problem.agents)
            {
                unlimited_[a.start] = 1;
                unlimited_[a.goal] = 1;
            }
        bits_ = 1;
        while ((std::size_t{1} << bits_) < graph_.numVertices())
            ++bits_;
        forbiddenVertex_.resize(n);
        forbiddenEdge_.resize(n);
        for (const auto& c : problem.constraints.vertices)
            if (c.time == kAnyTime)
                forbiddenVertex_[c.agent].insert(c.vertex);
        for (const auto& c : problem.constraints.edges)
            if (c.time == kAnyTime)
                forbiddenEdge_[c.agent].insert(c.edge);
        for (const auto& c : problem.constraints.jointMoves)
            if (c.time == kAnyTime)
                moves_.push_back(&c);
        for (const auto& c : problem.constraints.jointPositions)
            if (c.time == kAnyTime)
                positions_.push_back(&c);
    }

    bool encodable() const { return bits_ * problem_.agents.size() <= 64; }

    /// True when the goal configuration is proved unreachable; false when reached or out of budget.
    bool goalUnreachable()
    {
        const std::size_t n = problem_.agents.size();
        std::vector<VertexId> start(n), goal(n);
        for (std::size_t i = 0; i < n; ++i)
        {
            start[i] = problem_.agents[i].start;
            goal[i] = problem_.agents[i].goal;
        }
        const std::uint64_t goalKey = encode(goal);
        std::unordered_set<std::uint64_t> seen{encode(start)};
        std::vector<std::uint64_t> queue{encode(start)};
        std::vector<VertexId> current(n), next(n);
        for (std::size_t head = 0; head < queue.size(); ++head)
        {
            if (queue[head] == goalKey)
                return false;
            if ((head & 1023) == 0 && !budget_.check())
                return false;
            decode(queue[head], current);
            bool overflow = false;
            enumerate(current, next, 0,
                      [&](const std::vector<VertexId>& to)
                      {
                          if (overflow)
                              return;
                          const std::uint64_t key = encode(to);
                          if (seen.insert(key).second)
                          {
                              queue.push_back(key);
                              if (seen.size() > maxStates_)
                                  overflow = true;
                          }
                      });
            if (overflow || work_ > maxWork_)
                return false;  // out of budget: no verdict
        }
        return true;
    }

private:
    std::uint64_t encode(const std::vector<VertexId>& config) const
    {
        std::uint64_t key = 0;
        for (VertexId v : config)
            key = (key << bits_) | v;
        return key;
    }
    void decode(std::uint64_t key, std::vector<VertexId>& config) const
    {
        for (std::size_t i = config.size(); i-- > 0;)
        {
            config[i] = static_cast<VertexId>(key & ((std::uint64_t{1} << bits_) - 1));
            key >>= bits_;
        }
    }

    bool fits(double load, double capacity) const { return !exceedsCapacity(load, capacity); }

    /// Assigns agents i.. a step each, keeping loads within capacity, and calls visit on complete steps.
    template <typename Visit>
    void enumerate(const std::vector<VertexId>& from, std::vector<VertexId>& to, std::size_t i, Visit&& visit)
    {
        if (work_ > maxWork_)
            return;
        ++work_;
        const std::size_t n = from.size();
        if (i == n)
        {
            if (stepAllowed(from, to))
                visit(to);
            return;
        }
        const Agent& agent = problem_.agents[i];
        const auto tryVertex = [&](VertexId v, EdgeId e)
        {
            if (forbiddenVertex_[i].count(v) || (e != kNoEdge && forbiddenEdge_[i].count(e)))
                return;
            const bool limited = !unlimited_[v];
            if (limited && !fits(vertexLoad_[v] + agent.size, graph_.vertexCapacity(v)))
                return;
            if (e != kNoEdge && !fits(edgeLoad_[e] + agent.size, graph_.edgeCapacity(e)))
                return;
            if (limited)
                vertexLoad_[v] += agent.size;
            if (e != kNoEdge)
                edgeLoad_[e] += agent.size;
            to[i] = v;
            enumerate(from, to, i + 1, visit);
            if (limited)
                vertexLoad_[v] -= agent.size;
            if (e != kNoEdge)
                edgeLoad_[e] -= agent.size;
        };
        tryVertex(from[i], kNoEdge);
        for (const Adjacent& a : graph_.neighbors(from[i]))
            tryVertex(a.vertex, a.edge);
    }

    bool stepAllowed(const std::vector<VertexId>& from, const std::vector<VertexId>& to) const
    {
        for (const ForbiddenJointMove* c : moves_)
        {
            bool all = true;
            for (const AgentMove& m : c->moves)
                all = all && from[m.agent] == m.from && to[m.agent] == m.to;
            // With an explicit edge the step may have used another parallel edge: stay relaxed.
            for (const AgentMove& m : c->moves)
                all = all && (m.from == m.to || m.edge == kAnyEdge || graph_.countEdges(m.from, m.to) == 1);
            if (all)
                return false;
        }
        for (const ForbiddenJointPosition* c : positions_)
        {
            bool all = true;
            for (const AgentPosition& q : c->positions)
                all = all && to[q.agent] == q.vertex;
            if (all)
                return false;
        }
        return true;
    }

    const Problem& problem_;
    const Graph& graph_;
    std::size_t maxStates_;
    SearchBudget& budget_;
    std::size_t bits_;
    std::vector<char> unlimited_;
    std::size_t work_{0};
    std::size_t maxWork_;
    std::vector<std::unordered_set<VertexId>> forbiddenVertex_;
    std::vector<std::unordered_set<EdgeId>> forbiddenEdge_;
    std::vector<const ForbiddenJointMove*> moves_;
    std::vector<const ForbiddenJointPosition*> positions_;
    std::vector<double> vertexLoad_;
    std::vector<double> edgeLoad_;
};
}  // namespace

Verdict FeasibilityProver::prove(const Problem& problem, DistanceCache& distances, std::size_t maxStates,
                                 SearchBudget& budget)
{
    const Graph& g = *problem.graph;
    const bool exempt = problem.exemptStartAndGoalOccupancy;
    const std::size_t n = problem.agents.size();
    for (std::size_t i = 0; i < n; ++i)
    {
        const Agent& a = problem.agents[i];
        const std::string who = "agent " + std::to_string(i);
        if (!exempt && exceedsCapacity(a.size, g.vertexCapacity(a.start)))
            return infeasible(who + " does not fit its start vertex");
        if (!exempt && exceedsCapacity(a.size, g.vertexCapacity(a.goal)))
            return infeasible(who + " does not fit its goal vertex");
        const auto& d = distances.distancesTo(a.goal, a.size);
        bool reachable = d[a.start] != DistanceCache::kUnreachable;
        if (!reachable && exempt)
            for (const Adjacent& adj : g.neighbors(a.start))
                reachable = reachable || (!exceedsCapacity(a.size, g.edgeCapacity(adj.edge)) &&
                                          d[adj.vertex] != DistanceCache::kUnreachable);
        if (!reachable)
            return infeasible(who + " cannot reach its goal through vertices and edges it fits");
    }
    if (!exempt)
    {
        std::map<VertexId, double> starts, goals;
        for (const Agent& a : problem.agents)
        {
            starts[a.start] += a.size;
            goals[a.goal] += a.size;
        }
        for (const auto& [v, load] : starts)
            if (exceedsCapacity(load, g.vertexCapacity(v)))
                return infeasible("the agents starting at vertex " + std::to_string(v) + " overload it");
        for (const auto& [v, load] : goals)
            if (exceedsCapacity(load, g.vertexCapacity(v)))
                return infeasible("the agents whose goal is vertex " + std::to_string(v) +
                                  " overload it once they have all arrived");
    }
    for (const auto& c : problem.constraints.vertices)
    {
        const Agent& a = problem.agents[c.agent];
        if (c.vertex == a.start && (c.time == 0 || c.time == kAnyTime))
            return infeasible("a vertex constraint forbids agent " + std::to_string(c.agent) +
                              "'s start at t=0");
        if (c.vertex == a.goal && c.time == kAnyTime)
            return infeasible("a vertex constraint forbids agent " + std::to_string(c.agent) +
                              "'s goal forever");
    }
    for (std::size_t k = 0; k < problem.constraints.jointPositions.size(); ++k)
    {
        const auto& c = problem.constraints.jointPositions[k];
        bool atStarts = c.time == 0 || c.time == kAnyTime;
        bool atGoals = c.time == kAnyTime;
        for (const AgentPosition& q : c.positions)
        {
            atStarts = atStarts && problem.agents[q.agent].start == q.vertex;
            atGoals = atGoals && problem.agents[q.agent].goal == q.vertex;
        }
        if (atStarts)
            return infeasible("forbidden joint position " + std::to_string(k) +
                              " is the start configuration");
        if (atGoals)
            return infeasible("forbidden joint position " + std::to_string(k) + " is the goal configuration");
    }

    if (maxStates == 0 || n < 2)
        return {};
    // Skip the joint search unless the joint space may fit the budget.
    double product = 1.0;
    for (std::size_t i = 0; i < n && product <= static_cast<double>(maxStates); ++i)
    {
        const auto& d = distances.distancesTo(problem.agents[i].goal, problem.agents[i].size);
        std::size_t reachable = 0;
        for (std::uint32_t x : d)
            reachable += x != DistanceCache::kUnreachable ? 1 : 0;
        product *= static_cast<double>(reachable + 1);
    }
    if (product > static_cast<double>(maxStates) * 4.0)
        return {};
    JointSearch search(problem, maxStates, budget);
    if (search.encodable() && search.goalUnreachable())
        return infeasible("the goal configuration is unreachable in the joint configuration space");
    return {};
}
}  // namespace ompl_cdr::mapf
