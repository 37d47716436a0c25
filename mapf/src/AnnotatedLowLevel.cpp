#include "AnnotatedLowLevel.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <tuple>
#include <unordered_map>

#include "ompl_cdr/mapf/DistanceCache.h"

namespace ompl_cdr::mapf
{
AgentConstraintTable::AgentConstraintTable(const std::vector<AnnotatedConstraint>& constraints,
                                           std::size_t agent, VertexId goal)
{
    for (const AnnotatedConstraint& c : constraints)
    {
        if (c.agent != agent)
            continue;
        keys_.insert(key(c.kind, c.element, c.time));
        lastTime_ = std::max(lastTime_, c.time);
        // Staying at the goal for good from time T breaks "not at goal at t" and "not waiting at goal
        // from t" for every t >= T.
        if (c.kind != AnnotatedConstraint::Kind::Edge && c.element == goal)
            goalFreeFrom_ = std::max(goalFreeFrom_, c.time + 1);
    }
}

std::uint64_t AgentConstraintTable::key(AnnotatedConstraint::Kind kind, std::uint32_t element, Time time)
{
    return (static_cast<std::uint64_t>(time) << 34) | (static_cast<std::uint64_t>(kind) << 32) | element;
}

bool AgentConstraintTable::forbidden(AnnotatedConstraint::Kind kind, std::uint32_t element, Time time) const
{
    return time <= lastTime_ && keys_.count(key(kind, element, time)) != 0;
}

AnnotatedLowLevel::AnnotatedLowLevel(const AnnotatedProblem& problem, double suboptimality)
    : problem_(problem), suboptimality_(suboptimality), finder_(problem)
{
}

std::uint32_t AnnotatedLowLevel::stepConflicts(std::size_t agent, const AgentStep& step, Time t,
                                               const std::vector<Path>& others) const
{
    std::uint32_t n = 0;
    for (std::size_t j = 0; j < others.size(); ++j)
        if (j != agent && !others[j].vertices.empty() &&
            finder_.stepsConflict(agent, step, j, AnnotatedConflictFinder::stepOf(others[j], t), t))
            ++n;
    return n;
}

Time AnnotatedLowLevel::restFreeFrom(std::size_t agent, const std::vector<Path>& others) const
{
    const VertexId goal = problem_.agents[agent].goal;
    const AgentStep rest{goal, kNoEdge, goal};
    Time from = 0;
    for (std::size_t j = 0; j < others.size(); ++j)
    {
        if (j == agent || others[j].vertices.empty())
            continue;
        // At t = cost() agent j has parked: a conflict then lasts forever.
        for (Time t = 0; t <= others[j].cost(); ++t)
            if (finder_.stepsConflict(agent, rest, j, AnnotatedConflictFinder::stepOf(others[j], t), t))
            {
                if (t == others[j].cost())
                    return kForever;
                from = std::max(from, t + 1);
            }
    }
    return from;
}

namespace
{
struct SearchNode
{
    VertexId vertex;
    Time time;
    std::uint32_t f;
    std::uint32_t conflicts;
    std::int64_t parent;
    EdgeId edge;  ///< from the parent (kNoEdge: waited)
    bool closed;
};

Path reconstruct(const std::vector<SearchNode>& nodes, std::int64_t last)
{
    Path path;
    for (std::int64_t k = last; k >= 0; k = nodes[k].parent)
    {
        path.vertices.push_back(nodes[k].vertex);
        if (nodes[k].parent >= 0)
            path.edges.push_back(nodes[k].edge);
    }
    std::reverse(path.vertices.begin(), path.vertices.end());
    std::reverse(path.edges.begin(), path.edges.end());
    return path;
}
}  // namespace

std::optional<LowLevelPath> AnnotatedLowLevel::plan(std::size_t agent,
                                                    const std::vector<std::uint32_t>& distances,
                                                    const AgentConstraintTable& table,
                                                    const std::vector<Path>& others, SearchBudget& budget,
                                                    bool othersAreObstacles) const
{
    using Kind = AnnotatedConstraint::Kind;
    const Graph& graph = *problem_.graph;
    const VertexId start = problem_.agents[agent].start;
    const VertexId goal = problem_.agents[agent].goal;
    if (distances[start] == DistanceCache::kUnreachable || table.forbidden(Kind::Vertex, start, 0))
        return std::nullopt;
    const Time goalFrom =
        std::max(table.goalFreeFrom(), othersAreObstacles ? restFreeFrom(agent, others) : 0);
    if (goalFrom == kForever)
        return std::nullopt;
    if (othersAreObstacles)
        for (std::size_t j = 0; j < others.size(); ++j)
            if (j != agent && !others[j].vertices.empty() &&
                finder_.verticesConflict(agent, start, j, others[j].at(0), 0))
                return std::nullopt;
    // Past every constraint and every other path's end nothing changes but the time: merge those times.
    Time horizon = table.lastTime();
    for (const Path& p : others)
        horizon = std::max(horizon, p.cost());
    const Time cap = horizon + 1;
    const auto key = [&](VertexId v, Time t)
    { return static_cast<std::uint64_t>(v) * static_cast<std::uint64_t>(cap + 1) + std::min(t, cap); };

    std::vector<SearchNode> nodes;
    std::unordered_map<std::uint64_t, std::int64_t> byKey;
    // Open: by f, then fewer conflicts; focal: by conflicts, then f; both prefer later times (deeper).
    const auto openLess = [&](std::int64_t x, std::int64_t y)
    {
        const SearchNode &a = nodes[x], &b = nodes[y];
        return std::tuple(a.f, a.conflicts, -a.time, x) < std::tuple(b.f, b.conflicts, -b.time, y);
    };
    const auto focalLess = [&](std::int64_t x, std::int64_t y)
    {
        const SearchNode &a = nodes[x], &b = nodes[y];
        return std::tuple(a.conflicts, a.f, -a.time, x) < std::tuple(b.conflicts, b.f, -b.time, y);
    };
    std::set<std::int64_t, decltype(openLess)> open(openLess);
    std::set<std::int64_t, decltype(focalLess)> focal(focalLess);
    std::uint32_t bound = 0;
    const auto boundOf = [&](std::uint32_t fmin)
    { return static_cast<std::uint32_t>(std::floor(suboptimality_ * fmin + 1e-9)); };

    const auto push = [&](const SearchNode& node)
    {
        const std::uint64_t k = key(node.vertex, node.time);
        auto it = byKey.find(k);
        if (it != byKey.end())
        {
            SearchNode& old = nodes[it->second];
            const bool better =
                node.time < old.time || (node.time == old.time && node.conflicts < old.conflicts);
            if (old.closed || !better)
                return;
            open.erase(it->second);
            focal.erase(it->second);
            old = node;
            open.insert(it->second);
            if (old.f <= bound)
                focal.insert(it->second);
            return;
        }
        nodes.push_back(node);
        const auto index = static_cast<std::int64_t>(nodes.size() - 1);
        byKey.emplace(k, index);
        open.insert(index);
        if (node.f <= bound)
            focal.insert(index);
    };

    push({start, 0, distances[start], 0, -1, kNoEdge, false});
    while (!open.empty())
    {
        if (!budget.chargeLowLevel())
            return std::nullopt;
        const std::uint32_t fmin = nodes[*open.begin()].f;
        // Pushes insert states within the bound into focal; when min f grows, so does the bound.
        if (const std::uint32_t newBound = boundOf(fmin); newBound > bound)
        {
            for (auto it = open.begin(); it != open.end() && nodes[*it].f <= newBound; ++it)
                if (nodes[*it].f > bound)
                    focal.insert(*it);
            bound = newBound;
        }
        const std::int64_t current = *focal.begin();
        focal.erase(focal.begin());
        open.erase(current);
        nodes[current].closed = true;
        const SearchNode node = nodes[current];
        if (node.vertex == goal && node.time >= goalFrom)
            return LowLevelPath{reconstruct(nodes, current), static_cast<Time>(fmin)};

        const Time next = node.time + 1;
        const auto tryStep = [&](EdgeId edge, VertexId to)
        {
            if (distances[to] == DistanceCache::kUnreachable || table.forbidden(Kind::Vertex, to, next))
                return;
            if (edge == kNoEdge ? table.forbidden(Kind::Wait, to, node.time)
                                : table.forbidden(Kind::Edge, edge, node.time))
                return;
            const std::uint32_t added = stepConflicts(agent, {node.vertex, edge, to}, node.time, others);
            if (added > 0 && othersAreObstacles)
                return;
            const std::uint32_t conflicts = node.conflicts + added;
            push({to, next, static_cast<std::uint32_t>(next) + distances[to], conflicts, current, edge,
                  false});
        };
        tryStep(kNoEdge, node.vertex);
        for (const Adjacent& adjacent : graph.neighbors(node.vertex))
            tryStep(adjacent.edge, adjacent.vertex);
    }
    return std::nullopt;
}
}  // namespace ompl_cdr::mapf
