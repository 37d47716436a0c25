// The expanded scenario (cdr_plan --dump-scenario): loading what scenarioYaml() writes gives the same
// problem (bounds, obstacles, robots, tolerances to the bit) and the same CDR-RRT plan for the same seed,
// for every scenario family at two team sizes.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <ompl/util/Console.h>

#include "ompl_cdr/ProblemFactory.h"
#include "ompl_cdr/ScenarioLoader.h"
#include "ompl_cdr/ScenarioWriter.h"
#include "ompl_cdr/WorkspaceSkeleton.h"
#include "ompl_cdr/planners/CDRRRT.h"

namespace
{
using namespace ompl_cdr;
namespace fs = std::filesystem;

std::vector<std::string> familyFiles()
{
    std::vector<std::string> out;
    for (const auto& entry : fs::directory_iterator(fs::path(OMPL_CDR_SOURCE_DIR) / "scenarios"))
        if (entry.path().extension() == ".yaml" && !loadScenario(entry.path().string()).family.empty())
            out.push_back(entry.path().string());
    std::sort(out.begin(), out.end());
    return out;
}

void expectSameScenario(const Scenario& a, const Scenario& b)
{
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.dimension, b.dimension);
    EXPECT_EQ(a.goalTolerance, b.goalTolerance);
    EXPECT_EQ(a.workspace.bounds.min, b.workspace.bounds.min);
    EXPECT_EQ(a.workspace.bounds.max, b.workspace.bounds.max);
    ASSERT_EQ(a.workspace.boxes.size(), b.workspace.boxes.size());
    for (std::size_t i = 0; i < a.workspace.boxes.size(); ++i)
    {
        EXPECT_EQ(a.workspace.boxes[i].min, b.workspace.boxes[i].min) << "box " << i;
        EXPECT_EQ(a.workspace.boxes[i].max, b.workspace.boxes[i].max) << "box " << i;
    }
    ASSERT_EQ(a.workspace.polygons.size(), b.workspace.polygons.size());
    for (std::size_t i = 0; i < a.workspace.polygons.size(); ++i)
        EXPECT_EQ(a.workspace.polygons[i].vertices, b.workspace.polygons[i].vertices) << "polygon " << i;
    ASSERT_EQ(a.robots.size(), b.robots.size());
    for (std::size_t i = 0; i < a.robots.size(); ++i)
    {
        const Robot &x = a.robots[i], &y = b.robots[i];
        EXPECT_EQ(x.name, y.name);
        EXPECT_EQ(x.geometry.shape, y.geometry.shape) << x.name;
        EXPECT_EQ(x.geometry.radius, y.geometry.radius) << x.name;
        EXPECT_EQ(x.geometry.length, y.geometry.length) << x.name;
        // A 2D box has no height (the loader reads [sx, sy]).
        EXPECT_EQ(x.geometry.halfExtents.head(a.dimension), y.geometry.halfExtents.head(a.dimension))
            << x.name;
        EXPECT_EQ(x.maxSpeed, y.maxSpeed) << x.name;
        for (const auto& [p, q] : {std::pair{x.start, y.start}, std::pair{x.goal, y.goal}})
        {
            EXPECT_EQ(p.position, q.position) << x.name;
            EXPECT_EQ(p.yaw, q.yaw) << x.name;
            EXPECT_EQ(p.orientation.coeffs(), q.orientation.coeffs()) << x.name;
        }
    }
}

bool sameObstacles(const skeleton::Workspace& a, const skeleton::Workspace& b)
{
    if (a.boxes.size() != b.boxes.size() || a.polygons.size() != b.polygons.size() ||
        a.bounds.min != b.bounds.min || a.bounds.max != b.bounds.max)
        return false;
    for (std::size_t i = 0; i < a.boxes.size(); ++i)
        if (a.boxes[i].min != b.boxes[i].min || a.boxes[i].max != b.boxes[i].max)
            return false;
    for (std::size_t i = 0; i < a.polygons.size(); ++i)
        if (a.polygons[i].vertices != b.polygons[i].vertices)
            return false;
    return true;
}

