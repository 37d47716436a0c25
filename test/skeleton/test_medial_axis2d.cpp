#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "SkeletonTestUtil.h"
#include "ompl_cdr/skeleton/MedialAxis2D.h"

using namespace ompl_cdr::skeleton;
using namespace ompl_cdr::skeleton::test;

namespace
{
std::size_t countDegree(const Skeleton& s, std::size_t degree)
{
    std::size_t n = 0;
    for (std::size_t v = 0; v < s.numVertices(); ++v)
        n += s.degree(v) == degree;
    return n;
}

void expectStraightCentreEdge(const Skeleton& s, double y, double halfWidth)
{
    ASSERT_EQ(s.numEdges(), 1u);
    ASSERT_EQ(s.numVertices(), 2u);
    const SkeletonEdge& edge = s.edge(0);
    for (std::size_t i = 0; i < edge.points.size(); ++i)
    {
        EXPECT_NEAR(edge.points[i].y(), y, 1e-3);
        EXPECT_NEAR(edge.clearances[i], halfWidth, 1e-3);
    }
    EXPECT_NEAR(edge.width(), 2 * halfWidth, 2e-3);
}
}  // namespace

TEST(MedialAxis2D, StraightCorridorIsOneCentreEdge)
{
    const Workspace ws = workspace2(0, 0, 10, 1);
    const Skeleton s = computeMedialAxis2D(ws);
    expectStraightCentreEdge(s, 0.5, 0.5);
    // The centre line runs from x = 0.5 to 9.5: the ends of a rectangle's medial axis.
    EXPECT_NEAR(s.edge(0).length(), 9.0, 1e-3);
    expectClearancesMatch(s, ws);
}

TEST(MedialAxis2D, CorridorBetweenObstaclesTouchingTheBounds)
{
    // Obstacles flush with and sticking out of the bounds: the union/clipping must handle both.
    const Workspace ws =
        workspace2(0, 0, 10, 3, {box2(-1, -1, 11, 1), box2(0, 2, 10, 3), box2(3, 2.5, 4, 3.5)});
    const Skeleton s = computeMedialAxis2D(ws);
    expectStraightCentreEdge(s, 1.5, 0.5);
    expectClearancesMatch(s, ws);
}

TEST(MedialAxis2D, RingHasExactlyOneCycle)
{
    const Workspace ws = workspace2(0, 0, 10, 10, {box2(2, 2, 8, 8)});
    const Skeleton s = computeMedialAxis2D(ws);
    EXPECT_EQ(s.numComponents(), 1u);
    EXPECT_EQ(s.cycleRank(), 1);
    // A cycle without junctions is three edges, no self-loop.
    EXPECT_EQ(s.numEdges(), 3u);
    for (const SkeletonEdge& e : s.edges())
        EXPECT_NE(e.source, e.target);
    EXPECT_NEAR(s.minWidth(), 2.0, 2e-3);
    expectClearancesMatch(s, ws);
}

TEST(MedialAxis2D, TJunctionHasOneDegreeThreeVertex)
{
    // A 1 m corridor along the top, a 1 m stem down from its middle.
    const Workspace ws =
        workspace2(0, 0, 10, 6, {box2(0, 0, 4.5, 4), box2(5.5, 0, 10, 4), box2(0, 5, 10, 6)});
    const Skeleton s = computeMedialAxis2D(ws);
    EXPECT_EQ(s.numComponents(), 1u);
    EXPECT_EQ(s.cycleRank(), 0);
    EXPECT_EQ(countDegree(s, 3), 1u);
    EXPECT_EQ(countDegree(s, 1), 3u);
    EXPECT_EQ(s.numVertices(), 4u);
    EXPECT_NEAR(s.minWidth(), 1.0, 2e-3);
    expectClearancesMatch(s, ws);
}

