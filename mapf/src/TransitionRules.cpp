#include "TransitionRules.h"

#include <algorithm>

namespace ompl_cdr::mapf::detail
{
TransitionRules::TransitionRules(const Graph& graph, const LowLevelQuery& query,
                                 const std::vector<std::uint32_t>& distances)
    : graph_(graph), query_(query), distances_(distances)
{
    useHard_ = query.occupancy != nullptr && query.hardAgents != nullptr;
    useSoft_ = query.occupancy != nullptr;

    // While unmoved under the exemption the agent may sit at a start it does not fit.
    startDistance_ = distances[query.start];
    if (startDistance_ == UINT32_MAX && query.exempt)
        for (const Adjacent& a : graph.neighbors(query.start))
            if (fitsEdge(a.edge) && distances[a.vertex] != UINT32_MAX)
                startDistance_ = std::min(startDistance_, distances[a.vertex] + 1);

    lastParkBlock_ = query.constraints ? query.constraints->lastParkBlock(query.goal, query.exempt) : -1;
    arrivalBy_ = query.constraints ? query.constraints->arrivalDeadline() : kForever;
    if (!query.exempt && !fitsVertex(query.goal))
        lastParkBlock_ = kInfinite;
    if (!query.exempt && useSoft_ && lastParkBlock_ != kInfinite)
    {
        // Sample the goal's load at every time it can change, plus once after all of them.
        const OccupancyTable& occ = *query.occupancy;
        std::vector<Time> times;
        for (const auto& e : occ.vertexEntries(query.goal))
            times.push_back(e.time);
        for (const auto& e : occ.parkedEntries(query.goal))
            times.push_back(e.time);
        std::sort(times.begin(), times.end());
        times.erase(std::unique(times.begin(), times.end()), times.end());
        const double capacity = graph.vertexCapacity(query.goal);
        for (Time t : times)
        {
            const auto load = occ.vertexLoad(query.goal, t, query.agent, query.hardAgents);
            if (useHard_ && exceedsCapacity(load.hard + query.size, capacity))
                lastParkBlock_ = std::max(lastParkBlock_, t);
            else if (exceedsCapacity(load.hard + load.soft + query.size, capacity))
                softParkTimes_.push_back(t);
        }
        OccupancyTable::Load forever;
        for (const auto& e : occ.parkedEntries(query.goal))
            if (e.agent != query.agent)
                (useHard_ && query.hardAgents->contains(e.agent) ? forever.hard : forever.soft) += e.size;
        if (useHard_ && exceedsCapacity(forever.hard + query.size, capacity))
            lastParkBlock_ = kInfinite;
        else if (exceedsCapacity(forever.hard + forever.soft + query.size, capacity))
            softParkForever_ = 1;
    }

    if (lastParkBlock_ >= arrivalBy_)
        lastParkBlock_ = kInfinite;  // it would have to arrive after its deadline

    Time last = query.constraints ? query.constraints->lastTime() : -1;
    if (query.occupancy)
        last = std::max(last, query.occupancy->lastTime());
    if (lastParkBlock_ != kInfinite)
        last = std::max(last, lastParkBlock_);
    stationary_ = last + 1;
}

bool TransitionRules::vertexAllowed(VertexId v, Time t, bool exemptHere) const
{
    const ConstraintTable* c = query_.constraints;
    if (c && c->presenceForbidden(v, t))
        return false;
    if (exemptHere)
        return true;
    if (!fitsVertex(v))
        return false;
    if (c && c->consumptionForbidden(v, t))
        return false;
    if (useHard_)
    {
        const auto load = query_.occupancy->vertexLoad(v, t, query_.agent, query_.hardAgents);
        if (load.hard > 0.0 && exceedsCapacity(load.hard + query_.size, graph_.vertexCapacity(v)))
            return false;
    }
    return true;
}

bool TransitionRules::stepAllowed(VertexId from, VertexId to, EdgeId edge, Time t) const
{
    if (query_.constraints && query_.constraints->stepForbidden(from, to, edge, t))
        return false;
    if (edge == kNoEdge)
        return true;
    if (!fitsEdge(edge))
        return false;
    if (useHard_)
    {
        const auto load = query_.occupancy->edgeLoad(edge, t, query_.agent, query_.hardAgents);
        if (load.hard > 0.0 && exceedsCapacity(load.hard + query_.size, graph_.edgeCapacity(edge)))
            return false;
    }
    return true;
}

std::uint32_t TransitionRules::vertexConflicts(VertexId v, Time t, bool exemptHere) const
{
    if (!useSoft_ || exemptHere)
        return 0;
    const auto load = query_.occupancy->vertexLoad(v, t, query_.agent, query_.hardAgents);
    return load.soft > 0.0 && exceedsCapacity(load.hard + load.soft + query_.size, graph_.vertexCapacity(v))
               ? 1
               : 0;
}

std::uint32_t TransitionRules::edgeConflicts(EdgeId e, Time t) const
{
    if (!useSoft_)
        return 0;
    const auto load = query_.occupancy->edgeLoad(e, t, query_.agent, query_.hardAgents);
    return load.soft > 0.0 && exceedsCapacity(load.hard + load.soft + query_.size, graph_.edgeCapacity(e))
               ? 1
               : 0;
}

std::uint32_t TransitionRules::parkConflicts(Time t) const
{
    const auto after = std::upper_bound(softParkTimes_.begin(), softParkTimes_.end(), t);
    return static_cast<std::uint32_t>(softParkTimes_.end() - after) + softParkForever_;
}
}  // namespace ompl_cdr::mapf::detail
