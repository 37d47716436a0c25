// Makespan lower bounds: exact against hand-computed detours and tunnel schedules, never above a plan the
// validator accepts (2D, 3D, single-file tunnels).

#include <gtest/gtest.h>

#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <random>

#include "FoundationTestUtil.h"
#include "ompl_cdr/LowerBound.h"
#include "ompl_cdr/PlanValidator.h"
#include "ompl_cdr/PlannerFactory.h"
#include "ompl_cdr/ProblemFactory.h"
#include "ompl_cdr/ScenarioLoader.h"
#include "ompl_cdr/planners/CDRRRT.h"

using namespace ompl_cdr;
using namespace ompl_cdr::test;

namespace
{
/// The shortest path of a disc of radius r from (-3, 0) to (3, 0) around the square [-1, 1]^2: tangent to
/// the rounded corner, along the grown top edge, tangent back down.
double aroundSquare(double r)
{
    const Eigen::Vector2d s(-3, 0), c(-1, 1);
    const double d = (c - s).norm();
    const double tangent = std::sqrt(d * d - r * r);
    const double toStart = std::atan2(s.y() - c.y(), s.x() - c.x());
    const double touch = toStart - std::acos(r / d) + 2.0 * M_PI;  // the upper tangent point
    const double arc = r * (touch - M_PI / 2.0);
    return 2.0 * (tangent + arc) + 2.0;
}
}  // namespace

TEST(LowerBound, MatchesTheExactDetourAroundABox)
{
    Scenario s = room2(10, 10);
    s.workspace.bounds = aabb({-5, -5, 0}, {5, 5, 0});
    s.workspace.boxes.push_back(aabb({-1, -1, 0}, {1, 1, 0}));
    s.goalTolerance = 0.0;
    s.robots.push_back(robot("A", disc(0.5), pose2(-3, 0), pose2(3, 0), 2.0));
    const LowerBound bound = LowerBound::compute(s);
    const double exact = aroundSquare(0.5);
    ASSERT_EQ(bound.method[0], "visibility");
    EXPECT_LE(bound.robotSeconds[0], exact / 2.0 + 1e-9);
    EXPECT_GE(bound.robotSeconds[0], exact / 2.0 - 0.01);  // chords of pi/8 lose about 0.2% of the arc
    EXPECT_DOUBLE_EQ(bound.makespan, bound.robotSeconds[0]);
}

TEST(LowerBound, NonConvexPolygonAndGoalTolerance)
{
    // A U-shaped cup open to the right with the robot inside: it must come out and go round.
    Scenario s = room2(20, 20);
    skeleton::Polygon cup;
    cup.vertices = {{5, 5}, {12, 5}, {12, 6}, {6, 6}, {6, 14}, {12, 14}, {12, 15}, {5, 15}};
    s.workspace.polygons.push_back(cup);
    s.goalTolerance = 0.1;
    s.robots.push_back(robot("A", disc(0.3), pose2(8, 10), pose2(3, 10)));
    s.robots.push_back(robot("B", disc(0.3), pose2(15, 2), pose2(15, 18), 0.5));
    const LowerBound bound = LowerBound::compute(s);
    // A: out of the cup's mouth, round a rim end and the cup's back to x = 3; the polyline through the
    // grown corners is feasible and only a little longer than the shortest path (which rounds them).
    const double polyline = std::hypot(4.3, 3.7) + 1.6 + 7.6 + std::hypot(1.7, 5.3) - 0.1;
    EXPECT_LE(bound.robotSeconds[0], polyline);
    EXPECT_GE(bound.robotSeconds[0], polyline - 0.6);
    EXPECT_NEAR(bound.robotSeconds[1], (16.0 - 0.1) / 0.5, 1e-9);  // B is not in the way: straight
    EXPECT_DOUBLE_EQ(bound.makespan, std::max(bound.robotSeconds[0], bound.robotSeconds[1]));
    EXPECT_DOUBLE_EQ(bound.sumOfCosts, bound.robotSeconds[0] + bound.robotSeconds[1]);
}

TEST(LowerBound, ThreeDimensionsGoRoundAWallThroughItsHole)
{
    // A wall x in [4, 5] filling the room but for the hole y, z in [8, 9], as four face-sharing boxes.
    Scenario s = room3(10);
    s.workspace.boxes = {aabb({4, 0, 0}, {5, 8, 10}), aabb({4, 9, 0}, {5, 10, 10}),
                         aabb({4, 8, 0}, {5, 9, 8}), aabb({4, 8, 9}, {5, 9, 10})};
    s.goalTolerance = 0.05;
    s.robots.push_back(robot("A", sphere(0.3), pose3(2, 2, 2), pose3(7, 2, 2)));
    const LowerBound bound = LowerBound::compute(s);
    EXPECT_EQ(bound.method[0], "cells");
    // Feasible: to (3.7, 8.5, 8.5), through the hole's middle to (5.3, 8.5, 8.5), back down: 20.30 m. Every
    // path reaches the hole's faces x = 4 and x = 5 at y, z >= 8.3: at least 2 |(2, 6.3, 6.3)| + 1 = 19.26 m.
    const double feasible = 2.0 * Eigen::Vector3d(1.7, 6.5, 6.5).norm() + 1.6;
    EXPECT_LE(bound.makespan, feasible - s.goalTolerance);
    EXPECT_GE(bound.makespan, 0.9 * (2.0 * Eigen::Vector3d(2, 6.3, 6.3).norm() + 1.0));
    // Never below the straight line (the bound before the cells).
    EXPECT_GE(bound.makespan, 5.0 - s.goalTolerance);
}

