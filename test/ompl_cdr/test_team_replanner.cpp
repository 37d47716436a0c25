// Team re-planning (prioritized planning in space-time in orders taken from the plan): a robot of the
// later group waits in a bay while the first group passes, instead of the groups going one after the
// other; always valid, executable with delays, deterministic; a robot that stays put is one of the team; its
// graphs stop with the stop condition.

#include <gtest/gtest.h>

#include <random>
#include <sstream>

#include "FoundationTestUtil.h"
#include "ompl_cdr/FreeSpaceGraph.h"
#include "ompl_cdr/PlanIO.h"
#include "ompl_cdr/PlanReplay.h"
#include "ompl_cdr/ProblemFactory.h"
#include "ompl_cdr/TeamReplanner.h"

using namespace ompl_cdr;
using namespace ompl_cdr::test;

namespace
{
/// A 14 x 4 room split by a single-file corridor (y in [1.6, 2.4], x in [4, 10]) with one bay off its upper
/// side (x in [8.6, 9.4], up to y = 3.2). A1 and A2 go from the left through the corridor to the right; B
/// goes from the right to the left.
Scenario bayCorridor()
{
    Scenario s = room2(14, 4);
    s.name = "bay_corridor";
    s.workspace.boxes.push_back(aabb({4, 0, 0}, {10, 1.6, 0}));
    s.workspace.boxes.push_back(aabb({4, 2.4, 0}, {8.6, 4, 0}));
    s.workspace.boxes.push_back(aabb({9.4, 2.4, 0}, {10, 4, 0}));
    s.workspace.boxes.push_back(aabb({8.6, 3.2, 0}, {9.4, 4, 0}));
    s.robots.push_back(robot("A1", disc(0.3), pose2(1, 1.5), pose2(12.5, 1.0)));
    s.robots.push_back(robot("A2", disc(0.3), pose2(1, 2.5), pose2(12.5, 3.0)));
    s.robots.push_back(robot("B", disc(0.3), pose2(12.5, 2), pose2(1.5, 2)));
    return s;
}

/// One group after the other: A2 follows A1 a second behind, B waits at its start until A2 is out.
Plan oneGroupAfterTheOther(const Scenario& s)
{
    RobotPlan a1 = trajectory("A1", {pose2(1, 1.5), pose2(3.5, 2), pose2(10.5, 2), pose2(12.5, 1.0)});
    RobotPlan a2 =
        trajectory("A2", {pose2(1, 2.5), pose2(3.5, 2), pose2(10.5, 2), pose2(12.5, 3.0)}, 1.0, 1.0);
    a2.waypoints.insert(a2.waypoints.begin(), {0.0, pose2(1, 2.5)});
    RobotPlan b = trajectory("B", {pose2(12.5, 2), pose2(10.5, 2), pose2(3.5, 2), pose2(1.5, 2)}, 1.0, 12.0);
    b.waypoints.insert(b.waypoints.begin(), {0.0, pose2(12.5, 2)});
    return planOf(s, {a1, a2, b});
}

/// The corridor's centre line and the bay's spur (what a workspace skeleton gives).
std::vector<Eigen::Vector3d> skeletonPoints()
{
    std::vector<Eigen::Vector3d> points;
    for (double x = 0.5; x <= 13.5 + 1e-9; x += 0.25)
        points.emplace_back(x, 2.0, 0.0);
    for (double y = 2.25; y <= 2.75 + 1e-9; y += 0.25)
        points.emplace_back(9.0, y, 0.0);
    return points;
}

void expectValid(const MultiRobotProblem& problem, const Plan& plan)
{
    const auto v = problem.validator().firstViolation(plan);
    EXPECT_FALSE(v) << v->describe();
}
}  // namespace

