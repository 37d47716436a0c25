#include "ompl_cdr/mapf/Mdd.h"

#include <algorithm>

#include "TransitionRules.h"

namespace ompl_cdr::mapf
{
namespace
{
/// A layered state: vertex and flag (0 ordinary, 1 unmoved at the start, 2 parked at the goal).
using State = std::uint64_t;
State makeState(VertexId v, std::uint8_t flag)
{
    return (static_cast<std::uint64_t>(v) << 2) | flag;
}
VertexId vertexOf(State s)
{
    return static_cast<VertexId>(s >> 2);
}
std::uint8_t flagOf(State s)
{
    return static_cast<std::uint8_t>(s & 3);
}

/// Calls visit(successor) for every legal successor of \a s at time \a t that can still reach the goal
/// by \a depth.
template <typename Visit>
void forEachSuccessor(const Graph& graph, const detail::TransitionRules& rules, State s, Time t, Time depth,
                      Visit&& visit)
{
    const VertexId v = vertexOf(s);
    const std::uint8_t flag = flagOf(s);
    const VertexId goal = rules.query().goal;
    const Time next = t + 1;
    const auto offer = [&](VertexId w, std::uint8_t f)
    {
        const Time h = f == 2 ? 0 : rules.heuristic(w, next, f == 1);
        if (h != detail::TransitionRules::kInfinite && next + h <= depth)
            visit(makeState(w, f));
    };
    if (flag == 2)
    {
        offer(v, 2);  // parking already covers every later step
        return;
    }
    if (rules.stepAllowed(v, v, kNoEdge, t))
    {
        if (rules.vertexAllowed(v, next, flag == 1))
            offer(v, flag);
        if (v == goal && rules.canPark(next))
            offer(v, 2);
    }
    for (const Adjacent& a : graph.neighbors(v))
    {
        if (!rules.stepAllowed(v, a.vertex, a.edge, t))
            continue;
        if (rules.vertexAllowed(a.vertex, next, false))
            offer(a.vertex, 0);
        if (a.vertex == goal && rules.canPark(next))
            offer(a.vertex, 2);
    }
}
}  // namespace

Mdd::Mdd(const Graph& graph, DistanceCache& distances, const LowLevelQuery& query, Time depth,
         SearchBudget& budget)
{
    goalLevel_.push_back(query.goal);
    const detail::TransitionRules rules(graph, query, distances.distancesTo(query.goal, query.size));
    if (depth < 0 || rules.lastParkBlock() == detail::TransitionRules::kInfinite)
        return;
    std::vector<std::vector<State>> layers(static_cast<std::size_t>(depth) + 1);
    const std::uint8_t startFlag = query.exempt ? 1 : 0;
    if (!rules.vertexAllowed(query.start, 0, query.exempt) ||
        rules.heuristic(query.start, 0, query.exempt) > depth)
        return;
    layers[0].push_back(makeState(query.start, startFlag));
    if (query.start == query.goal && rules.canPark(0))
        layers[0].push_back(makeState(query.start, 2));
    std::sort(layers[0].begin(), layers[0].end());

    for (Time t = 0; t < depth; ++t)
    {
        auto& next = layers[t + 1];
        for (State s : layers[t])
        {
            if (!budget.chargeLowLevel())
            {
                aborted_ = true;
                return;
            }
            forEachSuccessor(graph, rules, s, t, depth, [&](State n) { next.push_back(n); });
        }
        std::sort(next.begin(), next.end());
        next.erase(std::unique(next.begin(), next.end()), next.end());
    }

    // Keep only states from which the goal is reached (and held) by depth.
    const auto finishes = [&](State s)
    { return vertexOf(s) == query.goal && (flagOf(s) == 2 || rules.canPark(depth)); };
    auto& last = layers[depth];
    last.erase(std::remove_if(last.begin(), last.end(), [&](State s) { return !finishes(s); }), last.end());
    for (Time t = depth - 1; t >= 0; --t)
    {
        const auto& good = layers[t + 1];
        auto& layer = layers[t];
        layer.erase(std::remove_if(layer.begin(), layer.end(),
                                   [&](State s)
                                   {
                                       bool keep = false;
                                       forEachSuccessor(graph, rules, s, t, depth,
                                                        [&](State n)
                                                        {
                                                            if (!keep)
                                                                keep = std::binary_search(good.begin(),
                                                                                          good.end(), n);
                                                        });
                                       return !keep;
                                   }),
                    layer.end());
    }
    if (layers[0].empty())
        return;
    levels_.resize(layers.size());
    for (std::size_t t = 0; t < layers.size(); ++t)
    {
        for (State s : layers[t])
            levels_[t].push_back(vertexOf(s));
        std::sort(levels_[t].begin(), levels_[t].end());
        levels_[t].erase(std::unique(levels_[t].begin(), levels_[t].end()), levels_[t].end());
    }
}

const std::vector<VertexId>& Mdd::level(Time t) const
{
    return t < static_cast<Time>(levels_.size()) ? levels_[t] : goalLevel_;
}

bool Mdd::onlyVertex(Time t, VertexId v) const
{
    const auto& l = level(t);
    return !levels_.empty() && l.size() == 1 && l.front() == v;
}
}  // namespace ompl_cdr::mapf
