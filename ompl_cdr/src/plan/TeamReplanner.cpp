#include "ompl_cdr/TeamReplanner.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <numeric>

#include "ompl_cdr/FreeSpaceGraph.h"
#include "ompl_cdr/PointGrid.h"
#include "ompl_cdr/ProblemFactory.h"
#include "ompl_cdr/RobotReplanner.h"
#include "ompl_cdr/TemporalPlanGraph.h"

namespace ompl_cdr
{
namespace
{
/// Seconds the team must arrive earlier than the input to count.
constexpr double kMinGain = 1e-3;
/// Bisection steps of a slide towards a wall (reach / 2^12: well below a millimetre).
constexpr int kSlideSteps = 12;
/// A slid point stops this fraction of the robot's radius short of where it would touch: the exact
/// checks of other code (validator, retimer) then see no contact either.
constexpr double kWallMargin = 0.005;
}  // namespace

TeamReplanner::TeamReplanner(Retimer retimer, CollisionCheckerPtr checker,
                             std::vector<Eigen::Vector3d> guides, Options options)
    : retimer_(std::move(retimer)),
      checker_(std::move(checker)),
      guides_(std::move(guides)),
      options_(std::move(options))
{
    retimer_.setStopCondition(options_.stop);
}

TeamReplanner TeamReplanner::forProblem(const MultiRobotProblem& problem, std::vector<Eigen::Vector3d> guides,
                                        Options options)
{
    return TeamReplanner(Retimer::forProblem(problem), problem.checker(), std::move(guides),
                         std::move(options));
}

std::vector<Eigen::Vector3d> TeamReplanner::wallPoints(const CollisionChecker& checker, std::size_t robot,
                                                       const std::vector<Eigen::Vector3d>& guides,
                                                       int dimension, double reach,
                                                       const std::function<bool()>& stop)
{
    const double radius = checker.boundingRadius(robot);
    const double margin = kWallMargin * radius;
    // Guides closer than a radius to one slid from already give about the same points.
    const double thin = radius;
    PointGrid taken(thin, dimension);
    auto near = [&](const Eigen::Vector3d& g)
    {
        bool found = false;
        taken.forNear(g, [&](std::size_t k) { found = found || (guides[k] - g).norm() < thin; });
        return found;
    };
    const int zr = dimension == 3 ? 1 : 0;
    std::vector<Eigen::Vector3i> signs;
    for (int sz = -zr; sz <= zr; ++sz)
        for (int sy = -1; sy <= 1; ++sy)
            for (int sx = -1; sx <= 1; ++sx)
                if (sx != 0 || sy != 0 || sz != 0)
                    signs.emplace_back(sx, sy, sz);
    std::vector<Eigen::Vector3d> points;
    for (std::size_t k = 0; k < guides.size(); ++k)
    {
        const Eigen::Vector3d& g = guides[k];
        if (stop && stop())
            break;
        if (near(g) || !checker.sweptFree(robot, g, g))
            continue;
        taken.add(g, k);
        for (const Eigen::Vector3i& s : signs)
        {
            // Along each axis of the sign vector in turn, as far as the robot goes free (at most reach
            // from the guide): in a box-shaped passage this ends in the corner of that octant.
            Eigen::Vector3d p = g;
            bool blocked = false;
            for (int a = 0; a < dimension; ++a)
            {
                if (s[a] == 0)
                    continue;
                Eigen::Vector3d direction = Eigen::Vector3d::Zero();
                direction[a] = s[a];
                if (checker.sweptFree(robot, p, p + reach * direction))
                {
                    p += reach * direction;
                    continue;
                }
                blocked = true;
                double lo = 0.0, hi = reach;
                for (int k = 0; k < kSlideSteps; ++k)
                {
                    const double mid = 0.5 * (lo + hi);
                    (checker.sweptFree(robot, p, p + mid * direction) ? lo : hi) = mid;
                }
                p += std::max(0.0, lo - margin) * direction;
            }
            if (blocked && (p - g).norm() > margin)
                points.push_back(p);
        }
    }
    return points;
}

std::vector<std::vector<std::size_t>> TeamReplanner::orders(const Plan& plan) const
{
    const std::size_t n = plan.robots.size();
    auto travel = [&plan](std::size_t i)
    {
        const auto& w = plan.robots[i].waypoints;
        return Eigen::Vector3d(w.back().pose.position - w.front().pose.position);
    };
    // Robots that end where they start come last in every order: planned first they would stay put in
    // the others' way (and, arriving at t = 0, lead the arrival order and anchor the lattice); planned
    // last they step aside where the others pass.
    auto stays = [&travel](std::size_t i) { return travel(i).isZero(0.0); };
    std::vector<std::size_t> byArrival(n);
    std::iota(byArrival.begin(), byArrival.end(), 0);
    std::stable_sort(byArrival.begin(), byArrival.end(),
                     [&](std::size_t a, std::size_t b)
                     {
                         if (stays(a) != stays(b))
                             return stays(b);
                         return plan.arrivalTime(a) < plan.arrivalTime(b);
                     });
    std::vector<std::vector<std::size_t>> result{byArrival};
    // Robots that travel like the first to arrive (positive projection of start-to-goal) form one
    // group: going first as a train, or letting the other group go first.
    const Eigen::Vector3d lead = travel(byArrival.front());
    std::vector<std::size_t> with, against, still;
    for (std::size_t i : byArrival)
        (stays(i) ? still : lead.norm() > 0.0 && travel(i).dot(lead) > 0.0 ? with : against).push_back(i);
    if (!against.empty())
    {
        std::vector<std::size_t> first = with, second = against;
        first.insert(first.end(), against.begin(), against.end());
        second.insert(second.end(), with.begin(), with.end());
        first.insert(first.end(), still.begin(), still.end());
        second.insert(second.end(), still.begin(), still.end());
        for (auto& order : {first, second})
            if (std::find(result.begin(), result.end(), order) == result.end())
                result.push_back(order);
    }
    if (result.size() > options_.maxOrders)
        result.resize(options_.maxOrders);
    return result;
}

std::optional<Plan> TeamReplanner::replan(const Plan& plan, Report& report) const
{
    report = Report{};
    report.makespanBefore = report.makespanAfter = plan.makespan;
    if (!checker_ || !checker_->allSpheres() || plan.robots.empty() ||
        plan.robots.size() != checker_->robotCount())
        return std::nullopt;
    const MakespanMetric& metric = retimer_.metric();
    for (std::size_t i = 0; i < plan.robots.size(); ++i)
        if (metric.countsRotation(i) || plan.robots[i].waypoints.empty())
            return std::nullopt;
    RobotReplanner::Options replanOptions;
    replanOptions.stop = options_.stop;
    const RobotReplanner replanner(checker_, metric, replanOptions);
    // The wall points per robot size: they come from the guides alone, the same in every order.
    std::map<double, std::vector<Eigen::Vector3d>> walls;
    // One graph per robot size and order, its lattice through the start of the order's first robot of that
    // size (its leader). The lattice's phase against the passages decides which waiting and passing places
    // it offers (maze_cross_3d N = 6: anchored at the first group's robot the later group passes it at the
    // turns, anchored at one of the later group it does not), so each order gets the lattice of the robot
    // that leads it. The leader fixes the graph (size and anchor): orders with the same leader (the first
    // two: the first to arrive leads both) share it.
    std::map<std::size_t, std::unique_ptr<FreeSpaceGraph>> graphs;  // by leader
    std::map<double, std::size_t> leaders;                          // of the current order, by radius
    auto graphFor = [&](std::size_t robot) -> FreeSpaceGraph*
    {
        const double radius = checker_->boundingRadius(robot);
        const std::size_t leader = leaders.at(radius);
        auto& graph = graphs[leader];
        if (!graph)
        {
            const double spacing = options_.spacing > 0.0 ? options_.spacing : 2.0 * radius;
            graph = std::make_unique<FreeSpaceGraph>(
                checker_, leader, retimer_.space()->positionBounds(static_cast<unsigned int>(leader)),
                plan.dimension, spacing, plan.robots[leader].waypoints.front().pose.position, guides_,
                options_.maxLattice, options_.stop);
            if (graph->complete())
            {
                auto wall = walls.find(radius);
                if (wall == walls.end())
                    wall = walls
                               .emplace(radius, wallPoints(*checker_, leader, guides_, plan.dimension,
                                                           graph->spacing(), options_.stop))
                               .first;
                const std::size_t added = graph->addPoints(wall->second, 0.5 * radius, options_.stop);
                if (report.wallVertices == 0)
                    report.wallVertices = added;
            }
        }
        return graph->complete() && !stopped() ? graph.get() : nullptr;
    };

    std::optional<Plan> best;
    // A gain of a fraction of a percent does not pay for re-planning a whole team (warehouse-10-20-10-2-1
    // k = 50: 10 s for 0.2%); with the bar raised, the robots that could not clear it even alone end an
    // order before any search.
    double deadline = plan.makespan - std::max(kMinGain, options_.minRelativeGain * plan.makespan);
    std::uint64_t expansionsLeft = options_.expansions;
    const auto tries = orders(plan);
    for (std::size_t k = 0; k < tries.size() && expansionsLeft > 0 && !stopped(); ++k)
    {
        ++report.orders;
        report.anchors.push_back(plan.robots[tries[k].front()].waypoints.front().pose.position);
        leaders.clear();
        for (std::size_t robot : tries[k])
            leaders.emplace(checker_->boundingRadius(robot), robot);
        // At most one graph per robot size at a time, as each order needs.
        for (auto it = graphs.begin(); it != graphs.end();)
            it = leaders.at(checker_->boundingRadius(it->first)) == it->first ? std::next(it)
                                                                              : graphs.erase(it);
        // Robots not re-planned yet have no trajectory: the re-planned ones ignore them.
        Plan team = plan;
        for (RobotPlan& r : team.robots)
        {
            r.waypoints.clear();
            r.precedences.clear();
        }
        bool reachable = true;  // every robot alone could arrive before the deadline
        for (std::size_t robot : tries[k])
        {
            FreeSpaceGraph* graph = graphFor(robot);
            if (!graph)
                return std::nullopt;
            reachable = replanner.earliestArrival(plan, robot, *graph, deadline) < deadline;
            if (!reachable)
                break;
        }
        if (!reachable)
            continue;
        bool complete = true;
        for (std::size_t robot : tries[k])
        {
            FreeSpaceGraph* graph = graphFor(robot);
            if (!graph)
                return std::nullopt;
            team.robots[robot].waypoints = plan.robots[robot].waypoints;
            const std::uint64_t before = expansionsLeft;
            auto replanned = replanner.replan(team, robot, *graph, deadline, expansionsLeft);
            report.expansions += before - expansionsLeft;
            if (!replanned)
            {
                complete = false;
                break;
            }
            team.robots[robot] = std::move(*replanned);
        }
        if (!complete)
            continue;
        ++report.complete;
        team.makespan = team.lastWaypointTime();
        if (team.makespan < deadline)
        {
            deadline = team.makespan - kMinGain;
            report.accepted = static_cast<int>(k);
            report.teamMakespan = team.makespan;
            best = std::move(team);
        }
    }
    if (!best || stopped())
    {
        report.accepted = -1;
        return std::nullopt;
    }
    // The temporal plan graph's schedule: precedences for execution with delays. It orders robots that
    // pass each other at about the same time one after the other, so it may be a little longer than the
    // team; it counts if it still beats the input.
    TemporalPlanGraph::Options graphOptions;
    graphOptions.stop = options_.stop;
    graphOptions.pairTestsLeft = std::make_shared<std::uint64_t>(Retimer::kPairTestBudget);
    const auto graph = TemporalPlanGraph::build(*best, retimer_.radii(), metric, graphOptions);
    std::optional<Plan> retimed;
    if (graph)
        retimed = graph->schedule();
    if (!retimed || retimed->makespan >= plan.makespan - kMinGain)
    {
        report.accepted = -1;
        return std::nullopt;
    }
    retimed->scenario = plan.scenario;
    report.makespanAfter = retimed->makespan;
    return retimed;
}
}  // namespace ompl_cdr
