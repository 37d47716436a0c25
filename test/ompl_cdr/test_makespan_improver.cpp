// Anytime makespan improvement: the critical robot re-planned in space-time among the others' fixed
// trajectories; never longer, always valid, executable with delays, deterministic.

#include <gtest/gtest.h>

#include <ompl/util/Console.h>
#include <filesystem>
#include <random>

#include "FoundationTestUtil.h"
#include "ompl_cdr/MakespanImprover.h"
#include "ompl_cdr/PlanReplay.h"
#include "ompl_cdr/ProblemFactory.h"
#include "ompl_cdr/planners/CDRRRT.h"

using namespace ompl_cdr;
using namespace ompl_cdr::test;

namespace
{
/// A crosses a 10 x 6 room left to right at y = 3; B crosses it bottom to top at x = 5 after waiting
/// 2 s, so it passes A's line at t = 4.5 s, when A going straight would be there too.
Scenario crossing()
{
    Scenario s = room2(10, 6);
    s.name = "crossing";
    s.robots.push_back(robot("A", disc(0.3), pose2(0.5, 3), pose2(9.5, 3)));
    s.robots.push_back(robot("B", disc(0.3), pose2(5, 0.5), pose2(5, 5.5)));
    return s;
}

/// A detours over the top of the room to keep clear of B.
Plan detourPlan(const Scenario& s)
{
    RobotPlan b = trajectory("B", {pose2(5, 0.5), pose2(5, 5.5)}, 1.0, 2.0);
    b.waypoints.insert(b.waypoints.begin(), {0.0, pose2(5, 0.5)});
    return planOf(s, {trajectory("A", {pose2(0.5, 3), pose2(2, 0.4), pose2(8, 0.4), pose2(9.5, 3)}), b});
}

void expectValid(const MultiRobotProblem& problem, const Plan& plan)
{
    const auto v = problem.validator().firstViolation(plan);
    EXPECT_FALSE(v) << v->describe();
}

/// Replays \a plan with random delays that respect its precedences: every execution is valid.
void expectExecutableWithDelays(const MultiRobotProblem& problem, const Plan& plan, int replays)
{
    std::mt19937 rng(11);
    PlanReplay replay;
    for (int k = 0; k < replays; ++k)
        expectValid(problem, replay.run(plan, rng));
}
}  // namespace

TEST(MakespanImprover, ReplansTheCriticalRobotEarlierAndValid)
{
    const Scenario s = crossing();
    auto problem = ProblemFactory::create(s);
    const Plan plan = detourPlan(s);
    expectValid(*problem, plan);
    auto first = Retimer::forProblem(*problem).retime(plan);
    ASSERT_TRUE(first);
    EXPECT_GT(first->makespan, 11.0);  // the detour
    MakespanImprover::Report report;
    const Plan improved = MakespanImprover::forProblem(*problem, {}).improve(*first, report);
    EXPECT_GE(report.accepted, 1u);
    EXPECT_EQ(report.makespanBefore, first->makespan);
    EXPECT_EQ(report.makespanAfter, improved.makespan);
    // Nearly straight across (9 s at 1 m/s, lattice corners cut), never through B.
    EXPECT_LT(improved.makespan, 9.0 * 1.05);
    EXPECT_GE(improved.makespan, 9.0 - 1e-9);
    expectValid(*problem, improved);
    expectExecutableWithDelays(*problem, improved, 20);

    // The same input gives the same plan.
    const Plan again = MakespanImprover::forProblem(*problem, {}).improve(*first, report);
    ASSERT_EQ(again.robots.size(), improved.robots.size());
    for (std::size_t i = 0; i < again.robots.size(); ++i)
    {
        ASSERT_EQ(again.robots[i].waypoints.size(), improved.robots[i].waypoints.size());
        for (std::size_t k = 0; k < again.robots[i].waypoints.size(); ++k)
            EXPECT_EQ(again.robots[i].waypoints[k].time, improved.robots[i].waypoints[k].time);
        EXPECT_EQ(again.robots[i].precedences, improved.robots[i].precedences);
    }
}

TEST(MakespanImprover, NoBudgetNoChange)
{
    const Scenario s = crossing();
    auto problem = ProblemFactory::create(s);
    const auto first = Retimer::forProblem(*problem).retime(detourPlan(s));
    ASSERT_TRUE(first);
    MakespanImprover::Options options;
    options.expansions = 0;
    MakespanImprover::Report report;
    const Plan same = MakespanImprover::forProblem(*problem, options).improve(*first, report);
    EXPECT_EQ(same.makespan, first->makespan);
    EXPECT_EQ(report.replans, 0u);
}

TEST(MakespanImprover, CdrrrtAnytimeNoLongerValidExecutableAndDeterministic)
{
    if (!std::filesystem::exists(test::shippedScenario("open_cross")))
        GTEST_SKIP() << "scenarios/ not found under " << OMPL_CDR_SOURCE_DIR;
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    auto solve = [](unsigned int budget)
    {
        auto problem = ProblemFactory::fromFile(test::shippedScenario("open_cross"), 6);
        auto planner = CDRRRT::forProblem(*problem);
        planner->setSeed(2);
        planner->params().setParam("anytime_budget", std::to_string(budget));
        problem->setup()->setPlanner(planner);
        EXPECT_EQ(problem->setup()->solve(20.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
        EXPECT_TRUE(planner->retimedPlan());
        Plan plan = planner->retimedPlan().value_or(Plan{});
        plan.scenario = problem->scenario().name;
        for (std::size_t i = 0; i < plan.robots.size(); ++i)
            plan.robots[i].name = problem->scenario().robots[i].name;
        ompl::base::PlannerData data(problem->spaceInformation());
        planner->getPlannerData(data);
        return std::make_tuple(problem, plan, data.properties);
    };
    const auto [problem0, first, properties0] = solve(0);
    const auto [problem, improved, properties] = solve(50);
    EXPECT_LE(improved.makespan, first.makespan + 1e-9);
    EXPECT_NEAR(std::stod(properties.at("anytime makespan before REAL")), first.makespan, 1e-4);
    EXPECT_NEAR(std::stod(properties.at("anytime makespan after REAL")), improved.makespan, 1e-4);
    expectValid(*problem, improved);
    expectExecutableWithDelays(*problem, improved, 10);
    const auto& path = problem->setup()->getSolutionPath();
    EXPECT_NEAR(problem->makePlan(path).makespan, improved.makespan, 1e-6 * improved.makespan);

    const auto [problem2, again, properties2] = solve(50);
    EXPECT_EQ(again.makespan, improved.makespan);
    EXPECT_EQ(properties2.at("anytime accepted INTEGER"), properties.at("anytime accepted INTEGER"));
}
