// CDR-RRT: solves narrow-passage scenarios with validated plans, is deterministic for a seed, advances
// composite regions in lockstep, never re-proposes a failed composite edge, and epsilon = 1 never samples
// a region.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <string>
#include <tuple>

#include <ompl/base/PlannerData.h>
#include <ompl/util/Console.h>

#include "ompl_cdr/MapImport.h"
#include "ompl_cdr/ProblemFactory.h"
#include "ompl_cdr/ScenarioLoader.h"
#include "ompl_cdr/WorkspaceSkeleton.h"
#include "ompl_cdr/planners/CDRRRT.h"
#include "ompl_cdr/planners/CompositeRegion.h"
#include "ompl_cdr/planners/CompositeSkeleton.h"
#include "ompl_cdr/planners/SkeletonRoadmap.h"

#include "FoundationTestUtil.h"

namespace
{
using ompl_cdr::CDRRRT;
using ompl_cdr::CompositeRegion;
using ompl_cdr::CompositeSkeleton;
using ompl_cdr::SkeletonRoadmap;

struct PlanRun
{
    bool solved{false};
    bool valid{false};
    std::string violation;
    std::vector<std::vector<double>> states;
    std::uint64_t regionSamples{0};
    std::uint64_t iterations{0};
};

PlanRun plan(const std::string& scenario, std::optional<int> robots, std::uint32_t seed, double seconds,
             double explore = -1.0, std::uint64_t maxIterations = 0)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    auto problem = ompl_cdr::ProblemFactory::fromFile(ompl_cdr::test::shippedScenario(scenario), robots);
    auto planner = CDRRRT::forProblem(*problem);
    planner->setSeed(seed);
    if (explore >= 0.0)
        planner->setExplore(explore);
    auto& ss = *problem->setup();
    ss.setPlanner(planner);
    ss.setup();
    ompl::base::PlannerStatus status;
    if (maxIterations > 0)
        status = planner->solve(
            ompl::base::PlannerTerminationCondition([&] { return planner->iterations() >= maxIterations; }));
    else
        status = ss.solve(seconds);
    PlanRun run;
    run.regionSamples = planner->regionSamples();
    run.iterations = planner->iterations();
    run.solved = status == ompl::base::PlannerStatus::EXACT_SOLUTION;
    if (!run.solved)
        return run;
    auto& path = *ss.getProblemDefinition()->getSolutionPath()->as<ompl::geometric::PathGeometric>();
    const auto violation = problem->validator().firstViolation(problem->makePlan(path));
    run.valid = !violation;
    if (violation)
        run.violation = violation->describe();
    const auto& space = problem->spaceInformation()->getStateSpace();
    for (std::size_t i = 0; i < path.getStateCount(); ++i)
    {
        std::vector<double> values;
        space->copyToReals(values, path.getState(i));
        run.states.push_back(values);
    }
    return run;
}

bool haveScenarios()
{
    return std::filesystem::exists(ompl_cdr::test::shippedScenario("inlet")) &&
           std::filesystem::exists(ompl_cdr::test::shippedScenario("hallway_cross"));
}
}  // namespace

TEST(CDRRRT, SolvesInletWithValidPlan)
{
    if (!haveScenarios())
        GTEST_SKIP() << "scenarios/ not found under " << OMPL_CDR_SOURCE_DIR;
    const PlanRun run = plan("inlet", std::nullopt, 1, 30.0);
    ASSERT_TRUE(run.solved);
    EXPECT_TRUE(run.valid) << run.violation;
}

TEST(CDRRRT, SolvesHallwayCrossWithFourRobots)
{
    if (!haveScenarios())
        GTEST_SKIP() << "scenarios/ not found under " << OMPL_CDR_SOURCE_DIR;
    for (std::uint32_t seed : {1u, 2u})
    {
        const PlanRun run = plan("hallway_cross", 4, seed, 30.0);
        ASSERT_TRUE(run.solved) << "seed " << seed;
        EXPECT_TRUE(run.valid) << "seed " << seed << ": " << run.violation;
    }
}

