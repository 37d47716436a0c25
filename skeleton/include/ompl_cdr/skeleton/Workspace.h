#pragma once

#include <Eigen/Core>
#include <vector>

namespace ompl_cdr::skeleton
{
/// \brief An axis-aligned box. In 2D only x and y are used (z of min/max is ignored).
struct Box
{
    Eigen::Vector3d min{Eigen::Vector3d::Zero()};
    Eigen::Vector3d max{Eigen::Vector3d::Zero()};

    /// \brief Signed distance from \a p to the box over its first \a dimension axes: negative inside
    /// (minus the depth), positive outside.
    double signedDistance(const Eigen::Vector3d& p, int dimension) const;
};

/// \brief A simple 2D polygon; vertices in order (either orientation), not closed (last != first).
struct Polygon
{
    std::vector<Eigen::Vector2d> vertices;

    /// \brief True if \a p lies inside (even-odd rule).
    bool contains(const Eigen::Vector2d& p) const;
    /// \brief Distance from \a p to the polygon: 0 inside, else to the nearest boundary point.
    double distance(const Eigen::Vector2d& p) const;
};

/// \brief Plain workspace geometry: bounds and obstacles. Free space = inside bounds, outside obstacles.
struct Workspace
{
    int dimension{2};               ///< 2 or 3
    Box bounds;                     ///< the workspace box (2D: z ignored)
    std::vector<Box> boxes;         ///< box obstacles (2D or 3D)
    std::vector<Polygon> polygons;  ///< polygon obstacles (2D only)

    /// \brief Distance from \a p to the nearest obstacle or workspace boundary (0 inside an obstacle
    /// or outside the bounds). In 2D the z coordinate of \a p is ignored.
    double clearance(const Eigen::Vector3d& p) const;

    /// \brief True if \a p lies inside the bounds and outside every obstacle.
    bool isFree(const Eigen::Vector3d& p) const;

    /// \brief True if every point of the straight segment from \a a to \a b has clearance above
    /// \a minClearance (sphere tracing with clearance(): exact up to \a minClearance, no fixed step).
    bool segmentFree(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double minClearance = 1e-9) const;
};
}  // namespace ompl_cdr::skeleton
