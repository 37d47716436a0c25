#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <functional>
#include <vector>

namespace ompl_cdr::skeleton
{
/// \brief A skeleton vertex: a junction or a dead end of the workspace skeleton.
struct SkeletonVertex
{
    Eigen::Vector3d position{Eigen::Vector3d::Zero()};  ///< 2D skeletons have z = 0
    double clearance{0.0};                              ///< distance to the nearest obstacle/boundary
};

/// \brief An undirected skeleton edge: a polyline from vertex \a source to vertex \a target with the
/// clearance at each polyline point. points.front() is at source, points.back() at target.
struct SkeletonEdge
{
    std::size_t source{0};
    std::size_t target{0};
    std::vector<Eigen::Vector3d> points;
    std::vector<double> clearances;  ///< same size as points
    std::vector<double> arcLengths;  ///< cumulative arc length at each point; filled by Skeleton::addEdge

    /// \brief Total arc length.
    double length() const { return arcLengths.empty() ? 0.0 : arcLengths.back(); }
    /// \brief 2 x the minimum clearance along the edge (the passage width; the MAPF capacity).
    double width() const;
    /// \brief The point at arc length \a s from source (clamped to [0, length()]).
    Eigen::Vector3d pointAt(double s) const;
    /// \brief The clearance at arc length \a s, interpolated linearly between polyline points.
    double clearanceAt(double s) const;
};

/// \brief One way along an undirected edge: reversed means from target to source.
struct DirectedEdge
{
    std::size_t edge{0};
    bool reversed{false};
};

/// \brief A position on the skeleton: edge index and arc length from its source.
struct SkeletonPoint
{
    std::size_t edge{0};
    double arcLength{0.0};
    Eigen::Vector3d position{Eigen::Vector3d::Zero()};
    double distance{0.0};  ///< from the query position
};

/// \brief A workspace skeleton: an undirected graph embedded in the workspace, annotated with clearance.
class Skeleton
{
public:
    explicit Skeleton(int dimension = 2) : dimension_(dimension) {}

    int dimension() const { return dimension_; }

    /// \brief Adds a vertex; returns its index.
    std::size_t addVertex(const Eigen::Vector3d& position, double clearance);
    /// \brief Adds an edge whose polyline runs from vertex \a source to vertex \a target; returns its index.
    /// The arc lengths are computed here.
    std::size_t addEdge(std::size_t source, std::size_t target, std::vector<Eigen::Vector3d> points,
                        std::vector<double> clearances);

    std::size_t numVertices() const { return vertices_.size(); }
    std::size_t numEdges() const { return edges_.size(); }
    const SkeletonVertex& vertex(std::size_t v) const { return vertices_[v]; }
    const SkeletonEdge& edge(std::size_t e) const { return edges_[e]; }
    const std::vector<SkeletonVertex>& vertices() const { return vertices_; }
    const std::vector<SkeletonEdge>& edges() const { return edges_; }
    /// \brief Edges incident to \a v (a self-loop appears once).
    const std::vector<std::size_t>& incidentEdges(std::size_t v) const { return incident_[v]; }

    /// \brief The vertex at the other end of edge \a e from vertex \a v.
    std::size_t opposite(std::size_t e, std::size_t v) const;
    /// \brief The directed edge leaving \a from along edge \a e.
    DirectedEdge directed(std::size_t e, std::size_t from) const;
    /// \brief Source and target vertices of a directed edge.
    std::size_t sourceOf(const DirectedEdge& d) const;
    std::size_t targetOf(const DirectedEdge& d) const;
    /// \brief The point at arc length \a s measured from the directed edge's source.
    Eigen::Vector3d pointAt(const DirectedEdge& d, double s) const;
    /// \brief The polyline of a directed edge, in travel order.
    std::vector<Eigen::Vector3d> polyline(const DirectedEdge& d) const;

    /// \brief The vertex nearest to \a p (Euclidean). Requires numVertices() > 0.
    std::size_t nearestVertex(const Eigen::Vector3d& p) const;
    /// \brief The point on any edge polyline nearest to \a p. Requires numEdges() > 0.
    SkeletonPoint nearestPoint(const Eigen::Vector3d& p) const;

