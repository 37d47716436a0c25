// CDR-RRT in junction rooms: the roadmap has waiting vertices and loops where the room has space for
// robots to pass, MAPF then finds guidance there, a failed composite edge never comes back, and every
// plan returned (guided, or from the bidirectional growth without guidance) passes the validator.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include <ompl/base/PlannerData.h>
#include <ompl/util/Console.h>

#include "ompl_cdr/ProblemFactory.h"
#include "ompl_cdr/ScenarioLoader.h"
#include "ompl_cdr/WorkspaceSkeleton.h"
#include "ompl_cdr/planners/CDRRRT.h"
#include "ompl_cdr/planners/CompositeSkeleton.h"
#include "ompl_cdr/planners/SkeletonRoadmap.h"

#include "FoundationTestUtil.h"

namespace
{
using ompl_cdr::CDRRRT;
using ompl_cdr::CompositeSkeleton;
using ompl_cdr::SkeletonRoadmap;
using ompl_cdr::mapf::VertexId;

bool haveScenario(const std::string& name)
{
    return std::filesystem::exists(ompl_cdr::test::shippedScenario(name));
}

/// The roadmap CDR-RRT builds for a shipped scenario (with or without waiting vertices).
struct Junction
{
    ompl_cdr::Scenario scenario;
    std::shared_ptr<SkeletonRoadmap> roadmap;
    std::vector<double> radii;
};

Junction junction(const std::string& name, bool waiting)
{
    Junction j;
    j.scenario = ompl_cdr::loadScenario(ompl_cdr::test::shippedScenario(name), std::nullopt);
    std::vector<Eigen::Vector3d> starts, goals;
    for (const auto& robot : j.scenario.robots)
    {
        starts.push_back(robot.start.position);
        goals.push_back(robot.goal.position);
        j.radii.push_back(robot.geometry.boundingRadius(2));
    }
    ompl_cdr::WorkspaceSkeletonOptions skeletonOptions;
    skeletonOptions.minWidth = 2.0 * j.radii.front();
    const auto skel = ompl_cdr::workspaceSkeleton(j.scenario, skeletonOptions);
    auto options = ompl_cdr::SkeletonRoadmapOptions::forWorkspace(j.scenario.workspace);
    options.waitingVertices = waiting;
    j.roadmap = std::make_shared<SkeletonRoadmap>(skel, starts, goals, j.radii, options);
    return j;
}

bool inRoom(const Eigen::Vector3d& p)
{
    return std::abs(p.x()) < 1.0 && std::abs(p.y()) < 1.0;
}
}  // namespace

TEST(OpenSpace, JunctionRoomHasWaitingVerticesAndLoops)
{
    if (!haveScenario("junction_plus"))
        GTEST_SKIP() << "scenarios/junction_plus.yaml not found";
    const Junction j = junction("junction_plus", true);
    const SkeletonRoadmap& roadmap = *j.roadmap;
    const auto& graph = *roadmap.graph();
    const double r = j.radii.front(), d = 2.0 * r;
    ASSERT_GT(roadmap.numWaitingVertices(), 0u);
    // Waiting vertices (the last ones) have room for a robot, keep a spacing from every other vertex
    // and a diameter from every edge they are not on.
    for (VertexId w = static_cast<VertexId>(roadmap.numVertices() - roadmap.numWaitingVertices());
         w < roadmap.numVertices(); ++w)
    {
        const Eigen::Vector3d& p = roadmap.position(w);
        EXPECT_GE(j.scenario.workspace.clearance(p), 1.1 * r);
        for (VertexId v = 0; v < roadmap.numVertices(); ++v)
        {
            if (v == w)
                continue;
            EXPECT_GE((roadmap.position(v) - p).norm(), 0.999 * roadmap.spacing());
        }
        for (ompl_cdr::mapf::EdgeId e = 0; e < roadmap.numEdges(); ++e)
        {
            if (graph.edgeSource(e) == w || graph.edgeTarget(e) == w)
                continue;
            const auto line = roadmap.polyline(e, graph.edgeSource(e));
            for (std::size_t i = 1; i < line.size(); ++i)
            {
                const Eigen::Vector3d u = line[i] - line[i - 1];
                const double t = std::clamp((p - line[i - 1]).dot(u) / u.squaredNorm(), 0.0, 1.0);
                EXPECT_GE((line[i - 1] + t * u - p).norm(), d * 0.999);
            }
        }
    }
    // The room's part of the graph has a cycle (edges >= vertices): robots can go round each other.
    std::size_t roomVertices = 0, roomEdges = 0;
    for (VertexId v = 0; v < roadmap.numVertices(); ++v)
        roomVertices += inRoom(roadmap.position(v));
    for (ompl_cdr::mapf::EdgeId e = 0; e < roadmap.numEdges(); ++e)
        roomEdges +=
            inRoom(roadmap.position(graph.edgeSource(e))) && inRoom(roadmap.position(graph.edgeTarget(e)));
    EXPECT_GE(roomEdges, roomVertices);
    // Without waiting vertices the room is a tree (the failure this rule fixes).
    const Junction bare = junction("junction_plus", false);
    std::size_t bareVertices = 0, bareEdges = 0;
    for (VertexId v = 0; v < bare.roadmap->numVertices(); ++v)
        bareVertices += inRoom(bare.roadmap->position(v));
    for (ompl_cdr::mapf::EdgeId e = 0; e < bare.roadmap->numEdges(); ++e)
        bareEdges += inRoom(bare.roadmap->position(bare.roadmap->graph()->edgeSource(e))) &&
                     inRoom(bare.roadmap->position(bare.roadmap->graph()->edgeTarget(e)));
    EXPECT_LT(bareEdges, bareVertices);
}