TEST(MedialAxis2D, RoomsWithRandomDisjointBoxesHaveCycleRankH)
{
    std::mt19937 rng(20240601);
    std::uniform_real_distribution<double> position(0.3, 19.7), size(0.3, 3.0);
    for (int h = 1; h <= 12; ++h)
    {
        for (int trial = 0; trial < 3; ++trial)
        {
            Workspace ws = workspace2(0, 0, 20, 20);
            const double gap = 0.2;
            while (static_cast<int>(ws.boxes.size()) < h)
            {
                const double x = position(rng), y = position(rng);
                const Box b = box2(x, y, x + size(rng), y + size(rng));
                if (b.max.x() > 20 - gap || b.max.y() > 20 - gap)
                    continue;
                const bool clash =
                    std::any_of(ws.boxes.begin(), ws.boxes.end(),
                                [&](const Box& o)
                                {
                                    return b.min.x() < o.max.x() + gap && o.min.x() < b.max.x() + gap &&
                                           b.min.y() < o.max.y() + gap && o.min.y() < b.max.y() + gap;
                                });
                if (!clash)
                    ws.boxes.push_back(b);
            }
            const Skeleton s = computeMedialAxis2D(ws);
            EXPECT_EQ(s.numComponents(), 1u) << "h = " << h << " trial " << trial;
            EXPECT_EQ(s.cycleRank(), h) << "h = " << h << " trial " << trial;
            expectClearancesMatch(s, ws);
        }
    }
}

TEST(MedialAxis2D, WarehouseAislesHaveTheAisleWidth)
{
    for (double aisle : {1.0, 2.0, 4.0})
    {
        const int columns = 5;
        const Workspace ws = warehouse(columns, aisle);
        const Skeleton s = computeMedialAxis2D(ws);
        EXPECT_EQ(s.numComponents(), 1u);
        EXPECT_EQ(s.cycleRank(), 2 * columns) << "one cycle per shelf block";
        // Every passage of this warehouse is one aisle wide, so every edge is.
        for (std::size_t e = 0; e < s.numEdges(); ++e)
            EXPECT_NEAR(s.edge(e).width(), aisle, 2e-3) << "aisle " << aisle << " edge " << e;
        expectClearancesMatch(s, ws);
    }
}

TEST(MedialAxis2D, HallwayTunnelEdgeIsHalfAMetreWide)
{
    // Bays 3 x 4 m at both ends, joined by an 8 m tunnel 0.5 m wide.
    const Workspace ws = workspace2(0, 0, 14, 4, {box2(3, 0, 11, 1.75), box2(3, 2.25, 11, 4)});
    const Skeleton s = computeMedialAxis2D(ws);
    EXPECT_EQ(s.numComponents(), 1u);
    EXPECT_EQ(s.cycleRank(), 0);
    const SkeletonPoint p = s.nearestPoint({7.0, 2.0, 0.0});
    EXPECT_NEAR(p.distance, 0.0, 1e-3);
    EXPECT_NEAR(s.edge(p.edge).width(), 0.5, 2e-3);
    EXPECT_NEAR(s.minWidth(), 0.5, 2e-3);
    // The tunnel edge runs the whole tunnel: from one bay to the other.
    const SkeletonEdge& tunnel = s.edge(p.edge);
    EXPECT_LT(std::min(tunnel.points.front().x(), tunnel.points.back().x()), 3.0);
    EXPECT_GT(std::max(tunnel.points.front().x(), tunnel.points.back().x()), 11.0);
    expectClearancesMatch(s, ws);
}

TEST(MedialAxis2D, OverlappingObstaclesMakeOneHole)
{
    const Workspace ws = workspace2(0, 0, 12, 12, {box2(3, 3, 7, 6), box2(5, 4, 9, 9), box2(4, 5, 6, 8)});
    const Skeleton s = computeMedialAxis2D(ws);
    EXPECT_EQ(s.numComponents(), 1u);
    EXPECT_EQ(s.cycleRank(), 1);
    expectClearancesMatch(s, ws);
}

TEST(MedialAxis2D, ObstacleTouchingTheBoundIsNoHole)
{
    const Workspace ws = workspace2(0, 0, 12, 12, {box2(4, 0, 6, 7), box2(8, 3, 9, 5)});
    const Skeleton s = computeMedialAxis2D(ws);
    EXPECT_EQ(s.numComponents(), 1u);
    EXPECT_EQ(s.cycleRank(), 1);  // only the floating box is a hole
    expectClearancesMatch(s, ws);
}

