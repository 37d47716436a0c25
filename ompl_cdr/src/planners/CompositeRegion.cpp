#include "ompl_cdr/planners/CompositeRegion.h"

#include <algorithm>
#include <stdexcept>

namespace ompl_cdr
{
namespace
{
double polylineLength(const std::vector<Eigen::Vector3d>& polyline)
{
    double length = 0.0;
    for (std::size_t i = 1; i < polyline.size(); ++i)
        length += (polyline[i] - polyline[i - 1]).norm();
    return length;
}
}  // namespace

CompositeRegion::CompositeRegion(const std::vector<std::vector<Eigen::Vector3d>>& polylines,
                                 const std::vector<double>& radii, double regionFactor, double spacing)
    : radii_(radii)
{
    if (polylines.empty() || polylines.size() != radii.size())
        throw std::invalid_argument("CompositeRegion: need one polyline and one radius per robot");
    double longest = 0.0;
    for (const auto& polyline : polylines)
        longest = std::max(longest, polylineLength(polyline));
    const std::size_t steps = Region::stepsFor(longest, spacing);
    regions_.reserve(polylines.size());
    for (std::size_t i = 0; i < polylines.size(); ++i)
        regions_.emplace_back(polylines[i], steps, regionFactor * radii[i]);
}

bool CompositeRegion::containsAll(const std::vector<Eigen::Vector3d>& positions) const
{
    for (std::size_t i = 0; i < regions_.size(); ++i)
        if (!contains(i, positions[i]))
            return false;
    return true;
}

void CompositeRegion::advance()
{
    for (Region& r : regions_)
        r.advance();
}

std::size_t CompositeRegion::advancePast(const std::vector<Eigen::Vector3d>& positions)
{
    std::size_t moved = 0;
    while (!atEnd() && containsAll(positions))
    {
        advance();
        ++moved;
    }
    return moved;
}

Eigen::Vector3d CompositeRegion::sample(std::size_t robot, ompl::RNG& rng, int dimension) const
{
    const double reach = std::max(0.0, regions_[robot].radius() - radii_[robot]);
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();
    do
    {
        for (int i = 0; i < dimension; ++i)
            offset[i] = rng.uniformReal(-1.0, 1.0);
    } while (offset.squaredNorm() > 1.0);
    return regions_[robot].center() + reach * offset;
}
}  // namespace ompl_cdr
