// DR-RRT as an OMPL planner: solves the one-robot hallway, track and maze (plans checked by the independent
// PlanValidator), works on plain SE2/SE3 OMPL setups, is deterministic for a seed, honours the OMPL
// contract (termination, continuing solve(), clear(), planner data) and with explore = 1 never samples a
// region.
#include <gtest/gtest.h>

#include <ompl/base/PlannerData.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <string>
#include <vector>

#include "FoundationTestUtil.h"
#include "ompl_cdr/PlannerFactory.h"
#include "ompl_cdr/ProblemFactory.h"
#include "ompl_cdr/planners/DRRRT.h"
#include "ompl_cdr/skeleton/MedialAxis2D.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace ompl_cdr;
using namespace ompl_cdr::test;
using Eigen::Vector3d;

namespace
{
std::string scenarioPath(const std::string& name)
{
    return std::string(OMPL_CDR_SOURCE_DIR) + "/scenarios/" + name + ".yaml";
}

std::shared_ptr<DRRRT> drrrtOf(const ob::PlannerPtr& planner)
{
    auto p = std::dynamic_pointer_cast<DRRRT>(planner);
    EXPECT_TRUE(p);
    return p;
}

/// Solves \a problem with DR-RRT from the planner factory and checks the plan with the independent validator.
std::shared_ptr<DRRRT> solveValidated(const MultiRobotProblemPtr& problem, double seconds = 20.0)
{
    auto planner = PlannerFactory::instance().create("DRRRT", *problem);
    EXPECT_EQ(planner->getName(), "DR-RRT");
    problem->setup()->setPlanner(planner);
    const auto status = problem->setup()->solve(seconds);
    EXPECT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION) << problem->scenario().name;
    if (status != ob::PlannerStatus::EXACT_SOLUTION)
        return drrrtOf(planner);
    const og::PathGeometric& path = problem->setup()->getSolutionPath();
    EXPECT_TRUE(path.check());
    const Plan plan = problem->makePlan(path);
    const auto violation = problem->validator().firstViolation(plan);
    EXPECT_FALSE(violation) << problem->scenario().name << ": " << violation->describe();
    return drrrtOf(planner);
}

std::vector<double> pathCoordinates(const og::PathGeometric& path, const ob::StateSpacePtr& space)
{
    std::vector<double> out;
    for (std::size_t i = 0; i < path.getStateCount(); ++i)
    {
        const ob::State* s = path.getState(i);
        std::vector<double> v;
        space->copyToReals(v, s);
        out.insert(out.end(), v.begin(), v.end());
    }
    return out;
}

/// A 6 x 4 room split by a wall with a 1 m gap at its right end: a U-turn from bottom-left to top-left.
skeleton::Workspace uTurn()
{
    skeleton::Workspace ws;
    ws.dimension = 2;
    ws.bounds = aabb({0, 0, 0}, {6, 4, 0});
    ws.boxes.push_back(aabb({0, 1.8, 0}, {5, 2.2, 0}));
    return ws;
}

/// A plain OMPL SE2 setup over \a ws for a disc of \a radius (validity by workspace clearance).
og::SimpleSetupPtr se2Setup(const skeleton::Workspace& ws, double radius, const Vector3d& start,
                            const Vector3d& goal)
{
    auto space = std::make_shared<ob::SE2StateSpace>();
    ob::RealVectorBounds bounds(2);
    bounds.setLow(0, ws.bounds.min.x());
    bounds.setLow(1, ws.bounds.min.y());
    bounds.setHigh(0, ws.bounds.max.x());
    bounds.setHigh(1, ws.bounds.max.y());
    space->setBounds(bounds);
    auto ss = std::make_shared<og::SimpleSetup>(space);
    ss->setStateValidityChecker(
        [ws, radius](const ob::State* s)
        {
            const auto* se2 = s->as<ob::SE2StateSpace::StateType>();
            return ws.clearance(Vector3d(se2->getX(), se2->getY(), 0)) > radius;
        });
    ss->getSpaceInformation()->setStateValidityCheckingResolution(0.002);
    ob::ScopedState<ob::SE2StateSpace> s(space), g(space);
    s->setXY(start.x(), start.y());
    s->setYaw(0);
    g->setXY(goal.x(), goal.y());
    g->setYaw(0);
    ss->setStartAndGoalStates(s, g, 0.05);
    return ss;
}

