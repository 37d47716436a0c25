#include "ompl_cdr/mapf/ConflictAnnotations.h"

#include <algorithm>
#include <stdexcept>

namespace ompl_cdr::mapf
{
namespace
{
template <typename T>
void insertSorted(std::vector<T>& list, T value)
{
    auto it = std::lower_bound(list.begin(), list.end(), value);
    if (it == list.end() || *it != value)
        list.insert(it, value);
}

template <typename T>
bool containsSorted(const std::vector<T>& list, T value)
{
    return std::binary_search(list.begin(), list.end(), value);
}
}  // namespace

ConflictAnnotations::ConflictAnnotations(std::size_t numVertices, std::size_t numEdges,
                                         std::size_t numClasses)
    : numVertices_(numVertices), numEdges_(numEdges), numClasses_(numClasses)
{
    if (numClasses == 0)
        throw std::invalid_argument("ConflictAnnotations: at least one agent class");
    relations_.resize(numClasses * numClasses);
    for (Relation& r : relations_)
    {
        r.vertexVertices.resize(numVertices);
        r.vertexEdges.resize(numVertices);
        r.edgeVertices.resize(numEdges);
        r.edgeEdges.resize(numEdges);
    }
}

ConflictAnnotations ConflictAnnotations::standard(const Graph& graph, std::size_t numClasses)
{
    ConflictAnnotations annotations(graph.numVertices(), graph.numEdges(), numClasses);
    for (ClassId a = 0; a < numClasses; ++a)
        for (ClassId b = a; b < numClasses; ++b)
        {
            for (VertexId v = 0; v < graph.numVertices(); ++v)
                annotations.addVertexVertex(v, a, v, b);
            for (EdgeId e = 0; e < graph.numEdges(); ++e)
                annotations.addEdgeEdge(e, a, e, b);
        }
    return annotations;
}

std::size_t ConflictAnnotations::pairIndex(ClassId a, ClassId b) const
{
    if (a >= numClasses_ || b >= numClasses_)
        throw std::out_of_range("ConflictAnnotations: agent class " + std::to_string(std::max(a, b)) +
                                " out of range (" + std::to_string(numClasses_) + " classes)");
    return a * numClasses_ + b;
}

void ConflictAnnotations::checkVertex(VertexId v) const
{
    if (v >= numVertices_)
        throw std::out_of_range("ConflictAnnotations: vertex " + std::to_string(v) + " out of range");
}

void ConflictAnnotations::checkEdge(EdgeId e) const
{
    if (e >= numEdges_)
        throw std::out_of_range("ConflictAnnotations: edge " + std::to_string(e) + " out of range");
}

void ConflictAnnotations::addVertexVertex(VertexId u, ClassId a, VertexId v, ClassId b)
{
    checkVertex(u);
    checkVertex(v);
    insertSorted(relation(a, b).vertexVertices[u], v);
    insertSorted(relation(b, a).vertexVertices[v], u);
}

void ConflictAnnotations::addVertexEdge(VertexId u, ClassId a, EdgeId e, ClassId b)
{
    checkVertex(u);
    checkEdge(e);
    insertSorted(relation(a, b).vertexEdges[u], e);
    insertSorted(relation(b, a).edgeVertices[e], u);
}

void ConflictAnnotations::addEdgeEdge(EdgeId e, ClassId a, EdgeId f, ClassId b)
{
    checkEdge(e);
    checkEdge(f);
    insertSorted(relation(a, b).edgeEdges[e], f);
    insertSorted(relation(b, a).edgeEdges[f], e);
}

bool ConflictAnnotations::vertexVertex(VertexId u, ClassId a, VertexId v, ClassId b) const
{
    return containsSorted(relation(a, b).vertexVertices[u], v);
}

bool ConflictAnnotations::vertexEdge(VertexId u, ClassId a, EdgeId e, ClassId b) const
{
    return containsSorted(relation(a, b).vertexEdges[u], e);
}

bool ConflictAnnotations::edgeEdge(EdgeId e, ClassId a, EdgeId f, ClassId b) const
{
    return containsSorted(relation(a, b).edgeEdges[e], f);
}

const std::vector<VertexId>& ConflictAnnotations::vertexVertices(VertexId u, ClassId a, ClassId b) const
{
    return relation(a, b).vertexVertices[u];
}

const std::vector<EdgeId>& ConflictAnnotations::vertexEdges(VertexId u, ClassId a, ClassId b) const
{
    return relation(a, b).vertexEdges[u];
}

const std::vector<VertexId>& ConflictAnnotations::edgeVertices(EdgeId e, ClassId a, ClassId b) const
{
    return relation(a, b).edgeVertices[e];
}

const std::vector<EdgeId>& ConflictAnnotations::edgeEdges(EdgeId e, ClassId a, ClassId b) const
{
    return relation(a, b).edgeEdges[e];
}

std::size_t ConflictAnnotations::size() const
{
    std::size_t total = 0;
    for (const Relation& r : relations_)
    {
        for (const auto& list : r.vertexVertices)
            total += list.size();
        for (const auto& list : r.vertexEdges)
            total += list.size();
        for (const auto& list : r.edgeVertices)
            total += list.size();
        for (const auto& list : r.edgeEdges)
            total += list.size();
    }
    return total;
}

std::string ConflictAnnotations::symmetryError() const
{
    const auto name = [](const char* what, std::size_t x, ClassId c)
    { return std::string(what) + " " + std::to_string(x) + " (class " + std::to_string(c) + ")"; };
    for (ClassId a = 0; a < numClasses_; ++a)
        for (ClassId b = 0; b < numClasses_; ++b)
        {
            const Relation& ab = relation(a, b);
            const Relation& ba = relation(b, a);
            for (VertexId u = 0; u < numVertices_; ++u)
            {
                for (VertexId v : ab.vertexVertices[u])
                    if (!containsSorted(ba.vertexVertices[v], u))
                        return name("vertex", u, a) + " conflicts with " + name("vertex", v, b) +
                               " but not back";
                for (EdgeId e : ab.vertexEdges[u])
                    if (!containsSorted(ba.edgeVertices[e], u))
                        return name("vertex", u, a) + " conflicts with " + name("edge", e, b) +
                               " but not back";
            }
            for (EdgeId e = 0; e < numEdges_; ++e)
            {
                for (EdgeId f : ab.edgeEdges[e])
                    if (!containsSorted(ba.edgeEdges[f], e))
                        return name("edge", e, a) + " conflicts with " + name("edge", f, b) + " but not back";
                for (VertexId u : ab.edgeVertices[e])
                    if (!containsSorted(ba.vertexEdges[u], e))
                        return name("edge", e, a) + " conflicts with " + name("vertex", u, b) +
                               " but not back";
            }
        }
    return {};
}
}  // namespace ompl_cdr::mapf
