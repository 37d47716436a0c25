#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <random>
#include <set>

#include "SkeletonTestUtil.h"
#include "ompl_cdr/skeleton/MedialAxis2D.h"
#include "ompl_cdr/skeleton/QuerySkeleton.h"

using namespace ompl_cdr::skeleton;
using namespace ompl_cdr::skeleton::test;

namespace
{
Eigen::Vector3d p2(double x, double y)
{
    return {x, y, 0.0};
}

std::size_t line(Skeleton& s, std::size_t a, std::size_t b, double clearance = 0.5)
{
    return s.addEdge(a, b, {s.vertex(a).position, s.vertex(b).position}, {clearance, clearance});
}

/// A query skeleton is a DAG from start to goal in which every edge lies on a directed start-goal path.
void expectBipolar(const QuerySkeleton& q)
{
    ASSERT_TRUE(q.solvable());
    const Skeleton& s = q.skeleton();
    const auto& order = q.vertices();
    ASSERT_FALSE(order.empty());
    EXPECT_EQ(order.front(), q.startVertex());
    EXPECT_EQ(order.back(), q.goalVertex());
    std::vector<std::size_t> rank(s.numVertices(), 0);
    for (std::size_t i = 0; i < order.size(); ++i)
        rank[order[i]] = i;
    for (const DirectedEdge& d : q.edges())
    {
        ASSERT_TRUE(q.contains(s.sourceOf(d)));
        ASSERT_TRUE(q.contains(s.targetOf(d)));
        EXPECT_LT(rank[s.sourceOf(d)], rank[s.targetOf(d)]) << "edge " << d.edge << " against the order";
    }
    for (std::size_t v : order)
    {
        if (v != q.startVertex())
        {
            EXPECT_FALSE(q.inEdges(v).empty()) << "vertex " << v << " cannot be entered";
        }
        if (v != q.goalVertex())
        {
            EXPECT_FALSE(q.outEdges(v).empty()) << "vertex " << v << " is a dead end";
        }
    }
    EXPECT_TRUE(q.inEdges(q.startVertex()).empty());
    EXPECT_TRUE(q.outEdges(q.goalVertex()).empty());
}

/// The edges on some simple path from s to t, by enumerating them all (small graphs only).
std::set<std::size_t> edgesOnSimplePaths(const Skeleton& s, std::size_t from, std::size_t to)
{
    std::set<std::size_t> result;
    std::vector<bool> onPath(s.numVertices(), false);
    std::vector<std::size_t> edges;
    std::function<void(std::size_t)> dfs = [&](std::size_t v)
    {
        if (v == to)
        {
            result.insert(edges.begin(), edges.end());
            return;
        }
        onPath[v] = true;
        for (std::size_t e : s.incidentEdges(v))
        {
            const std::size_t w = s.opposite(e, v);
            if (onPath[w])
                continue;
            edges.push_back(e);
            dfs(w);
            edges.pop_back();
        }
        onPath[v] = false;
    };
    dfs(from);
    return result;
}
}  // namespace

TEST(QuerySkeleton, RingFromOneSideToTheOtherKeepsBothWaysRound)
{
    const Workspace ws = workspace2(0, 0, 10, 10, {box2(2, 2, 8, 8)});
    const Skeleton s = computeMedialAxis2D(ws);
    const QuerySkeleton q(s, p2(1, 5), p2(9, 5));
    expectBipolar(q);
    EXPECT_TRUE(q.skeleton().vertex(q.startVertex()).position.isApprox(p2(1, 5), 1e-3));
    EXPECT_TRUE(q.skeleton().vertex(q.goalVertex()).position.isApprox(p2(9, 5), 1e-3));
    // Every edge of the ring is in it, and the start has two ways out: over the top and below.
    EXPECT_EQ(q.numEdges(), q.skeleton().numEdges());
    ASSERT_EQ(q.outEdges(q.startVertex()).size(), 2u);
    ASSERT_EQ(q.inEdges(q.goalVertex()).size(), 2u);
    std::set<int> sides;
    for (const DirectedEdge& first : q.outEdges(q.startVertex()))
    {
        // Follow the (unique) way from this first edge to the goal and see which side it passes.
        DirectedEdge d = first;
        double maxY = -1e9, minY = 1e9;
        for (;;)
        {
            for (const auto& p : q.skeleton().polyline(d))
            {
                maxY = std::max(maxY, p.y());
                minY = std::min(minY, p.y());
            }
            const std::size_t v = q.skeleton().targetOf(d);
            if (v == q.goalVertex())
                break;
            ASSERT_EQ(q.outEdges(v).size(), 1u);
            d = q.outEdges(v).front();
        }
        sides.insert(maxY > 8.5 ? 1 : minY < 1.5 ? -1 : 0);
    }
    EXPECT_EQ(sides, (std::set<int>{-1, 1}));
    for (std::size_t e = 0; e < q.skeleton().numEdges(); ++e)
        EXPECT_LT(q.originalEdge(e), s.numEdges());
}

