#pragma once

#include <cstdint>
#include <vector>

#include "ompl_cdr/mapf/Problem.h"

namespace ompl_cdr::mapf::detail
{
/// One agent's step between t and t + 1 in a configuration-space search: a wait (edge == kNoEdge, to is
/// the current vertex) or a move along \a edge to \a to; \a park commits the agent to stay at its goal for
/// good from t + 1 on (only under the start/goal exemption, where a parked agent consumes nothing).
struct AgentStep
{
    VertexId to{0};
    EdgeId edge{kNoEdge};
    bool park{false};
};

/// Per-agent status bits of a configuration under the exemption (empty vectors without it).
enum AgentFlag : std::uint8_t
{
    kUnmoved = 1,  ///< still at its start without having moved: consumes nothing
    kParked = 2    ///< at its goal for good: consumes nothing and never moves again
};

/// A joint configuration: every agent's vertex and, under the exemption, its flags.
struct Configuration
{
    std::vector<VertexId> at;
    std::vector<std::uint8_t> flags;
    bool operator==(const Configuration& o) const { return at == o.at && flags == o.flags; }
};

/// The semantics of Problem.h and Constraints.h for a search over joint configurations: which single
/// steps an agent may take, what a configuration consumes, and whether a joint step is valid
/// (capacities, the caller's single and joint constraints). Time-specific constraints end at horizon():
/// from then on the rules no longer depend on time.
class JointStepRules
{
public:
    explicit JointStepRules(const Problem& problem);

    const Problem& problem() const { return problem_; }
    bool exempt() const { return problem_.exemptStartAndGoalOccupancy; }
    /// From this time on no constraint depends on time.
    Time horizon() const { return horizon_; }
    Time clamp(Time t) const { return t < horizon_ ? t : horizon_; }

    /// The start configuration (all agents unmoved).
    Configuration start() const;
    /// Calls f(step) for every step agent \a i may take alone from configuration \a c between t and t + 1:
    /// its edge fits it, no vertex or edge constraint of its own forbids it, and a park is allowed. The
    /// wait comes first, then the moves in adjacency order (a parking variant right after its plain one).
    template <typename F>
    void forEachStep(std::size_t i, const Configuration& c, Time t, F&& f) const;
    /// Whether agent \a i may stay at its goal from \a t on (no vertex constraint of its own forbids it).
    bool canParkFrom(std::size_t i, Time t) const;
    /// Whether a vertex constraint of agent \a i forbids it \a v at \a t.
    bool presenceBanned(std::size_t i, VertexId v, Time t) const
    {
        for (const auto& [vertex, time] : vertexBans_[i])
            if (vertex == v && (time == kAnyTime || time == t))
                return true;
        return false;
    }

    std::uint8_t flagsAfter(std::size_t i, const Configuration& c, const AgentStep& s) const;
    /// Capacity agent \a i consumes at its vertex with flags \a flags.
    double consumption(std::size_t i, std::uint8_t flags) const
    {
        return flags == 0 ? problem_.agents[i].size : 0.0;
    }
    std::uint8_t flagsOf(const Configuration& c, std::size_t i) const
    {
        return c.flags.empty() ? 0 : c.flags[i];
    }

    /// Whether the start configuration is valid at t = 0 (loads, presence and joint-position constraints).
    bool startValid(const Configuration& c);
    /// Whether the joint step from \a from (at t) through \a steps to \a to (at t + 1) is valid: vertex
    /// loads at t + 1, edge loads, joint moves at t and joint positions at t + 1. Single-agent rules are
    /// assumed checked by forEachStep().
    bool stepValid(const Configuration& from, const std::vector<AgentStep>& steps, const Configuration& to,
                   Time t);
    /// Whether everyone being at its goal in \a c at \a t ends the search: c is the goal configuration
    /// and staying there forever breaks no constraint after t.
    bool finished(const Configuration& c, Time t) const;

private:
    bool loadsFit(const Configuration& c, const std::vector<AgentStep>* steps);
    bool jointPositionForbidden(const Configuration& c, Time t) const;

    const Problem& problem_;
    const Graph& graph_;
    Time horizon_{0};
    /// Per agent: (vertex, time) presence bans, (edge, time) traversal bans.
    std::vector<std::vector<std::pair<VertexId, Time>>> vertexBans_;
    std::vector<std::vector<std::pair<EdgeId, Time>>> edgeBans_;
    /// Per agent: the latest time (kForever: for ever) a ban keeps it off its goal.
    std::vector<Time> goalBannedUntil_;
    std::vector<double> vertexLoad_;
    std::vector<double> edgeLoad_;
    std::vector<VertexId> touchedVertices_;
    std::vector<EdgeId> touchedEdges_;
};

template <typename F>
void JointStepRules::forEachStep(std::size_t i, const Configuration& c, Time t, F&& f) const
{
    const VertexId from = c.at[i];
    const std::uint8_t flags = flagsOf(c, i);
    const Agent& agent = problem_.agents[i];
    const bool mayPark = exempt() && canParkFrom(i, t + 1);
    if (!presenceBanned(i, from, t + 1))
    {
        f(AgentStep{from, kNoEdge, false});
        if (mayPark && from == agent.goal && flags == 0)
            f(AgentStep{from, kNoEdge, true});
    }
    if (flags & kParked)
        return;
    for (const Adjacent& a : graph_.neighbors(from))
    {
        if (exceedsCapacity(agent.size, graph_.edgeCapacity(a.edge)) || presenceBanned(i, a.vertex, t + 1))
            continue;
        bool banned = false;
        for (const auto& [edge, time] : edgeBans_[i])
            banned = banned || (edge == a.edge && (time == kAnyTime || time == t));
        if (banned)
            continue;
        f(AgentStep{a.vertex, a.edge, false});
        if (mayPark && a.vertex == agent.goal)
            f(AgentStep{a.vertex, a.edge, true});
    }
}
}  // namespace ompl_cdr::mapf::detail