TEST(LowerBound, ThreeDimensionsOpenRoomIsTheStraightLine)
{
    Scenario s = room3(10);
    s.goalTolerance = 0.05;
    s.robots.push_back(robot("A", sphere(0.3), pose3(1, 1, 1), pose3(4, 5, 1)));
    const LowerBound bound = LowerBound::compute(s);
    EXPECT_NEAR(bound.makespan, 5.0 - 0.05, 1e-9);
    EXPECT_EQ(bound.corridorMakespan, 0.0);
}

TEST(LowerBound, NeverAboveAValidPlanOnRandomWorlds)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    ompl::RNG::setSeed(7);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int checked = 0;
    for (int world = 0; world < 12; ++world)
    {
        Scenario s = room2(8, 8);
        s.name = "random_" + std::to_string(world);
        for (int k = 0; k < 4; ++k)
        {
            const double x = 1 + 5 * u(rng), y = 1 + 5 * u(rng);
            s.workspace.boxes.push_back(aabb({x, y, 0}, {x + 0.4 + 1.2 * u(rng), y + 0.4 + 1.2 * u(rng), 0}));
        }
        const int team = 1 + world % 3;
        for (int i = 0; i < team; ++i)
        {
            Pose a, b;
            bool ok = false;
            for (int tries = 0; tries < 200 && !ok; ++tries)
            {
                a = pose2(0.4 + 7.2 * u(rng), 0.4 + 7.2 * u(rng));
                b = pose2(0.4 + 7.2 * u(rng), 0.4 + 7.2 * u(rng));
                ok = s.workspace.clearance(a.position) > 0.35 && s.workspace.clearance(b.position) > 0.35;
                for (const Robot& r : s.robots)
                    ok = ok && (r.start.position - a.position).norm() > 0.7 &&
                         (r.goal.position - b.position).norm() > 0.7;
            }
            if (ok)
                s.robots.push_back(robot("r" + std::to_string(i), disc(0.25), a, b, 0.5 + u(rng)));
        }
        if (s.robots.empty())
            continue;
        const LowerBound bound = LowerBound::compute(s);
        auto problem = ProblemFactory::create(s);
        problem->setup()->setPlanner(PlannerFactory::instance().create("RRTConnect", *problem));
        if (problem->setup()->solve(1.0) != ompl::base::PlannerStatus::EXACT_SOLUTION)
            continue;
        problem->setup()->simplifySolution();
        const Plan plan = problem->makePlan(problem->setup()->getSolutionPath());
        if (!problem->validator().isValid(plan))
            continue;
        ++checked;
        EXPECT_LE(bound.makespan, plan.makespan + 1e-9) << s.name;
        EXPECT_LE(bound.sumOfCosts, plan.sumOfCosts() + 1e-9) << s.name;
        for (std::size_t i = 0; i < s.robots.size(); ++i)
            EXPECT_LE(bound.robotSeconds[i], plan.arrivalTime(i) + 1e-9) << s.name << " robot " << i;
    }
    EXPECT_GE(checked, 6);
}

namespace
{
/// Two bays joined by a tunnel x in [-L/2, L/2], |y| <= width / 2; \a bypass opens a second way round below.
Scenario tunnelWorld(double length, double width, double bayDepth, double bayHeight, bool bypass = false)
{
    const double h = 0.5 * length;
    Scenario s = room2(1, 1);
    s.name = "tunnel";
    s.workspace.bounds = aabb({-h - bayDepth, -0.5 * bayHeight, 0}, {h + bayDepth, 0.5 * bayHeight, 0});
    s.workspace.boxes = {
        aabb({-h, 0.5 * width, 0}, {h, 0.5 * bayHeight, 0}),
        aabb({-h, bypass ? -0.5 * bayHeight + 1.0 : -0.5 * bayHeight, 0}, {h, -0.5 * width, 0})};
    s.goalTolerance = 0.0;
    return s;
}
}  // namespace

TEST(LowerBound, SingleFileTunnelCrossedOneDirectionAtATime)
{
    // Discs of r = 0.15 in a 0.5 m tunnel: centres within 0.1 of the axis, so they cannot pass. A and B swap
    // bays: the one that goes second enters after the first has left, so the best is 1.6 + 8 + 8 + 1.6.
    Scenario s = tunnelWorld(8.0, 0.5, 2.4, 4.0);
    s.robots.push_back(robot("A", disc(0.15), pose2(-5.6, 0), pose2(5.6, 0)));
    s.robots.push_back(robot("B", disc(0.15), pose2(5.6, 0), pose2(-5.6, 0)));
    const LowerBound bound = LowerBound::compute(s);
    EXPECT_NEAR(bound.robotSeconds[0], 11.2, 1e-9);
    EXPECT_NEAR(bound.corridorMakespan, 19.2, 1e-6);
    EXPECT_EQ(bound.corridorRobots, 2u);
    EXPECT_DOUBLE_EQ(bound.makespan, bound.corridorMakespan);
    EXPECT_NEAR(bound.sumOfCosts, 2 * 11.2, 1e-9);  // per robot, as before
}