/// What CDRRRT::forProblem builds, with the workspace skeleton computed once per workspace (the 3D one
/// takes seconds; the scenario comparison has already shown both workspaces equal).
std::shared_ptr<CDRRRT> plannerFor(const MultiRobotProblem& problem)
{
    static std::vector<std::pair<skeleton::Workspace, std::shared_ptr<const skeleton::Skeleton>>> cache;
    const Scenario& s = problem.scenario();
    std::vector<double> radii;
    std::vector<bool> matters;
    for (std::size_t i = 0; i < problem.robotCount(); ++i)
    {
        radii.push_back(problem.checker()->boundingRadius(i));
        matters.push_back(!problem.checker()->isSphere(i));
    }
    std::shared_ptr<const skeleton::Skeleton> skeleton;
    for (const auto& [workspace, cached] : cache)
        if (sameObstacles(workspace, s.workspace))
            skeleton = cached;
    if (!skeleton)
    {
        WorkspaceSkeletonOptions options;
        options.minWidth = 2.0 * *std::min_element(radii.begin(), radii.end());
        skeleton = std::make_shared<const skeleton::Skeleton>(workspaceSkeleton(s, options));
        cache.emplace_back(s.workspace, skeleton);
    }
    auto planner = std::make_shared<CDRRRT>(problem.spaceInformation(), skeleton, radii);
    planner->setWorkspace(s.workspace);
    planner->setCollisionChecker(problem.checker());
    planner->setRotationMatters(matters);
    return planner;
}

/// CDR-RRT's path for \a scenario with seed 1, at most 4000 iterations (deterministic, unlike a time
/// limit); empty when unsolved.
std::vector<std::vector<double>> plan(const Scenario& scenario)
{
    auto problem = ProblemFactory::create(scenario);
    auto planner = plannerFor(*problem);
    planner->setSeed(1);
    problem->setup()->setPlanner(planner);
    problem->setup()->setup();
    const auto status = planner->solve(
        ompl::base::PlannerTerminationCondition([&] { return planner->iterations() >= 4000; }));
    std::vector<std::vector<double>> states;
    if (status != ompl::base::PlannerStatus::EXACT_SOLUTION)
        return states;
    const auto& path =
        *problem->setup()->getProblemDefinition()->getSolutionPath()->as<ompl::geometric::PathGeometric>();
    for (std::size_t i = 0; i < path.getStateCount(); ++i)
    {
        states.emplace_back();
        problem->space()->copyToReals(states.back(), path.getState(i));
    }
    return states;
}
}  // namespace

TEST(ScenarioDump, EveryFamilyRoundTripsAtTwoSizesWithTheSamePlan)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    const std::vector<std::string> files = familyFiles();
    ASSERT_GE(files.size(), 5u);
    const fs::path dir = fs::temp_directory_path() / ("ompl_cdr_dump_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    for (const std::string& file : files)
        for (int robots : {2, 4})
        {
            SCOPED_TRACE(file + " with " + std::to_string(robots) + " robots");
            const Scenario original = loadScenario(file, robots);
            ASSERT_FALSE(original.family.empty());
            const std::string dumped =
                (dir / (original.name + "_" + std::to_string(robots) + ".yaml")).string();
            writeScenario(original, dumped);
            const Scenario loaded = loadScenario(dumped);
            EXPECT_TRUE(loaded.family.empty()) << "the dump is a fixed scenario";
            expectSameScenario(original, loaded);
            const auto a = plan(original);
            EXPECT_FALSE(a.empty()) << "unsolved in 4000 iterations";
            EXPECT_EQ(a, plan(loaded));
        }
    fs::remove_all(dir);
}

TEST(ScenarioDump, UrdfRobotsAndPolygonsAreWrittenOut)
{
    const Scenario original = loadScenario(std::string(OMPL_CDR_SOURCE_DIR) + "/scenarios/mixed_team.yaml");
    const std::string text = scenarioYaml(original);
    EXPECT_EQ(text.find("urdf"), std::string::npos) << text;
    EXPECT_NE(text.find("polygon"), std::string::npos) << text;
    const fs::path file =
        fs::temp_directory_path() / ("ompl_cdr_mixed_" + std::to_string(::getpid()) + ".yaml");
    writeScenario(original, file.string());
    expectSameScenario(original, loadScenario(file.string()));
    fs::remove(file);
}
