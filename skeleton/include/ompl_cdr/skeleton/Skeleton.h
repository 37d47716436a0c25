#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace ompl_cdr::skeleton
{
/// \brief A skeleton vertex: a junction or a dead end of the workspace skeleton.
struct SkeletonVertex
{
    Eigen::Vector3d position{Eigen::Vector3d::Zero()};  ///< 2D skeletons have z = 0
    double clearance{0.0};                               ///< distance to the nearest obstacle/boundary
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

    /// \brief Shortest path (by arc length) as a vertex sequence from \a from to \a to; empty if none.
    /// Edges narrower than \a minWidth are not used.
    std::vector<std::size_t> shortestPath(std::size_t from, std::size_t to, double minWidth = 0.0) const;
    /// \brief Shortest-path arc length from every vertex to \a to (infinity where unreachable).
    std::vector<double> distancesTo(std::size_t to, double minWidth = 0.0) const;

    /// \brief Number of connected components (isolated vertices count).
    std::size_t numComponents() const;
    /// \brief E - V + components.
    long cycleRank() const;
    double minWidth() const;
    double maxWidth() const;

    /// \brief A copy without the edges narrower than \a width; vertices left isolated are dropped and
    /// degree-2 vertices left behind are merged into single edges.
    Skeleton pruned(double width) const;

    bool operator==(const Skeleton& other) const;

private:
    int dimension_;
    std::vector<SkeletonVertex> vertices_;
    std::vector<SkeletonEdge> edges_;
    std::vector<std::vector<std::size_t>> incident_;
};
}  // namespace ompl_cdr::skeleton