TEST(LowerBound, SingleFileTunnelOneDirectionKeepsItsSpacing)
{
    // Two robots the same way: the second enters no sooner than the first has gone the least gap of two
    // centres in the tunnel, sqrt(0.3^2 - 0.2^2), and leaves that much after it.
    Scenario s = tunnelWorld(8.0, 0.5, 2.4, 4.0);
    s.robots.push_back(robot("A", disc(0.15), pose2(-5.6, 0.8), pose2(5.6, 0.8)));
    s.robots.push_back(robot("B", disc(0.15), pose2(-5.6, -0.8), pose2(5.6, -0.8)));
    const LowerBound bound = LowerBound::compute(s);
    const double approach = std::hypot(1.6, 0.7), gap = std::sqrt(0.09 - 0.04);
    EXPECT_GE(bound.robotSeconds[0], 2 * approach + 8.0);  // round the tunnel's corners
    EXPECT_LE(bound.robotSeconds[0], 2 * approach + 8.0 + 0.01);
    EXPECT_NEAR(bound.corridorMakespan, 2 * approach + 8.0 + gap, 1e-4);
    EXPECT_GT(bound.makespan, bound.robotSeconds[0] + 0.2);
}

TEST(LowerBound, TunnelsRobotsCanPassInOrGoRoundGiveThePerRobotBound)
{
    for (const bool bypass : {false, true})
    {
        // Wide: centres within 0.2 of the axis, 0.4 > 0.3 apart side by side. Narrow with a bypass: no cut.
        Scenario s = tunnelWorld(8.0, bypass ? 0.5 : 0.7, 2.4, 4.0, bypass);
        s.robots.push_back(robot("A", disc(0.15), pose2(-5.6, 0), pose2(5.6, 0)));
        s.robots.push_back(robot("B", disc(0.15), pose2(5.6, 0), pose2(-5.6, 0)));
        const LowerBound bound = LowerBound::compute(s);
        EXPECT_EQ(bound.corridorMakespan, 0.0) << (bypass ? "bypass" : "wide");
        EXPECT_NEAR(bound.makespan, 11.2, 1e-9) << (bypass ? "bypass" : "wide");
    }
}

namespace
{
/// Plans \a s with \a planner for \a seconds; the plan if it is solved and valid.
std::optional<Plan> validPlan(const Scenario& s, const std::string& planner, double seconds)
{
    auto problem = ProblemFactory::create(s);
    if (planner == "CDRRRT")
    {
        auto cdr = CDRRRT::forProblem(*problem);
        cdr->setSeed(5);
        problem->setup()->setPlanner(cdr);
        if (problem->setup()->solve(seconds) != ompl::base::PlannerStatus::EXACT_SOLUTION ||
            !cdr->retimedPlan())
            return std::nullopt;
        Plan plan = *cdr->retimedPlan();
        plan.scenario = s.name;
        for (std::size_t i = 0; i < plan.robots.size(); ++i)
            plan.robots[i].name = s.robots[i].name;
        if (!problem->validator().isValid(plan))
            return std::nullopt;
        return plan;
    }
    problem->setup()->setPlanner(PlannerFactory::instance().create(planner, *problem));
    if (problem->setup()->solve(seconds) != ompl::base::PlannerStatus::EXACT_SOLUTION)
        return std::nullopt;
    problem->setup()->simplifySolution();
    Plan plan = problem->makePlan(problem->setup()->getSolutionPath());
    if (!problem->validator().isValid(plan))
        return std::nullopt;
    return plan;
}

void expectBelow(const LowerBound& bound, const Plan& plan, const std::string& name)
{
    EXPECT_LE(bound.makespan, plan.makespan + 1e-9) << name;
    EXPECT_LE(bound.sumOfCosts, plan.sumOfCosts() + 1e-9) << name;
    for (std::size_t i = 0; i < bound.robotSeconds.size(); ++i)
        EXPECT_LE(bound.robotSeconds[i], plan.arrivalTime(i) + 1e-9) << name << " robot " << i;
}

/// expectBelow() against \a planner's plan of \a s if it finds a valid one in \a seconds; 1 if it did, else
/// 0.
int belowAValidPlan(const LowerBound& bound, const Scenario& s, const std::string& planner, double seconds)
{
    const auto plan = validPlan(s, planner, seconds);
    if (plan)
        expectBelow(bound, *plan, s.name);
    return plan ? 1 : 0;
}
}  // namespace

TEST(LowerBound, NeverAboveAValidPlanOnRandom3DWorlds)
{
    // Walls across the room with a random hole each: the bound sees the detour, a short plan must too.
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int checked = 0, detours = 0;
    for (int world = 0; world < 8; ++world)
    {
        Scenario s = room3(6);
        s.name = "random3_" + std::to_string(world);
        const double x = 2.0 + 1.5 * u(rng), hy = 0.8 + 3.4 * u(rng), hz = 0.8 + 3.4 * u(rng), side = 1.2;
        s.workspace.boxes = {aabb({x, 0, 0}, {x + 0.5, hy, 6}), aabb({x, hy + side, 0}, {x + 0.5, 6, 6}),
                             aabb({x, hy, 0}, {x + 0.5, hy + side, hz}),
                             aabb({x, hy, hz + side}, {x + 0.5, hy + side, 6})};
        const int team = 1 + world % 2;
        for (int i = 0; i < team; ++i)
        {
            const double y = 1.0 + 4.0 * u(rng), z = 1.0 + 4.0 * u(rng);
            s.robots.push_back(robot("r" + std::to_string(i), sphere(0.25), pose3(0.8 + 0.8 * i, y, z),
                                     pose3(5.2 - 0.8 * i, 6.0 - y, 6.0 - z), 0.5 + u(rng)));
        }
        const LowerBound bound = LowerBound::compute(s);
        for (std::size_t i = 0; i < s.robots.size(); ++i)  // never below the straight line (the old bound)
            EXPECT_GE(
                bound.robotSeconds[i] * s.robots[i].maxSpeed,
                (s.robots[i].goal.position - s.robots[i].start.position).norm() - s.goalTolerance - 1e-9);
        for (std::size_t i = 0; i < s.robots.size(); ++i)
            detours += bound.robotSeconds[i] * s.robots[i].maxSpeed >
                       (s.robots[i].goal.position - s.robots[i].start.position).norm() + 0.1;
        checked += belowAValidPlan(bound, s, "RRTConnect", 2.0);
    }
    EXPECT_GE(checked, 5);
    EXPECT_GE(detours, 4);
}

