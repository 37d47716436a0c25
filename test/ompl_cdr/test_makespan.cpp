// Makespan of hand-computed composite paths, and the plan timing derived from it.

#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>
#include <ompl/geometric/PathGeometric.h>

#include "FoundationTestUtil.h"
#include "ompl_cdr/Makespan.h"
#include "ompl_cdr/ProblemFactory.h"

using namespace ompl_cdr;
using namespace ompl_cdr::test;

namespace
{
ompl::geometric::PathGeometric pathThrough(const MultiRobotProblem& p,
                                           const std::vector<std::vector<Pose>>& states)
{
    ompl::geometric::PathGeometric path(p.spaceInformation());
    ompl::base::ScopedState<> s(p.space());
    for (const auto& poses : states)
    {
        for (unsigned int i = 0; i < poses.size(); ++i)
            p.space()->setPose(s.get(), i, poses[i]);
        path.append(s.get());
    }
    return path;
}
}  // namespace

TEST(FoundationMakespan, SlowestRobotSetsEachSegment)
{
    Scenario s = room2(20, 20);
    s.robots.push_back(robot("fast", disc(0.2), pose2(1, 1), pose2(5, 6), 1.0));
    s.robots.push_back(robot("slow", disc(0.2), pose2(1, 10), pose2(4, 10), 0.5));
    auto p = ProblemFactory::create(s);
    // segment 1: fast moves (1,1)->(4,5) = 5 m -> 5 s; slow moves 1 m at 0.5 m/s -> 2 s  => 5 s
    // segment 2: fast moves 1 m -> 1 s; slow moves 2 m -> 4 s                              => 4 s
    // yaw changes do not count for discs
    auto path = pathThrough(
        *p,
        {{pose2(1, 1), pose2(1, 10)}, {pose2(4, 5, 2.0), pose2(2, 10)}, {pose2(5, 5), pose2(4, 10, -1.0)}});
    EXPECT_DOUBLE_EQ(p->makespan().segmentDuration(*p->space(), path.getState(0), path.getState(1)), 5.0);
    EXPECT_DOUBLE_EQ(p->makespan().pathMakespan(*p->space(), path), 9.0);
    // the OMPL objective sums the same segments
    const auto objective = p->setup()->getOptimizationObjective();
    ASSERT_TRUE(objective);
    EXPECT_NEAR(path.cost(objective).value(), 9.0, 1e-12);
    // the timed plan: both robots share the times 0, 5, 9
    const Plan plan = p->makePlan(path);
    EXPECT_DOUBLE_EQ(plan.makespan, 9.0);
    ASSERT_EQ(plan.robots.size(), 2u);
    for (const RobotPlan& r : plan.robots)
    {
        ASSERT_EQ(r.waypoints.size(), 3u);
        EXPECT_DOUBLE_EQ(r.waypoints[0].time, 0.0);
        EXPECT_DOUBLE_EQ(r.waypoints[1].time, 5.0);
        EXPECT_DOUBLE_EQ(r.waypoints[2].time, 9.0);
    }
    EXPECT_DOUBLE_EQ(plan.robots[1].waypoints[2].pose.position.x(), 4.0);
}

TEST(FoundationMakespan, RotationCountsForBoxesAtTheAngularSpeed)
{
    Scenario s = room2(20, 20);
    s.robots.push_back(robot("box", box(0.5, 0.1), pose2(2, 2), pose2(2.5, 2, M_PI / 2)));
    s.robots.push_back(robot("disc", disc(0.2), pose2(5, 5), pose2(5.5, 5, M_PI)));
    ProblemOptions o;
    o.angularSpeed = 0.5;  // rad/s
    auto p = ProblemFactory::create(s, o);
    // box: 0.5 m at 1 m/s = 0.5 s, a quarter turn at 0.5 rad/s = pi s; the disc's half turn is free.
    auto path = pathThrough(*p, {{pose2(2, 2), pose2(5, 5)}, {pose2(2.5, 2, M_PI / 2), pose2(5.5, 5, M_PI)}});
    EXPECT_NEAR(p->makespan().pathMakespan(*p->space(), path), M_PI, 1e-12);
    // rotation is free with an infinite angular speed
    MakespanMetric free(s, std::numeric_limits<double>::infinity());
    EXPECT_NEAR(free.pathMakespan(*p->space(), path), 0.5, 1e-12);
    // turning the short way round: from 170 deg to -170 deg is 20 deg
    auto wrap = pathThrough(
        *p, {{pose2(2, 2, 170 * M_PI / 180), pose2(5, 5)}, {pose2(2, 2, -170 * M_PI / 180), pose2(5, 5)}});
    EXPECT_NEAR(p->makespan().pathMakespan(*p->space(), wrap), (20 * M_PI / 180) / 0.5, 1e-9);
}

TEST(FoundationMakespan, ThreeDimensionalSpheres)
{
    Scenario s = room3(10);
    s.robots.push_back(robot("a", sphere(0.2), pose3(1, 1, 1), pose3(3, 3, 2), 2.0));
    s.robots.push_back(robot("b", sphere(0.2), pose3(5, 5, 5), pose3(5, 5, 8), 1.0));
    auto p = ProblemFactory::create(s);
    // a: 3 m at 2 m/s = 1.5 s; b: 3 m at 1 m/s = 3 s
    auto path = pathThrough(*p, {{pose3(1, 1, 1), pose3(5, 5, 5)}, {pose3(3, 3, 2), pose3(5, 5, 8)}});
    EXPECT_DOUBLE_EQ(p->makespan().pathMakespan(*p->space(), path), 3.0);
}
