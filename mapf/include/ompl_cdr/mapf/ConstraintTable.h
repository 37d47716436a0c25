#pragma once

#include <cstdint>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "ompl_cdr/mapf/Types.h"

namespace ompl_cdr::mapf
{
/// \brief The hard constraints on one agent for one low-level search.
///
/// Presence constraints forbid being at a vertex at all; consumption constraints forbid only consuming its
/// capacity (they do not apply while the agent is exempt, see Problem). Step constraints forbid one step
/// (a move or a wait) at a time; edge constraints forbid traversing an edge in either direction.
/// kAnyTime means at every time; the *From variants apply at every time >= the given one.
class ConstraintTable
{
public:
    void clear();
    bool empty() const { return empty_; }

    void forbidPresence(VertexId v, Time t);
    void forbidPresenceFrom(VertexId v, Time from);
    void forbidConsumption(VertexId v, Time t);
    void forbidConsumptionFrom(VertexId v, Time from);
    void forbidEdge(EdgeId e, Time t);
    /// \brief Forbids the step from \a from to \a to at \a t (a wait when from == to; \a edge may be
    /// kAnyEdge).
    void forbidStep(VertexId from, VertexId to, EdgeId edge, Time t);
    void forbidStepFrom(VertexId from, VertexId to, EdgeId edge, Time fromTime);
    /// \brief The agent's final arrival at its goal must come after \a t.
    void forbidArrivalUntil(Time t);
    /// \brief The agent's final arrival at its goal must come no later than \a t.
    void requireArrivalBy(Time t);

    bool presenceForbidden(VertexId v, Time t) const { return !empty_ && presenceLookup(v, t); }
    bool consumptionForbidden(VertexId v, Time t) const { return !empty_ && consumptionLookup(v, t); }
    /// \brief Whether the step (from -> to through \a edge, kNoEdge for a wait) at \a t is forbidden by a
    /// step or edge constraint.
    bool stepForbidden(VertexId from, VertexId to, EdgeId edge, Time t) const
    {
        return !empty_ && stepLookup(from, to, edge, t);
    }

    /// \brief The latest allowed final arrival (kForever when unconstrained).
    Time arrivalDeadline() const { return arrivalBy_; }

    /// \brief The largest time at which any constraint starts or applies (-1 when none); beyond it the
    /// table is the same at every time.
    Time lastTime() const { return lastTime_; }
    /// \brief The largest time t such that an agent parked at \a goal from some time <= t would break a
    /// constraint at or after t (-1 when parking is never blocked, kForever when always blocked).
    /// Consumption constraints count unless \a exempt.
    Time lastParkBlock(VertexId goal, bool exempt) const;

private:
    struct StepRule
    {
        EdgeId edge;
        Time time;  ///< kAnyTime for every time
        bool from;  ///< applies at every time >= time
    };
    static std::uint64_t key(std::uint32_t a, std::uint32_t b)
    {
        return (static_cast<std::uint64_t>(a) << 32) | b;
    }
    void touch(Time t);
    bool presenceLookup(VertexId v, Time t) const;
    bool consumptionLookup(VertexId v, Time t) const;
    bool stepLookup(VertexId from, VertexId to, EdgeId edge, Time t) const;

    bool empty_{true};
    Time lastTime_{-1};
    Time arrivalUntil_{-1};
    Time arrivalBy_{kForever};
    std::unordered_map<VertexId, Time> consumptionFrom_;
    std::unordered_set<std::uint64_t> presence_;     ///< (v, t)
    std::unordered_set<std::uint64_t> consumption_;  ///< (v, t)
    std::unordered_map<VertexId, Time> presenceFrom_;
    std::unordered_set<std::uint64_t> edges_;  ///< (e, t)
    std::unordered_set<EdgeId> edgesAlways_;
    std::unordered_map<std::uint64_t, std::vector<StepRule>> steps_;  ///< (from, to) -> rules
    std::vector<std::pair<VertexId, Time>> presenceList_;
    std::vector<std::pair<VertexId, Time>> consumptionList_;
};
}  // namespace ompl_cdr::mapf
