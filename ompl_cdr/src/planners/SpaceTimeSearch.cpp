#include "ompl_cdr/planners/SpaceTimeSearch.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <queue>
#include <tuple>
#include <unordered_set>

#include "SegmentDistance.h"
#include "ompl_cdr/CollisionChecker.h"

namespace ob = ompl::base;

namespace ompl_cdr
{
namespace
{
/// Times closer than this are one time (composite breakpoints, zero-length checks).
constexpr double kTimeEpsilon = 1e-9;
/// A wait until a constraint's window closes ends this much after it (windows are closed intervals).
constexpr double kReleaseMargin = 1e-6;
}  // namespace

SpaceTimeSearch::SpaceTimeSearch(const std::vector<std::unique_ptr<RobotRoadmap>>& roadmaps,
                                 std::shared_ptr<const CollisionChecker> checker,
                                 std::shared_ptr<const CollisionChecker> inflated, double resolution)
    : roadmaps_(roadmaps),
      checker_(std::move(checker)),
      inflated_(inflated ? std::move(inflated) : checker_),
      resolution_(resolution)
{
}

SpaceTimeSearch::Where SpaceTimeSearch::locate(const TimedPath& path, double t)
{
    const auto& times = path.times;
    if (t >= times.back())
        return {path.vertices.back(), path.vertices.back(), 0.0};
    const std::size_t k = std::upper_bound(times.begin(), times.end(), t) - times.begin() - 1;
    const double span = times[k + 1] - times[k];
    return {path.vertices[k], path.vertices[k + 1], span > 0.0 ? (t - times[k]) / span : 1.0};
}

bool SpaceTimeSearch::pairFree(unsigned int robot, std::size_t u, std::size_t v, double t0, double t1,
                               const TimedPath& other) const
{
    return pairFreeWithin(robot, u, v, t0, t1, other, t0, std::max(t0, t1));
}

bool SpaceTimeSearch::pairFreeWithin(unsigned int robot, std::size_t u, std::size_t v, double t0, double t1,
                                     const TimedPath& other, double from, double to) const
{
    const RobotRoadmap& mine = *roadmaps_[robot];
    const RobotRoadmap& theirs = *roadmaps_[other.robot];
    const bool round = mine.round() && theirs.round();
    const CollisionChecker& checker = round ? *checker_ : *inflated_;
    const double reach = checker.boundingRadius(robot) + checker.boundingRadius(other.robot);

    std::vector<double> cuts{from};
    for (double t : other.times)
        if (t > from + kTimeEpsilon && t < to - kTimeEpsilon)
            cuts.push_back(t);
    cuts.push_back(to);

    const double span = t1 - t0;
    auto mineAt = [&](double t) { return mine.transformBetween(u, v, span > 0.0 ? (t - t0) / span : 0.0); };
    auto theirsAt = [&](double t)
    {
        const Where w = locate(other, t);
        return theirs.transformBetween(w.u, w.v, w.fraction);
    };
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k)
    {
        const Eigen::Isometry3d a0 = mineAt(cuts[k]), a1 = mineAt(cuts[k + 1]);
        const Eigen::Isometry3d b0 = theirsAt(cuts[k]), b1 = theirsAt(cuts[k + 1]);
        const double moveA = poseTravel(a0, a1, checker.boundingRadius(robot));
        const double moveB = poseTravel(b0, b1, checker.boundingRadius(other.robot));
        // Too far apart to meet within this piece, whatever the shapes.
        if ((a0.translation() - b0.translation()).norm() - moveA - moveB > reach)
            continue;
        if (round)
        {
            if (!checker.sweptPairFree(robot, a0.translation(), a1.translation(), other.robot,
                                       b0.translation(), b1.translation()))
                return false;
            continue;
        }
        const auto steps = static_cast<unsigned int>(std::ceil(std::max(moveA, moveB) / resolution_));
        for (unsigned int s = 0; s <= steps; ++s)
        {
            const double t = steps == 0 ? cuts[k] : cuts[k] + (cuts[k + 1] - cuts[k]) * s / steps;
            if (!checker.pairFree(robot, mineAt(t), other.robot, theirsAt(t)))
                return false;
        }
    }
    return true;
}