TEST(CDRRRT, SameSeedSamePlan)
{
    if (!haveScenarios())
        GTEST_SKIP() << "scenarios/ not found under " << OMPL_CDR_SOURCE_DIR;
    const PlanRun a = plan("hallway_cross", 4, 7, 30.0);
    const PlanRun b = plan("hallway_cross", 4, 7, 30.0);
    ASSERT_TRUE(a.solved);
    ASSERT_TRUE(b.solved);
    EXPECT_EQ(a.iterations, b.iterations);
    EXPECT_EQ(a.states, b.states);
}

TEST(CDRRRT, ExploreOneNeverSamplesARegion)
{
    if (!haveScenarios())
        GTEST_SKIP() << "scenarios/ not found under " << OMPL_CDR_SOURCE_DIR;
    const PlanRun whole = plan("inlet", std::nullopt, 3, 0.0, 1.0, 500);
    EXPECT_EQ(whole.regionSamples, 0u);
    EXPECT_GT(whole.iterations, 0u);
    // The counter does count: with epsilon = 0 every guided iteration samples a region.
    const PlanRun guided = plan("inlet", std::nullopt, 3, 0.0, 0.0, 20);
    EXPECT_GT(guided.regionSamples, 0u);
}

// A perfect maze (a tree) of 2-cell corridors and 1-cell walls, 20 x 20 cells of 1 m, 12 robots: two
// 0.3 m discs pass side by side in a corridor, but MAPF on its roadmap sees single lanes that meet at
// junctions, so its moves have robots follow one another round bends and off the spurs of starts and
// goals, where the two robots' ball centres at one intermediate lie closer than two radii. The robot that
// was in its ball first used to be kept where it stood, and there it could leave the other's ball no free
// centre: the composite edge failed, and each failure cost a MAPF re-plan. Before the fix seeds 1-3 had
// 47, 17 and 82 failed edges (cdr_plan --time 10 did not solve seed 1), after it 2, 4 and 4. Made with a
// depth-first maze generator (corridor cells 2, maze seed 1) and random start and goal cells.
const char* const kTwoWideMaze =
    "type octile\nheight 20\nwidth 20\nmap\n"
    "........@...........\n"
    "........@...........\n"
    "@@@@@@..@@@@..@@@@..\n"
    ".....@.....@..@.....\n"
    ".....@.....@..@.....\n"
    "@@@..@@@@..@@@@..@..\n"
    ".....@.....@.....@..\n"
    ".....@.....@.....@..\n"
    "..@..@..@@@@..@@@@..\n"
    "..@..@..@.....@..@..\n"
    "..@..@..@.....@..@..\n"
    "..@@@@..@..@@@@..@..\n"
    "........@..@........\n"
    "........@..@........\n"
    "..@@@@@@@..@..@@@@@@\n"
    "..@........@..@.....\n"
    "..@........@..@.....\n"
    "..@..@@@@@@@..@..@..\n"
    ".....@...........@..\n"
    ".....@...........@..\n";

TEST(CDRRRT, SolvesATwoRobotWideMazeWithoutStallingOnFollowers)
{
    namespace fs = std::filesystem;
    const fs::path dir = fs::path(OMPL_CDR_BINARY_DIR) / "test_cdrrrt_tmp" / "two_wide_maze";
    fs::create_directories(dir);
    std::ofstream(dir / "maze.map") << kTwoWideMaze;
    // start column, start row, goal column, goal row (rows count from the top, as in the map file)
    const int cells[][4] = {{0, 16, 12, 10}, {0, 3, 18, 2},    {10, 7, 16, 7}, {16, 4, 3, 4},
                            {2, 13, 14, 7},  {16, 7, 12, 15},  {16, 0, 13, 7}, {13, 2, 11, 10},
                            {8, 19, 15, 0},  {10, 10, 18, 10}, {6, 12, 5, 1},  {11, 0, 19, 16}};
    {
        std::ofstream scen(dir / "maze.scen");
        scen << "version 1\n";
        for (const auto& c : cells)
            scen << "0\tmaze.map\t20\t20\t" << c[0] << "\t" << c[1] << "\t" << c[2] << "\t" << c[3]
                 << "\t1.0\n";
    }
    ompl_cdr::MapImportOptions map;
    map.file = (dir / "maze.map").string();
    ompl_cdr::ScenAgentsOptions agents;
    agents.file = (dir / "maze.scen").string();
    agents.agents = std::size(cells);
    const ompl_cdr::Scenario scenario = ompl_cdr::importMapScenario(map, agents);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    for (std::uint32_t seed : {1u, 2u, 3u})
    {
        auto problem = ompl_cdr::ProblemFactory::create(scenario);
        auto planner = CDRRRT::forProblem(*problem);
        planner->setSeed(seed);
        planner->params().setParam("anytime_budget", "0");
        auto& ss = *problem->setup();
        ss.setPlanner(planner);
        ss.setup();
        // An iteration budget (deterministic); the clock only stops a stalled run, which sits in MAPF calls
        // whose iterations do not count.
        const auto t0 = std::chrono::steady_clock::now();
        const auto status = planner->solve(ompl::base::PlannerTerminationCondition(
            [&]
            {
                return planner->iterations() >= 3000 ||
                       std::chrono::steady_clock::now() - t0 > std::chrono::seconds(20);
            }));
        ASSERT_EQ(status, ompl::base::PlannerStatus::EXACT_SOLUTION)
            << "seed " << seed << ": " << planner->iterations() << " iterations, " << planner->mapfCalls()
            << " MAPF calls, " << planner->failedEdges() << " failed edges";
        EXPECT_LE(planner->failedEdges(), 10u) << "seed " << seed;
        auto& path = *ss.getProblemDefinition()->getSolutionPath()->as<ompl::geometric::PathGeometric>();
        const auto violation = problem->validator().firstViolation(problem->makePlan(path));
        EXPECT_FALSE(violation) << "seed " << seed << ": " << violation->describe();
    }
}

