// CBS-MP (issue 15): continuous conflicts and time-window constraints on hand-made roadmaps, DR-PRM
// roadmaps, and the planner on the shipped inlet and hallway_cross with validated plans.

#include <gtest/gtest.h>

#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <cmath>
#include <filesystem>

#include "FoundationTestUtil.h"
#include "ompl_cdr/PlannerFactory.h"
#include "ompl_cdr/ProblemFactory.h"
#include "ompl_cdr/planners/CBSMP.h"
#include "ompl_cdr/planners/RoadmapCbs.h"
#include "ompl_cdr/planners/TimedConflictFinder.h"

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

/// A plus-shaped roadmap: a west-east line y = 3 and a south-north line x = 3 through x, y = 1..5,
/// crossing at (3, 3) (vertex 2 of both lines: the west-east line is vertices 0..4, the south-north
/// line 5..8 plus the shared centre).
std::unique_ptr<RobotRoadmap> plus(const MultiRobotProblem& p, unsigned int robot)
{
    auto roadmap = std::make_unique<RobotRoadmap>(p, robot);
    for (int k = 0; k < 5; ++k)
        addPoint(*roadmap, 1.0 + k, 3.0);
    for (int k : {0, 1, 3, 4})
        addPoint(*roadmap, 3.0, 1.0 + k);
    for (std::size_t k = 0; k < 4; ++k)
        roadmap->addEdge(k, k + 1);
    roadmap->addEdge(5, 6);
    roadmap->addEdge(6, 2);
    roadmap->addEdge(2, 7);
    roadmap->addEdge(7, 8);
    return roadmap;
}

bool waits(const TimedPath& path)
{
    for (std::size_t k = 0; k + 1 < path.vertices.size(); ++k)
        if (path.vertices[k] == path.vertices[k + 1] && path.times[k + 1] > path.times[k])
            return true;
    return false;
}
}  // namespace

// A goes west to east, B south to north, both through the centre at the same time. CBS finds the
// collision, constrains each robot in one branch to keep clear of the other's move through the centre
// for the collision's window, and in the solution one robot waits.
TEST(RoadmapCbs, ResolvesACrossingByATimeConstraint)
{
    Scenario s = room2(6, 6);
    s.robots.push_back(robot("A", disc(0.2), pose2(1, 3), pose2(5, 3)));
    s.robots.push_back(robot("B", disc(0.2), pose2(3, 1), pose2(3, 5)));
    auto p = ProblemFactory::create(s);
    std::vector<std::unique_ptr<RobotRoadmap>> roadmaps;
    roadmaps.push_back(plus(*p, 0));
    roadmaps.push_back(plus(*p, 1));
    roadmaps[0]->setQuery(0, 4);
    roadmaps[1]->setQuery(5, 8);

    RoadmapCbs::Options options;
    options.waitTime = 0.25;
    options.conflictPenalty = 0.0;  // plain CBS: the root's paths are the straight ones
    RoadmapCbs cbs(roadmaps, p->checker(), nullptr, p->options().resolution, options);
    const auto never = ob::PlannerTerminationCondition([] { return false; });
    ASSERT_EQ(cbs.solve(never), RoadmapCbs::Outcome::Solved);

    // The straight paths collide at the centre: that is the first conflict split, on the moves into it.
    ASSERT_FALSE(cbs.splitConflicts().empty());
    const TimedConflict& first = cbs.splitConflicts().front();
    EXPECT_GT(first.time, 0.5);
    EXPECT_LT(first.time, 2.0);
    for (int side = 0; side < 2; ++side)
    {
        // Each robot is to keep clear of the other's move into or out of the centre, for the window.
        const MotionConstraint& c = first.constraints[side];
        EXPECT_EQ(c.other, first.robots[1 - side]);
        EXPECT_LT(c.begin, c.end);
        EXPECT_LE(c.moveBegin, c.begin);
        EXPECT_GE(c.moveEnd, c.end);
        EXPECT_TRUE(c.to == 2 || c.from == 2) << c.from << " -> " << c.to;
    }

    const auto& paths = cbs.paths();
    ASSERT_EQ(paths.size(), 2u);
    TimedConflictFinder finder(roadmaps, p->checker(), nullptr, p->options().resolution);
    EXPECT_FALSE(finder.first(paths[0], paths[1]));
    EXPECT_NE(waits(paths[0]), waits(paths[1]));  // exactly one waits
    EXPECT_NEAR(std::min(paths[0].endTime(), paths[1].endTime()), 4.0, 1e-9);
    EXPECT_GT(std::max(paths[0].endTime(), paths[1].endTime()), 4.0);

    const auto path = cbs.lowLevel().compose(p->spaceInformation(), paths);
    EXPECT_TRUE(compositePathValid(p->spaceInformation(), *path));
    const auto violation = p->validator().firstViolation(p->makePlan(*path));
    EXPECT_FALSE(violation) << violation->describe();
}

