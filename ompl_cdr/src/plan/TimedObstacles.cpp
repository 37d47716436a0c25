#include "TimedObstacles.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace ompl_cdr
{
namespace
{
/// Cells per time bucket at most (the cells grow beyond).
constexpr double kMaxCells = 4096.0;
}  // namespace

Eigen::Vector3d TimedObstacles::Track::at(std::size_t k, double t) const
{
    if (k == 0)
        return points.front();
    if (k >= times.size())
        return points.back();
    const double span = times[k] - times[k - 1];
    return span > 0.0 ? points[k - 1] + (points[k] - points[k - 1]) * ((t - times[k - 1]) / span) : points[k];
}

TimedObstacles::TimedObstacles(const CollisionChecker& checker, const Plan& plan, std::size_t robot,
                               double bucketSeconds)
    : checker_(checker), robot_(robot), bucketSeconds_(std::max(bucketSeconds, 1e-3))
{
    Eigen::AlignedBox3d extent;
    double reach = 0.0, speed = 0.0;
    for (std::size_t j = 0; j < plan.robots.size(); ++j)
    {
        if (j == robot || plan.robots[j].waypoints.empty())
            continue;
        Track track;
        track.robot = j;
        for (const Waypoint& w : plan.robots[j].waypoints)
        {
            if (!track.times.empty() && w.time > track.times.back())
                speed = std::max(
                    speed, (w.pose.position - track.points.back()).norm() / (w.time - track.times.back()));
            track.times.push_back(w.time);
            track.points.push_back(w.pose.position);
            extent.extend(w.pose.position);
        }
        end_ = std::max(end_, track.times.back());
        reach = std::max(reach, checker.boundingRadius(robot) + checker.boundingRadius(j));
        tracks_.push_back(std::move(track));
    }
    end_ += 1.0;
    stamp_.assign(tracks_.size(), 0);
    if (tracks_.empty())
        return;
    // Cells about as large as a robot's sweep in one bucket, so each sweep meets a few.
    const int axes = plan.dimension;
    extent.min().array() -= reach;
    extent.max().array() += reach;
    const Eigen::Vector3d size = extent.sizes();
    cellSize_ = std::max({2.0 * reach, speed * bucketSeconds_, 1e-3});
    double cells = 1.0;
    for (int a = 0; a < axes; ++a)
        cells *= std::ceil(size[a] / cellSize_);
    if (cells > kMaxCells)
        cellSize_ *= std::pow(cells / kMaxCells, 1.0 / axes) * (1.0 + 1e-6);
    origin_ = extent.min();
    for (int a = 0; a < axes; ++a)
        dims_[a] = std::max(1, static_cast<int>(std::ceil(size[a] / cellSize_)));
    buckets_ = static_cast<std::size_t>(std::ceil(end_ / bucketSeconds_)) + 1;
    cells_.assign(buckets_ * static_cast<std::size_t>(dims_[0] * dims_[1] * dims_[2]), {});
    for (std::size_t k = 0; k < tracks_.size(); ++k)
        index(k, checker.boundingRadius(robot) + checker.boundingRadius(tracks_[k].robot));
}

std::size_t TimedObstacles::bucketOf(double t) const
{
    return std::min(buckets_ - 1, static_cast<std::size_t>(std::max(0.0, t / bucketSeconds_)));
}

int TimedObstacles::cellOf(double x, int a) const
{
    return std::clamp(static_cast<int>(std::floor((x - origin_[a]) / cellSize_)), 0, dims_[a] - 1);
}

void TimedObstacles::index(std::size_t trackIndex, double reach)
{
    const Track& track = tracks_[trackIndex];
    const std::size_t perBucket = static_cast<std::size_t>(dims_[0] * dims_[1] * dims_[2]);
    std::size_t k = 0;  // first waypoint after the bucket's start
    for (std::size_t b = 0; b < buckets_; ++b)
    {
        const double from = b * bucketSeconds_;
        const double to = b + 1 == buckets_ ? std::max(end_, from) : from + bucketSeconds_;
        while (k < track.times.size() && track.times[k] <= from)
            ++k;
        Eigen::AlignedBox3d box(track.at(k, from));
        std::size_t m = k;
        for (; m < track.times.size() && track.times[m] < to; ++m)
            box.extend(track.points[m]);
        box.extend(track.at(m, to));
        int lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
        for (int a = 0; a < 3; ++a)
            if (dims_[a] > 1)
                lo[a] = cellOf(box.min()[a] - reach, a), hi[a] = cellOf(box.max()[a] + reach, a);
        for (int z = lo[2]; z <= hi[2]; ++z)
            for (int y = lo[1]; y <= hi[1]; ++y)
                for (int x = lo[0]; x <= hi[0]; ++x)
                    cells_[b * perBucket + static_cast<std::size_t>((z * dims_[1] + y) * dims_[0] + x)]
                        .push_back(static_cast<std::uint32_t>(trackIndex));
    }
}

bool TimedObstacles::moveFree(const Eigen::Vector3d& p0, double t0, const Eigen::Vector3d& p1,
                              double t1) const
{
    if (tracks_.empty())
        return true;
    if (++query_ == 0)
        std::fill(stamp_.begin(), stamp_.end(), 0), query_ = 1;
    const std::size_t perBucket = static_cast<std::size_t>(dims_[0] * dims_[1] * dims_[2]);
    int lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
    for (int a = 0; a < 3; ++a)
        if (dims_[a] > 1)
            lo[a] = cellOf(std::min(p0[a], p1[a]), a), hi[a] = cellOf(std::max(p0[a], p1[a]), a);
    for (std::size_t b = bucketOf(t0), last = bucketOf(t1); b <= last; ++b)
        for (int z = lo[2]; z <= hi[2]; ++z)
            for (int y = lo[1]; y <= hi[1]; ++y)
                for (int x = lo[0]; x <= hi[0]; ++x)
                    for (std::uint32_t k :
                         cells_[b * perBucket + static_cast<std::size_t>((z * dims_[1] + y) * dims_[0] + x)])
                    {
                        if (stamp_[k] == query_)
                            continue;
                        stamp_[k] = query_;
                        if (!trackFree(tracks_[k], p0, t0, p1, t1))
                            return false;
                    }
    return true;
}

bool TimedObstacles::trackFree(const Track& track, const Eigen::Vector3d& p0, double t0,
                               const Eigen::Vector3d& p1, double t1) const
{
    const double span = t1 - t0;
    auto mine = [&](double t) -> Eigen::Vector3d
    { return span > 0.0 ? p0 + (p1 - p0) * ((t - t0) / span) : p0; };
    const std::vector<double>& times = track.times;
    auto k = static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), t0) - times.begin());
    Eigen::Vector3d a0 = p0, b0 = track.at(k, t0);
    // Between consecutive event times both move linearly: the closest approach is exact.
    for (;;)
    {
        const bool inner = k < times.size() && times[k] < t1;
        const double next = inner ? times[k] : t1;
        const Eigen::Vector3d a1 = mine(next);
        const Eigen::Vector3d b1 = inner ? track.points[k] : track.at(k, next);
        if (!checker_.sweptPairFree(robot_, a0, a1, track.robot, b0, b1))
            return false;
        if (!inner)
            break;
        a0 = a1, b0 = b1, ++k;
    }
    return true;
}
}  // namespace ompl_cdr