TEST(QuerySkeleton, DeadEndBranchesAreLeftOut)
{
    Skeleton s;
    std::vector<std::size_t> v;
    for (int i = 0; i < 4; ++i)
        v.push_back(s.addVertex(p2(i, 0), 0.5));
    const std::size_t spur = s.addVertex(p2(1, 1), 0.5), beyond = s.addVertex(p2(4, 0), 0.5);
    line(s, v[0], v[1]);
    line(s, v[1], v[2]);
    line(s, v[2], v[3]);
    const std::size_t spurEdge = line(s, v[1], spur);
    line(s, v[3], beyond);
    const QuerySkeleton q(s, v[0], v[3]);
    expectBipolar(q);
    EXPECT_EQ(q.numEdges(), 3u);
    EXPECT_FALSE(q.contains(spur));
    EXPECT_FALSE(q.contains(beyond));
    for (const DirectedEdge& d : q.edges())
        EXPECT_NE(d.edge, spurEdge);
    EXPECT_EQ(q.vertices(), (std::vector<std::size_t>{v[0], v[1], v[2], v[3]}));
}

TEST(QuerySkeleton, SymmetricLadderIsBipolar)
{
    // A ladder whose rungs join vertices at equal potential: ties must still give a DAG.
    Skeleton s;
    const std::size_t start = s.addVertex(p2(-1, 0.5), 0.5), goal = s.addVertex(p2(5, 0.5), 0.5);
    std::vector<std::size_t> top, bottom;
    for (int i = 0; i < 5; ++i)
    {
        top.push_back(s.addVertex(p2(i, 1), 0.5));
        bottom.push_back(s.addVertex(p2(i, 0), 0.5));
        line(s, top[i], bottom[i]);
        if (i > 0)
        {
            line(s, top[i - 1], top[i]);
            line(s, bottom[i - 1], bottom[i]);
        }
    }
    line(s, start, top[0]);
    line(s, start, bottom[0]);
    line(s, top[4], goal);
    line(s, bottom[4], goal);
    const QuerySkeleton q(s, start, goal);
    expectBipolar(q);
    EXPECT_EQ(q.numEdges(), s.numEdges());
}

TEST(QuerySkeleton, MatchesEdgesOnSimplePathsOfRandomGraphs)
{
    std::mt19937 rng(7);
    for (int trial = 0; trial < 200; ++trial)
    {
        Skeleton s;
        const int n = 3 + static_cast<int>(rng() % 6);
        std::uniform_real_distribution<double> coordinate(0.0, 10.0);
        for (int i = 0; i < n; ++i)
            s.addVertex(p2(coordinate(rng), coordinate(rng)), 0.5);
        const int m = n - 1 + static_cast<int>(rng() % (2 * n));
        for (int k = 0; k < m; ++k)
        {
            const std::size_t a = rng() % n, b = rng() % n;
            if (a != b)
                line(s, a, b);
        }
        const std::size_t from = rng() % n, to = rng() % n;
        const QuerySkeleton q(s, from, to);
        const auto expected = edgesOnSimplePaths(s, from, to);
        if (from == to)
        {
            EXPECT_TRUE(q.solvable());
            EXPECT_EQ(q.numEdges(), 0u);
            continue;
        }
        EXPECT_EQ(q.solvable(), !expected.empty()) << "trial " << trial;
        if (!q.solvable())
            continue;
        std::set<std::size_t> got;
        for (const DirectedEdge& d : q.edges())
            got.insert(d.edge);
        EXPECT_EQ(got, expected) << "trial " << trial;
        expectBipolar(q);
    }
}