TEST(MedialAxis2D, PolygonObstacles)
{
    Workspace ws = workspace2(0, 0, 10, 10);
    Polygon triangle;
    triangle.vertices = {{2, 2}, {6, 3}, {3, 6}};
    Polygon concave;  // an L, listed clockwise, overlapping a box
    concave.vertices = {{6, 6}, {6, 9}, {7, 9}, {7, 7}, {9, 7}, {9, 6}};
    ws.polygons = {triangle, concave};
    ws.boxes = {box2(8.5, 5.5, 9.2, 6.5)};
    const Skeleton s = computeMedialAxis2D(ws);
    EXPECT_EQ(s.numComponents(), 1u);
    EXPECT_EQ(s.cycleRank(), 2);
    expectClearancesMatch(s, ws);
}

TEST(MedialAxis2D, DisconnectedFreeSpaceGivesComponents)
{
    const Workspace ws = workspace2(0, 0, 10, 4, {box2(4, -1, 5, 5)});
    const Skeleton s = computeMedialAxis2D(ws);
    EXPECT_EQ(s.numComponents(), 2u);
    EXPECT_EQ(s.cycleRank(), 0);
    expectClearancesMatch(s, ws);
}

TEST(MedialAxis2D, NarrowEdgesArePrunedOnRequest)
{
    // Two rooms joined by a 0.2 m door.
    const Workspace ws = workspace2(0, 0, 9, 4, {box2(4, 0, 5, 1.9), box2(4, 2.1, 5, 4)});
    const Skeleton full = computeMedialAxis2D(ws);
    EXPECT_EQ(full.numComponents(), 1u);
    EXPECT_NEAR(full.minWidth(), 0.2, 2e-3);
    MedialAxis2DOptions options;
    options.minWidth = 0.3;
    const Skeleton pruned = computeMedialAxis2D(ws, options);
    EXPECT_EQ(pruned.numComponents(), 2u);
    EXPECT_GE(pruned.minWidth(), 0.3);
    expectClearancesMatch(pruned, ws);
}

TEST(MedialAxis2D, DeterministicAndIndependentOfObstacleOrder)
{
    Workspace ws = warehouse(4, 1.5);
    ws.boxes.push_back(box2(2.0, 0.2, 2.6, 1.0));
    const Skeleton a = computeMedialAxis2D(ws);
    const Skeleton b = computeMedialAxis2D(ws);
    EXPECT_TRUE(a == b);
    Workspace shuffled = ws;
    std::reverse(shuffled.boxes.begin(), shuffled.boxes.end());
    const Skeleton c = computeMedialAxis2D(shuffled);
    ASSERT_EQ(a.numVertices(), c.numVertices());
    ASSERT_EQ(a.numEdges(), c.numEdges());
    for (std::size_t v = 0; v < a.numVertices(); ++v)
        EXPECT_LT((a.vertex(v).position - c.vertex(v).position).norm(), 1e-9);
    for (std::size_t e = 0; e < a.numEdges(); ++e)
    {
        EXPECT_EQ(a.edge(e).source, c.edge(e).source);
        EXPECT_EQ(a.edge(e).target, c.edge(e).target);
        EXPECT_NEAR(a.edge(e).length(), c.edge(e).length(), 1e-9);
    }
}

TEST(MedialAxis2D, RejectsBadWorkspaces)
{
    Workspace ws = workspace2(0, 0, 1, 1);
    ws.dimension = 3;
    EXPECT_THROW(computeMedialAxis2D(ws), std::invalid_argument);
    EXPECT_THROW(computeMedialAxis2D(workspace2(0, 0, 0, 1)), std::invalid_argument);
    Workspace bad = workspace2(0, 0, 1, 1);
    bad.polygons.push_back(Polygon{{{0.1, 0.1}, {0.2, 0.2}}});
    EXPECT_THROW(computeMedialAxis2D(bad), std::invalid_argument);
    Workspace nan = workspace2(0, 0, 1, 1, {box2(0.2, 0.2, std::nan(""), 0.4)});
    EXPECT_THROW(computeMedialAxis2D(nan), std::invalid_argument);
}

TEST(MedialAxis2D, FullyBlockedWorkspaceIsEmpty)
{
    const Skeleton s = computeMedialAxis2D(workspace2(0, 0, 2, 2, {box2(-1, -1, 3, 3)}));
    EXPECT_EQ(s.numVertices(), 0u);
    EXPECT_EQ(s.numEdges(), 0u);
}