unsigned long property(const ob::PlannerPtr& planner, const std::string& name)
{
    ob::PlannerData data(planner->getSpaceInformation());
    planner->getPlannerData(data);
    const auto it = data.properties.find(name);
    EXPECT_NE(it, data.properties.end()) << name;
    return it == data.properties.end() ? 0ul : std::stoul(it->second);
}

class DRRRTTest : public ::testing::Test
{
protected:
    void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); }
};
}  // namespace

TEST_F(DRRRTTest, SolvesTheOneRobotHallway)
{
    auto p = solveValidated(ProblemFactory::fromFile(scenarioPath("hallway_1robot")));
    ASSERT_TRUE(p->dynamicRegions());
    EXPECT_GE(p->dynamicRegions()->created(), 1u);
    EXPECT_GT(p->regionSamples(), 0u);
}

TEST_F(DRRRTTest, SolvesTheOneRobotTrack)
{
    auto p = solveValidated(ProblemFactory::fromFile(scenarioPath("track_1robot")));
    ASSERT_TRUE(p->dynamicRegions());
    // a ring: the query skeleton keeps both ways round, so the start opens a region on each
    EXPECT_GE(p->dynamicRegions()->created(), 2u);
}

TEST_F(DRRRTTest, SolvesTheMaze)
{
    auto p = solveValidated(ProblemFactory::fromFile(scenarioPath("maze_2d")));
    ASSERT_TRUE(p->dynamicRegions());
    // the regions were handed on along the serpentine: junctions explored, edges passed
    EXPECT_GE(p->dynamicRegions()->passed(), 2u);
    EXPECT_GE(p->dynamicRegions()->created(), 3u);
}

TEST_F(DRRRTTest, SolvesAOneRobotHandMadeScenario)
{
    Scenario s = room2(6, 4);
    s.name = "u_turn";
    s.workspace = uTurn();
    s.robots.push_back(robot("r", disc(0.15), pose2(0.5, 1.0), pose2(0.5, 3.0)));
    solveValidated(ProblemFactory::create(s));
}

TEST_F(DRRRTTest, WorksOnAPlainSE2Setup)
{
    const skeleton::Workspace ws = uTurn();
    auto skeleton = std::make_shared<const skeleton::Skeleton>(skeleton::computeMedialAxis2D(ws));
    auto ss = se2Setup(ws, 0.15, {0.5, 1.0, 0}, {0.5, 3.0, 0});
    auto planner = std::make_shared<DRRRT>(ss->getSpaceInformation(), skeleton, 0.15);
    ss->setPlanner(planner);
    ASSERT_EQ(ss->solve(20.0), ob::PlannerStatus::EXACT_SOLUTION);
    const og::PathGeometric& path = ss->getSolutionPath();
    EXPECT_TRUE(path.check());
    for (std::size_t i = 0; i < path.getStateCount(); ++i)
        EXPECT_GT(ws.clearance(planner->position(path.getState(i))), 0.15);
    EXPECT_GT(planner->regionSamples(), 0u);
    EXPECT_GE(planner->dynamicRegions()->created(), 1u);
}