// The DR-PRM roadmap: region samples are drawn, start and goal connect, and growing it keeps the vertices
// it had (CBS constraints refer to them) while adding new ones.
TEST(CBSMP, DrPrmRoadmapsGrowKeepingTheirVertices)
{
    if (!std::filesystem::exists(test::shippedScenario("inlet")))
        GTEST_SKIP() << test::shippedScenario("inlet") << " not found";
    // A fixed seed: the size check at the end compares the two robots' roadmaps, whose sizes the seed sets.
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);  // re-seeding after RNG use logs an error
    ompl::RNG::setSeed(7);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    auto p = ProblemFactory::fromFile(test::shippedScenario("inlet"), 2);
    auto planner = std::dynamic_pointer_cast<CBSMP>(PlannerFactory::instance().create("CBSMP", *p));
    ASSERT_TRUE(planner);
    p->setup()->setPlanner(planner);
    ASSERT_EQ(p->setup()->solve(20.0), ob::PlannerStatus::EXACT_SOLUTION);
    RobotRoadmap& roadmap = *planner->roadmaps().at(0);
    EXPECT_TRUE(std::isfinite(roadmap.timeToGoal(roadmap.start())));
    const std::size_t before = roadmap.size();
    const Eigen::Vector3d kept = roadmap.position(before / 2);
    EXPECT_TRUE(roadmap.grow(50, ob::PlannerTerminationCondition([] { return false; })));
    EXPECT_EQ(roadmap.size(), before + 50);
    EXPECT_EQ(roadmap.position(before / 2), kept);

    ob::PlannerData data(p->spaceInformation());
    planner->getPlannerData(data);
    EXPECT_GT(std::stoul(data.properties["roadmap vertices INTEGER"]), 2 * before - 10);
    EXPECT_GE(std::stoul(data.properties["constraint tree nodes INTEGER"]), 1u);
}

TEST(CBSMP, SolvesInletAndHallwayCrossWithValidPlansSameSeedSamePlan)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    for (const char* name : {"inlet", "hallway_cross"})
    {
        if (!std::filesystem::exists(test::shippedScenario(name)))
            GTEST_SKIP() << test::shippedScenario(name) << " not found";
        std::vector<double> makespans;
        for (int run = 0; run < 2; ++run)
        {
            ompl::msg::setLogLevel(ompl::msg::LOG_NONE);  // re-seeding after RNG use logs an error
            ompl::RNG::setSeed(7);
            ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
            auto p = ProblemFactory::fromFile(test::shippedScenario(name), 2);
            p->setup()->setPlanner(PlannerFactory::instance().create("CBSMP", *p));
            ASSERT_EQ(p->setup()->solve(20.0), ob::PlannerStatus::EXACT_SOLUTION) << name;
            const auto& path = p->setup()->getSolutionPath();
            EXPECT_TRUE(compositePathValid(p->spaceInformation(), path));
            const Plan plan = p->makePlan(path);
            const auto violation = p->validator().firstViolation(plan);
            EXPECT_FALSE(violation) << name << ": " << violation->describe();
            makespans.push_back(plan.makespan);
        }
        EXPECT_EQ(makespans[0], makespans[1]) << name;
    }
}