// The shortcutting before a solution is returned is a fixed number of tries, each a whole team's motion
// check; it stops with the termination condition (maze-32-32-2 k = 50 ran 1.8 s past --time in it). With
// the condition true from the solution's iteration on, the path is the unshortened tree path.
TEST(CDRRRT, ShortcuttingStopsWithTheTerminationCondition)
{
    if (!haveScenarios())
        GTEST_SKIP() << "scenarios/ not found under " << OMPL_CDR_SOURCE_DIR;
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    auto run = [](bool shortcut, std::uint64_t maxIterations, std::uint64_t& iterations)
    {
        auto problem =
            ompl_cdr::ProblemFactory::fromFile(ompl_cdr::test::shippedScenario("hallway_cross"), 4);
        auto planner = CDRRRT::forProblem(*problem);
        planner->setSeed(5);
        planner->params().setParam("shortcut", shortcut ? "1" : "0");
        auto& ss = *problem->setup();
        ss.setPlanner(planner);
        ss.setup();
        const auto status = planner->solve(ompl::base::PlannerTerminationCondition(
            [&] { return maxIterations > 0 && planner->iterations() >= maxIterations; }));
        iterations = planner->iterations();
        EXPECT_EQ(status, ompl::base::PlannerStatus::EXACT_SOLUTION);
        std::vector<std::vector<double>> states;
        if (status != ompl::base::PlannerStatus::EXACT_SOLUTION)
            return states;
        auto& path = *ss.getProblemDefinition()->getSolutionPath()->as<ompl::geometric::PathGeometric>();
        const auto violation = problem->validator().firstViolation(problem->makePlan(path));
        EXPECT_FALSE(violation) << violation->describe();
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
        {
            std::vector<double> values;
            problem->spaceInformation()->getStateSpace()->copyToReals(values, path.getState(i));
            states.push_back(values);
        }
        return states;
    };
    std::uint64_t solvedAt = 0, iterations = 0;
    run(true, 0, solvedAt);
    ASSERT_GT(solvedAt, 0u);
    const auto stopped = run(true, solvedAt, iterations);
    EXPECT_EQ(iterations, solvedAt);
    // Without the stop the tries cut this path from 111 to 20 states.
    const auto unshortened = run(false, solvedAt, iterations);
    EXPECT_EQ(stopped, unshortened);
}