bool SpaceTimeSearch::moveFree(unsigned int robot, std::size_t u, std::size_t v, double t0, double t1,
                               const std::vector<TimedPath>& fixed) const
{
    for (const TimedPath& other : fixed)
        if (!pairFree(robot, u, v, t0, t1, other))
            return false;
    return true;
}

bool SpaceTimeSearch::constraintsAllow(unsigned int robot, std::size_t u, std::size_t v, double t0, double t1,
                                       const MotionConstraints& constraints) const
{
    for (std::size_t i = 0; i < constraints.size(); ++i)
    {
        const MotionConstraint& c = constraints.constraints()[i];
        const double from = std::max(t0, c.begin);
        const double to = std::min(t1, c.end);
        if (from > to)
            continue;
        // Staying for good (t1 = inf) against an endless window is one static check.
        const double last = std::isfinite(to) ? to : from;
        if (!pairFreeWithin(robot, u, v, t0, std::isfinite(t1) ? t1 : t0, constraints.ghost(i), from, last))
            return false;
    }
    return true;
}

std::optional<TimedPath> SpaceTimeSearch::plan(unsigned int robot, std::size_t from,
                                               const std::vector<TimedPath>& fixed,
                                               const ob::PlannerTerminationCondition& ptc, double startDelay,
                                               const MotionConstraints* constraints,
                                               const std::vector<TimedPath>* soft) const
{
    const RobotRoadmap& roadmap = *roadmaps_[robot];
    auto allowed = [&](std::size_t u, std::size_t v, double t0, double t1)
    { return !constraints || constraintsAllow(robot, u, v, t0, t1, *constraints); };
    if (!std::isfinite(roadmap.timeToGoal(from)) || !moveFree(robot, from, from, 0.0, startDelay, fixed) ||
        (startDelay > 0.0 && !allowed(from, from, 0.0, startDelay)))
        return std::nullopt;
    double horizon = 0.0;
    for (const TimedPath& other : fixed)
        horizon = std::max(horizon, other.endTime());
    if (constraints)
        horizon = std::max(horizon, constraints->lastTime());
    if (soft)
        for (const TimedPath& other : *soft)
            horizon = std::max(horizon, other.endTime());
    // Beyond this the fixed robots rest; a path that needs longer than that plus a generous detour is not
    // searched for.
    const double timeCap = startDelay + horizon + 3.0 * roadmap.timeToGoal(from) + 30.0 * waitTime_;

    // A* on time + soft-conflict penalties (0 without soft paths). A "rest" node stands for staying at the
    // goal for good once that was charged its own penalty.
    std::vector<SearchNode> nodes{{from, startDelay, -1, 0.0, false}};
    using Entry = std::tuple<double, std::size_t>;  // f, node index (ties: first pushed)
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
    open.push({roadmap.timeToGoal(from), 0});
    std::unordered_set<std::uint64_t> closed;
    auto key = [&](std::size_t vertex, double time)
    { return (std::uint64_t(vertex) << 24) ^ std::uint64_t(std::llround(time / waitTime_)); };
    auto penaltyOf = [&](std::size_t u, std::size_t v, double t0, double t1)
    {
        double penalty = 0.0;
        if (soft)
            for (const TimedPath& other : *soft)
                if (!pairFree(robot, u, v, t0, t1, other))
                    penalty += conflictPenalty_;
        return penalty;
    };

    std::size_t expanded = 0;
    while (!open.empty())
    {
        const long index = static_cast<long>(std::get<1>(open.top()));
        const SearchNode node = nodes[index];
        open.pop();
        if (node.rest)
            return reconstruct(nodes, node.parent, from, startDelay, robot);
        if (!closed.insert(key(node.vertex, node.time)).second)
            continue;
        ++expansions_;
        if (++expanded > maxExpansions_ || (expanded % 128 == 0 && ptc()))
            return std::nullopt;
        if (node.vertex == roadmap.goal() &&
            (!constraints || constraintsAllow(robot, node.vertex, node.vertex, node.time,
                                              std::numeric_limits<double>::infinity(), *constraints)) &&
            moveFree(robot, node.vertex, node.vertex, node.time, std::max(node.time, horizon), fixed))
        {
            const double restPenalty =
                penaltyOf(node.vertex, node.vertex, node.time, std::max(node.time, horizon));
            if (!soft)
                return reconstruct(nodes, index, from, startDelay, robot);
            nodes.push_back({node.vertex, node.time, index, node.penalty + restPenalty, true});
            open.push({node.time + node.penalty + restPenalty, nodes.size() - 1});
        }
        auto tryMove = [&](std::size_t to, double duration)
        {
            const double t = node.time + duration;
            if (t > timeCap || closed.count(key(to, t)) || !allowed(node.vertex, to, node.time, t) ||
                !moveFree(robot, node.vertex, to, node.time, t, fixed))
                return;
            const double penalty = node.penalty + penaltyOf(node.vertex, to, node.time, t);
            nodes.push_back({to, t, index, penalty, false});
            open.push({t + penalty + roadmap.timeToGoal(to), nodes.size() - 1});
        };
        tryMove(node.vertex, waitTime_);
        if (constraints)
        {
            const auto& releases = constraints->releaseTimes();
            for (auto it = std::upper_bound(releases.begin(), releases.end(), node.time + kTimeEpsilon);
                 it != releases.end() && *it < node.time + waitTime_; ++it)
                tryMove(node.vertex, *it - node.time + kReleaseMargin);
        }
        for (const RobotRoadmap::Edge& edge : roadmap.edges(node.vertex))
            tryMove(edge.to, edge.duration);
    }
    return std::nullopt;
}

