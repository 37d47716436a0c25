#include "ompl_cdr/RobotReplanner.h"

#include "TimedObstacles.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <unordered_set>
#include <utility>

namespace ompl_cdr
{
namespace
{
/// Seconds a shortcut must save on the robot's own path to be tried.
constexpr double kMinGain = 1e-6;
/// Default clearance from the other robots, as a fraction of the robot's bounding radius.
constexpr double kClearanceFactor = 0.05;

/// The start and goal vertices of \a old's query, added to \a graph; one vertex when the robot ends where
/// it starts (a second one there would get no edge to the first, and the robot would have to leave and
/// come back to arrive).
std::pair<std::optional<std::size_t>, std::optional<std::size_t>> queryVertices(const RobotPlan& old,
                                                                                FreeSpaceGraph& graph)
{
    const Eigen::Vector3d& from = old.waypoints.front().pose.position;
    const Eigen::Vector3d& to = old.waypoints.back().pose.position;
    const auto start = graph.addVertex(from);
    if (!start || to == from)
        return {start, start};
    return {start, graph.addVertex(to)};
}
}  // namespace

RobotReplanner::RobotReplanner(CollisionCheckerPtr checker, MakespanMetric metric, Options options)
    : checker_(std::move(checker)), metric_(std::move(metric)), options_(std::move(options))
{
    std::vector<double> grow(checker_->robotCount());
    for (std::size_t i = 0; i < grow.size(); ++i)
        grow[i] = 0.5 * (options_.clearance > 0.0 ? options_.clearance
                                                  : kClearanceFactor * checker_->boundingRadius(i));
    apart_ = checker_->inflated(grow);
}

std::optional<RobotPlan> RobotReplanner::replan(const Plan& plan, std::size_t robot, FreeSpaceGraph& graph,
                                                double deadline, std::uint64_t& expansions) const
{
    const RobotPlan& old = plan.robots[robot];
    if (old.waypoints.empty())
        return std::nullopt;
    const std::size_t base = graph.size();
    const auto [start, goal] = queryVertices(old, graph);
    std::optional<std::vector<Waypoint>> path;
    const TimedObstacles others(*apart_, plan, robot, graph.linkRadius() / metric_.speed(robot));
    if (start && goal)
        path = search(others, graph, *start, *goal, deadline, expansions);
    graph.truncate(base);
    if (!path)
        return std::nullopt;
    // The exact start pose first; every other waypoint with the final orientation (rotation costs nothing
    // for the sphere-like robots this is used for).
    path->front().pose = old.waypoints.front().pose;
    for (std::size_t k = 1; k < path->size(); ++k)
    {
        const Eigen::Vector3d p = (*path)[k].pose.position;
        (*path)[k].pose = old.waypoints.back().pose;
        (*path)[k].pose.position = p;
    }
    path->back().pose = old.waypoints.back().pose;
    straighten(others, *path);
    RobotPlan result;
    result.name = old.name;
    result.waypoints = std::move(*path);
    return result;
}

double RobotReplanner::earliestArrival(const Plan& plan, std::size_t robot, FreeSpaceGraph& graph,
                                       double horizon) const
{
    const RobotPlan& old = plan.robots[robot];
    if (old.waypoints.empty())
        return std::numeric_limits<double>::infinity();
    const double speed = metric_.speed(robot);
    const std::size_t base = graph.size();
    const auto [start, goal] = queryVertices(old, graph);
    double arrival = std::numeric_limits<double>::infinity();
    if (start && goal)
        arrival = graph.distancesTo(*goal, horizon * speed)[*start] / speed;
    graph.truncate(base);
    return arrival;
}

std::optional<std::vector<Waypoint>> RobotReplanner::search(const TimedObstacles& others,
                                                            const FreeSpaceGraph& graph, std::size_t start,
                                                            std::size_t goal, double deadline,
                                                            std::uint64_t& expansions) const
{
    const double speed = metric_.speed(others.robot());
    const std::vector<double> distance = graph.distancesTo(goal, deadline * speed);
    const double waitStep = options_.waitStep > 0.0 ? options_.waitStep : 0.5 * graph.spacing() / speed;
    auto h = [&](std::size_t v) { return distance[v] / speed; };

    struct Node
    {
        std::size_t vertex;
        double time;
        std::int64_t parent;
    };
    struct Open
    {
        double f;
        double time;
        std::size_t id;
        bool operator<(const Open& o) const  // std::priority_queue pops the largest
        {
            if (f != o.f)
                return f > o.f;
            if (time != o.time)
                return time < o.time;  // deeper first among equals
            return id > o.id;
        }
    };
    std::vector<Node> nodes;
    std::priority_queue<Open> open;
    std::unordered_set<std::uint64_t> closed;
    // A state per (vertex, time rounded to the wait step): the search is complete up to that rounding.
    auto key = [waitStep](std::size_t v, double t)
    { return (static_cast<std::uint64_t>(v) << 32) | static_cast<std::uint64_t>(std::floor(t / waitStep)); };
    auto push = [&](std::size_t v, double t, std::int64_t parent)
    {
        nodes.push_back({v, t, parent});
        open.push({t + h(v), t, nodes.size() - 1});
    };
    if (!std::isfinite(h(start)) || h(start) >= deadline)
        return std::nullopt;
    push(start, 0.0, -1);
    while (!open.empty() && expansions > 0 && !stopped())
    {
        const std::size_t id = open.top().id;
        open.pop();
        const Node node = nodes[id];
        if (!closed.insert(key(node.vertex, node.time)).second)
            continue;
        --expansions;
        const Eigen::Vector3d& p = graph.position(node.vertex);
        if (node.vertex == goal && others.restFree(p, node.time))
        {
            std::vector<Waypoint> path;
            for (auto k = static_cast<std::int64_t>(id); k >= 0; k = nodes[k].parent)
            {
                Waypoint w;
                w.time = nodes[k].time;
                w.pose.position = graph.position(nodes[k].vertex);
                path.push_back(w);
            }
            std::reverse(path.begin(), path.end());
            // A run of waits at one place is one wait: keep its first and last waypoint.
            std::vector<Waypoint> merged;
            for (std::size_t k = 0; k < path.size(); ++k)
                if (k == 0 || k + 1 == path.size() || path[k].pose.position != path[k - 1].pose.position ||
                    path[k].pose.position != path[k + 1].pose.position)
                    merged.push_back(path[k]);
            return merged;
        }
        const double waited = node.time + waitStep;
        if (waited + h(node.vertex) < deadline && !closed.count(key(node.vertex, waited)) &&
            others.moveFree(p, node.time, p, waited))
            push(node.vertex, waited, static_cast<std::int64_t>(id));
        for (const FreeSpaceGraph::Edge& e : graph.edges(node.vertex))
        {
            const double arrival = node.time + e.length / speed;
            if (arrival + h(e.to) >= deadline || closed.count(key(e.to, arrival)) || !graph.free(e))
                continue;
            if (others.moveFree(p, node.time, graph.position(e.to), arrival))
                push(e.to, arrival, static_cast<std::int64_t>(id));
        }
    }
    return std::nullopt;
}

void RobotReplanner::straighten(const TimedObstacles& others, std::vector<Waypoint>& path) const
{
    const std::size_t robot = others.robot();
    unsigned int tries = 0;
    for (std::size_t a = 0; a + 2 < path.size(); ++a)
    {
        // The farthest waypoint reachable in one straight move first (string pulling).
        for (std::size_t b = path.size() - 1; b >= a + 2 && tries < options_.shortcutTries; --b, ++tries)
        {
            const Waypoint& from = path[a];
            const Waypoint& to = path[b];
            double along = 0.0;
            for (std::size_t k = a; k < b; ++k)
                along += metric_.robotDuration(robot, path[k].pose, path[k + 1].pose);
            const double direct = metric_.robotDuration(robot, from.pose, to.pose);
            const double slack = to.time - from.time - direct;
            if (direct > along - kMinGain || slack < 0.0 ||
                !checker_->sweptFree(robot, from.pose.position, to.pose.position))
                continue;
            // Go at once and wait at b, or wait at a and go: both keep the times of a and b.
            const Eigen::Vector3d& p = from.pose.position;
            const Eigen::Vector3d& q = to.pose.position;
            std::optional<Waypoint> middle;
            if (others.moveFree(p, from.time, q, from.time + direct) &&
                others.moveFree(q, from.time + direct, q, to.time))
                middle = Waypoint{from.time + direct, to.pose};
            else if (others.moveFree(p, from.time, p, to.time - direct) &&
                     others.moveFree(p, to.time - direct, q, to.time))
                middle = Waypoint{to.time - direct, from.pose};
            else
                continue;
            path.erase(path.begin() + static_cast<std::ptrdiff_t>(a + 1),
                       path.begin() + static_cast<std::ptrdiff_t>(b));
            if (slack > 1e-9)
                path.insert(path.begin() + static_cast<std::ptrdiff_t>(a + 1), *middle);
            break;
        }
    }
}
}  // namespace ompl_cdr