// The paper's Fig. "adv": two point robots on 1D skeletons. Both regions advance by the same number of
// intermediates and stop at the first one whose region no longer contains q_new.
TEST(CompositeRegion, AdvancesInLockstepUntilQNewIsLeftBehind)
{
    const double r = 0.05;
    // Robot 0 travels 4 m along x, robot 1 2 m along y: 4 pieces each (spacing 1), so robot 1's
    // intermediates are half as far apart.
    CompositeRegion region({{{0, 0, 0}, {4, 0, 0}}, {{0, 0, 0}, {0, 2, 0}}}, {r, r}, 2.0, 1.0);
    ASSERT_EQ(region.steps(), 4u);
    EXPECT_DOUBLE_EQ(region.center(1).y(), 0.0);

    // q_new at both robots' first intermediates (within the reach R - r = r): one step, then left behind.
    std::vector<Eigen::Vector3d> q = {{0.02, 0, 0}, {0, 0.01, 0}};
    EXPECT_EQ(region.advancePast(q), 1u);
    EXPECT_EQ(region.region(0).index(), region.region(1).index());
    EXPECT_DOUBLE_EQ(region.center(0).x(), 1.0);
    EXPECT_DOUBLE_EQ(region.center(1).y(), 0.5);
    EXPECT_FALSE(region.containsAll(q));

    // Only robot 0 has reached its second intermediate: the composite region does not contain q_new.
    q = {{1.0, 0, 0}, {0, 0.2, 0}};
    EXPECT_EQ(region.advancePast(q), 0u);
    EXPECT_EQ(region.index(), 1u);

    // Both there: one more step, and both regions move on together.
    q = {{1.01, 0, 0}, {0, 0.49, 0}};
    EXPECT_EQ(region.advancePast(q), 1u);
    EXPECT_EQ(region.region(0).index(), 2u);
    EXPECT_EQ(region.region(1).index(), 2u);
    EXPECT_DOUBLE_EQ(region.center(0).x(), 2.0);
    EXPECT_DOUBLE_EQ(region.center(1).y(), 1.0);

    // At the end the region stays at its last intermediate.
    q = {{2.0, 0, 0}, {0, 1.0, 0}};
    EXPECT_EQ(region.advancePast(q), 1u);
    q = {{3.0, 0, 0}, {0, 1.5, 0}};
    EXPECT_EQ(region.advancePast(q), 1u);
    q = {{4.0, 0, 0}, {0, 2.0, 0}};
    EXPECT_EQ(region.advancePast(q), 0u);
    EXPECT_TRUE(region.atEnd());
    EXPECT_TRUE(region.containsAll(q));
}

TEST(CompositeRegion, SamplesInsideTheAcceptedBall)
{
    CompositeRegion region({{{0, 0, 0}, {1, 0, 0}}}, {0.1}, 2.5, 0.5);
    ompl::RNG rng(5);
    for (int k = 0; k < 200; ++k)
    {
        const Eigen::Vector3d p = region.sample(0, rng, 2);
        EXPECT_TRUE(region.contains(0, p));
        EXPECT_EQ(p.z(), 0.0);
    }
}

namespace
{
/// A square ring of side 2 (corridor 0.5 wide around a block): two ways from a corner to the opposite one.
ompl_cdr::skeleton::Skeleton squareRing()
{
    ompl_cdr::skeleton::Skeleton s;
    const Eigen::Vector3d c[4] = {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}};
    for (const auto& p : c)
        s.addVertex(p, 0.25);
    for (int i = 0; i < 4; ++i)
        s.addEdge(i, (i + 1) % 4, {c[i], c[(i + 1) % 4]}, {0.25, 0.25});
    return s;
}
}  // namespace

TEST(SkeletonRoadmap, SplitsAtStartsAndSubdivides)
{
    const auto skel = squareRing();
    SkeletonRoadmap roadmap(skel, {{1.0, 0.0, 0}, {0, 0, 0}}, {{1.0, 2.0, 0}, {2, 2, 0}}, {0.15, 0.15});
    // Starts on the skeleton become roadmap vertices at the start.
    EXPECT_LT((roadmap.position(roadmap.startVertex(0)) - Eigen::Vector3d(1, 0, 0)).norm(), 1e-9);
    EXPECT_LT((roadmap.position(roadmap.goalVertex(1)) - Eigen::Vector3d(2, 2, 0)).norm(), 1e-9);
    // Pieces are longer than a diameter (robots on neighbouring vertices never touch) and at most twice
    // the spacing (1.5 x diameter).
    for (std::size_t e = 0; e < roadmap.numEdges(); ++e)
    {
        EXPECT_GE(roadmap.length(e), 1.05 * 0.3 - 1e-9);
        EXPECT_LE(roadmap.length(e), 2.0 * roadmap.spacing() + 1e-9);
        // One robot at a time (the corridor is 0.5 wide, two robots need 0.6).
        EXPECT_DOUBLE_EQ(roadmap.graph()->edgeCapacity(e), 0.3);
    }
}