TEST(OpenSpace, MapfGuidesThroughAJunctionRoom)
{
    if (!haveScenario("junction_plus"))
        GTEST_SKIP() << "scenarios/junction_plus.yaml not found";
    const auto never = [] { return false; };
    const Junction j = junction("junction_plus", true);
    CompositeSkeleton composite(j.roadmap, j.radii, "CBS");
    ASSERT_EQ(composite.grow(composite.startVertex(), never), CompositeSkeleton::GrowStatus::Grown)
        << composite.lastMapfMessage();
    EXPECT_FALSE(composite.guidanceSolver().empty());
}

TEST(OpenSpace, NeverReturnsTheSameFailingMoveTwice)
{
    if (!haveScenario("junction_plus"))
        GTEST_SKIP() << "scenarios/junction_plus.yaml not found";
    // Fail the front edge again and again (its moving robots "stuck", as CDR-RRT reports them) until MAPF
    // has nothing left: no later guidance may contain a failed local move (the involved robots from the
    // same vertices to the same vertices). Forbidding the whole team's joint move did not prevent this:
    // another robot waiting one more step made it a different joint move (the maze livelock).
    const auto never = [] { return false; };
    const Junction j = junction("junction_plus", true);
    CompositeSkeleton composite(j.roadmap, j.radii, "CBS");
    composite.setMaxEdges(1000);  // no backtracking: every failure is answered from the same vertex chain
    ASSERT_EQ(composite.grow(composite.startVertex(), never), CompositeSkeleton::GrowStatus::Grown);
    using Move = std::vector<std::tuple<std::size_t, VertexId, VertexId>>;
    std::vector<Move> failed;
    const auto local = [&](const ompl_cdr::CompositeEdge& e, const std::vector<std::size_t>& robots)
    {
        Move m;
        for (std::size_t i : robots)
            m.emplace_back(i, composite.tuple(e.source)[i], composite.tuple(e.target)[i]);
        return m;
    };
    int rounds = 0;
    for (; rounds < 40 && composite.hasEdge(); ++rounds)
    {
        for (const auto& e : composite.queue())
            for (const Move& f : failed)
            {
                std::vector<std::size_t> robots;
                for (const auto& [i, from, to] : f)
                    robots.push_back(i);
                EXPECT_NE(local(e, robots), f) << "round " << rounds << ": a failed move came back";
            }
        // The moving robots are the ones short of their balls (waiting ones far away are not involved).
        const auto& front = composite.front();
        std::vector<std::size_t> stuck;
        for (std::size_t i = 0; i < front.edges.size(); ++i)
            if (front.edges[i] != ompl_cdr::mapf::kNoEdge)
                stuck.push_back(i);
        failed.push_back(local(front, composite.involvedRobots(front, stuck)));
        const auto status = composite.failFront(never, stuck);
        if (status != CompositeSkeleton::GrowStatus::Grown)
            break;
    }
    EXPECT_GE(rounds, 5);
    EXPECT_EQ(composite.constraints().jointMoves.size(), failed.size());
}

