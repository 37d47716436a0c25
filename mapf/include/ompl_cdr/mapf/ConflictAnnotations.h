#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "ompl_cdr/mapf/Graph.h"
#include "ompl_cdr/mapf/Types.h"

namespace ompl_cdr::mapf
{
/// \brief Index of an agent class: agents of one class conflict alike (e.g. robots of one size).
using ClassId = std::uint32_t;

/// \brief Generalised conflicts given as data (Hönig et al. 2018, "conflict annotations"): which pairs of
/// graph elements two agents must not use at the same time, per pair of agent classes.
///
/// Three relations, all symmetric by construction (adding a pair adds its mirror):
/// - vertex-vertex: an agent of class a at vertex u and one of class b at vertex v at the same time t;
/// - vertex-edge: an agent of class a waiting at u from t to t + 1 while one of class b traverses edge e
///   (either direction) from t to t + 1;
/// - edge-edge: agents of classes a and b traversing e and f (either direction) from t to t + 1.
/// Nothing is implied: standard() adds the usual "same vertex" and "same edge" conflicts; a caller that
/// derives annotations from geometry gets those from the geometry. The annotations know nothing of what
/// the elements are; they only need the graph's vertex and edge counts.
class ConflictAnnotations
{
public:
    /// \brief No conflicts yet, for a graph of \a numVertices vertices and \a numEdges edges and agents of
    /// \a numClasses classes (>= 1).
    ConflictAnnotations(std::size_t numVertices, std::size_t numEdges, std::size_t numClasses = 1);
    /// \brief Standard MAPF on \a graph: every vertex conflicts with itself and every edge with itself
    /// (vertex and swap conflicts), for every pair of classes.
    static ConflictAnnotations standard(const Graph& graph, std::size_t numClasses = 1);

    /// \brief Class \a a at \a u conflicts with class \a b at \a v (and b at v with a at u).
    void addVertexVertex(VertexId u, ClassId a, VertexId v, ClassId b);
    /// \brief Class \a a waiting at \a u conflicts with class \a b traversing \a e (and the mirror).
    void addVertexEdge(VertexId u, ClassId a, EdgeId e, ClassId b);
    /// \brief Class \a a traversing \a e conflicts with class \a b traversing \a f (and the mirror).
    void addEdgeEdge(EdgeId e, ClassId a, EdgeId f, ClassId b);

    bool vertexVertex(VertexId u, ClassId a, VertexId v, ClassId b) const;
    bool vertexEdge(VertexId u, ClassId a, EdgeId e, ClassId b) const;
    bool edgeEdge(EdgeId e, ClassId a, EdgeId f, ClassId b) const;

    /// \brief The vertices where a class-\a b agent conflicts with a class-\a a agent at \a u (sorted).
    const std::vector<VertexId>& vertexVertices(VertexId u, ClassId a, ClassId b) const;
    /// \brief The edges whose traversal by class \a b conflicts with class \a a waiting at \a u (sorted).
    const std::vector<EdgeId>& vertexEdges(VertexId u, ClassId a, ClassId b) const;
    /// \brief The vertices where a waiting class-\a b agent conflicts with class \a a traversing \a e.
    const std::vector<VertexId>& edgeVertices(EdgeId e, ClassId a, ClassId b) const;
    /// \brief The edges whose traversal by class \a b conflicts with class \a a traversing \a e (sorted).
    const std::vector<EdgeId>& edgeEdges(EdgeId e, ClassId a, ClassId b) const;

    std::size_t numVertices() const { return numVertices_; }
    std::size_t numEdges() const { return numEdges_; }
    std::size_t numClasses() const { return numClasses_; }
    /// \brief Number of annotated pairs over all relations and class pairs, each counted in both orders.
    std::size_t size() const;

    /// \brief Empty when every annotated pair's mirror is annotated too, else the first pair that is not
    /// (an invariant check for callers and tests).
    std::string symmetryError() const;

private:
    struct Relation
    {
        std::vector<std::vector<VertexId>> vertexVertices;  ///< per vertex
        std::vector<std::vector<EdgeId>> vertexEdges;       ///< per vertex
        std::vector<std::vector<VertexId>> edgeVertices;    ///< per edge
        std::vector<std::vector<EdgeId>> edgeEdges;         ///< per edge
    };
    std::size_t pairIndex(ClassId a, ClassId b) const;
    const Relation& relation(ClassId a, ClassId b) const { return relations_[pairIndex(a, b)]; }
    Relation& relation(ClassId a, ClassId b) { return relations_[pairIndex(a, b)]; }
    void checkVertex(VertexId v) const;
    void checkEdge(EdgeId e) const;

    std::size_t numVertices_;
    std::size_t numEdges_;
    std::size_t numClasses_;
    std::vector<Relation> relations_;  ///< ordered class pair (a, b) at a * numClasses + b
};
}  // namespace ompl_cdr::mapf