/// The roadmap CDR-RRT builds for a shipped scenario of 0.15 m discs, with the robots' start and goal points.
struct ScenarioRoadmap
{
    std::unique_ptr<SkeletonRoadmap> roadmap;
    std::vector<Eigen::Vector3d> ends;  ///< starts, then goals
    std::set<ompl_cdr::mapf::VertexId> endVertices;
};

ScenarioRoadmap scenarioRoadmap(const std::string& name, int robots, double r)
{
    const ompl_cdr::Scenario scenario = ompl_cdr::loadScenario(ompl_cdr::test::shippedScenario(name), robots);
    ompl_cdr::WorkspaceSkeletonOptions skeletonOptions;
    skeletonOptions.minWidth = 2.0 * r;
    const auto skel = ompl_cdr::workspaceSkeleton(scenario, skeletonOptions);
    std::vector<Eigen::Vector3d> starts, goals;
    for (const auto& robot : scenario.robots)
    {
        EXPECT_DOUBLE_EQ(robot.geometry.boundingRadius(2), r);
        starts.push_back(robot.start.position);
        goals.push_back(robot.goal.position);
    }
    ompl_cdr::SkeletonRoadmapOptions options;
    const ompl_cdr::skeleton::Workspace ws = scenario.workspace;
    options.segmentFree = [ws](const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius)
    { return ws.segmentFree(a, b, radius); };
    options.clearance = [ws](const Eigen::Vector3d& p) { return ws.clearance(p); };
    ScenarioRoadmap out;
    out.roadmap = std::make_unique<SkeletonRoadmap>(skel, starts, goals,
                                                    std::vector<double>(starts.size(), r), options);
    out.ends = starts;
    out.ends.insert(out.ends.end(), goals.begin(), goals.end());
    for (std::size_t i = 0; i < starts.size(); ++i)
    {
        out.endVertices.insert(out.roadmap->startVertex(i));
        out.endVertices.insert(out.roadmap->goalVertex(i));
    }
    return out;
}

double segmentDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
    const Eigen::Vector3d d = b - a;
    const double t = d.squaredNorm() > 0.0 ? std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
    return (a + t * d - p).norm();
}

TEST(SkeletonRoadmap, NoVertexCrowdsAStartOrGoal)
{
    // A robot parked at its goal and another at a vertex nearer than two radii would touch although MAPF
    // sees two distinct vertices: side pockets must keep their distance from the start and goal spurs too
    // (they did not: hallway_cross N = 6 had a pocket 0.05 m from a goal).
    const double r = 0.15;
    for (const auto& [name, robots] : {std::pair<std::string, int>{"hallway_cross", 6}, {"warehouse_2m", 8}})
    {
        const ScenarioRoadmap s = scenarioRoadmap(name, robots, r);
        // The vertex a spur hangs from may be nearer (a known limit: docs/cdrrrt.md); no other may.
        const auto& graph = *s.roadmap->graph();
        for (ompl_cdr::mapf::VertexId end : s.endVertices)
            for (ompl_cdr::mapf::VertexId v = 0; v < s.roadmap->numVertices(); ++v)
            {
                if (s.endVertices.count(v) != 0 || graph.countEdges(v, end) != 0)
                    continue;
                EXPECT_GE((s.roadmap->position(v) - s.roadmap->position(end)).norm(), 2.0 * r)
                    << name << ": vertex " << v << " crowds start/goal vertex " << end;
            }
    }
}

