// Per-robot path shortening of retimed plans: never longer, always valid, shorter where a robot's own
// detour is free to cut; CDR-RRT's own retimed plan is what it returns, also on a repeated solve().

#include <gtest/gtest.h>

#include <ompl/util/Console.h>
#include <filesystem>
#include <limits>
#include <memory>

#include "FoundationTestUtil.h"
#include "ompl_cdr/PlanShortener.h"
#include "ompl_cdr/PlannerFactory.h"
#include "ompl_cdr/ProblemFactory.h"
#include "ompl_cdr/WorkspaceSkeleton.h"
#include "ompl_cdr/planners/CDRRRT.h"

using namespace ompl_cdr;
using namespace ompl_cdr::test;

namespace
{
/// A detours over the top of a 10 x 6 room while B goes straight along the bottom; with \a block, a box in
/// the middle of the room forbids A's straight line.
Scenario detour(const RobotGeometry& shape, bool block)
{
    Scenario s = room2(10, 6);
    s.name = "detour";
    if (block)
        s.workspace.boxes.push_back(aabb({4.5, 2.5, 0}, {5.5, 3.5, 0}));
    s.robots.push_back(robot("A", shape, pose2(0.5, 3), pose2(9.5, 3)));
    s.robots.push_back(robot("B", shape, pose2(0.5, 0.7), pose2(9.5, 0.7)));
    return s;
}

Plan detourPlan(const Scenario& s)
{
    return planOf(s,
                  {trajectory("A", {pose2(0.5, 3), pose2(3, 5), pose2(5, 5.3), pose2(7, 5), pose2(9.5, 3)}),
                   trajectory("B", {pose2(0.5, 0.7), pose2(9.5, 0.7)})});
}

/// Shortens the retimed detour plan; checks it is valid and no longer, returns its makespan.
double shortenedMakespan(const Scenario& s)
{
    auto problem = ProblemFactory::create(s);
    const Plan plan = detourPlan(s);
    EXPECT_TRUE(problem->validator().isValid(plan));
    const auto shortened = PlanShortener::retimeAndShorten(*problem, plan, 7, {});
    if (!shortened)
        return plan.makespan;
    EXPECT_LE(shortened->makespan, plan.makespan + 1e-9);
    const auto v = problem->validator().firstViolation(*shortened);
    EXPECT_FALSE(v) << v->describe();
    return shortened->makespan;
}
}  // namespace

TEST(PlanShortener, CutsAFreeDetour)
{
    const Scenario s = detour(disc(0.3), false);
    EXPECT_GT(detourPlan(s).makespan, 10.0);
    EXPECT_NEAR(shortenedMakespan(s), 9.0, 0.05);  // A straight across at 1 m/s
}

TEST(PlanShortener, CompositeChecksForBoxRobots)
{
    // Non-round robots: shortcuts are checked with the motion validator on composite states.
    const Scenario s = detour(box(0.3, 0.2), false);
    EXPECT_LT(shortenedMakespan(s), detourPlan(s).makespan - 0.5);
}

TEST(PlanShortener, KeepsClearOfObstacles)
{
    // The straight line is blocked: shorter, valid, but not straight through the box.
    for (const auto& shape : {disc(0.3), box(0.3, 0.2)})
    {
        const Scenario s = detour(shape, true);
        const double m = shortenedMakespan(s);
        EXPECT_GT(m, 9.0 + 0.05);
        EXPECT_LE(m, detourPlan(s).makespan + 1e-9);
    }
}

