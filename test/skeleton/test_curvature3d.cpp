// The 3D mean-curvature-flow skeleton (target ompl_cdr_skeleton_cgal; only built with CGAL).
#ifdef OMPL_CDR_WITH_CGAL

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "ompl_cdr/skeleton/CurvatureSkeleton3D.h"

namespace ompl_cdr::skeleton
{
namespace
{
Box box3(double x0, double y0, double z0, double x1, double y1, double z1)
{
    Box b;
    b.min = {x0, y0, z0};
    b.max = {x1, y1, z1};
    return b;
}

Workspace workspace3(const Box& bounds, std::vector<Box> boxes = {})
{
    Workspace ws;
    ws.dimension = 3;
    ws.bounds = bounds;
    ws.boxes = std::move(boxes);
    return ws;
}

/// A coarser surface than the default keeps each test well under a second.
CurvatureSkeletonOptions fastOptions()
{
    CurvatureSkeletonOptions options;
    options.targetVertices = 1500;
    return options;
}

/// Every point in free space, its clearance the workspace's, and no edge through an obstacle.
void expectInFreeSpace(const Skeleton& skeleton, const Workspace& ws)
{
    for (std::size_t v = 0; v < skeleton.numVertices(); ++v)
    {
        EXPECT_GT(skeleton.vertex(v).clearance, 0.0) << "vertex " << v;
        EXPECT_DOUBLE_EQ(skeleton.vertex(v).clearance, ws.clearance(skeleton.vertex(v).position));
    }
    for (std::size_t e = 0; e < skeleton.numEdges(); ++e)
    {
        const SkeletonEdge& edge = skeleton.edge(e);
        ASSERT_EQ(edge.points.size(), edge.clearances.size());
        ASSERT_GE(edge.points.size(), 2u);
        EXPECT_TRUE(edge.points.front().isApprox(skeleton.vertex(edge.source).position));
        EXPECT_TRUE(edge.points.back().isApprox(skeleton.vertex(edge.target).position));
        for (std::size_t i = 0; i < edge.points.size(); ++i)
        {
            ASSERT_GT(edge.clearances[i], 0.0) << "edge " << e << " point " << i;
            ASSERT_DOUBLE_EQ(edge.clearances[i], ws.clearance(edge.points[i]));
            if (i > 0)
            {
                // Consecutive free balls overlap: the segment between them is free.
                ASSERT_LT((edge.points[i] - edge.points[i - 1]).norm(),
                          edge.clearances[i] + edge.clearances[i - 1]);
            }
        }
    }
}

std::vector<std::size_t> degrees(const Skeleton& skeleton)
{
    std::vector<std::size_t> d(skeleton.numVertices(), 0);
    for (const SkeletonEdge& e : skeleton.edges())
    {
        ++d[e.source];
        ++d[e.target];
    }
    return d;
}

std::size_t countDegree(const Skeleton& skeleton, std::size_t degree)
{
    const auto d = degrees(skeleton);
    return static_cast<std::size_t>(std::count(d.begin(), d.end(), degree));
}

double distanceToSkeleton(const Skeleton& skeleton, const Eigen::Vector3d& p)
{
    double best = std::numeric_limits<double>::infinity();
    for (const SkeletonEdge& e : skeleton.edges())
        for (const Eigen::Vector3d& q : e.points)
            best = std::min(best, (q - p).norm());
    return best;
}

// ---- whole pipeline ----------------------------------------------------------------------------

TEST(CurvatureSkeleton3D, StraightTunnelIsOneCurveAlongTheAxis)
{
    // A closed 4 x 1 x 1 tunnel, bounded by obstacles filling a 4 x 3 x 3 block around it.
    const Workspace ws = workspace3(box3(0, 0, 0, 4, 3, 3), {box3(0, 0, 0, 4, 1, 3), box3(0, 2, 0, 4, 3, 3),
                                                             box3(0, 1, 0, 4, 2, 1), box3(0, 1, 2, 4, 2, 3)});
    CurvatureSkeletonStats stats;
    const Skeleton skeleton = computeCurvatureSkeleton3D(ws, fastOptions(), &stats);
    EXPECT_EQ(skeleton.dimension(), 3);
    ASSERT_EQ(skeleton.numEdges(), 1u);
    ASSERT_EQ(skeleton.numVertices(), 2u);
    EXPECT_EQ(stats.freeComponents, 1u);
    EXPECT_GT(stats.surfaceVertices, 200u);
    expectInFreeSpace(skeleton, ws);

    const SkeletonEdge& edge = skeleton.edge(0);
    double minX = 4.0, maxX = 0.0, maxOffAxis = 0.0;
    for (std::size_t i = 0; i < edge.points.size(); ++i)
    {
        const Eigen::Vector3d& p = edge.points[i];
        minX = std::min(minX, p.x());
        maxX = std::max(maxX, p.x());
        maxOffAxis = std::max(maxOffAxis, std::hypot(p.y() - 1.5, p.z() - 1.5));
        EXPECT_LE(edge.clearances[i], 0.5 + 1e-9);
    }
    EXPECT_LT(maxOffAxis, 0.05);  // a twentieth of the tunnel width
    // It reaches near both ends (within the half width), and the width is the tunnel's almost all along.
    EXPECT_LT(minX, 0.5 + 0.05);
    EXPECT_GT(maxX, 3.5 - 0.05);
    EXPECT_GT(edge.clearanceAt(0.5 * edge.length()), 0.49);
    EXPECT_GT(edge.width(), 0.95);
}

TEST(CurvatureSkeleton3D, LShapedTunnelIsOneEdgeAroundTheCorner)
{
    // Arms of cross-section 1 x 1: along x at y in [0, 1] and along y at x in [0, 1].
    const Workspace ws = workspace3(box3(0, 0, 0, 3, 3, 1), {box3(1, 1, 0, 3, 3, 1)});
    const Skeleton skeleton = computeCurvatureSkeleton3D(ws, fastOptions());
    expectInFreeSpace(skeleton, ws);
    ASSERT_EQ(skeleton.numEdges(), 1u);
    ASSERT_EQ(skeleton.numVertices(), 2u);
    EXPECT_LT(distanceToSkeleton(skeleton, {2.5, 0.5, 0.5}), 0.15);
    EXPECT_LT(distanceToSkeleton(skeleton, {0.5, 2.5, 0.5}), 0.15);
    EXPECT_LT(distanceToSkeleton(skeleton, {0.5, 0.5, 0.5}), 0.25);
}

TEST(CurvatureSkeleton3D, TShapedTunnelHasOneJunctionOfDegreeThree)
{
    // Crossbar along x at y in [0, 1]; stem along y at x in [1, 2].
    const Workspace ws =
        workspace3(box3(0, 0, 0, 3, 2.5, 1), {box3(0, 1, 0, 1, 2.5, 1), box3(2, 1, 0, 3, 2.5, 1)});
    const Skeleton skeleton = computeCurvatureSkeleton3D(ws, fastOptions());
    expectInFreeSpace(skeleton, ws);
    EXPECT_EQ(skeleton.numEdges(), 3u);
    EXPECT_EQ(skeleton.numVertices(), 4u);
    EXPECT_EQ(countDegree(skeleton, 3), 1u);
    EXPECT_EQ(countDegree(skeleton, 1), 3u);
    const auto d = degrees(skeleton);
    const std::size_t junction = std::find(d.begin(), d.end(), 3u) - d.begin();
    const Eigen::Vector3d& j = skeleton.vertex(junction).position;
    EXPECT_NEAR(j.x(), 1.5, 0.25);
    EXPECT_NEAR(j.y(), 0.5, 0.25);
    EXPECT_NEAR(j.z(), 0.5, 0.05);
    EXPECT_LT(distanceToSkeleton(skeleton, {0.5, 0.5, 0.5}), 0.15);
    EXPECT_LT(distanceToSkeleton(skeleton, {2.5, 0.5, 0.5}), 0.15);
    EXPECT_LT(distanceToSkeleton(skeleton, {1.5, 2.0, 0.5}), 0.15);
}

TEST(CurvatureSkeleton3D, FloatingObstacleIsAClearError)
{
    const Workspace ws =
        workspace3(box3(0, 0, 0, 3, 3, 3), {box3(0, 0, 0, 3, 3, 0.5), box3(1, 1, 1, 2, 2, 2)});
    try
    {
        computeCurvatureSkeleton3D(ws, fastOptions());
        FAIL() << "a floating obstacle must be rejected";
    }
    catch (const CurvatureSkeletonError& e)
    {
        const std::string what = e.what();
        EXPECT_NE(what.find("inner void"), std::string::npos) << what;
        EXPECT_NE(what.find("boxes[1]"), std::string::npos) << what;
        EXPECT_EQ(what.find("boxes[0]"), std::string::npos) << what;  // it touches the bounds
    }
}

TEST(CurvatureSkeleton3D, ObstaclesTouchingOnlyEachOtherStillFloat)
{
    // Two boxes sharing a face, neither touching the bounds: one void.
    const Workspace ws = workspace3(box3(0, 0, 0, 4, 3, 3), {box3(1, 1, 1, 2, 2, 2), box3(2, 1, 1, 3, 2, 2)});
    try
    {
        computeCurvatureSkeleton3D(ws, fastOptions());
        FAIL() << "a floating cluster must be rejected";
    }
    catch (const CurvatureSkeletonError& e)
    {
        const std::string what = e.what();
        EXPECT_NE(what.find("boxes[0]"), std::string::npos) << what;
        EXPECT_NE(what.find("boxes[1]"), std::string::npos) << what;
    }
}

TEST(CurvatureSkeleton3D, DisconnectedFreeSpaceIsRejectedOrSkeletonizedPerComponent)
{
    // A wall across the tunnel: two closed rooms.
    const Workspace ws = workspace3(box3(0, 0, 0, 4, 1, 1), {box3(1.5, 0, 0, 2.5, 1, 1)});
    EXPECT_THROW(computeCurvatureSkeleton3D(ws, fastOptions()), CurvatureSkeletonError);
    CurvatureSkeletonOptions options = fastOptions();
    options.allowDisconnected = true;
    const Skeleton skeleton = computeCurvatureSkeleton3D(ws, options);
    EXPECT_EQ(skeleton.numComponents(), 2u);
    expectInFreeSpace(skeleton, ws);
}

TEST(CurvatureSkeleton3D, EmptyFreeSpaceAndWrongDimensionAreErrors)
{
    EXPECT_THROW(computeCurvatureSkeleton3D(workspace3(box3(0, 0, 0, 1, 1, 1), {box3(-1, -1, -1, 2, 2, 2)})),
                 CurvatureSkeletonError);
    Workspace flat = workspace3(box3(0, 0, 0, 1, 1, 1));
    flat.dimension = 2;
    EXPECT_THROW(computeCurvatureSkeleton3D(flat), std::invalid_argument);
}

/// A 3D maze in a 5 x 5 x 3 block of unit cells: the solid cells are obstacles (one box per run of
/// solid cells along x), the tunnel cells wind through all three axes, close one loop and end at
/// (0, 2, 0) and (4, 0, 0).
Workspace maze(std::vector<Eigen::Vector3i>& tunnel)
{
    tunnel = {{0, 2, 0}, {1, 2, 0}, {2, 2, 0}, {2, 3, 0}, {2, 4, 0}, {3, 4, 0}, {4, 4, 0},  // level 0
              {4, 4, 1}, {4, 4, 2},                                                         // up
              {4, 3, 2}, {4, 2, 2}, {4, 1, 2}, {4, 0, 2},                                   // level 2
              {2, 2, 1}, {2, 2, 2}, {2, 1, 2}, {2, 0, 2}, {3, 0, 2},                        // the loop
              {4, 0, 1}, {4, 0, 0}};                                                        // down to the end
    const int nx = 5, ny = 5, nz = 3;
    std::vector<bool> open(nx * ny * nz, false);
    for (const auto& c : tunnel)
        open[c.x() + nx * (c.y() + ny * c.z())] = true;
    std::vector<Box> boxes;
    for (int z = 0; z < nz; ++z)
        for (int y = 0; y < ny; ++y)
            for (int x = 0; x < nx;)
            {
                if (open[x + nx * (y + ny * z)])
                {
                    ++x;
                    continue;
                }
                int end = x;
                while (end < nx && !open[end + nx * (y + ny * z)])
                    ++end;
                boxes.push_back(box3(x, y, z, end, y + 1, z + 1));
                x = end;
            }
    return workspace3(box3(0, 0, 0, nx, ny, nz), boxes);
}

TEST(CurvatureSkeleton3D, MazeIsConnectedWithItsLoopAndReachesBothEnds)
{
    std::vector<Eigen::Vector3i> tunnel;
    const Workspace ws = maze(tunnel);
    const Skeleton skeleton = computeCurvatureSkeleton3D(ws, fastOptions());
    expectInFreeSpace(skeleton, ws);
    EXPECT_EQ(skeleton.numComponents(), 1u);
    EXPECT_EQ(skeleton.cycleRank(), 1);
    // Every tunnel cell is on the skeleton's way, including the two ends.
    for (const auto& c : tunnel)
        EXPECT_LT(distanceToSkeleton(skeleton, c.cast<double>() + Eigen::Vector3d::Constant(0.5)), 0.5)
            << "cell " << c.transpose();
    EXPECT_LT(distanceToSkeleton(skeleton, {0.5, 2.5, 0.5}), 0.15);
    EXPECT_LT(distanceToSkeleton(skeleton, {4.5, 0.5, 0.5}), 0.15);
    const std::size_t from = skeleton.nearestVertex({0.0, 2.5, 0.5});
    const std::size_t to = skeleton.nearestVertex({4.5, 0.5, 0.0});
    EXPECT_FALSE(skeleton.shortestPath(from, to).empty());
}

TEST(CurvatureSkeleton3D, NarrowTunnelOutOfARoomIsMeshedFinerAndKeepsItsWidth)
{
    // A 2 m room and, through a solid block, a 0.4 m square tunnel closed at the far end.
    const Workspace ws =
        workspace3(box3(0, 0, 0, 4, 2, 2), {box3(2, 0, 0, 4, 0.8, 2), box3(2, 1.2, 0, 4, 2, 2),
                                            box3(2, 0.8, 0, 4, 1.2, 0.8), box3(2, 0.8, 1.2, 4, 1.2, 2)});
    CurvatureSkeletonStats stats;
    const Skeleton skeleton = computeCurvatureSkeleton3D(ws, fastOptions(), &stats);
    expectInFreeSpace(skeleton, ws);
    EXPECT_EQ(skeleton.numComponents(), 1u);
    EXPECT_GT(stats.narrowFaces, 0u);
    EXPECT_NEAR(stats.narrowEdgeLength, std::max(0.2 * 0.4, 0.25 * stats.edgeLength), 1e-9);
    EXPECT_LT(stats.narrowEdgeLength, stats.edgeLength);
    // The tunnel's part of the skeleton: centred, 0.4 wide, reaching about its half width from the end.
    double maxX = 0.0;
    for (const SkeletonEdge& e : skeleton.edges())
        for (std::size_t i = 0; i < e.points.size(); ++i)
            if (e.points[i].x() > 2.3)
            {
                maxX = std::max(maxX, e.points[i].x());
                EXPECT_LT(std::hypot(e.points[i].y() - 1.0, e.points[i].z() - 1.0), 0.02)
                    << e.points[i].transpose();
                EXPECT_GT(e.clearances[i], 0.19);
            }
    EXPECT_GT(maxX, 4.0 - 0.2 - 0.02);
}

/// The geometry of scenarios/maze_cross_3d.yaml (family maze_cross_3d, tunnel_width 0.5, bay_depth 2): a
/// 14 x 7 x 7 block of 0.5 m cells pierced by a one-cell tunnel with 8 turns, between two 2 m bays.
Workspace mazeCross3d()
{
    const int nx = 14, ny = 7, nz = 7;
    const double cell = 0.5, x0 = -0.5 * nx * cell;
    const std::vector<Eigen::Vector3i> waypoints{{0, 1, 1}, {3, 1, 1}, {3, 5, 1},  {3, 5, 5},  {7, 5, 5},
                                                 {7, 1, 5}, {7, 1, 3}, {10, 1, 3}, {10, 3, 3}, {13, 3, 3}};
    std::vector<bool> open(nx * ny * nz, false);
    auto at = [&](const Eigen::Vector3i& c) { return c.x() + nx * (c.y() + ny * c.z()); };
    for (std::size_t w = 0; w + 1 < waypoints.size(); ++w)
        for (Eigen::Vector3i c = waypoints[w];; c += (waypoints[w + 1] - c).cwiseSign())
        {
            open[at(c)] = true;
            if (c == waypoints[w + 1])
                break;
        }
    std::vector<Box> boxes;
    for (int z = 0; z < nz; ++z)
        for (int y = 0; y < ny; ++y)
            for (int x = 0; x < nx;)
            {
                if (open[at({x, y, z})])
                {
                    ++x;
                    continue;
                }
                int end = x;
                while (end < nx && !open[at({end, y, z})])
                    ++end;
                boxes.push_back(
                    box3(x0 + x * cell, y * cell, z * cell, x0 + end * cell, (y + 1) * cell, (z + 1) * cell));
                x = end;
            }
    return workspace3(box3(x0 - 2.0, 0, 0, -x0 + 2.0, ny * cell, nz * cell), boxes);
}

TEST(CurvatureSkeleton3D, MazeCross3dConnectsBothBaysThroughTheTunnel)
{
    const Workspace ws = mazeCross3d();
    const Skeleton skeleton = computeCurvatureSkeleton3D(ws);  // the default options, as the planners use
    expectInFreeSpace(skeleton, ws);
    EXPECT_EQ(skeleton.numComponents(), 1u);
    // From the middle of the left bay to the middle of the right one (where the robots start) along the
    // skeleton, through the 0.5 m tunnel.
    const std::size_t left = skeleton.nearestVertex({-4.5, 1.75, 1.75});
    const std::size_t right = skeleton.nearestVertex({4.5, 1.75, 1.75});
    EXPECT_LT(skeleton.vertex(left).position.x(), -3.5);
    EXPECT_GT(skeleton.vertex(right).position.x(), 3.5);
    const std::vector<std::size_t> path = skeleton.shortestPath(left, right);
    ASSERT_GE(path.size(), 2u);
    double narrowest = std::numeric_limits<double>::infinity();
    for (std::size_t e = 0; e < skeleton.numEdges(); ++e)
        narrowest = std::min(narrowest, skeleton.edge(e).width());
    EXPECT_NEAR(narrowest, 0.5, 0.03);
    // Every tunnel cell is passed close to its centre line.
    EXPECT_LT(distanceToSkeleton(skeleton, {-3.25, 0.75, 0.75}), 0.1);  // the tunnel's first cell
    EXPECT_LT(distanceToSkeleton(skeleton, {3.25, 1.75, 1.75}), 0.1);   // and its last
}

TEST(CurvatureSkeleton3D, RoomWithRandomPillarsHasOneLoopPerPillar)
{
    // Pillars from floor to ceiling make the free space a handle body of genus h: one independent cycle
    // per pillar, in one component.
    for (unsigned seed : {1u, 2u})
    {
        std::mt19937 rng(seed);
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        const int h = 2 + static_cast<int>(seed % 2);
        std::vector<Box> pillars;
        while (static_cast<int>(pillars.size()) < h)
        {
            const double w = 0.5 + 0.5 * unit(rng), d = 0.5 + 0.5 * unit(rng);
            const double x = 0.8 + (6.0 - 1.6 - w) * unit(rng), y = 0.8 + (5.0 - 1.6 - d) * unit(rng);
            bool apart = true;  // at least 0.8 m of free space between pillars
            for (const Box& b : pillars)
                apart = apart && (x > b.max.x() + 0.8 || x + w < b.min.x() - 0.8 || y > b.max.y() + 0.8 ||
                                  y + d < b.min.y() - 0.8);
            if (apart)
                pillars.push_back(box3(x, y, 0.0, x + w, y + d, 1.2));
        }
        const Workspace ws = workspace3(box3(0, 0, 0, 6, 5, 1.2), pillars);
        const Skeleton skeleton = computeCurvatureSkeleton3D(ws, fastOptions());
        SCOPED_TRACE("seed " + std::to_string(seed));
        expectInFreeSpace(skeleton, ws);
        EXPECT_EQ(skeleton.numComponents(), 1u);
        EXPECT_EQ(skeleton.cycleRank(), h);
    }
}

TEST(CurvatureSkeleton3D, Deterministic)
{
    const Workspace ws =
        workspace3(box3(0, 0, 0, 3, 2.5, 1), {box3(0, 1, 0, 1, 2.5, 1), box3(2, 1, 0, 3, 2.5, 1)});
    EXPECT_TRUE(computeCurvatureSkeleton3D(ws, fastOptions()) ==
                computeCurvatureSkeleton3D(ws, fastOptions()));
}

// ---- curve graph -> Skeleton (no CGAL involved) -----------------------------------------------------

TEST(CurveGraphToSkeleton, MergesChainsPrunesSpursAndExtendsDeadEnds)
{
    const Workspace ws = workspace3(box3(0, 0, 0, 10, 1, 1));
    CurveGraph graph;
    for (int i = 0; i <= 16; ++i)  // the axis from x = 1 to x = 9, slightly off centre
        graph.points.emplace_back(1.0 + 0.5 * i, 0.45, 0.55);
    for (int i = 0; i < 16; ++i)
        graph.segments.emplace_back(i, i + 1);
    graph.points.emplace_back(5.0, 0.45, 0.8);  // a 0.25 spur at x = 5 (clearance 0.45 there)
    graph.segments.emplace_back(8, 17);
    CurvatureSkeletonOptions options;
    options.sampleSpacing = 0.1;
    const Skeleton skeleton = curveGraphToSkeleton(ws, graph, options);
    ASSERT_EQ(skeleton.numEdges(), 1u);
    ASSERT_EQ(skeleton.numVertices(), 2u);
    expectInFreeSpace(skeleton, ws);
    const SkeletonEdge& edge = skeleton.edge(0);
    double minX = 10.0, maxX = 0.0;
    for (const Eigen::Vector3d& p : edge.points)
    {
        minX = std::min(minX, p.x());
        maxX = std::max(maxX, p.x());
        EXPECT_NEAR(p.y(), 0.5, 1e-3);  // recentred
        EXPECT_NEAR(p.z(), 0.5, 1e-3);
    }
    // Extended until the clearance drops to 0.98 x 0.5 near the end walls.
    EXPECT_NEAR(minX, 0.49, 0.005);
    EXPECT_NEAR(maxX, 9.51, 0.005);
    for (std::size_t i = 1; i < edge.points.size(); ++i)
        EXPECT_LE((edge.points[i] - edge.points[i - 1]).norm(), 0.1 + 1e-9);
}

TEST(CurveGraphToSkeleton, ClosedLoopBecomesThreeEdgesWithoutSelfLoops)
{
    // A square ring corridor around a central block; the raw curve is a loop of degree-2 points.
    const Workspace ws = workspace3(box3(0, 0, 0, 4, 4, 1), {box3(1, 1, 0, 3, 3, 1)});
    CurveGraph graph;
    const std::vector<Eigen::Vector3d> corners{
        {0.5, 0.5, 0.5}, {3.5, 0.5, 0.5}, {3.5, 3.5, 0.5}, {0.5, 3.5, 0.5}};
    for (int k = 0; k < 4; ++k)
        for (int i = 0; i < 6; ++i)
            graph.points.push_back(corners[k] + (corners[(k + 1) % 4] - corners[k]) * (i / 6.0));
    for (std::size_t i = 0; i < graph.points.size(); ++i)
        graph.segments.emplace_back(i, (i + 1) % graph.points.size());
    const Skeleton skeleton = curveGraphToSkeleton(ws, graph);
    EXPECT_EQ(skeleton.numEdges(), 3u);
    EXPECT_EQ(skeleton.numVertices(), 3u);
    EXPECT_EQ(skeleton.cycleRank(), 1);
    for (const SkeletonEdge& e : skeleton.edges())
    {
        EXPECT_NE(e.source, e.target);
        EXPECT_NEAR(e.length(), 4.0, 0.3);  // a third of the 12 m ring each
    }
    expectInFreeSpace(skeleton, ws);
}

TEST(CurveGraphToSkeleton, PointInsideAnObstacleIsRecentredOrRejected)
{
    const Workspace ws = workspace3(box3(0, 0, 0, 4, 3, 1), {box3(0, 1, 0, 4, 2, 1)});  // two 1 m corridors
    CurveGraph graph;
    graph.points = {{0.5, 0.5, 0.5}, {2.0, 1.5, 0.5}, {3.5, 0.5, 0.5}};  // the middle one inside the wall
    graph.segments = {{0, 1}, {1, 2}};
    CurvatureSkeletonOptions options;
    options.recenter = false;
    EXPECT_THROW(curveGraphToSkeleton(ws, graph, options), CurvatureSkeletonError);
}
TEST(CurvatureSkeleton3D, StopsWhenTheTerminationCheckSaysSo)
{
    const Workspace ws = workspace3(box3(0, 0, 0, 4, 3, 3), {box3(0, 0, 0, 4, 1, 3), box3(0, 2, 0, 4, 3, 3),
                                                             box3(0, 1, 0, 4, 2, 1), box3(0, 1, 2, 4, 2, 3)});
    CurvatureSkeletonOptions options = fastOptions();
    int asked = 0;
    options.terminate = [&asked] { return ++asked > 2; };  // after the boolean and the remeshing
    EXPECT_THROW(computeCurvatureSkeleton3D(ws, options), SkeletonTerminated);
    EXPECT_EQ(asked, 3);
}

}  // namespace
}  // namespace ompl_cdr::skeleton

#else
#include <gtest/gtest.h>
TEST(CurvatureSkeleton3D, NeedsCgal)
{
    GTEST_SKIP() << "built without CGAL (OMPL_CDR_WITH_CGAL=OFF): no 3D curvature skeleton";
}
#endif
