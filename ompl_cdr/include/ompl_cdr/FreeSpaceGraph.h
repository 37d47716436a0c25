#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "ompl_cdr/CollisionChecker.h"
#include "ompl_cdr/PointGrid.h"

namespace ompl_cdr
{
/// \brief The places one sphere-like robot may be, as a graph for its searches in space and time.
///
/// The vertices are the obstacle-free points of a regular lattice over the robot's position bounds plus
/// guide points (e.g. the workspace skeleton's roadmap, which follows corridors too narrow for the
/// lattice) not within half a spacing of another vertex; each vertex is joined to every vertex within
/// linkRadius(). An edge is checked (the checker's exact swept test) only when a search first asks
/// free(): a search touches a small part of the graph. Vertices added later (a query's start and goal)
/// can be removed again, so one graph serves every robot of the same size.
class FreeSpaceGraph
{
public:
    struct Edge
    {
        std::size_t to{0};
        double length{0.0};  ///< metres
        std::size_t id{0};   ///< shared by both directions
    };

    /// \brief The graph of robot \a robot of \a checker within \a bounds (positions; 2D: z = 0) of
    /// dimension \a dimension: a lattice of \a spacing metres through \a anchor (coarser if it would
    /// have more than \a maxLattice points) and the valid points of \a guides. Gives up when \a stop
    /// returns true (then complete() is false).
    FreeSpaceGraph(CollisionCheckerPtr checker, std::size_t robot, const Eigen::AlignedBox3d& bounds,
                   int dimension, double spacing, const Eigen::Vector3d& anchor,
                   const std::vector<Eigen::Vector3d>& guides, std::size_t maxLattice,
                   const std::function<bool()>& stop);

    /// \brief True if the graph was finished (not stopped).
    bool complete() const { return complete_; }
    std::size_t size() const { return positions_.size(); }
    const Eigen::Vector3d& position(std::size_t v) const { return positions_[v]; }
    /// \brief The edges of \a v, not all of them checked yet.
    const std::vector<Edge>& edges(std::size_t v) const { return edges_[v]; }
    /// \brief True if the robot moves along \a e free of the obstacles (checked once, then remembered).
    bool free(const Edge& e) const;
    double spacing() const { return spacing_; }
    double linkRadius() const { return linkRadius_; }

    /// \brief Adds \a p (if valid) joined to its neighbours within linkRadius(); its id, or nothing.
    std::optional<std::size_t> addVertex(const Eigen::Vector3d& p);
    /// \brief Adds the valid points of \a points that are not within \a minDistance (at most
    /// linkRadius()) of a vertex, in their order; how many were added. Extra vertices for one kind of
    /// search (e.g. places by the walls where a robot can let another pass), kept by truncate(). Stops
    /// early once \a stop returns true.
    std::size_t addPoints(const std::vector<Eigen::Vector3d>& points, double minDistance,
                          const std::function<bool()>& stop = {});
    /// \brief Removes the vertices from id \a count on, and their edges.
    void truncate(std::size_t count);

    /// \brief Metres from every vertex to \a goal along free edges (checked on the way), exact up to
    /// \a horizon metres; the vertices not settled by then get the first distance beyond it (a lower
    /// bound, so the result is an admissible heuristic everywhere), infinity those that cannot be reached.
    std::vector<double> distancesTo(std::size_t goal, double horizon) const;

private:
    void link(std::size_t v);

    CollisionCheckerPtr checker_;
    std::size_t robot_{0};
    int dimension_{2};
    double spacing_{1.0};
    double linkRadius_{1.0};
    bool complete_{false};
    std::vector<Eigen::Vector3d> positions_;
    std::vector<std::vector<Edge>> edges_;
    /// Per edge id: 0 not checked, 1 free, 2 blocked.
    mutable std::vector<std::int8_t> status_;
    /// The vertices by cubes of side linkRadius_ (the candidates of link()).
    PointGrid cells_;
};
}  // namespace ompl_cdr
