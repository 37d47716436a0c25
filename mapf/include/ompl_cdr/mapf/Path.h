#pragma once

#include <vector>

#include "ompl_cdr/mapf/Types.h"

namespace ompl_cdr::mapf
{
/// \brief One agent's path in discrete time.
///
/// vertices[t] is the vertex at time t for t = 0 .. cost(); edges[t] is the edge traversed between t and
/// t + 1, or kNoEdge for a wait (edges.size() == vertices.size() - 1). Paths returned by the solvers end
/// with the final arrival at the goal (no trailing waits); after cost() the agent stays at
/// vertices.back() forever ("padded" semantics), which at() and edgeAt() implement.
struct Path
{
    std::vector<VertexId> vertices;
    std::vector<EdgeId> edges;

    /// \brief Final arrival time (vertices.size() - 1); 0 for a path of one vertex.
    Time cost() const { return vertices.empty() ? 0 : static_cast<Time>(vertices.size()) - 1; }
    /// \brief The vertex at time \a t >= 0, padded with the last vertex.
    VertexId at(Time t) const
    {
        return t < static_cast<Time>(vertices.size()) ? vertices[t] : vertices.back();
    }
    /// \brief The edge used between \a t and \a t + 1 (kNoEdge for a wait and after the end).
    EdgeId edgeAt(Time t) const { return t < static_cast<Time>(edges.size()) ? edges[t] : kNoEdge; }
    bool operator==(const Path& other) const { return vertices == other.vertices && edges == other.edges; }
    bool operator!=(const Path& other) const { return !(*this == other); }
};

/// \brief The joint position (one vertex per agent) at time \a t of padded paths: the composite
/// vertex CDR-RRT reads off a solution.
inline std::vector<VertexId> configurationAt(const std::vector<Path>& paths, Time t)
{
    std::vector<VertexId> c;
    c.reserve(paths.size());
    for (const Path& p : paths)
        c.push_back(p.at(t));
    return c;
}

/// \brief The edges (kNoEdge for a waiting agent) every agent uses between \a t and \a t + 1: the
/// composite edge from configurationAt(t) to configurationAt(t + 1).
inline std::vector<EdgeId> stepAt(const std::vector<Path>& paths, Time t)
{
    std::vector<EdgeId> e;
    e.reserve(paths.size());
    for (const Path& p : paths)
        e.push_back(p.edgeAt(t));
    return e;
}
}  // namespace ompl_cdr::mapf
