#include "ompl_cdr/skeleton/Workspace.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ompl_cdr::skeleton
{
double Box::signedDistance(const Eigen::Vector3d& p, int dimension) const
{
    double outside = 0.0;
    double inside = -std::numeric_limits<double>::infinity();
    for (int i = 0; i < dimension; ++i)
    {
        const double d = std::max(min[i] - p[i], p[i] - max[i]);
        if (d > 0.0)
            outside += d * d;
        inside = std::max(inside, d);
    }
    return outside > 0.0 ? std::sqrt(outside) : inside;
}

bool Polygon::contains(const Eigen::Vector2d& p) const
{
    bool inside = false;
    const auto& v = vertices;
    for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++)
    {
        if ((v[i].y() > p.y()) != (v[j].y() > p.y()) &&
            p.x() < (v[j].x() - v[i].x()) * (p.y() - v[i].y()) / (v[j].y() - v[i].y()) + v[i].x())
            inside = !inside;
    }
    return inside;
}

double Polygon::distance(const Eigen::Vector2d& p) const
{
    if (contains(p))
        return 0.0;
    double best = std::numeric_limits<double>::infinity();
    const auto& v = vertices;
    for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++)
    {
        const Eigen::Vector2d ab = v[i] - v[j];
        const double len2 = ab.squaredNorm();
        const double t = len2 > 0.0 ? std::clamp((p - v[j]).dot(ab) / len2, 0.0, 1.0) : 0.0;
        best = std::min(best, (v[j] + t * ab - p).norm());
    }
    return best;
}

double Workspace::clearance(const Eigen::Vector3d& p) const
{
    // Distance to the boundary from inside the bounds.
    double best = std::numeric_limits<double>::infinity();
    for (int i = 0; i < dimension; ++i)
        best = std::min({best, p[i] - bounds.min[i], bounds.max[i] - p[i]});
    if (best <= 0.0)
        return 0.0;
    for (const Box& box : boxes)
        best = std::min(best, box.signedDistance(p, dimension));
    if (dimension == 2)
    {
        const Eigen::Vector2d q = p.head<2>();
        for (const Polygon& poly : polygons)
            best = std::min(best, poly.distance(q));
    }
    return std::max(best, 0.0);
}

bool Workspace::isFree(const Eigen::Vector3d& p) const
{
    return clearance(p) > 0.0;
}

bool Workspace::segmentFree(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double minClearance) const
{
    Eigen::Vector3d direction = b - a;
    if (dimension == 2)
        direction.z() = 0.0;
    const double length = direction.norm();
    if (length > 0.0)
        direction /= length;
    // The ball of radius clearance(p) around p is free, so stepping by it cannot jump over an obstacle.
    const double minStep = std::max(minClearance, 1e-9 * std::max(1.0, length));
    for (double t = 0.0;;)
    {
        const double c = clearance(a + t * direction);
        if (c <= minClearance)
            return false;
        if (t >= length)
            return true;
        t = std::min(length, t + std::max(c - minClearance, minStep));
    }
}
}  // namespace ompl_cdr::skeleton
