#include "ompl_cdr/planners/Region.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ompl_cdr
{
namespace
{
/// The point at arc length s along a polyline whose cumulative arc lengths are given.
Eigen::Vector3d pointAtArcLength(const std::vector<Eigen::Vector3d>& polyline,
                                 const std::vector<double>& cumulative, double s)
{
    const auto it = std::lower_bound(cumulative.begin(), cumulative.end(), s);
    if (it == cumulative.begin())
        return polyline.front();
    if (it == cumulative.end())
        return polyline.back();
    const std::size_t i = static_cast<std::size_t>(it - cumulative.begin());
    const double piece = cumulative[i] - cumulative[i - 1];
    const double t = piece > 0.0 ? (s - cumulative[i - 1]) / piece : 0.0;
    return polyline[i - 1] + t * (polyline[i] - polyline[i - 1]);
}
}  // namespace

Region::Region(const std::vector<Eigen::Vector3d>& polyline, std::size_t steps, double radius)
    : radius_(radius)
{
    if (polyline.empty())
        throw std::invalid_argument("Region: empty polyline");
    std::vector<double> cumulative(polyline.size(), 0.0);
    for (std::size_t i = 1; i < polyline.size(); ++i)
        cumulative[i] = cumulative[i - 1] + (polyline[i] - polyline[i - 1]).norm();
    const double length = cumulative.back();
    intermediates_.reserve(steps + 1);
    for (std::size_t k = 0; k <= steps; ++k)
        intermediates_.push_back(steps == 0 ? polyline.back()
                                            : pointAtArcLength(polyline, cumulative, length * k / steps));
}

std::size_t Region::stepsFor(double length, double spacing)
{
    if (spacing <= 0.0)
        throw std::invalid_argument("Region: intermediate spacing must be positive");
    return static_cast<std::size_t>(std::max(1.0, std::ceil(length / spacing)));
}

void Region::advance()
{
    if (atEnd())
        return;
    ++index_;
    failuresHere_ = 0;
}

bool Region::contains(const Eigen::Vector3d& p, double robotRadius) const
{
    const double reach = radius_ - robotRadius;
    return reach >= 0.0 && (p - center()).squaredNorm() <= reach * reach;
}

Eigen::Vector3d Region::sample(ompl::RNG& rng, int dimension) const
{
    // Rejection from the enclosing cube: no allocation, acceptance pi/4 (2D) or pi/6 (3D).
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();
    do
    {
        for (int i = 0; i < dimension; ++i)
            offset[i] = rng.uniformReal(-1.0, 1.0);
    } while (offset.squaredNorm() > 1.0);
    return center() + radius_ * offset;
}
}  // namespace ompl_cdr
