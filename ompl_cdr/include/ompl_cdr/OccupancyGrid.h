#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "ompl_cdr/skeleton/Workspace.h"

namespace ompl_cdr
{
/// \brief A 2D grid of blocked and free square cells placed in the plane, as maps and images store them:
/// cell (column c, row r), row 0 at the top. With H rows, cell size s and origin o (the lower-left
/// corner of the grid), cell (c, r) covers [o.x + c·s, o.x + (c + 1)·s] × [o.y + (H − r − 1)·s, o.y + (H −
/// r)·s].
class OccupancyGrid
{
public:
    OccupancyGrid() = default;
    /// \brief A grid of free cells. Throws std::invalid_argument for a non-positive size or cell size.
    OccupancyGrid(int width, int height, double cellSize,
                  const Eigen::Vector2d& origin = Eigen::Vector2d::Zero());

    int width() const { return width_; }
    int height() const { return height_; }
    double cellSize() const { return cellSize_; }
    const Eigen::Vector2d& origin() const { return origin_; }

    bool blocked(int column, int row) const { return blocked_[index(column, row)] != 0; }
    void setBlocked(int column, int row, bool blocked = true) { blocked_[index(column, row)] = blocked; }
    std::size_t numBlocked() const;

    /// \brief The centre of cell (column, row) in the plane.
    Eigen::Vector2d cellCentre(int column, int row) const;
    /// \brief The rectangle the grid covers (the workspace bounds of an imported map).
    skeleton::Box bounds() const;

    /// \brief The blocked cells as few axis-aligned boxes whose union is exactly the blocked cells.
    ///
    /// Greedy maximal rectangles: in row-major order, each blocked cell not yet covered starts a box
    /// grown right then down (or down then right, whichever covers more uncovered cells) over blocked
    /// cells, covered ones included; so boxes may overlap, which neither the collision checker nor the
    /// medial axis (it takes the union) minds, and large blocks become one box.
    std::vector<skeleton::Box> mergedBoxes() const;

    /// \brief The 2D workspace of the grid: bounds() with mergedBoxes() as obstacles.
    skeleton::Workspace workspace() const;

private:
    std::size_t index(int column, int row) const
    {
        return static_cast<std::size_t>(row) * static_cast<std::size_t>(width_) +
               static_cast<std::size_t>(column);
    }
    skeleton::Box cellsBox(int column0, int row0, int column1, int row1) const;

    int width_{0};
    int height_{0};
    double cellSize_{1.0};
    Eigen::Vector2d origin_{Eigen::Vector2d::Zero()};
    std::vector<std::uint8_t> blocked_;
};
}  // namespace ompl_cdr
