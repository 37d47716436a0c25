#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "ompl_cdr/ScenarioLoader.h"
#include "ompl_cdr/WorkspaceSkeleton.h"
#include "ompl_cdr/skeleton/SkeletonIO.h"

using namespace ompl_cdr;

namespace
{
skeleton::Box box(double x0, double y0, double x1, double y1)
{
    skeleton::Box b;
    b.min = {x0, y0, 0};
    b.max = {x1, y1, 0};
    return b;
}

Scenario ringScenario()
{
    Scenario s;
    s.name = "ring";
    s.dimension = 2;
    s.workspace.dimension = 2;
    s.workspace.bounds = box(0, 0, 10, 10);
    s.workspace.boxes = {box(2, 2, 8, 8), box(4.8, 0, 5.2, 1.8)};  // a 0.2 m gap below the ring's bottom
    return s;
}

std::string scenarioPath(const std::string& name)
{
    return std::string(OMPL_CDR_SOURCE_DIR) + "/scenarios/" + name;
}
}  // namespace

TEST(WorkspaceSkeleton, ComputesTheMedialAxisOfA2DScenario)
{
    WorkspaceSkeletonInfo info;
    const skeleton::Skeleton s = workspaceSkeleton(ringScenario(), {}, &info);
    EXPECT_EQ(info.source, SkeletonSource::MedialAxis2D);
    EXPECT_EQ(s.cycleRank(), 1);
    EXPECT_NEAR(s.minWidth(), 0.2, 2e-3);
    WorkspaceSkeletonOptions options;
    options.minWidth = 0.3;  // the robot no longer fits through the gap: the ring is cut there
    const skeleton::Skeleton pruned = workspaceSkeleton(ringScenario(), options);
    EXPECT_EQ(pruned.cycleRank(), 0);
    EXPECT_GE(pruned.minWidth(), 0.3);
}

TEST(WorkspaceSkeleton, LoadsThePrecomputedSkeletonFile)
{
    const skeleton::Skeleton computed = workspaceSkeleton(ringScenario());
    const std::filesystem::path dir = std::filesystem::path(OMPL_CDR_BINARY_DIR) / "test_workspace_skeleton";
    std::filesystem::create_directories(dir);
    skeleton::saveSkeleton(computed, (dir / "ring.skel").string());

    Scenario s = ringScenario();
    s.file = (dir / "ring.yaml").string();
    s.skeletonFile = "ring.skel";  // relative to the scenario file
    WorkspaceSkeletonInfo info;
    EXPECT_TRUE(workspaceSkeleton(s, {}, &info) == computed);
    EXPECT_EQ(info.source, SkeletonSource::File);
    EXPECT_EQ(info.file, (dir / "ring.skel").string());

    WorkspaceSkeletonOptions compute;
    compute.usePrecomputed = false;
    workspaceSkeleton(s, compute, &info);
    EXPECT_EQ(info.source, SkeletonSource::MedialAxis2D);

    {
        std::ofstream bad(dir / "bad.skel");
        bad << "ompl_cdr_skeleton 1\ndimension 2\nvertices one\n";
    }
    s.skeletonFile = (dir / "bad.skel").string();
    try
    {
        workspaceSkeleton(s);
        FAIL() << "a bad skeleton file must throw";
    }
    catch (const ScenarioError& e)
    {
        const std::string what = e.what();
        EXPECT_NE(what.find("ring.yaml"), std::string::npos) << what;
        EXPECT_NE(what.find("bad.skel:3"), std::string::npos) << what;
    }
    s.dimension = 3;
    s.skeletonFile = (dir / "ring.skel").string();
    EXPECT_THROW(workspaceSkeleton(s), ScenarioError);  // a 2D skeleton for a 3D scenario
    std::filesystem::remove_all(dir);
}

TEST(WorkspaceSkeleton, BadWorkspacesAndMissingCgalAreScenarioErrors)
{
    Scenario s = ringScenario();
    s.workspace.bounds = box(0, 0, 0, 10);
    EXPECT_THROW(workspaceSkeleton(s), ScenarioError);
#ifndef OMPL_CDR_WITH_CGAL
    Scenario three = ringScenario();
    three.dimension = 3;
    three.workspace.dimension = 3;
    three.workspace.bounds.max.z() = 3;
    EXPECT_THROW(workspaceSkeleton(three), ScenarioError);
#endif
}

TEST(WorkspaceSkeleton, HallwayTunnelIsHalfAMetreWide)
{
    if (!std::filesystem::exists(scenarioPath("hallway_cross.yaml")))
        GTEST_SKIP() << "scenarios/hallway_cross.yaml not present";
    const Scenario scenario = loadScenario(scenarioPath("hallway_cross.yaml"), 4);
    const skeleton::Skeleton s = workspaceSkeleton(scenario);
    EXPECT_EQ(s.numComponents(), 1u);
    EXPECT_NEAR(s.minWidth(), 0.5, 0.01);
    std::size_t tunnelEdges = 0;
    for (const skeleton::SkeletonEdge& e : s.edges())
        tunnelEdges += std::abs(e.width() - 0.5) < 0.01;
    EXPECT_EQ(tunnelEdges, 1u);
}

TEST(WorkspaceSkeleton, TrackIsOneCycle)
{
    if (!std::filesystem::exists(scenarioPath("track.yaml")))
        GTEST_SKIP() << "scenarios/track.yaml not present";
    for (int robots : {2, 6})
    {
        const skeleton::Skeleton s = workspaceSkeleton(loadScenario(scenarioPath("track.yaml"), robots));
        EXPECT_EQ(s.numComponents(), 1u);
        EXPECT_EQ(s.cycleRank(), 1);
    }
}
