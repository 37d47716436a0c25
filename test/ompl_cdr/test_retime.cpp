// Retiming along the temporal plan graph: retimed plans are valid, never longer, reproduced by their
// composite path, safe under delays that respect the precedences (and not without them); the precedences
// round-trip through the plan file.

#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <algorithm>
#include <filesystem>
#include <optional>
#include <random>
#include <sstream>

#include "FoundationTestUtil.h"
#include "ompl_cdr/PlanIO.h"
#include "ompl_cdr/PlanReplay.h"
#include "ompl_cdr/PlannerFactory.h"
#include "ompl_cdr/ProblemFactory.h"
#include "ompl_cdr/Retimer.h"
#include "ompl_cdr/TemporalPlanGraph.h"
#include "ompl_cdr/planners/CDRRRT.h"

using namespace ompl_cdr;
using namespace ompl_cdr::test;

namespace
{
/// A crosses the room left to right; B crosses bottom to top through the same spot and waits for A.
Scenario crossing()
{
    Scenario s = room2(6, 6);
    s.name = "crossing";
    s.robots.push_back(robot("A", disc(0.3), pose2(0.5, 3), pose2(5.5, 3)));
    s.robots.push_back(robot("B", disc(0.3), pose2(3, 0.5), pose2(3, 5.5)));
    return s;
}

Plan crossingPlan(const Scenario& s)
{
    RobotPlan a = trajectory("A", {pose2(0.5, 3), pose2(5.5, 3)});
    RobotPlan b = trajectory("B", {pose2(3, 0.5), pose2(3, 0.5), pose2(3, 5.5)});
    b.waypoints[1].time = 3.2;  // waits until A has passed
    b.waypoints[2].time = 8.2;
    return planOf(s, {a, b});
}

int failedReplays(const PlanValidator& validator, const Plan& plan, bool honour, int runs, double maxDelay)
{
    PlanReplay replay;
    replay.maxDelay = maxDelay;
    replay.honourPrecedences = honour;
    std::mt19937 rng(5);
    int failed = 0;
    for (int k = 0; k < runs; ++k)
        failed += validator.isValid(replay.run(plan, rng)) ? 0 : 1;
    return failed;
}

std::string scenarioFile(const std::string& name)
{
    return std::string(OMPL_CDR_SOURCE_DIR) + "/scenarios/" + name + ".yaml";
}

/// Solves \a problem with \a planner and checks what retiming its path gives; false if the retimer
/// found no schedule shorter than the lockstep one.
bool checkRetiming(const MultiRobotProblemPtr& problem, const std::string& planner, double seconds)
{
    auto p = PlannerFactory::instance().create(planner, *problem);
    if (p->params().hasParam("retime"))
        p->params().setParam("retime", "0");
    problem->setup()->setPlanner(p);
    EXPECT_EQ(problem->setup()->solve(seconds), ompl::base::PlannerStatus::EXACT_SOLUTION);
    const auto& path = problem->setup()->getSolutionPath();
    const Plan lockstep = problem->makePlan(path);
    EXPECT_TRUE(problem->validator().isValid(lockstep));
    const Retimer retimer = Retimer::forProblem(*problem);
    const auto retimed = retimer.retime(lockstep);
    if (!retimed)
        return false;
    EXPECT_LE(retimed->makespan, lockstep.makespan + 1e-9);
    EXPECT_LE(retimed->sumOfCosts(), lockstep.sumOfCosts() + 1e-9);
    const auto v = problem->validator().firstViolation(*retimed);
    EXPECT_FALSE(v) << v->describe();
    // The composite path through its event times, timed in lockstep again, is the same schedule.
    const auto again = retimer.toPath(*retimed, problem->spaceInformation());
    EXPECT_TRUE(again.check());
    const Plan replayed = problem->makePlan(again);
    EXPECT_NEAR(replayed.makespan, retimed->makespan, 1e-6 * std::max(1.0, retimed->makespan));
    EXPECT_TRUE(problem->validator().isValid(replayed));
    // It only has states where some robot's velocity changes (fewer than its waypoint times: the graph
    // cuts straight moves into pieces), yet every robot is where the schedule has it at each waypoint time.
    std::vector<double> times;
    for (const RobotPlan& r : retimed->robots)
        for (const Waypoint& w : r.waypoints)
            times.push_back(w.time);
    std::sort(times.begin(), times.end());
    EXPECT_LT(again.getStateCount(),
              static_cast<std::size_t>(std::unique(times.begin(), times.end()) - times.begin()));
    for (std::size_t i = 0; i < retimed->robots.size(); ++i)
        for (const Waypoint& w : retimed->robots[i].waypoints)
            EXPECT_LT(
                (replayed.robots[i].poseAt(w.time, replayed.dimension).position - w.pose.position).norm(),
                1e-6)
                << "robot " << i << " at " << w.time << " s";
    EXPECT_EQ(failedReplays(problem->validator(), *retimed, true, 10, retimed->makespan / 10), 0);
    return true;
}
}  // namespace

