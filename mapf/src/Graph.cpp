#include "ompl_cdr/mapf/Graph.h"

#include <stdexcept>
#include <string>

namespace ompl_cdr::mapf
{
namespace
{
void requireNonNegative(double value, const char* what)
{
    if (!(value >= 0.0) || !std::isfinite(value))
        throw std::invalid_argument(std::string("mapf::Graph: ") + what + " must be finite and >= 0, got " +
                                    std::to_string(value));
}
}  // namespace

VertexId Graph::addVertex(double capacity)
{
    requireNonNegative(capacity, "vertex capacity");
    vertexCapacity_.push_back(capacity);
    adjacency_.emplace_back();
    return static_cast<VertexId>(vertexCapacity_.size() - 1);
}

EdgeId Graph::addEdge(VertexId u, VertexId v, double capacity, double length)
{
    if (u >= numVertices() || v >= numVertices())
        throw std::invalid_argument("mapf::Graph: edge {" + std::to_string(u) + ", " + std::to_string(v) +
                                    "} names a vertex that does not exist (" + std::to_string(numVertices()) +
                                    " vertices)");
    if (u == v)
        throw std::invalid_argument("mapf::Graph: self-loop at vertex " + std::to_string(u) +
                                    " (waiting is implicit; split a loop corridor by adding a vertex)");
    requireNonNegative(capacity, "edge capacity");
    requireNonNegative(length, "edge length");
    const auto e = static_cast<EdgeId>(edgeSource_.size());
    edgeSource_.push_back(u);
    edgeTarget_.push_back(v);
    edgeCapacity_.push_back(capacity);
    edgeLength_.push_back(length);
    adjacency_[u].push_back({v, e});
    adjacency_[v].push_back({u, e});
    return e;
}

EdgeId Graph::findEdge(VertexId u, VertexId v) const
{
    EdgeId best = kNoEdge;
    if (u >= numVertices())
        return best;
    for (const Adjacent& a : adjacency_[u])
        if (a.vertex == v && (best == kNoEdge || a.edge < best))
            best = a.edge;
    return best;
}

std::size_t Graph::countEdges(VertexId u, VertexId v) const
{
    std::size_t n = 0;
    if (u >= numVertices())
        return n;
    for (const Adjacent& a : adjacency_[u])
        n += a.vertex == v ? 1 : 0;
    return n;
}

double Graph::maxVertexCapacity() const
{
    double best = 0.0;
    for (double c : vertexCapacity_)
        best = std::max(best, c);
    return best;
}
}  // namespace ompl_cdr::mapf
