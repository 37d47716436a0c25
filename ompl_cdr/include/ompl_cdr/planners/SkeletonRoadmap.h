#pragma once

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <vector>

#include "ompl_cdr/mapf/Graph.h"
#include "ompl_cdr/skeleton/Skeleton.h"
#include "ompl_cdr/skeleton/Termination.h"
#include "ompl_cdr/skeleton/Workspace.h"

namespace ompl_cdr
{
/// \brief Settings of SkeletonRoadmap.
struct SkeletonRoadmapOptions
{
    /// Target arc length between roadmap vertices, metres (<= 0: 1.5 x the largest robot diameter).
    /// Pieces are never shorter than this unless a whole skeleton edge (or the stretch between two split
    /// points) is, so robots at neighbouring vertices do not touch.
    double spacing{0.0};
    /// A start or goal within this distance of the skeleton (<= 0: the robot's radius) is placed on the
    /// skeleton by splitting the edge there; one farther away gets a private spur vertex of its own.
    double snapDistance{0.0};
    /// Whether one robot of the given radius can move straight between two points (e.g. a
    /// Workspace::segmentFree wrapper). Unset: every straight segment is assumed free.
    std::function<bool(const Eigen::Vector3d&, const Eigen::Vector3d&, double radius)> segmentFree;
    /// Clearance at a point (for spur capacities); unset: the skeleton clearance at the spur's far end.
    std::function<double(const Eigen::Vector3d&)> clearance;
    /// false (default): a vertex or edge holds one robot at a time wherever it is wide enough for it
    /// (capacity min(width, largest diameter)): CDR-RRT's regions move robots in lockstep to the
    /// intermediates, so two robots at one vertex would be asked to stand on the same point. true: the
    /// paper's capacities, the full width (several robots may share a wide spot).
    bool shareWidth{false};
    /// Add side pockets (needs \a clearance): a vertex one spacing off each roadmap vertex that has room
    /// for it, along each axis, so that robots can let others pass in open areas.
    bool pockets{true};
    /// Add waiting vertices (needs \a clearance and \a boundsMin / \a boundsMax): free points of open
    /// areas (rooms, junctions, wide aisles) at least one spacing from every other vertex and a diameter
    /// from every edge, joined to the vertices they see within two spacings. Gives MAPF the places where
    /// robots can pass each other off the medial axis.
    bool waitingVertices{true};
    /// The workspace box the waiting vertices are sampled in (2D: z ignored).
    Eigen::Vector3d boundsMin{Eigen::Vector3d::Zero()};
    Eigen::Vector3d boundsMax{Eigen::Vector3d::Zero()};

    /// \brief Defaults with \a workspace's segmentFree, clearance and bounds (\a workspace is kept by
    /// reference and must outlive the roadmap's construction); waiting vertices in 2D only.
    static SkeletonRoadmapOptions forWorkspace(const skeleton::Workspace& workspace);
    /// Asked once per skeleton edge while building; true stops the constructor with
    /// skeleton::SkeletonTerminated (CDR-RRT passes its planner termination condition).
    skeleton::TerminationCheck terminate;
};

/// \brief The refined workspace skeleton CDR-RRT plans MAPF on: the skeleton split at the robots' starts
/// and goals, every edge subdivided into pieces about `spacing` long, plus a private spur vertex for a
/// start or goal that lies off the skeleton. Every roadmap vertex and edge carries a position / polyline
/// and a capacity derived from the skeleton width and the robot sizes.
///
/// A skeleton without edges (open free space: the medial axis of an empty room loses its branches into
/// the corners and is a single point) gets a lattice roadmap instead: the waiting vertices over the whole
/// free space (in 2D and 3D, whatever SkeletonRoadmapOptions::waitingVertices says), with every start and
/// goal a vertex of its own joined to the lattice and to its neighbours by the waiting vertices' rules.
/// With waiting vertices, a start or goal whose spur would be longer than two spacings (the lattice's
/// longest edge: a robot far out in a hall) is joined the same way instead, by its spur only if the lattice
/// does not join it to the skeleton.
class SkeletonRoadmap
{
public:
    /// \brief Builds the roadmap of \a skeleton for robots of \a radii with the given starts and goals.
    /// Throws std::invalid_argument when a robot's start or goal cannot be connected to the skeleton, and
    /// for a skeleton without edges when the options have no clearance or bounds for the lattice or a robot
    /// that moves has a start or goal the lattice does not reach.
    SkeletonRoadmap(const skeleton::Skeleton& skeleton, const std::vector<Eigen::Vector3d>& starts,
                    const std::vector<Eigen::Vector3d>& goals, const std::vector<double>& radii,
                    const SkeletonRoadmapOptions& options = {});

    /// \brief The MAPF graph (vertex and edge ids are the roadmap's).
    const std::shared_ptr<const mapf::Graph>& graph() const { return graph_; }
    std::size_t numVertices() const { return positions_.size(); }
    std::size_t numEdges() const { return polylines_.size(); }
    const Eigen::Vector3d& position(mapf::VertexId v) const { return positions_[v]; }
    /// \brief The polyline of edge \a e travelled from its endpoint \a from.
    std::vector<Eigen::Vector3d> polyline(mapf::EdgeId e, mapf::VertexId from) const;
    /// \brief Arc length of edge \a e.
    double length(mapf::EdgeId e) const { return graph_->edgeLength(e); }
    mapf::VertexId startVertex(std::size_t robot) const { return startVertex_[robot]; }
    mapf::VertexId goalVertex(std::size_t robot) const { return goalVertex_[robot]; }
    double spacing() const { return spacing_; }
    /// \brief The skeleton after the start/goal splits and the subdivision (without the spurs).
    const skeleton::Skeleton& refinedSkeleton() const { return refined_; }

    /// \brief The roadmap as a skeleton (vertex/edge clearance = half the capacity), e.g. for
    /// skeleton::writeSkeletonSvg.
    skeleton::Skeleton asSkeleton() const;
    /// \brief Number of waiting vertices (the last ones of the graph).
    std::size_t numWaitingVertices() const { return waitingVertices_; }

private:
    struct Build;  ///< the state shared by the construction steps (SkeletonRoadmap.cpp)

    void snapEndsToSkeleton(Build& b);
    void subdivideEdges();
    void contractShortPieces(Build& b);
    void addSkeletonGraph(Build& b);
    void attachSpurs(Build& b);
    void addSidePockets(Build& b);
    void addWaitingVertices(Build& b);
    void addMissedSpurs(Build& b);
    double capacity(const Build& b, double width) const;
    mapf::VertexId addVertex(const Eigen::Vector3d& p, double capacity);
    void addEdge(mapf::VertexId u, mapf::VertexId v, double capacity, std::vector<Eigen::Vector3d> points);

    skeleton::Skeleton refined_;
    std::shared_ptr<mapf::Graph> graphMutable_;
    std::shared_ptr<const mapf::Graph> graph_;
    std::vector<Eigen::Vector3d> positions_;
    std::vector<std::vector<Eigen::Vector3d>> polylines_;  ///< from the graph's edgeSource to edgeTarget
    std::vector<mapf::VertexId> startVertex_;
    std::vector<mapf::VertexId> goalVertex_;
    double spacing_{0.0};
    std::size_t waitingVertices_{0};
};
}  // namespace ompl_cdr