TEST(LowerBound, NeverAboveAValidPlanThroughRandomTunnels)
{
    // Single-file tunnels of random length and width, robots from both bays: the corridor bound (about
    // twice the per-robot one) must stay below what CDR-RRT's retimed plans achieve.
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int checked = 0;
    for (int world = 0; world < 4; ++world)
    {
        const double length = 1.5 + 2.0 * u(rng), width = 0.42 + 0.12 * u(rng);
        Scenario s = tunnelWorld(length, width, 2.0, 3.0);
        s.name = "tunnel_" + std::to_string(world);
        s.goalTolerance = 0.05;
        const double h = 0.5 * length;
        s.robots.push_back(robot("A", disc(0.15), pose2(-h - 1.2, -0.6 + 1.2 * u(rng)), pose2(h + 1.2, 0.7)));
        s.robots.push_back(robot("B", disc(0.15), pose2(h + 1.2, -0.6 + 1.2 * u(rng)), pose2(-h - 1.2, 0.7)));
        if (world % 2)
            s.robots.push_back(robot("C", disc(0.15), pose2(-h - 1.4, -1.0), pose2(h + 1.2, -0.7)));
        const LowerBound bound = LowerBound::compute(s);
        EXPECT_GT(bound.corridorMakespan, bound.robotSeconds[0] + 0.9 * length) << s.name;
        for (double seconds : bound.robotSeconds)  // the per-robot bound (the old one) is kept
            EXPECT_GE(bound.makespan, seconds);
        checked += belowAValidPlan(bound, s, "CDRRRT", 10.0);
    }
    EXPECT_GE(checked, 3);
}

namespace
{
/// Builds one robot's timed polyline at (just under) its top speed, with waits.
class TimedPolyline
{
public:
    TimedPolyline(const Eigen::Vector3d& start, double speed) : speed_(0.999 * speed)
    {
        robot_.waypoints.push_back({0.0, pose3(start.x(), start.y(), start.z())});
    }
    void to(const Eigen::Vector3d& p)
    {
        const Waypoint& last = robot_.waypoints.back();
        const double t = last.time + (p - last.pose.position).norm() / speed_;
        robot_.waypoints.push_back({t, pose3(p.x(), p.y(), p.z())});
    }
    void waitUntil(double t)
    {
        if (t > time())
            robot_.waypoints.push_back({t, robot_.waypoints.back().pose});
    }
    double time() const { return robot_.waypoints.back().time; }
    RobotPlan& robot() { return robot_; }

private:
    RobotPlan robot_;
    double speed_;
};
}  // namespace

namespace
{
/// maze_cross_3d's tunnel as ScenarioFamilies carves it, seen from one bay: the cells where it turns and the
/// points a robot steers by.
struct MazeTunnel
{
    std::vector<Eigen::Vector3d> centres;  ///< first cell, the 8 turns, last cell (from this side)
    Eigen::Vector3d mouth, farMouth;       ///< on the axis, 0.2 m out of the block
    double h = 0.1 - 0.005;                ///< half the centres' cube, 5 mm off the walls

    MazeTunnel(bool fromLeft)
    {
        const double cell = 0.5, x0 = -3.5;
        const std::vector<Eigen::Vector3i> cells{{0, 1, 1}, {3, 1, 1}, {3, 5, 1},  {3, 5, 5},  {7, 5, 5},
                                                 {7, 1, 5}, {7, 1, 3}, {10, 1, 3}, {10, 3, 3}, {13, 3, 3}};
        for (const auto& c : cells)
            centres.emplace_back(x0 + (c.x() + 0.5) * cell, (c.y() + 0.5) * cell, (c.z() + 0.5) * cell);
        mouth = centres.front() - Eigen::Vector3d(0.45, 0.0, 0.0);
        farMouth = centres.back() + Eigen::Vector3d(0.45, 0.0, 0.0);
        if (!fromLeft)
        {
            std::reverse(centres.begin(), centres.end());
            std::swap(mouth, farMouth);
        }
    }
    Eigen::Vector3d in(std::size_t k) const { return (centres[k] - centres[k - 1]).normalized(); }
    Eigen::Vector3d out(std::size_t k) const { return (centres[k + 1] - centres[k]).normalized(); }
    /// Where a robot going this way cuts turn k (the inner edge); the same point for either direction.
    Eigen::Vector3d inner(std::size_t k) const { return centres[k] + h * (out(k) - in(k)); }
    /// The outer corner where a robot going this way waits at turn k.
    Eigen::Vector3d nook(std::size_t k) const
    {
        return centres[k] + h * (in(k)-out(k) - in(k).cross(out(k)));
    }
    /// Where a robot going the other way goes round turn k while one waits in its nook (0.329 m away).
    Eigen::Vector3d passing(std::size_t k) const
    {
        return centres[k] + h * (out(k) + in(k).cross(out(k)) - in(k));
    }
};
}  // namespace

