#pragma once

// Straight axis-aligned corridors of a workspace: a box [from, to] along one axis whose side faces (two in
// 2D, four in 3D) lie on obstacle boxes or the workspace bounds over their whole extent. A disc or ball
// whose centre is between the corridor's end planes is then confined to the corridor's cross-section
// shrunk by its radius; whether the corridor is single-file and a cut is decided by the caller.

#include <chrono>
#include <vector>

#include "FreeSpaceCells.h"
#include "ompl_cdr/skeleton/Workspace.h"

namespace ompl_cdr::detail
{
struct Corridor
{
    int axis{0};  ///< the direction of travel
    CellBox box;  ///< the corridor's extent: along axis [from, to], across it the walls' faces
    double length() const { return box.hi[axis] - box.lo[axis]; }
};

/// \brief The maximal corridors of \a workspace whose every cross-section width is below \a maxWidth, at most
/// \a maxCount (longest first). Stops at \a deadline (then returns those found so far).
std::vector<Corridor> findCorridors(const skeleton::Workspace& workspace, int dimension, double maxWidth,
                                    std::size_t maxCount, std::chrono::steady_clock::time_point deadline);
}  // namespace ompl_cdr::detail