namespace
{
struct PlanResult
{
    bool solved{false};
    std::string violation;
    std::string solver;
    long goalTree{0};
};

PlanResult plan(const std::string& scenario, std::uint32_t seed, double seconds)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    auto problem =
        ompl_cdr::ProblemFactory::fromFile(ompl_cdr::test::shippedScenario(scenario), std::nullopt);
    auto planner = CDRRRT::forProblem(*problem);
    planner->setSeed(seed);
    auto& ss = *problem->setup();
    ss.setPlanner(planner);
    PlanResult run;
    run.solved = ss.solve(seconds) == ompl::base::PlannerStatus::EXACT_SOLUTION;
    ompl::base::PlannerData data(problem->spaceInformation());
    planner->getPlannerData(data);
    run.solver = data.properties["mapf solver STRING"];
    run.goalTree = std::stol(data.properties["goal tree states INTEGER"]);
    if (!run.solved)
        return run;
    auto& path = *ss.getProblemDefinition()->getSolutionPath()->as<ompl::geometric::PathGeometric>();
    if (const auto violation = problem->validator().firstViolation(problem->makePlan(path)))
        run.violation = violation->describe();
    return run;
}
}  // namespace

TEST(OpenSpace, SolvesJunctionRoomsWithValidPlans)
{
    for (const std::string name : {"junction_plus", "junction_t", "junction_doors"})
    {
        if (!haveScenario(name))
            GTEST_SKIP() << "scenarios/" << name << ".yaml not found";
        const PlanResult run = plan(name, 1, 30.0);
        ASSERT_TRUE(run.solved) << name;
        EXPECT_EQ(run.violation, "") << name;
        EXPECT_NE(run.solver, "none") << name << ": guidance came from no MAPF solver";
    }
}