TEST(LowerBound, MazeCross3dRobotsCanPassAtEveryTurnOfTheTunnel)
{
    // Why the single-file corridor bound is not chained through maze_cross_3d's turns: spheres of r = 0.15 in
    // the 0.5 m square tunnel cannot pass on a straight run (centres within a 0.2 m square, diagonal 0.283 <
    // 0.3), but at an L-turn the centres share a 0.2 m cube, diagonal 0.346 > 0.3. One robot waits in the
    // cube's outer corner (deep along its way in, against the way out, low across both) while the other goes
    // round the inner edge on the far side. A plan doing this at each of the 8 turns passes the validator,
    // so no bound may make opposite crossings of the whole tunnel exclusive here (docs/foundation.md).
    const Scenario s = loadScenario(shippedScenario("maze_cross_3d"), 2);
    ASSERT_EQ(s.robots.size(), 2u);
    const double x0 = -3.5;
    const MazeTunnel tunnel(true);  // the validator checks that its cells are free
    const double h = tunnel.h;
    const auto& corners = tunnel.centres;
    const Eigen::Vector3d leftStart = s.robots[0].start.position, rightStart = s.robots[1].start.position;
    const Eigen::Vector3d leftMouth(x0 - 0.5, corners.front().y(), corners.front().z());
    const PlanValidator validator(s);
    const LowerBound bound = LowerBound::compute(s);
    const double speed = s.robots[0].maxSpeed;
    int passed = 0;
    for (std::size_t k = 1; k + 1 < corners.size(); ++k)
    {
        SCOPED_TRACE("turn " + std::to_string(k));
        const Eigen::Vector3d c = corners[k];
        // u: the left robot's way in, v: its way out, w: across both.
        const Eigen::Vector3d u = (corners[k] - corners[k - 1]).normalized();
        const Eigen::Vector3d v = (corners[k + 1] - corners[k]).normalized();
        const Eigen::Vector3d w = u.cross(v);
        const Eigen::Vector3d nook = c + h * (u - v - w);
        // Right robot: along the axis from its bay to one cell past the turn, then round the inner edge.
        TimedPolyline right(rightStart, speed);
        for (std::size_t j = corners.size(); j-- > k + 1;)
            right.to(corners[j]);
        right.to(c + 0.5 * v);
        const double rightAtTurn = right.time();
        right.to(c + 0.5 * v + h * (w - u));
        right.to(c + h * (v + w - u));
        right.to(c - 0.5 * u + h * (v + w));
        right.to(c - 0.5 * u);
        const double rightPast = right.time();
        for (std::size_t j = k; j-- > 0;)
            right.to(corners[j]);
        right.to(leftMouth);
        right.to(s.robots[1].goal.position);
        // Left robot: along the axis into the nook, there until the right one has gone by, then on.
        TimedPolyline left(leftStart, speed);
        left.to(leftMouth);
        for (std::size_t j = 0; j <= k; ++j)
            left.to(corners[j]);
        left.to(nook);
        // The right one waits in its bay until the left one has been in the nook for 0.5 s.
        const double shift = std::max(0.0, left.time() + 0.5 - rightAtTurn);
        for (auto& waypoint : right.robot().waypoints)
            waypoint.time += waypoint.time > 0.0 ? shift : 0.0;
        if (shift > 0.0)
            right.robot().waypoints.insert(right.robot().waypoints.begin() + 1,
                                           {shift, right.robot().waypoints.front().pose});
        left.waitUntil(rightPast + shift + 0.1);
        for (std::size_t j = k; j < corners.size(); ++j)
            left.to(corners[j]);
        left.to(s.robots[0].goal.position);

        Plan plan;
        plan.scenario = s.name;
        plan.dimension = 3;
        plan.robots = {left.robot(), right.robot()};
        plan.robots[0].name = s.robots[0].name;
        plan.robots[1].name = s.robots[1].name;
        plan.makespan = std::max(left.time(), right.time());
        const auto violation = validator.firstViolation(plan);
        EXPECT_FALSE(violation) << (violation ? violation->describe() : std::string());
        // They did pass: at the turn the left one is still on its way in and the right one already past it.
        const double mid = 0.5 * (rightAtTurn + rightPast) + shift;
        EXPECT_LT((plan.robots[0].poseAt(mid, 3).position - nook).norm(), 1e-9);
        EXPECT_GT(plan.robots[1].poseAt(rightPast + shift, 3).position.dot(-u), c.dot(-u) + 0.4);
        expectBelow(bound, plan, s.name);
        passed += !violation;
    }
    EXPECT_EQ(passed, 8);
}