TEST_F(DRRRTTest, WorksOnAPlainSE3Setup)
{
    // A 4 m cube split at x = 2 by a plate with a 0.8 m square hole; a hand-made skeleton through it.
    skeleton::Workspace ws;
    ws.dimension = 3;
    ws.bounds = aabb({0, 0, 0}, {4, 4, 4});
    ws.boxes = {aabb({1.9, 0, 0}, {2.1, 1.6, 4}), aabb({1.9, 2.4, 0}, {2.1, 4, 4}),
                aabb({1.9, 1.6, 0}, {2.1, 2.4, 1.6}), aabb({1.9, 1.6, 2.4}, {2.1, 2.4, 4})};
    auto graph = std::make_shared<skeleton::Skeleton>(3);
    graph->addVertex(Vector3d(0.8, 2, 2), 0.8);
    graph->addVertex(Vector3d(3.2, 2, 2), 0.8);
    graph->addEdge(0, 1, {Vector3d(0.8, 2, 2), Vector3d(2, 2, 2), Vector3d(3.2, 2, 2)}, {0.8, 0.4, 0.8});

    auto space = std::make_shared<ob::SE3StateSpace>();
    ob::RealVectorBounds bounds(3);
    bounds.setLow(0.0);
    bounds.setHigh(4.0);
    space->setBounds(bounds);
    auto ss = std::make_shared<og::SimpleSetup>(space);
    ss->setStateValidityChecker(
        [ws](const ob::State* s)
        {
            const auto* se3 = s->as<ob::SE3StateSpace::StateType>();
            return ws.clearance(Vector3d(se3->getX(), se3->getY(), se3->getZ())) > 0.15;
        });
    ss->getSpaceInformation()->setStateValidityCheckingResolution(0.002);
    ob::ScopedState<ob::SE3StateSpace> start(space), goal(space);
    start->setXYZ(0.5, 0.5, 0.5);
    start->rotation().setIdentity();
    goal->setXYZ(3.5, 3.5, 3.5);
    goal->rotation().setIdentity();
    ss->setStartAndGoalStates(start, goal, 0.05);

    auto planner = std::make_shared<DRRRT>(ss->getSpaceInformation(), graph, 0.15);
    planner->setRange(1.0);
    ss->setPlanner(planner);
    ASSERT_EQ(ss->solve(20.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_TRUE(ss->getSolutionPath().check());
    EXPECT_GT(planner->regionSamples(), 0u);
    EXPECT_TRUE(
        planner->position(ss->getSolutionPath().getStates().back()).isApprox(Vector3d(3.5, 3.5, 3.5), 0.1));
}

TEST_F(DRRRTTest, SameSeedSamePath)
{
    std::vector<std::vector<double>> paths;
    std::vector<unsigned long> iterations;
    for (int run = 0; run < 2; ++run)
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_NONE);  // re-seeding after RNG use logs an error
        ompl::RNG::setSeed(11);
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        auto problem = ProblemFactory::fromFile(scenarioPath("maze_2d"));
        auto planner = PlannerFactory::instance().create("DRRRT", *problem);
        problem->setup()->setPlanner(planner);
        ASSERT_EQ(problem->setup()->solve(20.0), ob::PlannerStatus::EXACT_SOLUTION);
        paths.push_back(pathCoordinates(problem->setup()->getSolutionPath(), problem->space()));
        iterations.push_back(drrrtOf(planner)->iterations());
    }
    EXPECT_EQ(iterations[0], iterations[1]);
    EXPECT_EQ(paths[0], paths[1]);
}

