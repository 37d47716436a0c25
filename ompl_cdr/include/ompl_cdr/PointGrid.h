#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace ompl_cdr
{
/// \brief Ids of points filed by the cube of side cellSize() they lie in, so that the points near a point
/// are found without a look at every point: forNear() visits the cells around it.
class PointGrid
{
public:
    /// \brief A grid of cubes of side \a cellSize metres in \a dimension dimensions (2: of points with z =
    /// 0).
    PointGrid(double cellSize, int dimension);

    double cellSize() const { return cellSize_; }
    /// \brief Files \a id under point \a p.
    void add(const Eigen::Vector3d& p, std::size_t id) { cells_[key(p)].push_back(id); }
    /// \brief Removes \a id, filed under \a p.
    void remove(const Eigen::Vector3d& p, std::size_t id);
    /// \brief Calls \a visit with the id of every point in the cells next to \a p's and its own: every point
    /// within cellSize() of \a p among them.
    template <typename Visit>
    void forNear(const Eigen::Vector3d& p, Visit visit) const
    {
        const int zr = dimension_ == 3 ? 1 : 0;
        for (int dz = -zr; dz <= zr; ++dz)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx)
                {
                    const auto it = cells_.find(key(p + cellSize_ * Eigen::Vector3d(dx, dy, dz)));
                    if (it != cells_.end())
                        for (std::size_t id : it->second)
                            visit(id);
                }
    }

private:
    std::int64_t key(const Eigen::Vector3d& p) const
    {
        // 21 bits per axis: cells 2^21 apart on an axis share a key, which only adds far candidates.
        std::int64_t key = 0;
        for (int a = 0; a < 3; ++a)
            key = (key << 21) |
                  ((static_cast<std::int64_t>(std::floor(p[a] / cellSize_)) + (1 << 20)) & 0x1fffff);
        return key;
    }

    double cellSize_;
    int dimension_;
    std::unordered_map<std::int64_t, std::vector<std::size_t>> cells_;
};
}  // namespace ompl_cdr