TEST(LowerBound, MazeCross3dSixRobotsPassWhileOneSideWaitsAtThreeTurns)
{
    // maze_cross_3d N = 6 with passes at the turns: one side's three robots go into the nooks of three
    // consecutive turns (the farthest first), the other side's three go round all three inner edges one after
    // the other (0.45 s apart: at a 90 degree bend 0.4 m of arc is only 0.28 m of chord), then the waiters go
    // on. Every such plan (either side waiting, first turn 1..6) passes the validator, and the bound must
    // stay below all of them. The best is 23.7 s (the right side waiting at turns 3-5 from the right),
    // against 33-35 s for CDR-RRT's "one group after the other" (docs/results.md): passes pay here.
    const Scenario s = loadScenario(shippedScenario("maze_cross_3d"), 6);
    ASSERT_EQ(s.robots.size(), 6u);
    const PlanValidator validator(s);
    const LowerBound bound = LowerBound::compute(s);
    const double speed = 0.999 * s.robots[0].maxSpeed, gap = 0.45, margin = 0.1;
    auto length = [](const std::vector<Eigen::Vector3d>& p, std::size_t from, std::size_t to)
    {
        double l = 0.0;
        for (std::size_t i = from; i < to; ++i)
            l += (p[i + 1] - p[i]).norm();
        return l;
    };
    auto timed = [&](const std::vector<Eigen::Vector3d>& p, double depart, std::size_t hold, double until)
    {
        TimedPolyline tp(p[0], s.robots[0].maxSpeed);
        tp.waitUntil(depart);
        for (std::size_t q = 1; q < p.size(); ++q)
        {
            tp.to(p[q]);
            if (q == hold)
                tp.waitUntil(until);
        }
        return tp.robot();
    };
    double best = std::numeric_limits<double>::infinity();
    int valid = 0;
    for (const bool leftWaits : {true, false})
        for (std::size_t a = 1; a + 2 <= 8; ++a)
        {
            SCOPED_TRACE(std::string(leftWaits ? "left" : "right") + " side waits from turn " +
                         std::to_string(a));
            const MazeTunnel t(leftWaits);
            std::vector<std::size_t> waiters, passers;
            for (std::size_t i = 0; i < 6; ++i)
                ((i < 3) == leftWaits ? waiters : passers).push_back(i);
            auto byDistance = [&](std::vector<std::size_t>& ids, const Eigen::Vector3d& m)
            {
                std::sort(ids.begin(), ids.end(),
                          [&](std::size_t x, std::size_t y) {
                              return (s.robots[x].start.position - m).norm() <
                                     (s.robots[y].start.position - m).norm();
                          });
            };
            byDistance(waiters, t.mouth);
            byDistance(passers, t.farMouth);
            // Waiter i (i-th into the tunnel, 0.45 s after the one before) holds in the nook of turn a + 2 -
            // i.
            std::vector<std::vector<Eigen::Vector3d>> wayW(3), wayP(3);
            std::vector<double> departW(3), inNook(3);
            std::vector<std::size_t> hold(3);
            double lastMouth = -1e9;
            for (std::size_t i = 0; i < 3; ++i)
            {
                const std::size_t k = a + 2 - i;
                auto& p = wayW[i];
                p = {s.robots[waiters[i]].start.position, t.mouth};
                for (std::size_t j = 1; j < k; ++j)
                    p.push_back(t.inner(j));
                p.push_back(t.nook(k));
                hold[i] = p.size() - 1;
                for (std::size_t j = k + 1; j <= 8; ++j)
                    p.push_back(t.inner(j));
                p.push_back(t.farMouth);
                p.push_back(s.robots[waiters[i]].goal.position);
                lastMouth = std::max(length(p, 0, 1) / speed, lastMouth + gap);
                departW[i] = lastMouth - length(p, 0, 1) / speed;
                inNook[i] = lastMouth + length(p, 1, hold[i]) / speed;
            }
            // Passer j goes round turns a + 2, a + 1, a once each waiter is in its nook.
            std::vector<double> departP(3);
            std::vector<std::vector<double>> roundTurn(3, std::vector<double>(3));  // [passer][waiter]
            double lastRound = -1e9;
            for (std::size_t j = 0; j < 3; ++j)
            {
                auto& p = wayP[j];
                p = {s.robots[passers[j]].start.position, t.farMouth};
                for (std::size_t k = 8; k > a + 2; --k)
                    p.push_back(t.inner(k));
                const std::size_t first = p.size();
                for (std::size_t i = 0; i < 3; ++i)
                    p.push_back(t.passing(a + 2 - i));
                for (std::size_t k = a - 1; k >= 1; --k)
                    p.push_back(t.inner(k));
                p.push_back(t.mouth);
                p.push_back(s.robots[passers[j]].goal.position);
                double at = std::max(length(p, 0, first) / speed, lastRound + gap);
                for (std::size_t i = 0; i < 3; ++i)
                    at = std::max(at, inNook[i] + margin - length(p, first, first + i) / speed);
                lastRound = at;
                departP[j] = at - length(p, 0, first) / speed;
                for (std::size_t i = 0; i < 3; ++i)
                    roundTurn[j][i] = at + length(p, first, first + i) / speed;
            }
            Plan plan;
            plan.scenario = s.name;
            plan.dimension = 3;
            plan.robots.resize(6);
            for (std::size_t i = 0; i < 3; ++i)
                plan.robots[waiters[i]] = timed(wayW[i], departW[i], hold[i], roundTurn[2][i] + 0.1);
            for (std::size_t j = 0; j < 3; ++j)
                plan.robots[passers[j]] = timed(wayP[j], departP[j], 0, 0.0);
            for (std::size_t r = 0; r < 6; ++r)
            {
                plan.robots[r].name = s.robots[r].name;
                plan.makespan = std::max(plan.makespan, plan.robots[r].waypoints.back().time);
            }
            const auto violation = validator.firstViolation(plan);
            EXPECT_FALSE(violation) << (violation ? violation->describe() : std::string());
            // They pass: each passer goes round each turn while that turn's waiter is in its nook.
            for (std::size_t i = 0; i < 3; ++i)
                for (std::size_t j = 0; j < 3; ++j)
                {
                    EXPECT_LT(
                        (plan.robots[waiters[i]].poseAt(roundTurn[j][i], 3).position - t.nook(a + 2 - i))
                            .norm(),
                        1e-9);
                    EXPECT_LT(
                        (plan.robots[passers[j]].poseAt(roundTurn[j][i], 3).position - t.passing(a + 2 - i))
                            .norm(),
                        1e-9);
                }
            expectBelow(bound, plan, s.name);
            valid += !violation;
            best = std::min(best, plan.makespan);
        }
    EXPECT_EQ(valid, 12);
    EXPECT_LT(best, 24.0);
}

