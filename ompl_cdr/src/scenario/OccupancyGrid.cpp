#include "ompl_cdr/OccupancyGrid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ompl_cdr
{
OccupancyGrid::OccupancyGrid(int width, int height, double cellSize, const Eigen::Vector2d& origin)
    : width_(width), height_(height), cellSize_(cellSize), origin_(origin)
{
    if (width <= 0 || height <= 0)
        throw std::invalid_argument("OccupancyGrid: width and height must be positive");
    if (!(cellSize > 0.0) || !std::isfinite(cellSize))
        throw std::invalid_argument("OccupancyGrid: the cell size must be a positive number of metres");
    if (!origin.allFinite())
        throw std::invalid_argument("OccupancyGrid: the origin must be finite");
    blocked_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0);
}

std::size_t OccupancyGrid::numBlocked() const
{
    return static_cast<std::size_t>(std::count(blocked_.begin(), blocked_.end(), 1));
}

Eigen::Vector2d OccupancyGrid::cellCentre(int column, int row) const
{
    return origin_ + cellSize_ * Eigen::Vector2d(column + 0.5, height_ - row - 0.5);
}

skeleton::Box OccupancyGrid::cellsBox(int column0, int row0, int column1, int row1) const
{
    // Columns [column0, column1), rows [row0, row1); rows count downwards from the top.
    skeleton::Box b;
    b.min =
        Eigen::Vector3d(origin_.x() + column0 * cellSize_, origin_.y() + (height_ - row1) * cellSize_, 0.0);
    b.max =
        Eigen::Vector3d(origin_.x() + column1 * cellSize_, origin_.y() + (height_ - row0) * cellSize_, 0.0);
    return b;
}

skeleton::Box OccupancyGrid::bounds() const
{
    return cellsBox(0, 0, width_, height_);
}

std::vector<skeleton::Box> OccupancyGrid::mergedBoxes() const
{
    std::vector<std::uint8_t> covered(blocked_.size(), 0);
    auto blockedRun = [&](int c0, int c1, int r)  // all of columns [c0, c1) blocked in row r
    {
        for (int c = c0; c < c1; ++c)
            if (!blocked(c, r))
                return false;
        return true;
    };
    auto blockedColumn = [&](int r0, int r1, int c)  // all of rows [r0, r1) blocked in column c
    {
        for (int r = r0; r < r1; ++r)
            if (!blocked(c, r))
                return false;
        return true;
    };
    auto uncoveredIn = [&](int c0, int r0, int c1, int r1)
    {
        std::size_t n = 0;
        for (int r = r0; r < r1; ++r)
            for (int c = c0; c < c1; ++c)
                n += covered[index(c, r)] == 0;
        return n;
    };

    std::vector<skeleton::Box> boxes;
    for (int r = 0; r < height_; ++r)
        for (int c = 0; c < width_; ++c)
        {
            if (!blocked(c, r) || covered[index(c, r)])
                continue;
            // Right, then down.
            int wideC1 = c + 1;
            while (wideC1 < width_ && blocked(wideC1, r))
                ++wideC1;
            int wideR1 = r + 1;
            while (wideR1 < height_ && blockedRun(c, wideC1, wideR1))
                ++wideR1;
            // Down, then right.
            int tallR1 = r + 1;
            while (tallR1 < height_ && blocked(c, tallR1))
                ++tallR1;
            int tallC1 = c + 1;
            while (tallC1 < width_ && blockedColumn(r, tallR1, tallC1))
                ++tallC1;
            int c1 = wideC1, r1 = wideR1;
            if (uncoveredIn(c, r, tallC1, tallR1) > uncoveredIn(c, r, wideC1, wideR1))
                c1 = tallC1, r1 = tallR1;
            for (int rr = r; rr < r1; ++rr)
                for (int cc = c; cc < c1; ++cc)
                    covered[index(cc, rr)] = 1;
            boxes.push_back(cellsBox(c, r, c1, r1));
        }
    return boxes;
}

skeleton::Workspace OccupancyGrid::workspace() const
{
    skeleton::Workspace ws;
    ws.dimension = 2;
    ws.bounds = bounds();
    ws.boxes = mergedBoxes();
    return ws;
}
}  // namespace ompl_cdr