TEST(TeamReplanner, LaterGroupWaitsInTheBayWhileTheFirstPasses)
{
    const Scenario s = bayCorridor();
    auto problem = ProblemFactory::create(s);
    const Plan plan = oneGroupAfterTheOther(s);
    expectValid(*problem, plan);
    EXPECT_NEAR(plan.makespan, 23.0, 1e-9);

    TeamReplanner::Report report;
    const auto team = TeamReplanner::forProblem(*problem, skeletonPoints(), {}).replan(plan, report);
    ASSERT_TRUE(team);
    EXPECT_GE(report.accepted, 0);
    EXPECT_GE(report.complete, 1u);
    EXPECT_GT(report.wallVertices, 0u);
    EXPECT_EQ(report.makespanBefore, plan.makespan);
    EXPECT_EQ(report.makespanAfter, team->makespan);
    // Two orders (A1 A2 B by arrival = A's group first; B first), each on a lattice through its first
    // robot's start: the lattice's phase decides where robots can wait and pass.
    ASSERT_EQ(report.orders, 2u);
    ASSERT_EQ(report.anchors.size(), 2u);
    EXPECT_EQ(report.anchors[0], s.robots[0].start.position);
    EXPECT_EQ(report.anchors[1], s.robots[2].start.position);
    // B cannot get through before A1 and A2 (single file), so it must pass them in the bay: it is there
    // (above the corridor) while A2 goes by, and arrives seconds earlier than after A2 is out.
    EXPECT_LT(team->makespan, plan.makespan - 3.0);
    const RobotPlan& b = team->robots[2];
    bool inBay = false;
    for (double t = 0.0; t < team->makespan; t += 0.05)
        inBay = inBay || b.poseAt(t, 2).position.y() > 2.45;
    EXPECT_TRUE(inBay);
    expectValid(*problem, *team);
    // With precedences: random delays that respect them keep every execution valid.
    std::mt19937 rng(5);
    PlanReplay replay;
    for (int k = 0; k < 20; ++k)
        expectValid(*problem, replay.run(*team, rng));

    // The same input gives the same plan.
    TeamReplanner::Report again;
    const auto twice = TeamReplanner::forProblem(*problem, skeletonPoints(), {}).replan(plan, again);
    ASSERT_TRUE(twice);
    EXPECT_EQ(twice->makespan, team->makespan);
    EXPECT_EQ(again.expansions, report.expansions);
    std::ostringstream first, second;
    writePlan(*team, first);
    writePlan(*twice, second);
    EXPECT_EQ(second.str(), first.str());
}

TEST(TeamReplanner, NoBudgetOrNoGainNothing)
{
    const Scenario s = bayCorridor();
    auto problem = ProblemFactory::create(s);
    const Plan plan = oneGroupAfterTheOther(s);
    TeamReplanner::Options options;
    options.expansions = 0;
    TeamReplanner::Report report;
    EXPECT_FALSE(TeamReplanner::forProblem(*problem, skeletonPoints(), options).replan(plan, report));
    EXPECT_EQ(report.orders, 0u);
    EXPECT_EQ(report.makespanAfter, plan.makespan);

    // A has the room to itself: the straight lines are as early as it gets.
    Scenario alone = room2(10, 4);
    alone.robots.push_back(robot("A", disc(0.3), pose2(1, 2), pose2(9, 2)));
    auto single = ProblemFactory::create(alone);
    const Plan straight = planOf(alone, {trajectory("A", {pose2(1, 2), pose2(9, 2)})});
    EXPECT_FALSE(TeamReplanner::forProblem(*single, {}, {}).replan(straight, report));
    EXPECT_EQ(report.accepted, -1);
}

TEST(TeamReplanner, WallPointsAreFreeAndTouchAWall)
{
    const Scenario s = bayCorridor();
    auto problem = ProblemFactory::create(s);
    const CollisionChecker& checker = *problem->checker();
    const auto points = TeamReplanner::wallPoints(checker, 0, skeletonPoints(), 2, 0.6);
    ASSERT_FALSE(points.empty());
    bool bayCorner = false;
    for (const Eigen::Vector3d& p : points)
    {
        EXPECT_TRUE(checker.sweptFree(0, p, p));
        // Within a few millimetres of contact along some axis.
        bool touches = false;
        for (int a = 0; a < 2; ++a)
            for (double sign : {-1.0, 1.0})
            {
                Eigen::Vector3d q = p;
                q[a] += sign * 0.01;
                touches = touches || !checker.sweptFree(0, q, q);
            }
        EXPECT_TRUE(touches) << p.transpose();
        bayCorner = bayCorner || (p - Eigen::Vector3d(8.9, 2.9, 0)).norm() < 0.01 ||
                    (p - Eigen::Vector3d(9.1, 2.9, 0)).norm() < 0.01;
    }
    EXPECT_TRUE(bayCorner);
}

