// The decoupled baselines (issue 14): prioritized space-time search on hand-made roadmaps, the MRdRRT
// direction oracle, and both planners on the shipped inlet and hallway_cross with validated plans.

#include <gtest/gtest.h>

#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/util/Console.h>
#include <filesystem>

#include "FoundationTestUtil.h"
#include "ompl_cdr/PlannerFactory.h"
#include "ompl_cdr/ProblemFactory.h"
#include "ompl_cdr/planners/MRdRRT.h"
#include "ompl_cdr/planners/RobotRoadmap.h"
#include "ompl_cdr/planners/SpaceTimeSearch.h"

using namespace ompl_cdr;
using namespace ompl_cdr::test;
namespace ob = ompl::base;

namespace
{
std::size_t addPoint(RobotRoadmap& roadmap, double x, double y)
{
    ob::State* state = roadmap.spaceInformation()->allocState();
    state->as<ob::SE2StateSpace::StateType>()->setXY(x, y);
    state->as<ob::SE2StateSpace::StateType>()->setYaw(0.0);
    const std::size_t v = roadmap.addVertex(state);
    roadmap.spaceInformation()->freeState(state);
    return v;
}

/// A corridor y = 3 through x = 0.5, 1.5, ..., 5.5 (vertices 0..5); \a pocket adds a vertex at (3, 3.4)
/// joined to the corridor at (3, 3), which is vertex 6 (x = 3 is between vertices 2 and 3, so the corridor
/// for both robots also holds (3, 3) as vertex 7 between them).
std::unique_ptr<RobotRoadmap> corridor(const MultiRobotProblem& p, unsigned int robot, bool pocket)
{
    auto roadmap = std::make_unique<RobotRoadmap>(p, robot);
    for (int k = 0; k < 6; ++k)
        addPoint(*roadmap, 0.5 + k, 3.0);
    const std::size_t pocketVertex = addPoint(*roadmap, 3.0, 3.4);
    const std::size_t junction = addPoint(*roadmap, 3.0, 3.0);
    for (std::size_t k = 0; k < 5; ++k)
        if (k != 2)
            roadmap->addEdge(k, k + 1);
    roadmap->addEdge(2, junction);
    roadmap->addEdge(junction, 3);
    if (pocket)
        roadmap->addEdge(junction, pocketVertex);
    return roadmap;
}

void solveAndValidate(const MultiRobotProblemPtr& p, const std::string& planner, double seconds)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    p->setup()->setPlanner(PlannerFactory::instance().create(planner, *p));
    ASSERT_EQ(p->setup()->solve(seconds), ob::PlannerStatus::EXACT_SOLUTION) << planner;
    const auto& path = p->setup()->getSolutionPath();
    EXPECT_TRUE(compositePathValid(p->spaceInformation(), path));
    EXPECT_TRUE(p->goal()->isSatisfied(path.getState(path.getStateCount() - 1)));
    const auto violation = p->validator().firstViolation(p->makePlan(path));
    EXPECT_FALSE(violation) << violation->describe();
    ob::PlannerData data(p->spaceInformation());
    p->setup()->getPlanner()->getPlannerData(data);
    EXPECT_GT(data.numVertices(), 1u);
}
}  // namespace