TEST(QuerySkeleton, NarrowEdgesAndUnreachableGoals)
{
    Skeleton s;
    const std::size_t a = s.addVertex(p2(0, 0), 1), b = s.addVertex(p2(10, 0), 1);
    const std::size_t c = s.addVertex(p2(5, 5), 1), d = s.addVertex(p2(5, -5), 1);
    line(s, a, c, 1.0);
    line(s, c, b, 1.0);
    line(s, a, d, 0.1);
    line(s, d, b, 1.0);
    const std::size_t far = s.addVertex(p2(50, 50), 1);
    EXPECT_EQ(QuerySkeleton(s, a, b).numEdges(), 4u);
    const QuerySkeleton wide(s, a, b, 0.5);
    expectBipolar(wide);
    EXPECT_EQ(wide.numEdges(), 2u);
    EXPECT_FALSE(wide.contains(d));
    const QuerySkeleton none(s, a, far);
    EXPECT_FALSE(none.solvable());
    EXPECT_TRUE(none.vertices().empty());
    const QuerySkeleton same(s, b, b);
    EXPECT_TRUE(same.solvable());
    EXPECT_EQ(same.vertices(), std::vector<std::size_t>{b});
}

TEST(QuerySkeleton, PositionsSnapToNearbyVerticesOrSplitEdges)
{
    Skeleton s;
    const std::size_t a = s.addVertex(p2(0, 0), 1), b = s.addVertex(p2(10, 0), 1);
    line(s, a, b);
    const QuerySkeleton q(s, p2(0.0001, 1), p2(7, -1));
    EXPECT_EQ(q.startVertex(), a);
    EXPECT_EQ(q.goalVertex(), 2u);
    EXPECT_EQ(q.skeleton().numEdges(), 2u);
    EXPECT_EQ(q.originalEdge(1), 0u);
    EXPECT_EQ(q.vertices(), (std::vector<std::size_t>{a, 2u}));
    QuerySkeletonOptions options;
    options.splitEdges = false;
    const QuerySkeleton r(s, p2(3, 1), p2(7, -1), options);
    EXPECT_EQ(r.startVertex(), a);
    EXPECT_EQ(r.goalVertex(), b);
    EXPECT_THROW(QuerySkeleton(Skeleton{}, p2(0, 0), p2(1, 1)), std::invalid_argument);
}

TEST(QuerySkeleton, WarehouseQueriesAreBipolar)
{
    const Workspace ws = warehouse(8, 1.0);
    const Skeleton s = computeMedialAxis2D(ws);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> x(ws.bounds.min.x(), ws.bounds.max.x()),
        y(ws.bounds.min.y(), ws.bounds.max.y());
    auto visible = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return ws.segmentFree(a, b); };
    auto freePoint = [&]
    {
        for (;;)
        {
            const Eigen::Vector3d p(x(rng), y(rng), 0.0);
            if (ws.clearance(p) > 0.15)
                return p;
        }
    };
    for (int trial = 0; trial < 50; ++trial)
    {
        const Eigen::Vector3d start = freePoint(), goal = freePoint();
        const QuerySkeleton q(s, start, goal, {}, visible);
        expectBipolar(q);
        // The start and goal vertices are where the robots can see them.
        EXPECT_TRUE(ws.segmentFree(start, q.skeleton().vertex(q.startVertex()).position));
        EXPECT_TRUE(ws.segmentFree(goal, q.skeleton().vertex(q.goalVertex()).position));
        // A shortest path is a simple start-goal path, so all its vertices are in the query skeleton.
        for (std::size_t v : q.skeleton().shortestPath(q.startVertex(), q.goalVertex()))
            EXPECT_TRUE(q.contains(v));
    }
}