    /// \brief Tells whether the straight segment between two points is free (e.g. Workspace::segmentFree).
    using VisibilityFn = std::function<bool(const Eigen::Vector3d& from, const Eigen::Vector3d& to)>;
    /// \brief The nearest point on an edge at least \a minWidth wide that \a visible (if set) can see
    /// from \a p. Returns false when there is none.
    bool nearestPoint(const Eigen::Vector3d& p, double minWidth, const VisibilityFn& visible,
                      SkeletonPoint& result) const;
    /// \brief The nearest vertex with an incident edge at least \a minWidth wide (any vertex when
    /// minWidth <= 0) that \a visible (if set) can see from \a p. Returns false when there is none.
    bool nearestVertex(const Eigen::Vector3d& p, double minWidth, const VisibilityFn& visible,
                       std::size_t& result) const;

    /// \brief Shortest path (by arc length) as a vertex sequence from \a from to \a to; empty if none.
    /// Edges narrower than \a minWidth are not used.
    std::vector<std::size_t> shortestPath(std::size_t from, std::size_t to, double minWidth = 0.0) const;
    /// \brief The same shortest path as directed edges (parallel edges make a vertex sequence ambiguous).
    std::vector<DirectedEdge> shortestPathEdges(std::size_t from, std::size_t to,
                                                double minWidth = 0.0) const;
    /// \brief Shortest-path arc length from every vertex to \a to (infinity where unreachable).
    std::vector<double> distancesTo(std::size_t to, double minWidth = 0.0) const;

    /// \brief Number of incident edge ends at \a v (a self-loop counts twice).
    std::size_t degree(std::size_t v) const;
    /// \brief Every way out of \a v: each incident edge directed away from \a v (a self-loop gives both).
    std::vector<DirectedEdge> outEdges(std::size_t v) const;
    /// \brief Connected-component label of every vertex, 0..numComponents()-1 in order of lowest vertex.
    std::vector<std::size_t> componentLabels() const;
    /// \brief Sum of all edge lengths.
    double totalLength() const;

    /// \brief Number of connected components (isolated vertices count).
    std::size_t numComponents() const;
    /// \brief E - V + components.
    long cycleRank() const;
    double minWidth() const;
    double maxWidth() const;

    /// \brief A copy without the parts of edges narrower than \a width: each edge is cut where its
    /// clearance drops below width / 2 and only its wide stretches are kept (a cut is a new dead end, so
    /// a room behind a narrow door keeps its skeleton). Vertices left isolated are dropped and degree-2
    /// vertices left behind are merged into single edges (simplified()).
    Skeleton pruned(double width) const;

    /// \brief A copy in which every chain through degree-2 vertices is one edge, so vertices sit only at
    /// junctions and dead ends (and isolated vertices are kept). A closed chain (a cycle without
    /// junction, or a loop from a junction back to itself) is split into three equal-length edges: no
    /// self-loops (planners use those for waiting) and no parallel pair. The result is in canonical
    /// order (see canonical()).
    Skeleton simplified() const;
    /// \brief A copy without spurs: dead-end edges whose dead-end vertex has clearance <= \a maxClearance
    /// (branches into corners), repeated until none is left, then simplified(). An edge between two such
    /// dead ends is kept (it would leave nothing of its component).
    Skeleton withoutSpurs(double maxClearance) const;
    /// \brief The same graph in canonical order: vertices sorted by position (x, then y, then z), every
    /// edge running from its lower to its higher vertex index, edges sorted by (source, target, polyline).
    /// Makes the result independent of the order in which it was built.
    Skeleton canonical() const;
    /// \brief A copy in which edges longer than \a maxLength are split into equal-length pieces by new
    /// degree-2 vertices (for planners that want shorter steps).
    Skeleton subdivided(double maxLength) const;

    /// \brief Splits edge \a e at arc length \a s from its source: edge \a e becomes source -> new vertex,
    /// a new edge (index numEdges() - 1 afterwards) runs new vertex -> old target. Returns the new vertex.
    /// Requires 0 < s < edge(e).length().
    std::size_t splitEdge(std::size_t e, double s);

    bool operator==(const Skeleton& other) const;

private:
    int dimension_;
    std::vector<SkeletonVertex> vertices_;
    std::vector<SkeletonEdge> edges_;
    std::vector<std::vector<std::size_t>> incident_;
};
}  // namespace ompl_cdr::skeleton