TimedPath SpaceTimeSearch::reconstruct(const std::vector<SearchNode>& nodes, long last, std::size_t from,
                                       double startDelay, unsigned int robot)
{
    TimedPath path;
    path.robot = robot;
    for (long k = last; k >= 0; k = nodes[k].parent)
    {
        // Keep only the first and last state of a wait.
        const std::size_t n = path.vertices.size();
        if (n >= 2 && path.vertices[n - 1] == nodes[k].vertex && path.vertices[n - 2] == nodes[k].vertex)
            path.vertices.pop_back(), path.times.pop_back();
        path.vertices.push_back(nodes[k].vertex);
        path.times.push_back(nodes[k].time);
    }
    std::reverse(path.vertices.begin(), path.vertices.end());
    std::reverse(path.times.begin(), path.times.end());
    if (startDelay > 0.0)
    {
        path.vertices.insert(path.vertices.begin(), from);
        path.times.insert(path.times.begin(), 0.0);
    }
    return path;
}

std::shared_ptr<ompl::geometric::PathGeometric> SpaceTimeSearch::compose(
    const ob::SpaceInformationPtr& si, const std::vector<TimedPath>& paths) const
{
    std::vector<double> times;
    for (const TimedPath& path : paths)
        times.insert(times.end(), path.times.begin(), path.times.end());
    std::sort(times.begin(), times.end());
    times.erase(std::unique(times.begin(), times.end(),
                            [](double a, double b) { return std::abs(a - b) < kTimeEpsilon; }),
                times.end());

    auto result = std::make_shared<ompl::geometric::PathGeometric>(si);
    const auto* space = si->getStateSpace()->as<ob::CompoundStateSpace>();
    ob::State* state = si->allocState();
    for (double t : times)
    {
        for (const TimedPath& path : paths)
        {
            const Where w = locate(path, t);
            const RobotRoadmap& roadmap = *roadmaps_[path.robot];
            space->getSubspace(path.robot)
                ->interpolate(roadmap.state(w.u), roadmap.state(w.v), w.fraction,
                              state->as<ob::CompoundState>()->components[path.robot]);
        }
        result->append(state);
    }
    si->freeState(state);
    return result;
}

bool compositePathValid(const ob::SpaceInformationPtr& si, const ompl::geometric::PathGeometric& path)
{
    if (path.getStateCount() == 0 || !si->isValid(path.getState(0)))
        return false;
    for (std::size_t k = 1; k < path.getStateCount(); ++k)
        if (!si->isValid(path.getState(k)) || !si->checkMotion(path.getState(k - 1), path.getState(k)))
            return false;
    return true;
}
}  // namespace ompl_cdr
