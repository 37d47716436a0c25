#pragma once

#include <cstdint>
#include <vector>

#include "ompl_cdr/mapf/Graph.h"
#include "ompl_cdr/mapf/LowLevelQuery.h"

namespace ompl_cdr::mapf::detail
{
/// What one agent may do in one low-level query: which (vertex, time) states and steps are legal under
/// its hard constraints and hard loads, and how many soft conflicts each costs. Shared by the A* and the
/// MDD so both read the same semantics.
class TransitionRules
{
public:
    static constexpr Time kInfinite = kForever;

    TransitionRules(const Graph& graph, const LowLevelQuery& query,
                    const std::vector<std::uint32_t>& distances);

    bool fitsVertex(VertexId v) const { return !exceedsCapacity(query_.size, graph_.vertexCapacity(v)); }
    bool fitsEdge(EdgeId e) const { return !exceedsCapacity(query_.size, graph_.edgeCapacity(e)); }

    /// Whether the agent may be at \a v at \a t; \a exemptHere when it is still at its start unmoved
    /// under the exemption (then only presence constraints apply).
    bool vertexAllowed(VertexId v, Time t, bool exemptHere) const;
    /// Whether the step from -> to through \a edge (kNoEdge: wait) between t and t + 1 is allowed
    /// (constraints, edge fit, hard edge load); the arrival vertex is checked separately.
    bool stepAllowed(VertexId from, VertexId to, EdgeId edge, Time t) const;
    /// vertexAllowed() and vertexConflicts() with one load lookup; adds the conflicts to \a conflicts.
    bool enterVertex(VertexId v, Time t, bool exemptHere, std::uint32_t& conflicts) const;
    /// stepAllowed() and edgeConflicts() for a move with one load lookup.
    bool traverse(VertexId from, VertexId to, EdgeId edge, Time t, std::uint32_t& conflicts) const;
    /// Soft conflicts of being at \a v at \a t (0 or 1).
    std::uint32_t vertexConflicts(VertexId v, Time t, bool exemptHere) const;
    std::uint32_t edgeConflicts(EdgeId e, Time t) const;

    /// Whether the agent may arrive at its goal at \a t and stay forever.
    bool canPark(Time t) const { return t > lastParkBlock_ && t <= arrivalBy_; }
    Time lastParkBlock() const { return lastParkBlock_; }
    /// Soft conflicts of staying at the goal after \a t.
    std::uint32_t parkConflicts(Time t) const;
    /// From this time on nothing in the query changes with time.
    Time stationaryTime() const { return stationary_; }
    /// Admissible, consistent lower bound on the remaining time from (v, t); kInfinite if the goal cannot
    /// be reached. \a unmoved: the agent is still at its start without having moved.
    Time heuristic(VertexId v, Time t, bool unmoved) const
    {
        const std::uint32_t d = unmoved ? startDistance_ : distances_[v];
        if (d == UINT32_MAX)
            return kInfinite;
        const Time parkWait = lastParkBlock_ + 1 - t;
        const Time h = std::max(static_cast<Time>(d), parkWait);
        return t + h > arrivalBy_ ? kInfinite : h;
    }
    const LowLevelQuery& query() const { return query_; }

private:
    const Graph& graph_;
    const LowLevelQuery& query_;
    const std::vector<std::uint32_t>& distances_;
    bool useHard_;
    bool useSoft_;
    std::uint32_t startDistance_;
    Time lastParkBlock_{-1};
    Time arrivalBy_{kForever};
    Time stationary_{0};
    std::vector<Time> softParkTimes_;  ///< sorted
    std::uint32_t softParkForever_{0};
};
inline bool TransitionRules::enterVertex(VertexId v, Time t, bool exemptHere, std::uint32_t& conflicts) const
{
    const ConstraintTable* c = query_.constraints;
    if (c && c->presenceForbidden(v, t))
        return false;
    if (exemptHere)
        return true;
    if (!fitsVertex(v) || (c && c->consumptionForbidden(v, t)))
        return false;
    if (useSoft_)
    {
        const auto load = query_.occupancy->vertexLoad(v, t, query_.agent, query_.hardAgents);
        const double capacity = graph_.vertexCapacity(v);
        if (load.hard > 0.0 && exceedsCapacity(load.hard + query_.size, capacity))
            return false;
        if (load.soft > 0.0 && exceedsCapacity(load.hard + load.soft + query_.size, capacity))
            ++conflicts;
    }
    return true;
}

inline bool TransitionRules::traverse(VertexId from, VertexId to, EdgeId edge, Time t,
                                      std::uint32_t& conflicts) const
{
    if (!fitsEdge(edge) || (query_.constraints && query_.constraints->stepForbidden(from, to, edge, t)))
        return false;
    if (useSoft_)
    {
        const auto load = query_.occupancy->edgeLoad(edge, t, query_.agent, query_.hardAgents);
        const double capacity = graph_.edgeCapacity(edge);
        if (load.hard > 0.0 && exceedsCapacity(load.hard + query_.size, capacity))
            return false;
        if (load.soft > 0.0 && exceedsCapacity(load.hard + load.soft + query_.size, capacity))
            ++conflicts;
    }
    return true;
}
}  // namespace ompl_cdr::mapf::detail
