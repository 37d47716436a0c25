#include "ompl_cdr/PointGrid.h"

#include <algorithm>

namespace ompl_cdr
{
PointGrid::PointGrid(double cellSize, int dimension) : cellSize_(cellSize), dimension_(dimension) {}

void PointGrid::remove(const Eigen::Vector3d& p, std::size_t id)
{
    // find, not operator[]: an id never filed must not leave an empty cell behind.
    const auto it = cells_.find(key(p));
    if (it == cells_.end())
        return;
    auto& cell = it->second;
    cell.erase(std::remove(cell.begin(), cell.end(), id), cell.end());
    if (cell.empty())
        cells_.erase(it);
}
}  // namespace ompl_cdr