// A (no way to dodge) crosses the corridor left to right; B, starting at x = 4 on A's way, must duck into
// the pocket before A gets there and wait in it until A has passed.
TEST(SpaceTimeSearch, SwapNeedsAWaitInThePocket)
{
    Scenario s = room2(6, 6);
    s.robots.push_back(robot("A", disc(0.15), pose2(0.5, 3), pose2(5.5, 3)));
    s.robots.push_back(robot("B", disc(0.15), pose2(4.0, 3), pose2(0.5, 3)));
    auto p = ProblemFactory::create(s);
    std::vector<std::unique_ptr<RobotRoadmap>> roadmaps;
    roadmaps.push_back(corridor(*p, 0, false));
    roadmaps.push_back(corridor(*p, 1, true));
    roadmaps[0]->setQuery(0, 5);
    const std::size_t bStart = addPoint(*roadmaps[1], 4.0, 3.0);
    roadmaps[1]->addEdge(bStart, 3);
    roadmaps[1]->addEdge(bStart, 4);
    roadmaps[1]->setQuery(bStart, 0);

    SpaceTimeSearch search(roadmaps, p->checker(), nullptr, p->options().resolution);
    search.setWaitTime(0.1);
    const auto never = ob::PlannerTerminationCondition([] { return false; });
    auto a = search.plan(0, 0, {}, never);
    ASSERT_TRUE(a);
    EXPECT_NEAR(a->endTime(), 5.0, 1e-9);  // straight through
    auto b = search.plan(1, bStart, {*a}, never);
    ASSERT_TRUE(b);
    bool waitedInPocket = false;
    for (std::size_t k = 0; k + 1 < b->vertices.size(); ++k)
        waitedInPocket |= b->vertices[k] == 6 && b->vertices[k + 1] == 6 && b->times[k + 1] > b->times[k];
    EXPECT_TRUE(waitedInPocket);
    EXPECT_GT(b->endTime(), roadmaps[1]->timeToGoal(bStart) + 0.1);

    const auto path = search.compose(p->spaceInformation(), {*a, *b});
    EXPECT_TRUE(compositePathValid(p->spaceInformation(), *path));
    EXPECT_TRUE(p->goal()->isSatisfied(path->getState(path->getStateCount() - 1)));
    const auto violation = p->validator().firstViolation(p->makePlan(*path));
    EXPECT_FALSE(violation) << violation->describe();

    // Without the pocket, B has nowhere to go: the search says so instead of returning a colliding path.
    std::vector<std::unique_ptr<RobotRoadmap>> noPocket;
    noPocket.push_back(corridor(*p, 0, false));
    noPocket.push_back(corridor(*p, 1, false));
    noPocket[0]->setQuery(0, 5);
    noPocket[1]->setQuery(4, 0);
    SpaceTimeSearch blocked(noPocket, p->checker(), nullptr, p->options().resolution);
    auto a2 = blocked.plan(0, 0, {}, never);
    ASSERT_TRUE(a2);
    EXPECT_FALSE(blocked.plan(1, 4, {*a2}, never));
}

TEST(DecoupledPRM, SolvesInletAndHallwayCross)
{
    for (const char* name : {"inlet", "hallway_cross"})
    {
        if (!std::filesystem::exists(test::shippedScenario(name)))
            GTEST_SKIP() << test::shippedScenario(name) << " not found";
        solveAndValidate(ProblemFactory::fromFile(test::shippedScenario(name), 2), "DecoupledPRM", 20.0);
    }
}

// The MRdRRT direction oracle on a hand-made star: the neighbour closest in direction to the sample, per
// robot, and no move when every neighbour points away from it.
TEST(MRdRRT, DirectionOraclePicksTheNeighbourClosestInDirection)
{
    Scenario s = room2(6, 6);
    s.robots.push_back(robot("A", disc(0.15), pose2(3, 3), pose2(4, 3)));
    auto p = ProblemFactory::create(s);
    RobotRoadmap roadmap(*p, 0);
    const std::size_t centre = addPoint(roadmap, 3.0, 3.0);
    const std::size_t east = addPoint(roadmap, 4.0, 3.0);
    const std::size_t north = addPoint(roadmap, 3.0, 4.0);
    const std::size_t west = addPoint(roadmap, 2.0, 3.0);
    const std::size_t southEast = addPoint(roadmap, 3.7, 2.3);
    for (std::size_t v : {east, north, west, southEast})
        roadmap.addEdge(centre, v);
    roadmap.setQuery(centre, east);

    EXPECT_EQ(MRdRRT::directionNeighbour(roadmap, centre, {5.0, 3.5, 0.0}), east);
    EXPECT_EQ(MRdRRT::directionNeighbour(roadmap, centre, {3.2, 10.0, 0.0}), north);
    EXPECT_EQ(MRdRRT::directionNeighbour(roadmap, centre, {3.0, -5.0, 0.0}), southEast);
    EXPECT_EQ(MRdRRT::directionNeighbour(roadmap, centre, {0.5, 3.2, 0.0}), west);
    // The nearer neighbour is not preferred: direction is what counts.
    EXPECT_EQ(MRdRRT::directionNeighbour(roadmap, centre, {5.0, 1.0, 0.0}), southEast);
    // West's only neighbour points away from a target further west: stay.
    EXPECT_EQ(MRdRRT::directionNeighbour(roadmap, west, {0.0, 3.0, 0.0}), west);
    EXPECT_EQ(MRdRRT::directionNeighbour(roadmap, centre, {3.0, 3.0, 0.0}), centre);
}

TEST(MRdRRT, SolvesInletAndHallwayCross)
{
    for (const char* name : {"inlet", "hallway_cross"})
    {
        if (!std::filesystem::exists(test::shippedScenario(name)))
            GTEST_SKIP() << test::shippedScenario(name) << " not found";
        solveAndValidate(ProblemFactory::fromFile(test::shippedScenario(name), 2), "MRdRRT", 20.0);
    }
}
