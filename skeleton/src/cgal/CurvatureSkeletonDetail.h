#pragma once

// Helpers shared by the two translation units of the 3D curvature skeleton. Kept free of CGAL so
// that only CurvatureSkeleton3D.cpp pays CGAL's compile time.

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "ompl_cdr/skeleton/Workspace.h"

namespace ompl_cdr::skeleton::detail
{
/// \brief The obstacle boxes clipped to the bounds, without those left with no volume; \a originalIndex
/// (if given) receives each kept box's index in workspace.boxes.
std::vector<Box> clippedObstacles(const Workspace& workspace,
                                  std::vector<std::size_t>* originalIndex = nullptr);

/// \brief Distance to the nearest obstacle or boundary, negative (minus the depth) inside an obstacle or
/// outside the bounds, so that it can be climbed out of. Boxes only (3D workspaces have no polygons).
double signedClearance(const Workspace& workspace, const Eigen::Vector3d& p);

/// \brief How far the ray from \a origin along the unit vector \a direction runs through free space before
/// it enters an obstacle or leaves the bounds (obstacles the origin lies on and the ray leaves are ignored).
double freeRayLength(const Workspace& workspace, const Eigen::Vector3d& origin,
                     const Eigen::Vector3d& direction);

/// \brief Indices (into \a obstacles) of the boxes whose cluster of face-touching boxes touches no face
/// of the bounds: each such cluster floats in free space and makes an inner void.
std::vector<std::size_t> floatingObstacles(const Workspace& workspace, const std::vector<Box>& obstacles);
}  // namespace ompl_cdr::skeleton::detail
