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
#include "ompl_cdr/planners/SkeletonRoadmap.h"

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