TEST(Retime, HandPlanGetsAPrecedenceAndIsSafeUnderDelays)
{
    const Scenario s = crossing();
    auto problem = ProblemFactory::create(s);
    const Plan plan = crossingPlan(s);
    ASSERT_TRUE(problem->validator().isValid(plan));
    const auto retimed = Retimer::forProblem(*problem).retime(plan);
    ASSERT_TRUE(retimed);
    EXPECT_TRUE(problem->validator().isValid(*retimed));
    EXPECT_LE(retimed->makespan, plan.makespan + 1e-9);
    // B leaves only after A has passed: one precedence on B, none on A.
    EXPECT_TRUE(retimed->robots[0].precedences.empty());
    ASSERT_FALSE(retimed->robots[1].precedences.empty());
    EXPECT_EQ(retimed->robots[1].precedences[0].robot, 0u);
    // Delays that respect the precedences never collide; without them they do.
    EXPECT_EQ(failedReplays(problem->validator(), *retimed, true, 100, 3.0), 0);
    EXPECT_GT(failedReplays(problem->validator(), *retimed, false, 100, 3.0), 0);
}

TEST(Retime, LockstepWaitingIsRemoved)
{
    // A lockstep path in which A's long move makes B's short one last as long.
    Scenario s = room2(10, 4);
    s.robots.push_back(robot("A", disc(0.2), pose2(0.5, 1), pose2(9.5, 1)));
    s.robots.push_back(robot("B", disc(0.2), pose2(0.5, 3), pose2(9.5, 3)));
    auto problem = ProblemFactory::create(s);
    ompl::geometric::PathGeometric path(problem->spaceInformation());
    ompl::base::ScopedState<> st(problem->space());
    const std::vector<std::pair<Pose, Pose>> steps = {
        {pose2(0.5, 1), pose2(0.5, 3)}, {pose2(8.5, 1), pose2(1.5, 3)}, {pose2(9.5, 1), pose2(9.5, 3)}};
    for (const auto& [a, b] : steps)
    {
        problem->space()->setPose(st.get(), 0, a);
        problem->space()->setPose(st.get(), 1, b);
        path.append(st.get());
    }
    const Plan lockstep = problem->makePlan(path);
    EXPECT_NEAR(lockstep.makespan, 16.0, 1e-9);  // 8 s + 8 s
    const auto retimed = Retimer::forProblem(*problem).retime(path);
    ASSERT_TRUE(retimed);
    EXPECT_NEAR(retimed->makespan, 9.0, 1e-9);  // both straight at 1 m/s, far apart
    EXPECT_TRUE(problem->validator().isValid(*retimed));
}

TEST(Retime, StockAndCdrPlansOnShippedScenarios)
{
    if (!std::filesystem::exists(scenarioFile("hallway_cross")))
        GTEST_SKIP() << "scenarios/ not found under " << OMPL_CDR_SOURCE_DIR;
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    int retimed = 0;
    retimed += checkRetiming(ProblemFactory::fromFile(scenarioFile("open_cross"), 4), "RRTConnect", 10.0);
    retimed += checkRetiming(ProblemFactory::fromFile(scenarioFile("open_cross"), 6), "RRTConnect", 10.0);
    retimed += checkRetiming(ProblemFactory::fromFile(scenarioFile("hallway_cross"), 4), "CDRRRT", 10.0);
    retimed += checkRetiming(ProblemFactory::fromFile(scenarioFile("track"), 6), "CDRRRT", 10.0);
    EXPECT_GE(retimed, 2);  // lockstep RRTConnect plans always have waits to remove
}