TEST(OpenSpace, GrowsBidirectionallyWithoutGuidance)
{
    // open_cross has no skeleton edges, and a planner given the bare skeleton without the workspace has
    // no clearance for a lattice either, so no roadmap: the start and goal trees of the bidirectional
    // growth find the plan (goal-tree states are used), and it is valid.
    if (!haveScenario("open_cross"))
        GTEST_SKIP() << "scenarios/open_cross.yaml not found";
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    auto problem =
        ompl_cdr::ProblemFactory::fromFile(ompl_cdr::test::shippedScenario("open_cross"), std::nullopt);
    std::vector<double> radii;
    for (unsigned int i = 0; i < problem->robotCount(); ++i)
        radii.push_back(problem->checker()->boundingRadius(i));
    ompl_cdr::WorkspaceSkeletonOptions skeletonOptions;
    skeletonOptions.minWidth = 2.0 * *std::min_element(radii.begin(), radii.end());
    auto skel = std::make_shared<ompl_cdr::skeleton::Skeleton>(
        ompl_cdr::workspaceSkeleton(problem->scenario(), skeletonOptions));
    ASSERT_EQ(skel->numEdges(), 0u);
    auto planner = std::make_shared<CDRRRT>(problem->spaceInformation(), skel, radii);
    planner->setCollisionChecker(problem->checker());
    planner->setRotationMatters(std::vector<bool>(radii.size(), false));  // discs, as forProblem says
    planner->setSeed(1);
    problem->setup()->setPlanner(planner);
    ASSERT_EQ(problem->solve(30.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
    ompl::base::PlannerData data(problem->spaceInformation());
    planner->getPlannerData(data);
    EXPECT_EQ(data.properties["mapf solver STRING"], "none");
    EXPECT_GT(std::stol(data.properties["goal tree states INTEGER"]), 0);
    const auto& path =
        *problem->setup()->getProblemDefinition()->getSolutionPath()->as<ompl::geometric::PathGeometric>();
    const auto violation = problem->validator().firstViolation(problem->makePlan(path));
    EXPECT_FALSE(violation) << violation->describe();
}

namespace
{
/// \a rows x \a cols discs of radius 0.3, \a pitch apart, in an empty w x w room, each going to the point
/// mirrored through the room's centre: every robot crosses the middle.
ompl_cdr::Scenario mirroredCrowd(double w, int rows, int cols, double pitch)
{
    ompl_cdr::Scenario s = ompl_cdr::test::room2(w, w);
    const double x0 = 0.5 * w - 0.5 * pitch * (cols - 1), y0 = 0.5 * w - 0.5 * pitch * (rows - 1);
    for (int i = 0; i < rows; ++i)
        for (int j = 0; j < cols; ++j)
        {
            const double x = x0 + pitch * j, y = y0 + pitch * i;
            s.robots.push_back(ompl_cdr::test::robot("r" + std::to_string(s.robots.size()),
                                                     ompl_cdr::test::disc(0.3), ompl_cdr::test::pose2(x, y),
                                                     ompl_cdr::test::pose2(w - x, w - y)));
        }
    return s;
}

/// The skeleton of a world of 0.3 m discs: its medial axis pruned to their diameter.
ompl_cdr::skeleton::Skeleton discSkeleton(const ompl_cdr::Scenario& s)
{
    ompl_cdr::WorkspaceSkeletonOptions options;
    options.minWidth = 0.6;
    return ompl_cdr::workspaceSkeleton(s, options);
}

/// The robots' goal positions if \a goals, else their start positions.
std::vector<Eigen::Vector3d> ends(const ompl_cdr::Scenario& s, bool goals)
{
    std::vector<Eigen::Vector3d> points;
    for (const auto& robot : s.robots)
        points.push_back(goals ? robot.goal.position : robot.start.position);
    return points;
}

/// Checks the lattice roadmap of an edgeless skeleton: every start and goal is a vertex at its point with
/// a neighbour, every vertex has room for the largest robot, every edge is free for it, and MAPF finds
/// guidance on it.
void expectLatticeRoadmap(const ompl_cdr::skeleton::Skeleton& skel, const ompl_cdr::skeleton::Workspace& ws,
                          const std::vector<Eigen::Vector3d>& starts,
                          const std::vector<Eigen::Vector3d>& goals, double radius)
{
    ASSERT_EQ(skel.numEdges(), 0u);
    const std::vector<double> radii(starts.size(), radius);
    std::shared_ptr<SkeletonRoadmap> roadmap;
    ASSERT_NO_THROW(roadmap = std::make_shared<SkeletonRoadmap>(
                        skel, starts, goals, radii, ompl_cdr::SkeletonRoadmapOptions::forWorkspace(ws)));
    const auto& graph = *roadmap->graph();
    EXPECT_GT(roadmap->numWaitingVertices(), starts.size());
    for (std::size_t i = 0; i < starts.size(); ++i)
    {
        EXPECT_LT((roadmap->position(roadmap->startVertex(i)) - starts[i]).norm(), 1e-9);
        EXPECT_LT((roadmap->position(roadmap->goalVertex(i)) - goals[i]).norm(), 1e-9);
        EXPECT_FALSE(graph.neighbors(roadmap->startVertex(i)).empty()) << "robot " << i;
        EXPECT_FALSE(graph.neighbors(roadmap->goalVertex(i)).empty()) << "robot " << i;
    }
    for (VertexId v = 0; v < roadmap->numVertices(); ++v)
        EXPECT_GE(ws.clearance(roadmap->position(v)), radius);
    for (ompl_cdr::mapf::EdgeId e = 0; e < roadmap->numEdges(); ++e)
    {
        const auto line = roadmap->polyline(e, graph.edgeSource(e));
        for (std::size_t k = 1; k < line.size(); ++k)
            EXPECT_TRUE(ws.segmentFree(line[k - 1], line[k], radius)) << "edge " << e;
    }
    CompositeSkeleton composite(roadmap, radii, "CBS");
    EXPECT_EQ(composite.grow(composite.startVertex(), [] { return false; }),
              CompositeSkeleton::GrowStatus::Grown)
        << composite.lastMapfMessage();
}
}  // namespace

TEST(OpenSpace, EdgelessSkeletonGetsALatticeRoadmap)
{
    // The medial axis of an empty room loses its branches into the corners: a single point, no edges.
    // The roadmap is then a lattice over the free space with the starts and goals on it, in 2D and 3D.
    const ompl_cdr::Scenario room = mirroredCrowd(8.0, 3, 3, 1.5);
    expectLatticeRoadmap(discSkeleton(room), room.workspace, ends(room, false), ends(room, true), 0.3);

    // A start 0.45 m from another robot's goal (closer than the 1.1 diameters an edge keeps from other
    // vertices): every edge from either would pass the other, so both were cut off the lattice.
    const ompl_cdr::Scenario empty = ompl_cdr::test::room2(8.0, 8.0);
    expectLatticeRoadmap(discSkeleton(empty), empty.workspace,
                         {{2.0, 2.0, 0.0}, {6.0, 2.0, 0.0}, {4.0, 6.5, 0.0}},
                         {{6.0, 6.0, 0.0}, {2.45, 2.0, 0.0}, {4.0, 1.5, 0.0}}, 0.3);

    const ompl_cdr::Scenario box = ompl_cdr::test::room3(4.0);
    ompl_cdr::skeleton::Skeleton point(3);
    point.addVertex({2.0, 2.0, 2.0}, 2.0);
    expectLatticeRoadmap(point, box.workspace, {{0.5, 0.5, 0.5}, {3.5, 3.5, 3.5}, {0.5, 3.5, 2.0}},
                         {{3.5, 3.5, 3.5}, {0.5, 0.5, 0.5}, {3.5, 0.5, 2.0}}, 0.3);
}

TEST(OpenSpace, SolvesAnEmptyRoomTooCrowdedForTheCompositeRrt)
{
    // 24 robots crossing an empty room: without a roadmap (the skeleton has no edges) CDR-RRT grew as a
    // composite RRT and found nothing in 20 s (seed 1, cb1a980); with the lattice roadmap MAPF guides it
    // in about half a second (seeds 1-10: 0.48-0.86 s).
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    auto problem = ompl_cdr::ProblemFactory::create(mirroredCrowd(16.0, 4, 6, 2.5));
    auto planner = CDRRRT::forProblem(*problem);
    planner->setSeed(1);
    problem->setup()->setPlanner(planner);
    ASSERT_EQ(problem->solve(10.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
    ompl::base::PlannerData data(problem->spaceInformation());
    planner->getPlannerData(data);
    EXPECT_NE(data.properties["mapf solver STRING"], "none");
    const auto& path =
        *problem->setup()->getProblemDefinition()->getSolutionPath()->as<ompl::geometric::PathGeometric>();
    const auto violation = problem->validator().firstViolation(problem->makePlan(path));
    EXPECT_FALSE(violation) << violation->describe();
}

TEST(OpenSpace, FarStartsAndGoalsJoinTheLatticeInsteadOfLongSpurs)
{
    // A 1 m post in a 16 m hall: the skeleton is a loop around the post (its corner branches pruned), far
    // from robots near the walls. A spur to it would be a long straight move that MAPF takes as one step
    // and other spurs cross; the lattice joins such a start or goal instead, with edges of at most two
    // spacings.
    ompl_cdr::Scenario hall = mirroredCrowd(16.0, 4, 4, 4.0);
    hall.workspace.boxes.push_back(ompl_cdr::test::aabb({7.5, 7.5, 0.0}, {8.5, 8.5, 0.0}));
    const std::vector<Eigen::Vector3d> starts = ends(hall, false), goals = ends(hall, true);
    const auto skel = discSkeleton(hall);
    ASSERT_GT(skel.numEdges(), 0u);
    const std::vector<double> radii(starts.size(), 0.3);
    const auto roadmap = std::make_shared<SkeletonRoadmap>(
        skel, starts, goals, radii, ompl_cdr::SkeletonRoadmapOptions::forWorkspace(hall.workspace));
    const auto& graph = *roadmap->graph();
    std::size_t far = 0;
    for (std::size_t i = 0; i < starts.size(); ++i)
        for (const VertexId v : {roadmap->startVertex(i), roadmap->goalVertex(i)})
        {
            ASSERT_FALSE(graph.neighbors(v).empty()) << "robot " << i;
            double nearest = std::numeric_limits<double>::infinity();
            for (std::size_t k = 0; k < skel.numVertices(); ++k)
                nearest = std::min(nearest, (skel.vertex(k).position - roadmap->position(v)).norm());
            far += nearest > 2.0 * roadmap->spacing();
        }
    EXPECT_GT(far, 0u);  // the rule is exercised: some ends lie farther from the skeleton than that
    for (ompl_cdr::mapf::EdgeId e = 0; e < roadmap->numEdges(); ++e)
        EXPECT_LE(roadmap->length(e), 2.0 * roadmap->spacing() + 1e-9)
            << "edge " << e << " from " << roadmap->position(graph.edgeSource(e)).transpose() << " to "
            << roadmap->position(graph.edgeTarget(e)).transpose();
    CompositeSkeleton composite(roadmap, radii, "CBS");
    EXPECT_EQ(composite.grow(composite.startVertex(), [] { return false; }),
              CompositeSkeleton::GrowStatus::Grown)
        << composite.lastMapfMessage();
}
