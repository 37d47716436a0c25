// Issue 11: every stage before and inside planning honours the time limit. The skeleton, the roadmap and
// planner construction take a termination callback; a stopped stage says so instead of running on.
#include <gtest/gtest.h>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/Console.h>

#include <atomic>
#include <memory>
#include <string>

#include "ompl_cdr/PlannerFactory.h"
#include "ompl_cdr/ProblemFactory.h"
#include "ompl_cdr/ScenarioLoader.h"
#include "ompl_cdr/WorkspaceSkeleton.h"
#include "ompl_cdr/planners/MAPFC.h"
#include "ompl_cdr/planners/RobotRoadmap.h"
#include "ompl_cdr/planners/SkeletonRoadmap.h"
#include "ompl_cdr/planners/SparseRoadmap.h"

#include "FoundationTestUtil.h"

using namespace ompl_cdr;

TEST(TimeLimits, WorkspaceSkeletonStopsWhenAsked)
{
    const Scenario s = loadScenario(test::shippedScenario("warehouse_1m"), 8);
    WorkspaceSkeletonOptions options;
    options.terminate = [] { return true; };
    EXPECT_THROW(workspaceSkeleton(s, options), skeleton::SkeletonTerminated);
    options.terminate = [] { return false; };
    EXPECT_GT(workspaceSkeleton(s, options).numEdges(), 0u);
}

TEST(TimeLimits, SkeletonRoadmapStopsWhenAsked)
{
    const Scenario s = loadScenario(test::shippedScenario("track"), 4);
    const skeleton::Skeleton skel = workspaceSkeleton(s);
    std::vector<Eigen::Vector3d> starts, goals;
    for (const Robot& r : s.robots)
    {
        starts.push_back(r.start.position);
        goals.push_back(r.goal.position);
    }
    SkeletonRoadmapOptions options;
    options.terminate = [] { return true; };
    EXPECT_THROW(SkeletonRoadmap(skel, starts, goals, std::vector<double>(4, 0.15), options),
                 skeleton::SkeletonTerminated);
}

TEST(TimeLimits, PlannerConstructionStopsAtTheProblemsPreparationLimit)
{
    ProblemOptions options;
    options.stopPreparation = [] { return true; };
    const auto team = ProblemFactory::fromFile(test::shippedScenario("hallway_cross"), 2, options);
    EXPECT_THROW(PlannerFactory::instance().create("CDRRRT", *team), skeleton::SkeletonTerminated);
    const auto single =
        ProblemFactory::fromFile(test::shippedScenario("hallway_1robot"), std::nullopt, options);
    EXPECT_THROW(PlannerFactory::instance().create("DRRRT", *single), skeleton::SkeletonTerminated);
}

TEST(TimeLimits, CdrRrtReturnsWhenTheTerminationConditionHoldsDuringTheRoadmap)
{
    // A condition that is already true: solve() returns at once (the roadmap stops at its first check)
    // without a solution, rather than building the whole 256-robot roadmap first.
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    const auto problem = ProblemFactory::fromFile(test::shippedScenario("warehouse_1m"), 256);
    auto planner = PlannerFactory::instance().create("CDRRRT", *problem);
    planner->setProblemDefinition(problem->setup()->getProblemDefinition());
    planner->setup();
    const auto status = planner->solve(ompl::base::PlannerTerminationCondition([] { return true; }));
    EXPECT_NE(status, ompl::base::PlannerStatus::EXACT_SOLUTION);
}

namespace
{
/// The problem's validity checker, counting its calls.
class CountingChecker : public ompl::base::StateValidityChecker
{
public:
    CountingChecker(const ompl::base::SpaceInformationPtr& si, ompl::base::StateValidityCheckerPtr checker)
        : StateValidityChecker(si), checker_(std::move(checker))
    {
    }
    bool isValid(const ompl::base::State* state) const override
    {
        ++calls;
        return checker_->isValid(state);
    }
    mutable std::atomic<std::size_t> calls{0};

private:
    ompl::base::StateValidityCheckerPtr checker_;
};
}  // namespace