TEST(MedialAxis2D, RandomOverlappingPolygonsKeepTheTopology)
{
    // Rotated boxes, triangles and stars, overlapping each other and the bounds: the skeleton has one
    // component per free region and one independent cycle per hole, and its clearances are right.
    std::mt19937 rng(99);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int trial = 0; trial < 200; ++trial)
    {
        Workspace ws = workspace2(0, 0, 12, 8);
        const int count = 1 + static_cast<int>(rng() % 9);
        for (int k = 0; k < count; ++k)
        {
            const double cx = -0.5 + 13.0 * unit(rng), cy = -0.5 + 9.0 * unit(rng);
            const int corners = 3 + static_cast<int>(rng() % 6);
            const double angle0 = 6.283 * unit(rng), r = 0.3 + 1.7 * unit(rng);
            Polygon p;
            for (int c = 0; c < corners; ++c)
            {
                // Every other corner pulled in for the larger ones: concave stars.
                const double radius = (corners > 5 && c % 2) ? 0.45 * r : r;
                const double a = angle0 + 6.283 * c / corners;
                p.vertices.push_back({cx + radius * std::cos(a), cy + radius * std::sin(a)});
            }
            if (unit(rng) < 0.5)
                std::reverse(p.vertices.begin(), p.vertices.end());
            ws.polygons.push_back(p);
        }
        SCOPED_TRACE("trial " + std::to_string(trial));
        MedialAxis2DStats stats;
        const Skeleton s = MedialAxis2D().compute(ws, &stats);
        EXPECT_EQ(s.numComponents(), stats.freeRegions) << "trial " << trial;
        EXPECT_EQ(s.cycleRank(), static_cast<long>(stats.holes)) << "trial " << trial;
        expectClearancesMatch(s, ws);
    }
}
TEST(MedialAxis2D, BoxesTouchingAtEdgesAndCornersKeepTheTopology)
{
    // Boxes on a 0.5 m grid touch and overlap along edges and at corners. Where two touch only at a
    // corner the free space (open) is pinched to nothing: the skeleton must not pass there.
    std::mt19937 rng(5);
    for (int trial = 0; trial < 300; ++trial)
    {
        SCOPED_TRACE("trial " + std::to_string(trial));
        Workspace ws = workspace2(0, 0, 6, 6);
        const int count = 1 + static_cast<int>(rng() % 10);
        for (int k = 0; k < count; ++k)
        {
            const double x = 0.5 * (rng() % 12), y = 0.5 * (rng() % 12);
            ws.boxes.push_back(box2(x, y, x + 0.5 * (1 + rng() % 3), y + 0.5 * (1 + rng() % 3)));
        }
        MedialAxis2DStats stats;
        const Skeleton s = MedialAxis2D().compute(ws, &stats);
        EXPECT_EQ(s.numComponents(), stats.freeRegions) << "trial " << trial;
        EXPECT_EQ(s.cycleRank(), static_cast<long>(stats.holes)) << "trial " << trial;
        expectClearancesMatch(s, ws);
    }
}

TEST(MedialAxis2D, PolygonsReachingFarBeyondTheBounds)
{
    // A long slanted wall from far outside: its edge inside the bounds must stay where it is.
    Workspace ws = workspace2(0, 0, 10, 4);
    Polygon wall;
    wall.vertices = {{-1000, 1.0 - 0.01 * 1010}, {1000, 1.0 + 0.01 * 990}, {1000, -1000}, {-1000, -1000}};
    ws.polygons.push_back(wall);  // its top edge: slope 0.01 through (10, 1)
    const Skeleton s = computeMedialAxis2D(ws);
    EXPECT_EQ(s.numComponents(), 1u);
    EXPECT_EQ(s.cycleRank(), 0);
    expectClearancesMatch(s, ws);
}

TEST(MedialAxis2D, StopsWhenTheTerminationCheckSaysSo)
{
    // Issue 11: every stage honours the time limit; the skeleton library takes a plain callback.
    const Workspace ws = workspace2(0, 0, 20, 20, {box2(2, 2, 8, 8), box2(12, 12, 18, 18)});
    MedialAxis2DOptions options;
    int asked = 0;
    options.terminate = [&asked] { return ++asked > 1; };  // stops at the second check
    EXPECT_THROW(MedialAxis2D(options).compute(ws), SkeletonTerminated);
    EXPECT_EQ(asked, 2);
    options.terminate = [] { return false; };
    EXPECT_EQ(MedialAxis2D(options).compute(ws).cycleRank(), 2);
}
