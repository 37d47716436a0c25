#pragma once

#include <cstddef>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "ompl_cdr/mapf/Graph.h"

namespace ompl_cdr::mapf
{
/// \brief The largest map GridMap::readMovingAi() reads, checked on the header before any row is read.
struct GridLimits
{
    int maxSide{100000};                                            ///< cells per side
    std::size_t maxCells{std::numeric_limits<std::size_t>::max()};  ///< width x height
};

/// \brief A MovingAI benchmark map: a grid of passable ('.', 'G', 'S') and blocked cells, seen as a
/// 4-connected graph with unit capacities and lengths (standard MAPF). x is the column, y the row.
class GridMap
{
public:
    /// \brief Reads a .map file ("type octile", "height H", "width W", "map", then H rows of W chars).
    /// Throws ParseError naming the file, line and field, also for a map larger than \a limits.
    static GridMap readMovingAi(const std::string& path, const GridLimits& limits = GridLimits{});
    /// \brief A map from rows of characters (all rows the same length).
    static GridMap fromRows(const std::vector<std::string>& rows);

    int width() const { return width_; }
    int height() const { return height_; }
    bool passable(int x, int y) const;
    std::size_t numPassable() const { return cells_.size(); }
    /// \brief The graph vertex of cell (x, y), or kNoVertex when blocked or outside. Vertices are the
    /// passable cells in row-major order.
    VertexId vertexAt(int x, int y) const;
    /// \brief The cell (x, y) of a vertex.
    std::pair<int, int> cellOf(VertexId v) const { return cells_[v]; }
    /// \brief The 4-connected grid graph (edges right and down from each cell, in row-major order).
    std::shared_ptr<Graph> toGraph() const;

private:
    int width_{0};
    int height_{0};
    std::vector<VertexId> vertexOfCell_;
    std::vector<std::pair<int, int>> cells_;
};
}  // namespace ompl_cdr::mapf