TEST_F(DRRRTTest, ExploreOneNeverSamplesARegion)
{
    auto problem = ProblemFactory::fromFile(scenarioPath("track_1robot"));
    auto planner = PlannerFactory::instance().create("DRRRT", *problem);
    planner->params().setParam("explore", "1");
    problem->setup()->setPlanner(planner);
    ASSERT_EQ(problem->setup()->solve(20.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_GT(drrrtOf(planner)->iterations(), 0u);
    EXPECT_EQ(drrrtOf(planner)->regionSamples(), 0u);
    EXPECT_EQ(property(planner, "region samples INTEGER"), 0u);

    // the same problem with the default explore does sample regions (the counter can move)
    problem->setup()->clear();
    planner->params().setParam("explore", "0.2");
    ASSERT_EQ(problem->setup()->solve(20.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_GT(property(planner, "region samples INTEGER"), 0u);
}

TEST_F(DRRRTTest, ParametersAreDeclared)
{
    auto problem = ProblemFactory::fromFile(scenarioPath("track_1robot"));
    auto planner = PlannerFactory::instance().create("DRRRT", *problem);
    for (const char* name : {"range", "explore", "region_factor", "max_failures", "vertex_radius",
                             "intermediate_spacing", "goal_bias", "failures_since_advance"})
        EXPECT_TRUE(planner->params().hasParam(name)) << name;
    EXPECT_TRUE(planner->params().setParam("max_failures", "7"));
    EXPECT_EQ(drrrtOf(planner)->getMaxFailures(), 7u);
    EXPECT_DOUBLE_EQ(drrrtOf(planner)->getRange(), problem->options().range);
    for (const char* name : {"iterations INTEGER", "active regions INTEGER"})
        EXPECT_EQ(planner->getPlannerProgressProperties().count(name), 1u) << name;
}

TEST_F(DRRRTTest, ContinuesClearsAndReportsTheTree)
{
    // A fixed seed, and 100 iterations a call: with 200 on a random seed, the first call solved maze_2d for 2
    // seeds of 1..2000 (1119, 1523), failing the EXPECT_NE; with 100, none of the 2000 did.
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);  // re-seeding after RNG use logs an error
    ompl::RNG::setSeed(7);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    auto problem = ProblemFactory::fromFile(scenarioPath("maze_2d"));
    auto planner = PlannerFactory::instance().create("DRRRT", *problem);
    problem->setup()->setPlanner(planner);
    problem->setup()->setup();
    auto dr = drrrtOf(planner);

    int checks = 0;
    const ob::PlannerTerminationCondition fewIterations([&] { return ++checks > 100; });
    EXPECT_NE(problem->setup()->solve(fewIterations), ob::PlannerStatus::EXACT_SOLUTION);
    const unsigned long firstIterations = dr->iterations();
    ob::PlannerData first(problem->spaceInformation());
    planner->getPlannerData(first);
    EXPECT_GT(first.numVertices(), 1u);
    EXPECT_EQ(first.numStartVertices(), 1u);
    EXPECT_EQ(first.numEdges(), first.numVertices() - 1);  // a tree
    EXPECT_EQ(first.properties.count("regions created INTEGER"), 1u);
    EXPECT_EQ(first.properties.count("regions deleted by failure INTEGER"), 1u);

    // a second call continues the same tree
    checks = 0;
    problem->setup()->solve(fewIterations);
    EXPECT_GT(dr->iterations(), firstIterations);
    ob::PlannerData second(problem->spaceInformation());
    planner->getPlannerData(second);
    EXPECT_GT(second.numVertices(), first.numVertices());
    EXPECT_EQ(second.numStartVertices(), 1u);

    // clear() frees the tree and the regions
    planner->clear();
    ob::PlannerData cleared(problem->spaceInformation());
    planner->getPlannerData(cleared);
    EXPECT_EQ(cleared.numVertices(), 0u);
    EXPECT_EQ(dr->iterations(), 0u);
    EXPECT_EQ(dr->dynamicRegions(), nullptr);

    // and it solves from scratch afterwards
    problem->setup()->getProblemDefinition()->clearSolutionPaths();
    EXPECT_EQ(problem->setup()->solve(20.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(property(planner, "regions created INTEGER"), dr->dynamicRegions()->created());
}

TEST_F(DRRRTTest, StopsOnTheTerminationConditionWhenUnsolvable)
{
    // The goal is walled in: no skeleton path, no solution; DR-RRT falls back to RRT and must stop.
    skeleton::Workspace ws = uTurn();
    ws.boxes.push_back(aabb({0, 2.6, 0}, {1.4, 2.7, 0}));
    ws.boxes.push_back(aabb({1.3, 2.2, 0}, {1.4, 4, 0}));
    auto skeleton = std::make_shared<const skeleton::Skeleton>(skeleton::computeMedialAxis2D(ws));
    auto ss = se2Setup(ws, 0.15, {0.5, 1.0, 0}, {0.5, 3.2, 0});
    auto planner = std::make_shared<DRRRT>(ss->getSpaceInformation(), skeleton, 0.15);
    ss->setPlanner(planner);
    ss->setup();
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    int checks = 0;
    const auto status = ss->solve(ob::PlannerTerminationCondition([&] { return ++checks > 2000; }));
    EXPECT_NE(status, ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(planner->dynamicRegions(), nullptr);
    EXPECT_GE(planner->iterations(), 1999u);
    EXPECT_LE(planner->iterations(), 2001u);
}

TEST_F(DRRRTTest, RejectsWhatItCannotPlanFor)
{
    auto twoRobots = ProblemFactory::fromFile(scenarioPath("inlet"));
    EXPECT_THROW(PlannerFactory::instance().create("DRRRT", *twoRobots), ompl::Exception);

    auto skeleton = std::make_shared<const skeleton::Skeleton>(skeleton::computeMedialAxis2D(uTurn()));
    auto rv = std::make_shared<ob::RealVectorStateSpace>(2);
    rv->setBounds(0, 1);
    EXPECT_THROW(DRRRT(std::make_shared<ob::SpaceInformation>(rv), skeleton, 0.15), ompl::Exception);

    auto pair = std::make_shared<ob::CompoundStateSpace>();
    pair->addSubspace(std::make_shared<ob::SE2StateSpace>(), 1.0);
    pair->addSubspace(std::make_shared<ob::SE2StateSpace>(), 1.0);
    EXPECT_THROW(DRRRT(std::make_shared<ob::SpaceInformation>(pair), skeleton, 0.15), ompl::Exception);

    auto se2 = std::make_shared<ob::SpaceInformation>(std::make_shared<ob::SE2StateSpace>());
    EXPECT_THROW(DRRRT(se2, nullptr, 0.15), ompl::Exception);
    EXPECT_THROW(DRRRT(se2, skeleton, 0.0), ompl::Exception);
    EXPECT_THROW(
        DRRRT(std::make_shared<ob::SpaceInformation>(std::make_shared<ob::SE3StateSpace>()), skeleton, 0.15),
        ompl::Exception);  // a 2D skeleton for a 3D robot
}