TEST(TimeLimits, CdrRrtStopsCheckingTheRoadmapAgainstTheValidityChecker)
{
    // After the roadmap, CDR-RRT puts a robot on every roadmap vertex through the space information's
    // validity checker (a whole team's check each: 1.4 s past --time 2 on a MovingAI warehouse at 0.5 m
    // cells). A condition that holds from the validity checker's 5th call on must end that within a few
    // dozen more calls, not after every vertex.
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    const auto problem = ProblemFactory::fromFile(test::shippedScenario("warehouse_1m"), 16);
    const auto& si = problem->setup()->getSpaceInformation();
    auto counting = std::make_shared<CountingChecker>(si, si->getStateValidityChecker());
    si->setStateValidityChecker(counting);
    auto planner = PlannerFactory::instance().create("CDRRRT", *problem);
    planner->setProblemDefinition(problem->setup()->getProblemDefinition());
    planner->setup();
    counting->calls = 0;
    const auto status =
        planner->solve(ompl::base::PlannerTerminationCondition([&] { return counting->calls >= 5; }));
    EXPECT_NE(status, ompl::base::PlannerStatus::EXACT_SOLUTION);
    EXPECT_LT(counting->calls.load(), 5u + 64u + 8u);
}

TEST(TimeLimits, MapfcStopsItsRoadmapWithoutCopyingIt)
{
    // Stopped while SPARStwo grows (its 50th check), MAPFC's roadmap stage returns without turning the
    // spanner into the MAPF graph and connecting every robot's start and goal to it (0.2 s past --time on
    // warehouse_4m with 256 robots): the graph stays empty.
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    const auto problem = ProblemFactory::fromFile(test::shippedScenario("warehouse_4m"), 16);
    auto planner = std::dynamic_pointer_cast<MAPFC>(PlannerFactory::instance().create("MAPFC", *problem));
    ASSERT_TRUE(planner);
    problem->setup()->setPlanner(planner);
    problem->setup()->setup();
    int checks = 0;
    const auto status =
        planner->solve(ompl::base::PlannerTerminationCondition([&] { return ++checks > 50; }));
    EXPECT_EQ(status, ompl::base::PlannerStatus::TIMEOUT);
    ASSERT_TRUE(planner->roadmap());
    EXPECT_EQ(planner->roadmap()->graph()->numVertices(), 0u);
    EXPECT_NE(planner->roadmap()->failure().find("stopped by the termination condition"), std::string::npos)
        << planner->roadmap()->failure();
}

TEST(TimeLimits, RobotRoadmapBuildStoppedBeforeConnectingCopiesNothing)
{
    // CBS-MP, DecoupledPRM and MRdRRT drop a roadmap whose build() was stopped before its start and goal
    // connect; copying the PRM into it first took 0.2 s past --time on a MovingAI warehouse (26 000
    // milestones). A wall between start and goal: stopped at once, the PRM holds the two unconnected
    // terminals, and the roadmap stays empty.
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    Scenario s = test::room2(6, 4);
    s.workspace.boxes.push_back(test::aabb({0, 1.8, 0}, {5, 2.2, 0}));
    s.robots.push_back(test::robot("r", test::disc(0.15), test::pose2(0.5, 1.0), test::pose2(0.5, 3.0)));
    const auto problem = ProblemFactory::create(s);
    const auto& si = problem->spaceInformation();
    const ompl::base::State* start = problem->setup()->getProblemDefinition()->getStartState(0);
    ompl::base::State* goal = si->allocState();
    problem->goal()->sampleGoal(goal);
    RobotRoadmap roadmap(*problem, 0);
    const auto* startOf = start->as<ompl::base::CompoundState>()->components[0];
    const auto* goalOf = goal->as<ompl::base::CompoundState>()->components[0];
    EXPECT_FALSE(
        roadmap.build(startOf, goalOf, 10, ompl::base::PlannerTerminationCondition([] { return true; })));
    EXPECT_EQ(roadmap.size(), 0u);
    // unstopped, the same build connects them and copies the PRM
    RobotRoadmap unstopped(*problem, 0);
    EXPECT_TRUE(
        unstopped.build(startOf, goalOf, 10, ompl::base::PlannerTerminationCondition([] { return false; })));
    EXPECT_GE(unstopped.size(), 10u);
    si->freeState(goal);
}
