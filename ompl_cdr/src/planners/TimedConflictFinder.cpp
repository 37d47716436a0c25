#include "ompl_cdr/planners/TimedConflictFinder.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "SegmentDistance.h"
#include "ompl_cdr/CollisionChecker.h"

namespace ompl_cdr
{
namespace
{
/// Times closer than this are one time; collisions shorter than this (in piece fractions) are touches.
constexpr double kEpsilon = 1e-9;
/// Conflict windows are widened by this much on both sides, so a window is never empty.
constexpr double kWindowMargin = 1e-6;
constexpr double kForever = std::numeric_limits<double>::infinity();
}  // namespace

TimedConflictFinder::TimedConflictFinder(const std::vector<std::unique_ptr<RobotRoadmap>>& roadmaps,
                                         std::shared_ptr<const CollisionChecker> checker,
                                         std::shared_ptr<const CollisionChecker> inflated, double resolution)
    : roadmaps_(roadmaps),
      checker_(std::move(checker)),
      inflated_(inflated ? std::move(inflated) : checker_),
      resolution_(resolution)
{
}

MotionConstraint TimedConflictFinder::actionAt(const TimedPath& path, double t)
{
    const auto& times = path.times;
    MotionConstraint action;
    action.other = path.robot;
    if (t >= times.back())
    {
        action.from = action.to = path.vertices.back();
        action.moveBegin = times.back();
        action.moveEnd = std::numeric_limits<double>::infinity();
        return action;
    }
    const std::size_t k = std::upper_bound(times.begin(), times.end(), t) - times.begin() - 1;
    action.from = path.vertices[k];
    action.to = path.vertices[k + 1];
    action.moveBegin = times[k];
    action.moveEnd = times[k + 1];
    return action;
}

std::pair<double, double> TimedConflictFinder::collisionWithin(const TimedPath& a, const TimedPath& b,
                                                               double t0, double t1) const
{
    const RobotRoadmap& ra = *roadmaps_[a.robot];
    const RobotRoadmap& rb = *roadmaps_[b.robot];
    auto at = [](const RobotRoadmap& roadmap, const TimedPath& path, double t)
    {
        const auto w = SpaceTimeSearch::locate(path, t);
        return roadmap.transformBetween(w.u, w.v, w.fraction);
    };
    const Eigen::Isometry3d a0 = at(ra, a, t0), a1 = at(ra, a, t1);
    const Eigen::Isometry3d b0 = at(rb, b, t0), b1 = at(rb, b, t1);
    const bool round = ra.round() && rb.round();
    const CollisionChecker& checker = round ? *checker_ : *inflated_;
    const double reach = checker.boundingRadius(a.robot) + checker.boundingRadius(b.robot) + kWindowMargin;
    const double moveA = poseTravel(a0, a1, checker.boundingRadius(a.robot));
    const double moveB = poseTravel(b0, b1, checker.boundingRadius(b.robot));
    const std::pair<double, double> none{1.0, 0.0};
    if ((a0.translation() - b0.translation()).norm() - moveA - moveB > reach)
        return none;
    if (round)
    {
        // |d0 + s v| < reach for s in [0, 1]: between the roots of a quadratic.
        const Eigen::Vector3d d0 = b0.translation() - a0.translation();
        const Eigen::Vector3d v =
            (b1.translation() - b0.translation()) - (a1.translation() - a0.translation());
        const double qa = v.squaredNorm(), qb = 2.0 * d0.dot(v), qc = d0.squaredNorm() - reach * reach;
        if (qa < kEpsilon * kEpsilon)
            return qc < 0.0 ? std::pair{0.0, 1.0} : none;
        const double discriminant = qb * qb - 4.0 * qa * qc;
        if (discriminant <= 0.0)
            return none;
        const double root = std::sqrt(discriminant);
        const double lo = std::max(0.0, (-qb - root) / (2.0 * qa)),
                     hi = std::min(1.0, (-qb + root) / (2.0 * qa));
        return hi - lo > kEpsilon ? std::pair{lo, hi} : none;
    }
    // Poses at the resolution: the collision is taken to span from the last free pose before the first
    // contact to the first free pose after it.
    const auto steps =
        std::max(1u, static_cast<unsigned int>(std::ceil(std::max(moveA, moveB) / resolution_)));
    auto freeAt = [&](unsigned int s)
    {
        const double t = t0 + (t1 - t0) * s / steps;
        return checker.pairFree(a.robot, at(ra, a, t), b.robot, at(rb, b, t));
    };
    for (unsigned int s = 0; s <= steps; ++s)
        if (!freeAt(s))
        {
            unsigned int e = s + 1;
            while (e <= steps && !freeAt(e))
                ++e;
            return {s == 0 ? 0.0 : double(s - 1) / steps, std::min(1.0, double(e) / steps)};
        }
    return none;
}

std::optional<TimedConflict> TimedConflictFinder::first(const TimedPath& a, const TimedPath& b) const
{
    std::vector<double> cuts(a.times);
    cuts.insert(cuts.end(), b.times.begin(), b.times.end());
    // After both have arrived they rest: one more piece checks that.
    cuts.push_back(std::max(a.endTime(), b.endTime()) + 1.0);
    std::sort(cuts.begin(), cuts.end());
    cuts.erase(std::unique(cuts.begin(), cuts.end(), [](double x, double y) { return y - x < kEpsilon; }),
               cuts.end());
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k)
    {
        auto [lo, hi] = collisionWithin(a, b, cuts[k], cuts[k + 1]);
        if (lo > hi)
            continue;
        const double span = cuts[k + 1] - cuts[k];
        const double begin = cuts[k] + lo * span;
        const double middle = cuts[k] + 0.5 * (lo + hi) * span;
        TimedConflict conflict;
        conflict.robots = {a.robot, b.robot};
        conflict.time = begin;
        // Robot a must keep clear of b's move, and b of a's.
        conflict.constraints = {actionAt(b, middle), actionAt(a, middle)};
        // The collision lasts while it runs on into the next pieces, but the window ends with either
        // robot's current move or stay.
        const double limit = std::min(conflict.constraints[0].moveEnd, conflict.constraints[1].moveEnd);
        double end = cuts[k] + hi * span;
        for (std::size_t j = k + 1; hi >= 1.0 - kEpsilon && j + 1 < cuts.size() && cuts[j] < limit - kEpsilon;
             ++j)
        {
            std::tie(lo, hi) = collisionWithin(a, b, cuts[j], cuts[j + 1]);
            if (lo > hi || lo > kEpsilon)
                break;
            end = cuts[j] + hi * (cuts[j + 1] - cuts[j]);
        }
        end = std::min(end, limit);
        for (MotionConstraint& c : conflict.constraints)
        {
            c.begin = std::max(c.moveBegin, begin - kWindowMargin);
            // A robot at rest at its goal stays there: keep the other off it for good (target reasoning).
            c.end = std::isfinite(c.moveEnd) ? std::min(c.moveEnd, end + kWindowMargin) : kForever;
        }
        return conflict;
    }
    return std::nullopt;
}
}  // namespace ompl_cdr
