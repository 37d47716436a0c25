#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "ompl_cdr/skeleton/Skeleton.h"

namespace ompl_cdr::skeleton
{
/// \brief Parameters of QuerySkeleton.
struct QuerySkeletonOptions
{
    /// Edges narrower than this are not used (e.g. the robot's diameter); 0 uses all.
    double minWidth{0.0};
    /// true: the start (goal) vertex is the nearest skeleton point, its edge split there when that point
    /// is not already at a vertex. false: the nearest existing vertex (as in the DR-RRT paper).
    bool splitEdges{true};
    /// A nearest point within this arc length of an edge's end uses the vertex there instead of splitting.
    double snapDistance{1e-3};
};

/// \brief The query skeleton of DR-RRT: the directed, pruned subgraph of a skeleton holding exactly
/// the edges that lie on some simple path from the start vertex to the goal vertex, each directed
/// away from the start.
///
/// Those edges are the blocks (biconnected components) on the block-cut-tree path from start to goal.
/// Inside each block the edges get a bipolar orientation from the block's entry to its exit (acyclic,
/// every edge on a directed entry-to-exit path): by the electrical potential of the block with entry
/// at 0 and exit at 1 (conductance 1 / length), ties broken by an st-numbering. So a ring from one side
/// to the other keeps both ways round, and dead-end branches are left out. Deterministic.
class QuerySkeleton
{
public:
    /// \brief The query skeleton from the skeleton point nearest to \a start to the one nearest to
    /// \a goal (see QuerySkeletonOptions). \a visible, if set, restricts those points to ones visible
    /// from the position (e.g. a Workspace::segmentFree wrapper). Throws std::invalid_argument if the
    /// skeleton has no usable point for start or goal.
    QuerySkeleton(const Skeleton& skeleton, const Eigen::Vector3d& start, const Eigen::Vector3d& goal,
                  const QuerySkeletonOptions& options = {}, const Skeleton::VisibilityFn& visible = {});
    /// \brief The query skeleton between two existing vertices of \a skeleton.
    QuerySkeleton(const Skeleton& skeleton, std::size_t startVertex, std::size_t goalVertex,
                  double minWidth = 0.0);

    /// \brief The skeleton all indices refer to: a copy of the input in which edges may have been split
    /// at the start and goal (input vertex and edge indices stay valid; new ones are appended).
    const Skeleton& skeleton() const { return skeleton_; }
    std::size_t startVertex() const { return start_; }
    std::size_t goalVertex() const { return goal_; }
    /// \brief True if the goal vertex can be reached from the start vertex (over wide enough edges).
    bool solvable() const { return solvable_; }

    /// \brief The vertices of the query skeleton in topological order: start first, goal last. Empty
    /// when not solvable; just the start when start and goal coincide.
    const std::vector<std::size_t>& vertices() const { return vertices_; }
    bool contains(std::size_t v) const { return v < member_.size() && member_[v]; }
    /// \brief The directed edges leaving \a v (empty for the goal and for vertices not in it).
    const std::vector<DirectedEdge>& outEdges(std::size_t v) const { return out_[v]; }
    /// \brief The directed edges entering \a v.
    const std::vector<DirectedEdge>& inEdges(std::size_t v) const { return in_[v]; }
    /// \brief All directed edges, grouped by block from start to goal.
    const std::vector<DirectedEdge>& edges() const { return edges_; }
    std::size_t numEdges() const { return edges_.size(); }
    /// \brief The edge of the input skeleton that edge \a e of skeleton() is (part of).
    std::size_t originalEdge(std::size_t e) const { return originalEdge_[e]; }

private:
    std::size_t locate(const Eigen::Vector3d& p, const QuerySkeletonOptions& options,
                       const Skeleton::VisibilityFn& visible);
    void build(double minWidth);

    Skeleton skeleton_;
    std::vector<std::size_t> originalEdge_;
    std::size_t start_{0};
    std::size_t goal_{0};
    bool solvable_{false};
    std::vector<std::size_t> vertices_;
    std::vector<bool> member_;
    std::vector<std::vector<DirectedEdge>> out_;
    std::vector<std::vector<DirectedEdge>> in_;
    std::vector<DirectedEdge> edges_;
};
}  // namespace ompl_cdr::skeleton