TEST(LowerBound, MazeCross3dCornerCellHoldsFourRobots)
{
    // What a junction capacity may not claim: the centres' region of one of maze_cross_3d's corner cells is
    // not only the 0.2 m cube between the two runs (which holds at most two centres, its max-min distance for
    // three points being 0.2 sqrt 2 = 0.283 < 0.3) but also the ends of both legs inside the cell and the
    // rounded inner edge. Four robots rest there at once: in the outer corner, at the end of the way in, on
    // the inner edge and at the end of the way out, all over 0.315 m apart. (u, v, w) as for the nooks:
    // the way in, the way out, across both.
    Scenario s = loadScenario(shippedScenario("maze_cross_3d"), 4);
    ASSERT_EQ(s.robots.size(), 4u);
    const MazeTunnel t(true);
    const std::array<Eigen::Vector3d, 4> places{
        Eigen::Vector3d(0.095, -0.095, 0.075), Eigen::Vector3d(-0.245, -0.095, -0.095),
        Eigen::Vector3d(-0.14, 0.14, 0.095), Eigen::Vector3d(0.095, 0.245, -0.095)};
    for (std::size_t a = 0; a < places.size(); ++a)
        for (std::size_t b = a + 1; b < places.size(); ++b)
            EXPECT_GT((places[a] - places[b]).norm(), 0.315);
    int held = 0;
    for (std::size_t k = 1; k <= 8; ++k)
    {
        SCOPED_TRACE("turn " + std::to_string(k));
        const Eigen::Vector3d u = t.in(k), v = t.out(k), w = u.cross(v);
        Plan plan;
        plan.scenario = s.name;
        plan.dimension = 3;
        plan.makespan = 1.0;
        for (std::size_t i = 0; i < 4; ++i)
        {
            const Eigen::Vector3d p =
                t.centres[k] + places[i].x() * u + places[i].y() * v + places[i].z() * w;
            s.robots[i].start = s.robots[i].goal = pose3(p.x(), p.y(), p.z());
            RobotPlan robot;
            robot.name = s.robots[i].name;
            robot.waypoints = {{0.0, s.robots[i].start}, {1.0, s.robots[i].start}};
            plan.robots.push_back(robot);
        }
        const auto violation = PlanValidator(s).firstViolation(plan);
        EXPECT_FALSE(violation) << (violation ? violation->describe() : std::string());
        held += !violation;
        // 1 cm further into the inner edge and the third robot touches the wall: the places are tight.
        const Eigen::Vector3d inward =
            t.centres[k] + (places[2].x() - 0.01) * u + (places[2].y() + 0.01) * v + places[2].z() * w;
        s.robots[2].start = s.robots[2].goal = pose3(inward.x(), inward.y(), inward.z());
        plan.robots[2].waypoints = {{0.0, s.robots[2].start}, {1.0, s.robots[2].start}};
        const auto touching = PlanValidator(s).firstViolation(plan);
        ASSERT_TRUE(touching);
        EXPECT_EQ(touching->kind, PlanViolation::Kind::ObstacleContact);
    }
    EXPECT_EQ(held, 8);
}

namespace
{
/// A 2D chain of three single-file runs of width \a w joined by square rooms of side \a room where robots can
/// pass: from the left bay [0, 2] along x (length \a a), up along y (\a b) from the first room, along x
/// (\a c) from the second room into the right bay (2 m deep). The runs' axes: y = 1 + w/2, x = 2 + a +
/// room/2, y = top. Walls are boxes filling the block.
struct RunChain
{
    double a, b, c, room, w;
    double x1 = 2.0, y1 = 1.0;
    double xr() const { return x1 + a; }                   // the rooms' left side
    double xc() const { return xr() + 0.5 * room; }        // the vertical run's axis
    double r1lo() const { return y1 + 0.5 * (w - room); }  // the first room's bottom
    double r1hi() const { return r1lo() + room; }
    double y2() const { return r1hi() + b; }  // the second room's bottom
    double top() const { return y2() + 0.5 * room; }
    double x2() const { return xr() + room + c; }
    double height() const { return y2() + room + 1.0; }

    Scenario scenario() const
    {
        Scenario s = room2(x2() + 2.0, height());
        s.name = "run_chain";
        const double h = height(), hw = 0.5 * w;
        s.workspace.boxes = {aabb({x1, 0, 0}, {xr(), y1, 0}),
                             aabb({x1, y1 + w, 0}, {xr(), h, 0}),
                             aabb({xr(), 0, 0}, {xr() + room, r1lo(), 0}),
                             aabb({xr() + room, 0, 0}, {x2(), top() - hw, 0}),
                             aabb({xr(), r1hi(), 0}, {xc() - hw, y2(), 0}),
                             aabb({xc() + hw, r1hi(), 0}, {xr() + room, y2(), 0}),
                             aabb({xr(), y2() + room, 0}, {xr() + room, h, 0}),
                             aabb({xr() + room, top() + hw, 0}, {x2(), h, 0})};
        s.goalTolerance = 0.05;
        return s;
    }
};

LowerBound plainBound(const Scenario& s)
{
    LowerBound::Options options;
    options.chainCorridors = false;
    return LowerBound::compute(s, options);
}
}  // namespace

