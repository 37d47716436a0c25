// Makespan lower bounds: exact against a hand-computed detour, never above a plan the validator accepts.

#include <gtest/gtest.h>

#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <cmath>
#include <random>

#include "FoundationTestUtil.h"
#include "ompl_cdr/LowerBound.h"
#include "ompl_cdr/PlannerFactory.h"
#include "ompl_cdr/ProblemFactory.h"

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

TEST(LowerBound, ThreeDimensionsUseTheStraightLine)
{
    Scenario s = room3(10);
    s.goalTolerance = 0.05;
    s.robots.push_back(robot("A", sphere(0.3), pose3(1, 1, 1), pose3(4, 5, 1)));
    const LowerBound bound = LowerBound::compute(s);
    EXPECT_NEAR(bound.makespan, 5.0 - 0.05, 1e-12);
    EXPECT_EQ(bound.method[0], "straight_line");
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
