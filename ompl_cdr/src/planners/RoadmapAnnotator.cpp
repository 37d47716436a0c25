#include "ompl_cdr/planners/RoadmapAnnotator.h"

#include <algorithm>
#include <stdexcept>

namespace ompl_cdr
{
RoadmapAnnotator::RoadmapAnnotator(const mapf::Graph& graph, std::vector<Eigen::Vector3d> positions,
                                   std::vector<double> radii)
    : graph_(graph), positions_(std::move(positions)), radii_(std::move(radii))
{
    if (positions_.size() != graph_.numVertices())
        throw std::invalid_argument("RoadmapAnnotator: one position per vertex");
    if (radii_.empty())
        throw std::invalid_argument("RoadmapAnnotator: at least one robot class");
    for (mapf::EdgeId e = 0; e < graph_.numEdges(); ++e)
    {
        const Eigen::Vector3d& a = positions_[graph_.edgeSource(e)];
        const Eigen::Vector3d& b = positions_[graph_.edgeTarget(e)];
        edgeMin_.push_back(a.cwiseMin(b));
        edgeMax_.push_back(a.cwiseMax(b));
    }
}

double RoadmapAnnotator::pointSegmentDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                              const Eigen::Vector3d& b)
{
    const Eigen::Vector3d ab = b - a;
    const double length2 = ab.squaredNorm();
    const double s = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
    return (a + s * ab - p).norm();
}

double RoadmapAnnotator::segmentDistance(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                         const Eigen::Vector3d& q0, const Eigen::Vector3d& q1)
{
    // Closest points of two segments: minimise |p0 + s d1 - q0 - t d2| over s, t in [0, 1]; the interior
    // minimum when the segments are not parallel, else (and when it is outside) the best endpoint case.
    const Eigen::Vector3d d1 = p1 - p0;
    const Eigen::Vector3d d2 = q1 - q0;
    const Eigen::Vector3d r = p0 - q0;
    const double a = d1.squaredNorm();
    const double e = d2.squaredNorm();
    const double b = d1.dot(d2);
    const double c = d1.dot(r);
    const double f = d2.dot(r);
    const double denominator = a * e - b * b;
    double best = std::min({pointSegmentDistance(p0, q0, q1), pointSegmentDistance(p1, q0, q1),
                            pointSegmentDistance(q0, p0, p1), pointSegmentDistance(q1, p0, p1)});
    if (denominator > 1e-12 * std::max(1.0, a * e))
    {
        const double s = (b * f - c * e) / denominator;
        const double t = (a * f - b * c) / denominator;
        if (s > 0.0 && s < 1.0 && t > 0.0 && t < 1.0)
            best = std::min(best, (p0 + s * d1 - q0 - t * d2).norm());
    }
    return best;
}

bool RoadmapAnnotator::boxesNear(const Eigen::Vector3d& minA, const Eigen::Vector3d& maxA,
                                 const Eigen::Vector3d& minB, const Eigen::Vector3d& maxB, double d) const
{
    return ((minA.array() - d) <= maxB.array()).all() && ((minB.array() - d) <= maxA.array()).all();
}

bool RoadmapAnnotator::vertexVertex(mapf::VertexId u, mapf::ClassId a, mapf::VertexId v,
                                    mapf::ClassId b) const
{
    return (positions_[u] - positions_[v]).norm() <= reach(a, b);
}

bool RoadmapAnnotator::vertexEdge(mapf::VertexId u, mapf::ClassId a, mapf::EdgeId e, mapf::ClassId b) const
{
    return pointSegmentDistance(positions_[u], positions_[graph_.edgeSource(e)],
                                positions_[graph_.edgeTarget(e)]) <= reach(a, b);
}

bool RoadmapAnnotator::edgeEdge(mapf::EdgeId e, mapf::ClassId a, mapf::EdgeId f, mapf::ClassId b) const
{
    return segmentDistance(positions_[graph_.edgeSource(e)], positions_[graph_.edgeTarget(e)],
                           positions_[graph_.edgeSource(f)], positions_[graph_.edgeTarget(f)]) <= reach(a, b);
}

std::optional<mapf::ConflictAnnotations> RoadmapAnnotator::annotate(const std::function<bool()>& stop) const
{
    const auto classes = static_cast<mapf::ClassId>(radii_.size());
    const std::size_t V = graph_.numVertices();
    const std::size_t E = graph_.numEdges();
    const double maxReach = 2.0 * *std::max_element(radii_.begin(), radii_.end());
    mapf::ConflictAnnotations notes(V, E, classes);
    // Each unordered element pair once; add*() stores both orders, and class pairs (a, b) and (b, a)
    // both get visited, so every ordered combination is decided by the predicate.
    const auto eachClassPair = [&](auto&& predicateAndAdd)
    {
        for (mapf::ClassId a = 0; a < classes; ++a)
            for (mapf::ClassId b = 0; b < classes; ++b)
                predicateAndAdd(a, b);
    };
    for (mapf::VertexId u = 0; u < V; ++u)
    {
        if (stop && stop())
            return std::nullopt;
        for (mapf::VertexId v = u; v < V; ++v)
            if ((positions_[u] - positions_[v]).norm() <= maxReach)
                eachClassPair(
                    [&](mapf::ClassId a, mapf::ClassId b)
                    {
                        if (vertexVertex(u, a, v, b))
                            notes.addVertexVertex(u, a, v, b);
                    });
        for (mapf::EdgeId e = 0; e < E; ++e)
            if (boxesNear(positions_[u], positions_[u], edgeMin_[e], edgeMax_[e], maxReach))
                eachClassPair(
                    [&](mapf::ClassId a, mapf::ClassId b)
                    {
                        if (vertexEdge(u, a, e, b))
                            notes.addVertexEdge(u, a, e, b);
                    });
    }
    for (mapf::EdgeId e = 0; e < E; ++e)
    {
        if (stop && stop())
            return std::nullopt;
        for (mapf::EdgeId f = e; f < E; ++f)
            if (boxesNear(edgeMin_[e], edgeMax_[e], edgeMin_[f], edgeMax_[f], maxReach))
                eachClassPair(
                    [&](mapf::ClassId a, mapf::ClassId b)
                    {
                        if (edgeEdge(e, a, f, b))
                            notes.addEdgeEdge(e, a, f, b);
                    });
    }
    return notes;
}
}  // namespace ompl_cdr