TEST(PlanShortener, CdrrrtPlansNoLongerAndValidAndSecondSolveReturnsTheSame)
{
    if (!std::filesystem::exists(test::shippedScenario("open_cross")))
        GTEST_SKIP() << "scenarios/ not found under " << OMPL_CDR_SOURCE_DIR;
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    for (const std::string name : {"open_cross", "track"})
    {
        double makespan[2] = {0.0, 0.0};
        for (int shortcut = 0; shortcut <= 1; ++shortcut)
        {
            auto problem = ProblemFactory::fromFile(test::shippedScenario(name), 6);
            auto planner = CDRRRT::forProblem(*problem);
            planner->setSeed(3);
            planner->setRobotShortcut(shortcut == 1);
            planner->setAnytimeBudget(0);  // the shortener's own effect (the anytime step may even it out)
            problem->setup()->setPlanner(planner);
            ASSERT_EQ(problem->setup()->solve(20.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
            ASSERT_TRUE(planner->retimedPlan()) << name;
            Plan own = *planner->retimedPlan();
            own.scenario = problem->scenario().name;
            for (std::size_t i = 0; i < own.robots.size(); ++i)
                own.robots[i].name = problem->scenario().robots[i].name;
            const auto v = problem->validator().firstViolation(own);
            EXPECT_FALSE(v) << name << ": " << v->describe();
            // The solution path goes through its event times: the same makespan in lockstep.
            const auto& path = problem->setup()->getSolutionPath();
            EXPECT_NEAR(problem->makePlan(path).makespan, own.makespan, 1e-6 * own.makespan);
            makespan[shortcut] = own.makespan;

            // Solved already: the same path and plan again, nothing re-shortened or re-retimed.
            const std::size_t states = path.getStateCount();
            ASSERT_EQ(problem->setup()->solve(20.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
            EXPECT_EQ(problem->setup()->getSolutionPath().getStateCount(), states);
            EXPECT_EQ(planner->retimedPlan()->makespan, own.makespan);
        }
        EXPECT_LE(makespan[1], makespan[0] + 1e-9) << name;
    }
}

namespace
{
bool samePlan(const Plan& a, const Plan& b)
{
    if (a.makespan != b.makespan || a.robots.size() != b.robots.size())
        return false;
    for (std::size_t i = 0; i < a.robots.size(); ++i)
    {
        const auto& u = a.robots[i].waypoints;
        const auto& v = b.robots[i].waypoints;
        if (u.size() != v.size())
            return false;
        for (std::size_t k = 0; k < u.size(); ++k)
            if (u[k].time != v[k].time || u[k].pose.position != v[k].pose.position)
                return false;
    }
    return true;
}
}  // namespace

TEST(PlanShortener, BeginsNoRoundWhoseGraphWouldNotFitThePairTestBudget)
{
    if (!std::filesystem::exists(test::shippedScenario("open_cross")))
        GTEST_SKIP() << "scenarios/ not found under " << OMPL_CDR_SOURCE_DIR;
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    auto problem = ProblemFactory::fromFile(test::shippedScenario("open_cross"), 6);
    // The bare edgeless skeleton without the workspace: no lattice roadmap, so the unguided growth's plan,
    // whose shortening takes several rounds (the lattice-guided plan is done after one).
    std::vector<double> radii(problem->robotCount());
    for (std::size_t i = 0; i < radii.size(); ++i)
        radii[i] = problem->checker()->boundingRadius(i);
    WorkspaceSkeletonOptions skeletonOptions;
    skeletonOptions.minWidth = 2.0 * radii.front();
    auto planner = std::make_shared<CDRRRT>(
        problem->spaceInformation(),
        std::make_shared<skeleton::Skeleton>(workspaceSkeleton(problem->scenario(), skeletonOptions)), radii);
    planner->setCollisionChecker(problem->checker());
    planner->setRotationMatters(std::vector<bool>(radii.size(), false));  // discs, as forProblem says
    planner->setSeed(3);
    planner->setRobotShortcut(false);
    planner->setAnytimeBudget(0);
    problem->setup()->setPlanner(planner);
    ASSERT_EQ(problem->setup()->solve(20.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
    ASSERT_TRUE(planner->retimedPlan());
    const Plan retimed = *planner->retimedPlan();

    // Shortens the retimed plan with a fresh retimer of \a retimerBudget pair tests; \a used: those spent.
    auto shorten = [&](unsigned int rounds, std::uint64_t budget, std::uint64_t retimerBudget,
                       std::uint64_t& used, std::uint64_t predicted = 0)
    {
        TemporalPlanGraph::Options graphOptions;
        graphOptions.pairTestsLeft = std::make_shared<std::uint64_t>(retimerBudget);
        std::vector<double> radii(problem->robotCount());
        for (std::size_t i = 0; i < radii.size(); ++i)
            radii[i] = problem->checker()->boundingRadius(i);
        const Retimer retimer(problem->space(), problem->makespan(), radii, graphOptions);
        PlanShortener::Options options;
        options.rounds = rounds;
        options.pairTestBudget = budget;
        options.inputGraphPairTests = predicted;
        const PlanShortener shortener(retimer, problem->spaceInformation(), problem->checker(), options);
        ompl::RNG rng(5);
        Plan plan = shortener.shorten(retimed, rng);
        used = retimerBudget - retimer.pairTestsLeft();
        EXPECT_LE(plan.makespan, retimed.makespan + 1e-9);
        return plan;
    };
    const std::uint64_t unbounded = std::numeric_limits<std::uint64_t>::max() / 2;
    std::uint64_t usedOne = 0, usedAll = 0, usedZero = 0, usedTight = 0;
    const Plan one = shorten(1, unbounded, Retimer::kPairTestBudget, usedOne);
    const Plan all = shorten(6, unbounded, Retimer::kPairTestBudget, usedAll);
    ASSERT_GT(usedOne, 0u);       // the first round built a graph
    ASSERT_GT(usedAll, usedOne);  // and unbounded, later rounds did too
    // No budget: the first round (nothing to predict from), then no graph fits: as one round.
    const Plan zero = shorten(6, 0, Retimer::kPairTestBudget, usedZero);
    EXPECT_EQ(usedZero, usedOne);
    EXPECT_TRUE(samePlan(zero, one));
    // The retimer's own budget left with one pair test less than the first round's graph: as one round.
    const Plan tight = shorten(6, unbounded, 2 * usedOne - 1, usedTight);
    EXPECT_EQ(usedTight, usedOne);
    EXPECT_TRUE(samePlan(tight, one));
    // A budget that leaves room for any one of the rounds' graphs after all of them changes nothing.
    std::uint64_t usedAmple = 0;
    const Plan ample = shorten(6, 2 * usedAll, Retimer::kPairTestBudget, usedAmple);
    EXPECT_EQ(usedAmple, usedAll);
    EXPECT_TRUE(samePlan(ample, all));
    // The input's graph as the first round's prediction: no round if it does not fit, one if it just does.
    std::uint64_t usedNone = 1, usedJust = 0;
    const Plan none = shorten(6, usedOne - 1, Retimer::kPairTestBudget, usedNone, usedOne);
    EXPECT_EQ(usedNone, 0u);
    EXPECT_TRUE(samePlan(none, retimed));
    const Plan just = shorten(6, usedOne, Retimer::kPairTestBudget, usedJust, usedOne);
    EXPECT_EQ(usedJust, usedOne);
    EXPECT_TRUE(samePlan(just, one));
}
