#include "ompl_cdr/mapf/Problem.h"

#include <cmath>
#include <set>

namespace ompl_cdr::mapf
{
namespace
{
std::string agentName(std::size_t i)
{
    return "agent " + std::to_string(i);
}
}  // namespace

std::string Problem::validationError() const
{
    if (!graph)
        return "no graph";
    const Graph& g = *graph;
    const std::size_t n = agents.size();
    const auto vertexOk = [&](VertexId v) { return v < g.numVertices(); };
    for (std::size_t i = 0; i < n; ++i)
    {
        const Agent& a = agents[i];
        if (!vertexOk(a.start))
            return agentName(i) + ": start vertex " + std::to_string(a.start) + " does not exist";
        if (!vertexOk(a.goal))
            return agentName(i) + ": goal vertex " + std::to_string(a.goal) + " does not exist";
        if (!(a.size >= 0.0) || !std::isfinite(a.size))
            return agentName(i) + ": size must be finite and >= 0";
    }
    const auto timeOk = [](Time t) { return t >= kAnyTime; };
    for (const auto& c : constraints.vertices)
    {
        if (c.agent >= n || !vertexOk(c.vertex) || !timeOk(c.time))
            return "vertex constraint (agent " + std::to_string(c.agent) + ", vertex " +
                   std::to_string(c.vertex) + ", time " + std::to_string(c.time) +
                   ") names an unknown agent/vertex or a bad time";
    }
    for (const auto& c : constraints.edges)
    {
        if (c.agent >= n || c.edge >= g.numEdges() || !timeOk(c.time))
            return "edge constraint (agent " + std::to_string(c.agent) + ", edge " + std::to_string(c.edge) +
                   ", time " + std::to_string(c.time) + ") names an unknown agent/edge or a bad time";
    }
    for (std::size_t k = 0; k < constraints.jointMoves.size(); ++k)
    {
        const auto& c = constraints.jointMoves[k];
        const std::string where = "forbidden joint move " + std::to_string(k) + ": ";
        if (c.moves.empty())
            return where + "lists no agent";
        if (!timeOk(c.time))
            return where + "bad time";
        std::set<std::size_t> seen;
        for (const AgentMove& m : c.moves)
        {
            if (m.agent >= n || !seen.insert(m.agent).second)
                return where + "unknown or repeated agent " + std::to_string(m.agent);
            if (!vertexOk(m.from) || !vertexOk(m.to))
                return where + "unknown vertex for " + agentName(m.agent);
            if (m.from == m.to)
            {
                if (m.edge != kAnyEdge && m.edge != kNoEdge)
                    return where + "a wait of " + agentName(m.agent) + " names an edge";
            }
            else if (m.edge == kAnyEdge ? g.findEdge(m.from, m.to) == kNoEdge
                                        : (m.edge >= g.numEdges() || !g.joins(m.edge, m.from, m.to)))
                return where + "no such edge for the move of " + agentName(m.agent);
        }
    }
    for (std::size_t k = 0; k < constraints.jointPositions.size(); ++k)
    {
        const auto& c = constraints.jointPositions[k];
        const std::string where = "forbidden joint position " + std::to_string(k) + ": ";
        if (c.positions.empty())
            return where + "lists no agent";
        if (!timeOk(c.time))
            return where + "bad time";
        std::set<std::size_t> seen;
        for (const AgentPosition& p : c.positions)
        {
            if (p.agent >= n || !seen.insert(p.agent).second)
                return where + "unknown or repeated agent " + std::to_string(p.agent);
            if (!vertexOk(p.vertex))
                return where + "unknown vertex for " + agentName(p.agent);
        }
    }
    return {};
}
}  // namespace ompl_cdr::mapf
