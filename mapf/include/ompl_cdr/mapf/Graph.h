#pragma once

#include <cstddef>
#include <vector>

#include "ompl_cdr/mapf/Types.h"

namespace ompl_cdr::mapf
{
/// \brief One entry of a vertex's adjacency list: the neighbour and the edge leading to it.
struct Adjacent
{
    VertexId vertex;
    EdgeId edge;
};

/// \brief An undirected graph whose vertices and edges have a capacity (a width: the largest total agent
/// size that fits at once) and whose edges have a length.
///
/// Parallel edges are allowed (two corridors joining the same junctions); self-loops are not (waiting is
/// implicit, so a loop would only be a slower wait — split such a corridor by adding a vertex).
/// Edge lengths are carried for callers and used only to break ties between equally good moves;
/// the MAPF objectives count time steps.
class Graph
{
public:
    /// \brief Adds a vertex with the given capacity (>= 0); returns its index (0, 1, 2, ...).
    VertexId addVertex(double capacity = 1.0);
    /// \brief Adds the undirected edge {u, v} (u != v) with the given capacity (>= 0) and length (>= 0);
    /// returns its index (0, 1, 2, ...). Throws std::invalid_argument on a bad vertex or value.
    EdgeId addEdge(VertexId u, VertexId v, double capacity = 1.0, double length = 1.0);

    std::size_t numVertices() const { return vertexCapacity_.size(); }
    std::size_t numEdges() const { return edgeSource_.size(); }

    double vertexCapacity(VertexId v) const { return vertexCapacity_[v]; }
    double edgeCapacity(EdgeId e) const { return edgeCapacity_[e]; }
    double edgeLength(EdgeId e) const { return edgeLength_[e]; }
    /// \brief The endpoints as given to addEdge().
    VertexId edgeSource(EdgeId e) const { return edgeSource_[e]; }
    VertexId edgeTarget(EdgeId e) const { return edgeTarget_[e]; }
    /// \brief The endpoint of \a e that is not \a v.
    VertexId opposite(EdgeId e, VertexId v) const
    {
        return edgeSource_[e] == v ? edgeTarget_[e] : edgeSource_[e];
    }
    /// \brief Whether \a e joins \a u and \a v (in either direction).
    bool joins(EdgeId e, VertexId u, VertexId v) const
    {
        return (edgeSource_[e] == u && edgeTarget_[e] == v) || (edgeSource_[e] == v && edgeTarget_[e] == u);
    }

    /// \brief Neighbours of \a v in the order their edges were added.
    const std::vector<Adjacent>& neighbors(VertexId v) const { return adjacency_[v]; }
    /// \brief The lowest-index edge joining \a u and \a v, or kNoEdge.
    EdgeId findEdge(VertexId u, VertexId v) const;
    /// \brief Number of edges joining \a u and \a v.
    std::size_t countEdges(VertexId u, VertexId v) const;

    /// \brief The largest vertex capacity (0 for an empty graph).
    double maxVertexCapacity() const;

private:
    std::vector<double> vertexCapacity_;
    std::vector<std::vector<Adjacent>> adjacency_;
    std::vector<VertexId> edgeSource_;
    std::vector<VertexId> edgeTarget_;
    std::vector<double> edgeCapacity_;
    std::vector<double> edgeLength_;
};
}  // namespace ompl_cdr::mapf