TEST(TeamReplanner, AGainBelowTheBarIsNotSearchedFor)
{
    // The bay plan gains about 4 of 23 s. Asking for more than B alone could gain (B's corridor run is
    // ~11 s, so it cannot arrive before ~11 s whatever the others do) ends every order before any search.
    const Scenario s = bayCorridor();
    auto problem = ProblemFactory::create(s);
    const Plan plan = oneGroupAfterTheOther(s);
    TeamReplanner::Options options;
    options.minRelativeGain = 0.6;  // arrive before 9.2 s
    TeamReplanner::Report report;
    EXPECT_FALSE(TeamReplanner::forProblem(*problem, skeletonPoints(), options).replan(plan, report));
    EXPECT_EQ(report.expansions, 0u);
    EXPECT_EQ(report.complete, 0u);
    EXPECT_GE(report.orders, 1u);

    // A bar the bay plan clears leaves it found.
    options.minRelativeGain = 0.1;
    const auto team = TeamReplanner::forProblem(*problem, skeletonPoints(), options).replan(plan, report);
    ASSERT_TRUE(team);
    EXPECT_LT(team->makespan, 0.9 * plan.makespan);
    expectValid(*problem, *team);
}

TEST(TeamReplanner, ARobotThatStaysPutIsAMemberOfTheTeam)
{
    // The bay corridor with a fourth robot C parked out of the way, start = goal: its plan is its one
    // waypoint at t = 0 (as cdr_plan writes a robot that never moves). It used to turn the team re-plan
    // off for everyone; now the others are re-planned as without it and C stays where it is.
    Scenario s = bayCorridor();
    s.robots.push_back(robot("C", disc(0.3), pose2(13.5, 0.5), pose2(13.5, 0.5)));
    auto problem = ProblemFactory::create(s);
    const Plan base = oneGroupAfterTheOther(bayCorridor());
    RobotPlan c;
    c.name = "C";
    c.waypoints.push_back({0.0, pose2(13.5, 0.5)});
    Plan plan = planOf(s, {base.robots[0], base.robots[1], base.robots[2], c});
    expectValid(*problem, plan);

    TeamReplanner::Report report;
    const auto team = TeamReplanner::forProblem(*problem, skeletonPoints(), {}).replan(plan, report);
    ASSERT_TRUE(team);
    expectValid(*problem, *team);
    EXPECT_LT(team->makespan, plan.makespan - 3.0);
    // The same two orders on the same lattices as without C: C, arriving at t = 0, neither leads an
    // order nor anchors its lattice.
    ASSERT_EQ(report.orders, 2u);
    ASSERT_EQ(report.anchors.size(), 2u);
    EXPECT_EQ(report.anchors[0], s.robots[0].start.position);
    EXPECT_EQ(report.anchors[1], s.robots[2].start.position);
    // Nobody passes C, so it never leaves its place (no detour out and back to "arrive").
    const RobotPlan& parked = team->robots[3];
    ASSERT_FALSE(parked.waypoints.empty());
    for (const Waypoint& w : parked.waypoints)
        EXPECT_EQ(w.pose.position, s.robots[3].start.position) << w.time;
    EXPECT_EQ(team->arrivalTime(3), 0.0);
}

TEST(FreeSpaceGraph, StopEndsTheGuidesAndTheAddedPoints)
{
    // The team re-plan builds its graphs under the planner's stop condition, which must also end the guide
    // and wall points (each a swept check and a neighbour search; thousands on a big map), not only the
    // lattice.
    const Scenario s = bayCorridor();
    auto problem = ProblemFactory::create(s);
    const Eigen::AlignedBox3d bounds = problem->space()->positionBounds(0);
    const Eigen::Vector3d anchor = s.robots[0].start.position;
    const auto guides = skeletonPoints();
    const std::size_t maxLattice = 1000;
    const FreeSpaceGraph lattice(problem->checker(), 0, bounds, 2, 0.6, anchor, {}, maxLattice, {});
    FreeSpaceGraph full(problem->checker(), 0, bounds, 2, 0.6, anchor, guides, maxLattice, {});
    ASSERT_TRUE(full.complete());
    ASSERT_GT(full.size(), lattice.size());  // the bay's guide points are off the lattice

    // The lattice (about 140 points) asks once; stopped from the next question on, no guide is added.
    int calls = 0;
    const FreeSpaceGraph stopped(problem->checker(), 0, bounds, 2, 0.6, anchor, guides, maxLattice,
                                 [&calls] { return ++calls > 1; });
    EXPECT_FALSE(stopped.complete());
    EXPECT_EQ(stopped.size(), lattice.size());

    const auto walls = TeamReplanner::wallPoints(*problem->checker(), 0, guides, 2, full.spacing());
    ASSERT_FALSE(walls.empty());
    const std::size_t before = full.size();
    EXPECT_EQ(full.addPoints(walls, 0.3, [] { return true; }), 0u);
    EXPECT_EQ(full.size(), before);
    EXPECT_GT(full.addPoints(walls, 0.3, {}), 0u);
}
