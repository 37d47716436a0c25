#include "ompl_cdr/PointGrid.h"

#include <algorithm>

namespace ompl_cdr
{
PointGrid::PointGrid(double cellSize, int dimension) : cellSize_(cellSize), dimension_(dimension) {}

void PointGrid::remove(const Eigen::Vector3d& p, std::size_t id)
{
    auto& cell = cells_[key(p)];
    cell.erase(std::remove(cell.begin(), cell.end(), id), cell.end());
}
}  // namespace ompl_cdr
