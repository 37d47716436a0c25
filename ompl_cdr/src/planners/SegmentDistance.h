#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <limits>
#include <vector>

namespace ompl_cdr
{
/// \brief How far a robot of bounding radius \a boundingRadius travels from pose \a a to \a b: its centre's
/// distance plus the arc its bounding sphere's surface sweeps in the rotation.
inline double poseTravel(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double boundingRadius)
{
    return (a.translation() - b.translation()).norm() +
           Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle() * boundingRadius;
}

/// \brief Distance from \a p to the segment [a, b].
inline double pointSegmentDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                   const Eigen::Vector3d& b)
{
    const Eigen::Vector3d d = b - a;
    const double dd = d.squaredNorm();
    const double t = dd > 0.0 ? std::clamp((p - a).dot(d) / dd, 0.0, 1.0) : 0.0;
    return (a + t * d - p).norm();
}

/// \brief Distance between the segments [a, b] and [c, d]: the interior closest points when both lie
/// inside, else the nearest endpoint-to-segment distance (exact, parallel segments included).
inline double segmentDistance(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                              const Eigen::Vector3d& d)
{
    const Eigen::Vector3d u = b - a, v = d - c, w = a - c;
    const double uu = u.dot(u), uv = u.dot(v), vv = v.dot(v), uw = u.dot(w), vw = v.dot(w);
    const double den = uu * vv - uv * uv;
    double best = std::min({pointSegmentDistance(a, c, d), pointSegmentDistance(b, c, d),
                            pointSegmentDistance(c, a, b), pointSegmentDistance(d, a, b)});
    if (den > 1e-12 * uu * vv)
    {
        const double s = (uv * vw - vv * uw) / den, t = (uu * vw - uv * uw) / den;
        if (s > 0.0 && s < 1.0 && t > 0.0 && t < 1.0)
            best = std::min(best, (a + s * u - c - t * v).norm());
    }
    return best;
}

/// \brief Distance between two polylines (a single point is a polyline of one point).
inline double polylineDistance(const std::vector<Eigen::Vector3d>& p, const std::vector<Eigen::Vector3d>& q)
{
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < std::max<std::size_t>(1, p.size() - 1); ++i)
        for (std::size_t j = 0; j < std::max<std::size_t>(1, q.size() - 1); ++j)
            best = std::min(best, segmentDistance(p[i], p[std::min(i + 1, p.size() - 1)], q[j],
                                                  q[std::min(j + 1, q.size() - 1)]));
    return best;
}
}  // namespace ompl_cdr
