// Stock OMPL planners on the multi-robot problem: RRTConnect solves small crossings (2D discs, 2D boxes,
// 3D spheres) and the independent validator accepts every plan; the planner factory knows its names.

#include <gtest/gtest.h>

#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>
#include <filesystem>

#include "FoundationTestUtil.h"
#include "ompl_cdr/PlannerFactory.h"
#include "ompl_cdr/ProblemFactory.h"
#include "ompl_cdr/ScenarioLoader.h"

using namespace ompl_cdr;
using namespace ompl_cdr::test;

namespace
{
/// Solves with \a planner for up to \a seconds, then validates the timed plan independently.
void solveAndValidate(const MultiRobotProblemPtr& p, const std::string& planner, double seconds)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    p->setup()->setPlanner(PlannerFactory::instance().create(planner, *p));
    const auto status = p->setup()->solve(seconds);
    ASSERT_EQ(status, ompl::base::PlannerStatus::EXACT_SOLUTION) << planner << " on " << p->scenario().name;
    const auto& path = p->setup()->getSolutionPath();
    EXPECT_TRUE(path.check());
    EXPECT_TRUE(p->goal()->isSatisfied(path.getState(path.getStateCount() - 1)));
    const Plan plan = p->makePlan(path);
    const auto violation = p->validator().firstViolation(plan);
    EXPECT_FALSE(violation) << violation->describe();
    // no robot can arrive before its straight-line time
    for (std::size_t i = 0; i < p->scenario().robots.size(); ++i)
    {
        const Robot& r = p->scenario().robots[i];
        EXPECT_GE(plan.makespan + 1e-9, (r.goal.position - r.start.position).norm() / r.maxSpeed - 0.1);
    }
}

/// A 6 x 6 open room: A crosses left to right, B bottom to top (an open-cross with two robots).
Scenario openCross2()
{
    Scenario s = room2(6, 6);
    s.name = "open_cross_2";
    s.robots.push_back(robot("A", disc(0.15), pose2(0.5, 3), pose2(5.5, 3)));
    s.robots.push_back(robot("B", disc(0.15), pose2(3, 0.5), pose2(3, 5.5)));
    return s;
}
}  // namespace

TEST(FoundationProblem, FactoryBuildsTheProblem)
{
    auto p = ProblemFactory::create(openCross2());
    EXPECT_EQ(p->robotCount(), 2u);
    EXPECT_EQ(p->space()->getSubspace(0)->getName(), "A");
    EXPECT_EQ(p->space()->getSubspace(1)->getName(), "B");
    EXPECT_TRUE(p->motionValidator()->exact());
    ASSERT_TRUE(p->setup()->getProblemDefinition()->getStartState(0));
    // the goal is per robot: one robot at its goal is not enough, each within 5 cm is
    ompl::base::ScopedState<> st(p->space());
    p->space()->setGoalState(st.get(), p->scenario());
    EXPECT_TRUE(p->goal()->isSatisfied(st.get()));
    p->space()->setPose(st.get(), 1, pose2(3, 5.46));
    EXPECT_TRUE(p->goal()->isSatisfied(st.get()));
    p->space()->setPose(st.get(), 1, pose2(3, 5.44));
    EXPECT_FALSE(p->goal()->isSatisfied(st.get()));
    EXPECT_NEAR(p->goal()->distanceGoal(st.get()), 0.06, 1e-9);
    // a colliding start is refused
    Scenario bad = openCross2();
    bad.robots[1].start = pose2(0.6, 3);
    EXPECT_THROW(ProblemFactory::create(bad), std::invalid_argument);
}

TEST(FoundationProblem, PlannerFactoryNames)
{
    auto& f = PlannerFactory::instance();
    for (const char* name : {"RRT", "RRTConnect", "PRM"})
        EXPECT_TRUE(f.has(name)) << name;
    EXPECT_EQ(f.displayName("RRT"), "Composite RRT");
    EXPECT_EQ(f.displayName("PRM"), "Composite PRM");
    auto p = ProblemFactory::create(openCross2());
    auto rrt = f.create("RRT", *p);
    EXPECT_EQ(rrt->getName(), "Composite RRT");
    EXPECT_DOUBLE_EQ(rrt->params().hasParam("range") ? std::stod(rrt->params()["range"].getValue()) : 0.0,
                     4.0);
    EXPECT_THROW(f.create("NoSuchPlanner", *p), std::invalid_argument);
}

TEST(FoundationProblem, RRTConnectSolvesATwoRobotOpenCross)
{
    solveAndValidate(ProblemFactory::create(openCross2()), "RRTConnect", 10.0);
}

TEST(FoundationProblem, RRTConnectSolvesTheShippedOpenCross)
{
    const std::string file = std::string(OMPL_CDR_SOURCE_DIR) + "/scenarios/open_cross.yaml";
    if (!std::filesystem::exists(file))
        GTEST_SKIP() << file << " not found";
    solveAndValidate(ProblemFactory::fromFile(file, 2), "RRTConnect", 10.0);
}

TEST(FoundationProblem, BoxRobotsUseDiscreteChecksAndValidate)
{
    Scenario s = room2(6, 6);
    s.workspace.boxes.push_back(aabb({2.5, 2.5, 0}, {3.5, 3.5, 0}));
    s.robots.push_back(robot("A", box(0.3, 0.1), pose2(0.5, 3, 0.0), pose2(5.5, 3, M_PI / 2)));
    s.robots.push_back(robot("B", box(0.3, 0.1), pose2(3, 0.5, M_PI / 2), pose2(3, 5.5, 0.0)));
    auto p = ProblemFactory::create(s);
    EXPECT_FALSE(p->motionValidator()->exact());
    solveAndValidate(p, "RRTConnect", 10.0);
}

TEST(FoundationProblem, SphereRobotsIn3D)
{
    Scenario s = room3(4);
    s.workspace.boxes.push_back(aabb({1.5, 1.5, 0}, {2.5, 2.5, 4}));  // a pillar in the middle
    s.robots.push_back(robot("A", sphere(0.2), pose3(0.5, 2, 2), pose3(3.5, 2, 2)));
    s.robots.push_back(robot("B", sphere(0.2), pose3(3.5, 2, 2), pose3(0.5, 2, 2)));
    solveAndValidate(ProblemFactory::create(s), "RRTConnect", 10.0);
}

TEST(FoundationProblem, PRMAndRRTSolveTheOpenCross)
{
    solveAndValidate(ProblemFactory::create(openCross2()), "PRM", 10.0);
    solveAndValidate(ProblemFactory::create(openCross2()), "RRT", 10.0);
}