TEST(LowerBound, ChainedRunsAddTheWayFromOneRunToTheNext)
{
    // Discs of r = 0.15 in 0.5 m runs of 2, 2.25 and 3 m joined by 1 m rooms. A robot that must cross all
    // three leaves each before it last enters the next, so it reaches the middle run no sooner than its
    // bay's way in, the first run and the way from its end face to the next run's (both faces are centre
    // regions of width 0.2: sqrt 2 * 0.4 apart). A and B swap bays: A first on the middle run is best, then
    // B enters it as A leaves and goes on through the first room and run: 1 + 2 + d + 2 * 2.25 + d + 2 +
    // 0.95.
    const RunChain chain{2.0, 2.25, 3.0, 1.0, 0.5};
    Scenario s = chain.scenario();
    const double axisLow = chain.y1 + 0.25, axisTop = chain.top();
    s.robots.push_back(robot("A", disc(0.15), pose2(1.0, axisLow), pose2(chain.x2() + 1.0, axisTop)));
    s.robots.push_back(robot("B", disc(0.15), pose2(chain.x2() + 1.0, axisTop), pose2(1.0, axisLow)));
    const LowerBound bound = LowerBound::compute(s), plain = plainBound(s);
    const double g = 0.15 * (1.0 - 1e-6), d = std::sqrt(2.0) * (0.5 * (chain.room - chain.w) + g);
    EXPECT_NEAR(bound.makespan, 1.0 + 2.0 + d + 2 * 2.25 + d + 2.0 + 0.95, 1e-6);
    EXPECT_GT(bound.makespan, plain.makespan + 0.2);  // every run on its own loses part of the ways between
    EXPECT_EQ(bound.sumOfCosts, plain.sumOfCosts);

    // They pass in the second room: B waits in its upper left corner while A comes up and goes on, then B
    // goes down. The validator accepts it, and the bound is below.
    const PlanValidator validator(s);
    const Eigen::Vector3d low(chain.xr(), axisLow, 0), up(chain.xc(), chain.r1hi(), 0),
        upTop(chain.xc(), chain.y2(), 0), right(chain.xr() + chain.room, axisTop, 0),
        nook(chain.xr() + 0.2, chain.y2() + chain.room - 0.2, 0);
    TimedPolyline a(s.robots[0].start.position, 1.0), b(s.robots[1].start.position, 1.0);
    for (const Eigen::Vector3d& p : {Eigen::Vector3d(chain.x1, axisLow, 0), low, up, upTop, right})
        a.to(p);
    const double aPast = a.time();
    a.to({chain.x2(), axisTop, 0});
    a.to(s.robots[0].goal.position);
    b.to({chain.x2(), axisTop, 0});
    b.to(right);
    b.to(nook);
    EXPECT_LT(b.time() + 0.5, aPast - 1.0);  // in the corner well before A comes up
    b.waitUntil(aPast + 0.05);
    for (const Eigen::Vector3d& p : {upTop, up, low, Eigen::Vector3d(chain.x1, axisLow, 0)})
        b.to(p);
    b.to(s.robots[1].goal.position);
    Plan plan;
    plan.scenario = s.name;
    plan.dimension = 2;
    plan.robots = {a.robot(), b.robot()};
    plan.robots[0].name = "A";
    plan.robots[1].name = "B";
    plan.makespan = std::max(a.time(), b.time());
    const auto violation = validator.firstViolation(plan);
    EXPECT_FALSE(violation) << (violation ? violation->describe() : std::string());
    expectBelow(bound, plan, s.name);
    EXPECT_LT(plan.makespan, bound.makespan + 2.0);
}

TEST(LowerBound, NeverAboveAValidPlanThroughRandomChainsOfRuns)
{
    // Random chains of three single-file runs joined by rooms, two or three robots from both bays: the
    // chained bound is never below the one of every run on its own, and never above CDR-RRT's valid plans.
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    std::mt19937 rng(23);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int checked = 0, stronger = 0;
    for (int world = 0; world < 4; ++world)
    {
        const RunChain chain{1.0 + 1.5 * u(rng), 1.0 + 1.5 * u(rng), 1.0 + 1.5 * u(rng), 0.9 + 0.4 * u(rng),
                             0.42 + 0.12 * u(rng)};
        Scenario s = chain.scenario();
        s.name = "run_chain_" + std::to_string(world);
        const double low = chain.y1 + 0.5 * chain.w, top = chain.top(), far = chain.x2() + 1.0;
        s.robots.push_back(robot("A", disc(0.15), pose2(1.0, low + 0.6 * u(rng)), pose2(far, top + 0.6)));
        s.robots.push_back(robot("B", disc(0.15), pose2(far, top - 0.6 * u(rng)), pose2(1.0, low + 0.8)));
        if (world % 2)
            s.robots.push_back(robot("C", disc(0.15), pose2(0.6, low + 1.4), pose2(far, top - 0.7)));
        const LowerBound bound = LowerBound::compute(s), plain = plainBound(s);
        EXPECT_GE(bound.makespan, plain.makespan) << s.name;
        stronger += bound.makespan > plain.makespan + 0.05;
        checked += belowAValidPlan(bound, s, "CDRRRT", 10.0);
    }
    EXPECT_GE(checked, 3);
    EXPECT_GE(stronger, 3);
}

TEST(LowerBound, MazeCross3dChainedRunsRaiseTheBound)
{
    // maze_cross_3d's 9 straight runs are single-file and each a cut; every robot crosses them in order, so
    // each run's release and tail include the runs before and after it and the corner cells between (box
    // distances of the end faces, 0.21 m, where the cell search loses most of it). Robots can pass at the
    // turns, so the runs stay separate schedules; the 12 passing plans of
    // MazeCross3dSixRobotsPassWhileOneSideWaitsAtThreeTurns (23.6 - 23.7 s) stay above.
    for (const int n : {2, 4, 6})
    {
        const Scenario s = loadScenario(shippedScenario("maze_cross_3d"), n);
        const LowerBound bound = LowerBound::compute(s), plain = plainBound(s);
        EXPECT_GT(bound.makespan, plain.makespan + 0.5) << n;
        EXPECT_LT(bound.makespan, 23.6) << n;
        EXPECT_EQ(bound.corridorRobots, static_cast<std::size_t>(n)) << n;
    }
}