TEST(SkeletonRoadmap, SpursPassNoOtherStartOrGoal)
{
    // In the bays of the hallways a spur straight to the nearest skeleton vertex ran through another
    // robot's goal; MAPF then sent robots through robots parked at their goals. A spur keeps a diameter
    // from every other start and goal where some skeleton vertex can be reached so, and never runs
    // through one (closer than a radius) in these bays.
    const double r = 0.15;
    for (const auto& [name, robots, keep] :
         {std::tuple<std::string, int, double>{"hallway_flow", 6, r}, {"hallway_cross", 6, 2.0 * r}})
    {
        const ScenarioRoadmap s = scenarioRoadmap(name, robots, r);
        const auto& graph = *s.roadmap->graph();
        for (ompl_cdr::mapf::EdgeId e = 0; e < s.roadmap->numEdges(); ++e)
        {
            const auto u = graph.edgeSource(e), v = graph.edgeTarget(e);
            if (s.endVertices.count(u) == 0 && s.endVertices.count(v) == 0)
                continue;
            const auto polyline = s.roadmap->polyline(e, u);
            for (const Eigen::Vector3d& q : s.ends)
            {
                if ((q - polyline.front()).norm() < 1e-9 || (q - polyline.back()).norm() < 1e-9)
                    continue;
                for (std::size_t i = 1; i < polyline.size(); ++i)
                    EXPECT_GE(segmentDistance(q, polyline[i - 1], polyline[i]), keep)
                        << name << ": edge " << e << " (" << polyline.front().transpose() << " -> "
                        << polyline.back().transpose() << ", " << polyline.size()
                        << " points) passes the start/goal at (" << q.x() << ", " << q.y() << ")";
            }
        }
    }
}

TEST(CompositeSkeleton, FailedEdgeIsNotProposedAgain)
{
    const auto skel = squareRing();
    auto roadmap = std::make_shared<SkeletonRoadmap>(skel, std::vector<Eigen::Vector3d>{{0, 0, 0}, {2, 0, 0}},
                                                     std::vector<Eigen::Vector3d>{{2, 2, 0}, {0, 2, 0}},
                                                     std::vector<double>{0.15, 0.15});
    CompositeSkeleton composite(roadmap, {0.15, 0.15}, "CBS");
    const auto never = [] { return false; };
    ASSERT_EQ(composite.grow(composite.startVertex(), never), CompositeSkeleton::GrowStatus::Grown);

    std::vector<std::pair<std::vector<ompl_cdr::mapf::VertexId>, std::vector<ompl_cdr::mapf::VertexId>>>
        failed;
    for (int round = 0; round < 3; ++round)
    {
        ASSERT_TRUE(composite.hasEdge());
        const auto& front = composite.front();
        failed.emplace_back(composite.tuple(front.source), composite.tuple(front.target));
        const auto status = composite.failFront(never);
        ASSERT_EQ(status, CompositeSkeleton::GrowStatus::Grown) << "round " << round;
        EXPECT_EQ(composite.failedEdges(), static_cast<std::uint64_t>(round + 1));
        // No edge of the new MAPF solution makes a forbidden joint step.
        for (const auto& e : composite.queue())
            for (const auto& [from, to] : failed)
                EXPECT_FALSE(composite.tuple(e.source) == from && composite.tuple(e.target) == to)
                    << "round " << round << ": a failed composite edge came back";
    }
    EXPECT_EQ(composite.constraints().jointMoves.size(), 3u);
}

TEST(CompositeSkeleton, BacktracksAfterTooManyFailedEdges)
{
    const auto skel = squareRing();
    auto roadmap =
        std::make_shared<SkeletonRoadmap>(skel, std::vector<Eigen::Vector3d>{{0, 0, 0}},
                                          std::vector<Eigen::Vector3d>{{2, 2, 0}}, std::vector<double>{0.15});
    CompositeSkeleton composite(roadmap, {0.15}, "PBS");
    composite.setMaxEdges(1);
    const auto never = [] { return false; };
    ASSERT_EQ(composite.grow(composite.startVertex(), never), CompositeSkeleton::GrowStatus::Grown);
    // Walk one edge forward, then fail twice from the second vertex: it gets forbidden and growth
    // goes back to the start.
    const std::size_t start = composite.front().source;
    composite.pop();
    ASSERT_TRUE(composite.hasEdge());
    const std::size_t second = composite.front().source;
    ASSERT_NE(second, start);
    composite.failFront(never);
    EXPECT_EQ(composite.backtracks(), 0u);
    EXPECT_EQ(composite.growthVertex(), second);
    composite.failFront(never);
    EXPECT_EQ(composite.backtracks(), 1u);
    EXPECT_EQ(composite.growthVertex(), start);
    EXPECT_EQ(composite.constraints().jointPositions.size(), 1u);
}
