#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "ompl_cdr/CollisionChecker.h"
#include "ompl_cdr/Plan.h"

namespace ompl_cdr
{
/// \brief The robots of a timed plan but one, as moving obstacles of that one: each linear between its
/// waypoints and resting at its last one afterwards. A space-time grid (time buckets x workspace cells,
/// each listing the robots whose inflated sweep in that bucket meets the cell) picks the few robots a
/// motion can meet; those are checked exactly (closest approach of two linear motions between
/// consecutive event times).
class TimedObstacles
{
public:
    /// \brief The robots of \a plan other than \a robot, checked with \a checker's radii, in time buckets
    /// of \a bucketSeconds.
    TimedObstacles(const CollisionChecker& checker, const Plan& plan, std::size_t robot,
                   double bucketSeconds);

    std::size_t robot() const { return robot_; }

    /// \brief True if the robot moving linearly from \a p0 at \a t0 to \a p1 at \a t1 >= t0 (equal
    /// positions: waiting) touches none of the others.
    bool moveFree(const Eigen::Vector3d& p0, double t0, const Eigen::Vector3d& p1, double t1) const;
    /// \brief True if the robot can stay at \a p from \a t on for good.
    bool restFree(const Eigen::Vector3d& p, double t) const { return moveFree(p, t, p, std::max(t, end_)); }

private:
    struct Track
    {
        std::size_t robot{0};
        std::vector<double> times;
        std::vector<Eigen::Vector3d> points;
        /// Position at \a t, where \a k is the index of the first time after \a t.
        Eigen::Vector3d at(std::size_t k, double t) const;
    };

    bool trackFree(const Track& track, const Eigen::Vector3d& p0, double t0, const Eigen::Vector3d& p1,
                   double t1) const;
    std::size_t bucketOf(double t) const;
    /// Cell coordinate of \a x on axis \a a (clamped to the grid).
    int cellOf(double x, int a) const;
    void index(std::size_t trackIndex, double reach);

    const CollisionChecker& checker_;
    std::size_t robot_;
    std::vector<Track> tracks_;
    double end_{0.0};  ///< every robot rests from then on

    double bucketSeconds_{1.0};
    std::size_t buckets_{1};  ///< the last one reaches to infinity
    Eigen::Vector3d origin_{Eigen::Vector3d::Zero()};
    double cellSize_{1.0};
    int dims_[3]{1, 1, 1};
    std::vector<std::vector<std::uint32_t>> cells_;  ///< per bucket and cell: indices into tracks_
    mutable std::vector<std::uint32_t> stamp_;       ///< per track: the query that last took it
    mutable std::uint32_t query_{0};
};
}  // namespace ompl_cdr