TEST(Retime, CdrrrtRetimesInsideSolve)
{
    if (!std::filesystem::exists(scenarioFile("warehouse_2m")))
        GTEST_SKIP() << "scenarios/ not found under " << OMPL_CDR_SOURCE_DIR;
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    auto problem = ProblemFactory::fromFile(scenarioFile("warehouse_2m"), 6);
    auto planner = PlannerFactory::instance().create("CDRRRT", *problem);
    // A fixed seed: on a random one this test once hit a precedence cycle in the temporal plan graph (global
    // OMPL seed 111321), now APlanWhosePairOrdersByRobotFormACycleIsOrderedByStartTime.
    std::dynamic_pointer_cast<CDRRRT>(planner)->setSeed(1);
    std::string value;
    ASSERT_TRUE(planner->params().getParam("retime", value));
    EXPECT_EQ(value, "1");
    problem->setup()->setPlanner(planner);
    ASSERT_EQ(problem->setup()->solve(10.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
    const Plan plan = problem->makePlan(problem->setup()->getSolutionPath());
    EXPECT_TRUE(problem->validator().isValid(plan));
    // Already retimed: retiming again (as cdr_plan does for the precedences) keeps it valid and no longer.
    if (const auto again = Retimer::forProblem(*problem).retime(plan))
    {
        EXPECT_LE(again->makespan, plan.makespan + 1e-9);
        EXPECT_TRUE(problem->validator().isValid(*again));
    }
}

TEST(Retime, APlanWhosePairOrdersByRobotFormACycleIsOrderedByStartTime)
{
    // Each simultaneous pair is ordered on its own (one stands while the other moves); on this valid plan,
    // ordered by robot, two such orders and a robot's own order closed a cycle (schedule() threw
    // std::logic_error, then the build gave no graph and the plan kept no precedences). build() orders
    // such a plan's pairs by start time instead: a graph, whose schedule is valid and safe with delays,
    // though a little longer than the plan, so retime() gives it only when asked for a longer one.
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    auto problem = ProblemFactory::fromFile(scenarioFile("warehouse_2m"), 6);
    const Plan plan =
        readPlan(std::string(OMPL_CDR_SOURCE_DIR) + "/test/data/retime/warehouse_2m_6_precedence_cycle.yaml");
    ASSERT_TRUE(problem->validator().isValid(plan));
    const Retimer retimer = Retimer::forProblem(*problem);
    std::optional<TemporalPlanGraph> graph;
    ASSERT_NO_THROW(graph = TemporalPlanGraph::build(plan, retimer.radii(), retimer.metric()));
    ASSERT_TRUE(graph);
    Plan scheduled;
    ASSERT_NO_THROW(scheduled = graph->schedule());
    EXPECT_TRUE(problem->validator().isValid(scheduled));
    EXPECT_EQ(failedReplays(problem->validator(), scheduled, true, 50, 2.0), 0);
    std::optional<Plan> retimed;
    EXPECT_NO_THROW(retimed = retimer.retime(plan));
    EXPECT_FALSE(retimed);
    retimed = retimer.retime(plan, true);
    ASSERT_TRUE(retimed);
    EXPECT_NEAR(retimed->makespan, scheduled.makespan, 1e-9);
    EXPECT_LT(retimed->makespan, plan.makespan * 1.01);
}

TEST(Retime, CdrrrtKeepsItsPathWhenTheReturnedOneIsChanged)
{
    // The problem definition's path is the user's to change (e.g. simplify, here interpolate); the
    // planner's own stays the one retimedPlan() describes, and a repeated solve() reports that again.
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    auto problem = ProblemFactory::create(crossing());
    auto planner = CDRRRT::forProblem(*problem);
    planner->setSeed(1);
    problem->setup()->setPlanner(planner);
    ASSERT_EQ(problem->setup()->solve(10.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
    ASSERT_TRUE(planner->retimedPlan());
    const ompl::geometric::PathGeometric first = problem->setup()->getSolutionPath();
    problem->setup()->getSolutionPath().interpolate(3 * static_cast<unsigned int>(first.getStateCount()));
    ASSERT_GT(problem->setup()->getSolutionPath().getStateCount(), first.getStateCount());

    problem->setup()->getProblemDefinition()->clearSolutionPaths();
    ASSERT_EQ(planner->solve(10.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
    const ompl::geometric::PathGeometric& again = problem->setup()->getSolutionPath();
    ASSERT_EQ(again.getStateCount(), first.getStateCount());
    for (std::size_t k = 0; k < again.getStateCount(); ++k)
        EXPECT_TRUE(problem->space()->equalStates(again.getState(k), first.getState(k))) << k;
    EXPECT_NEAR(problem->makePlan(again).makespan, planner->retimedPlan()->makespan, 1e-6);
}

TEST(Retime, PrecedencesRoundTripThroughThePlanFile)
{
    const Scenario s = crossing();
    auto problem = ProblemFactory::create(s);
    const auto retimed = Retimer::forProblem(*problem).retime(crossingPlan(s));
    ASSERT_TRUE(retimed);
    std::ostringstream out;
    writePlan(*retimed, out);
    const Plan back = parsePlan(out.str());
    ASSERT_EQ(back.robots.size(), retimed->robots.size());
    for (std::size_t i = 0; i < back.robots.size(); ++i)
        EXPECT_EQ(back.robots[i].precedences, retimed->robots[i].precedences);
    EXPECT_EQ(back.robots[1].waypoints.back().time, retimed->robots[1].waypoints.back().time);

    std::string text = out.str();
    const auto at = text.find("\"A\", ");
    ASSERT_NE(at, std::string::npos);
    std::string unknown = text;
    unknown.replace(at, 3, "\"Z\"");
    EXPECT_THROW(
        {
            try
            {
                parsePlan(unknown, "x.yaml");
            }
            catch (const PlanError& e)
            {
                EXPECT_NE(std::string(e.what()).find("robots[1].after[0]"), std::string::npos) << e.what();
                throw;
            }
        },
        PlanError);
    std::string range = text;
    const auto end = range.rfind("]");
    const auto comma = range.rfind(", ", end);
    range.replace(comma + 2, end - comma - 2, "99");
    EXPECT_THROW(parsePlan(range, "x.yaml"), PlanError);
}

TEST(Retime, ImpliedPrecedencesLeftOutKeepTheScheduleAndTheSafety)
{
    // On the track every robot passes where those ahead of it passed: most conflicting pairs are ordered
    // through the robots in between. Leaving those precedences out must not change the schedule, and the
    // plan must stay safe under delays that respect the precedences kept.
    if (!std::filesystem::exists(scenarioFile("track")))
        GTEST_SKIP() << "scenarios/ not found under " << OMPL_CDR_SOURCE_DIR;
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    auto problem = ProblemFactory::fromFile(scenarioFile("track"), 10);
    auto planner = PlannerFactory::instance().create("CDRRRT", *problem);
    planner->params().setParam("retime", "0");
    problem->setup()->setPlanner(planner);
    ASSERT_EQ(problem->setup()->solve(10.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
    const Plan lockstep = problem->makePlan(problem->setup()->getSolutionPath());
    const Retimer base = Retimer::forProblem(*problem);
    TemporalPlanGraph::Options everyPair;
    everyPair.clockEntries = 0;
    const auto full = Retimer(base.space(), base.metric(), base.radii(), everyPair).retime(lockstep);
    const auto pruned = base.retime(lockstep);
    ASSERT_TRUE(full && pruned);
    ASSERT_EQ(full->robots.size(), pruned->robots.size());
    std::size_t fullCount = 0, prunedCount = 0;
    for (std::size_t i = 0; i < full->robots.size(); ++i)
    {
        EXPECT_NEAR(full->arrivalTime(i), pruned->arrivalTime(i), 1e-9) << "robot " << i;
        fullCount += full->robots[i].precedences.size();
        prunedCount += pruned->robots[i].precedences.size();
    }
    EXPECT_LT(prunedCount, fullCount) << prunedCount << " of " << fullCount;
    EXPECT_TRUE(problem->validator().isValid(*pruned));
    EXPECT_EQ(failedReplays(problem->validator(), *pruned, true, 30, pruned->makespan / 10), 0);
    EXPECT_GT(failedReplays(problem->validator(), *pruned, false, 30, pruned->makespan / 10), 0);
}
