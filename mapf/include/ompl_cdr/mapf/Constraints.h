#pragma once

#include <cstddef>
#include <vector>

#include "ompl_cdr/mapf/Types.h"

namespace ompl_cdr::mapf
{
/// \brief Agent \a agent must not be at \a vertex at \a time (kAnyTime: at no time). This forbids
/// presence, so it also applies while the agent is exempt from occupancy (see Problem).
struct VertexConstraint
{
    std::size_t agent{0};
    VertexId vertex{0};
    Time time{kAnyTime};
};

/// \brief Agent \a agent must not traverse \a edge (in either direction) between \a time and \a time + 1
/// (kAnyTime: never).
struct EdgeConstraint
{
    std::size_t agent{0};
    EdgeId edge{0};
    Time time{kAnyTime};
};

/// \brief One agent's step from \a from to \a to. from == to is a wait. For a move, \a edge names the edge
/// (kAnyEdge: any edge joining the two vertices, the usual case without parallel edges).
struct AgentMove
{
    std::size_t agent{0};
    VertexId from{0};
    VertexId to{0};
    EdgeId edge{kAnyEdge};
};

/// \brief A joint step that must never be taken: it is taken at time t when every listed agent is at its
/// \a from at t and at its \a to at t + 1 (through its edge). Only steps before the makespan count (once
/// every agent has finished nobody steps any more). With \a time = kAnyTime the step is forbidden at every
/// t, otherwise only at t = \a time. Agents not listed are unconstrained.
struct ForbiddenJointMove
{
    std::vector<AgentMove> moves;
    Time time{kAnyTime};

    /// \brief The joint step of all agents 0..n-1 from composite vertex \a from to \a to (to[i] == from[i]
    /// for an agent that waits), the form CDR-RRT uses for a failed composite edge.
    static ForbiddenJointMove allAgents(const std::vector<VertexId>& from, const std::vector<VertexId>& to,
                                        Time time = kAnyTime);
};

/// \brief One agent at one vertex.
struct AgentPosition
{
    std::size_t agent{0};
    VertexId vertex{0};
};

/// \brief A joint position that must never occur: every listed agent at its vertex at the same time t
/// (the padded paths count, so a final configuration matching it is a violation). \a time = kAnyTime
/// forbids it at every t, otherwise only at t = \a time.
struct ForbiddenJointPosition
{
    std::vector<AgentPosition> positions;
    Time time{kAnyTime};

    /// \brief The composite vertex \a vertices (one per agent 0..n-1).
    static ForbiddenJointPosition allAgents(const std::vector<VertexId>& vertices, Time time = kAnyTime);
};

/// \brief Constraints a caller imposes on the solution. Solvers never return a solution that breaks one;
/// SolutionChecker verifies them.
struct CallerConstraints
{
    std::vector<VertexConstraint> vertices;
    std::vector<EdgeConstraint> edges;
    std::vector<ForbiddenJointMove> jointMoves;
    std::vector<ForbiddenJointPosition> jointPositions;

    bool empty() const
    {
        return vertices.empty() && edges.empty() && jointMoves.empty() && jointPositions.empty();
    }
    /// \brief The largest explicit time in any constraint (-1 when none has one).
    Time lastTime() const;
};
}  // namespace ompl_cdr::mapf
