#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "JointStepRules.h"

namespace ompl_cdr::mapf::detail
{
/// Priority Inheritance with Backtracking (Okumura et al., AIJ 2022) adapted to capacities: proposes
/// one joint step from a configuration. Agents choose, in priority order, the step that brings them
/// closest to their goal among those whose vertex and edge still have room; an agent that claims a
/// vertex whose unassigned occupants would overload it pushes them away first (priority inheritance),
/// and takes another step if they cannot go. Agents whose steps are fixed beforehand (LaCAM's
/// constraints) keep them. Two agents meeting head-on in a corridor where they cannot pass follow the
/// swap rule of LaCAM3 (corridorPartner()). The proposal respects capacities and single-agent rules by
/// construction; the caller still checks the joint step (JointStepRules::stepValid) because joint constraints
/// are not considered here.
class PibtGenerator
{
public:
    /// \a distances[i]: moves to agent i's goal from every vertex (DistanceCache::kUnreachable if none).
    PibtGenerator(JointStepRules& rules, std::vector<const std::vector<std::uint32_t>*> distances);

    /// Proposes steps from \a from at \a t for the agents in \a order (every agent once, highest priority
    /// first); \a fixed[i] is agent i's imposed step when \a isFixed[i]. False when the fixed steps alone
    /// overload a vertex or an edge, or an agent is left without a room.
    bool propose(const Configuration& from, Time t, const std::vector<std::uint32_t>& order,
                 const std::vector<AgentStep>& fixed, const std::vector<char>& isFixed, std::mt19937_64& rng,
                 std::vector<AgentStep>& steps);
    /// Single-agent step choices considered (a work counter for the budget).
    std::uint64_t considered() const { return considered_; }

private:
    bool plan(std::uint32_t agent, bool mustLeave);
    void assign(std::uint32_t agent, const AgentStep& step);
    void unassign(std::uint32_t agent);
    bool fits(std::uint32_t agent, const AgentStep& step) const;
    /// What agent \a a consumes at its vertex if it stays (under the exemption a stay may keep it
    /// unmoved or park it).
    double stayCost(std::uint32_t agent) const;
    AgentStep defaultStay(std::uint32_t agent) const;
    void reset();
    /// The swap rule of LaCAM3 (Okumura 2024), generalised to capacities: the unassigned agent standing
    /// on \a agent's preferred next vertex when the two cannot pass each other there and pushing it
    /// ahead would only jam it at the corridor's end, while backing up reaches a branching vertex; such
    /// an agent is led backwards (pull()) instead of pushed. kNoAgent otherwise.
    std::uint32_t corridorPartner(std::uint32_t agent, const AgentStep& preferred) const;
    bool mustPassInCorridor(std::uint32_t pusher, std::uint32_t puller) const;
    bool canBackUp(std::uint32_t leader, std::uint32_t follower) const;
    /// Ways on from \a v other than back to \a cameFrom (dead ends held by agents at their goal do not
    /// count); \a exit is the last one.
    std::size_t exitsFrom(VertexId v, VertexId cameFrom, VertexId& exit) const;
    /// Moves \a follower into the vertex its leader leaves, when its own rules and the loads allow.
    void pull(std::uint32_t follower, VertexId to, EdgeId edge);

    JointStepRules& rules_;
    const Problem& problem_;
    const Graph& graph_;
    std::vector<const std::vector<std::uint32_t>*> distances_;
    const Configuration* from_{nullptr};
    Time t_{0};
    std::mt19937_64* rng_{nullptr};
    std::vector<AgentStep>* steps_{nullptr};
    std::vector<char> assigned_;
    std::vector<double> vertexLoad_;   ///< next configuration's load
    std::vector<double> pendingLoad_;  ///< what unassigned agents at a vertex would consume by staying
    std::vector<double> edgeLoad_;
    std::vector<std::uint32_t> firstAt_;  ///< agents by current vertex: head of a list
    std::vector<std::uint32_t> nextAt_;
    std::vector<VertexId> touchedVertices_;
    std::vector<EdgeId> touchedEdges_;
    /// One candidate list per recursion depth (plan() recurses through pushed agents).
    std::vector<std::vector<std::pair<std::uint64_t, AgentStep>>> candidates_;
    std::size_t depth_{0};
    /// An agent left without any allowed step (its forced stay breaks a constraint of its own).
    bool broken_{false};
    std::uint64_t considered_{0};
};
}  // namespace ompl_cdr::mapf::detail
