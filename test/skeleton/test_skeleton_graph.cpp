#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "ompl_cdr/skeleton/Skeleton.h"

using namespace ompl_cdr::skeleton;

namespace
{
Eigen::Vector3d p2(double x, double y)
{
    return {x, y, 0.0};
}

/// A straight edge a->b with \a pieces points and constant clearance.
std::size_t straight(Skeleton& s, std::size_t a, std::size_t b, double clearance, int pieces = 1)
{
    std::vector<Eigen::Vector3d> points;
    std::vector<double> clearances;
    for (int k = 0; k <= pieces; ++k)
    {
        const double t = static_cast<double>(k) / pieces;
        points.push_back((1 - t) * s.vertex(a).position + t * s.vertex(b).position);
        clearances.push_back(clearance);
    }
    return s.addEdge(a, b, points, clearances);
}
}  // namespace

TEST(SkeletonGraph, ArcLengthAndInterpolation)
{
    Skeleton s;
    const std::size_t a = s.addVertex(p2(0, 0), 1.0), b = s.addVertex(p2(3, 4), 3.0);
    const std::size_t e = s.addEdge(a, b, {p2(0, 0), p2(3, 0), p2(3, 4)}, {1.0, 2.0, 3.0});
    const SkeletonEdge& edge = s.edge(e);
    EXPECT_DOUBLE_EQ(edge.length(), 7.0);
    EXPECT_DOUBLE_EQ(edge.width(), 2.0);
    EXPECT_TRUE(edge.pointAt(3.0).isApprox(p2(3, 0)));
    EXPECT_TRUE(edge.pointAt(5.0).isApprox(p2(3, 2)));
    EXPECT_DOUBLE_EQ(edge.clearanceAt(5.0), 2.5);
    EXPECT_TRUE(edge.pointAt(-1.0).isApprox(p2(0, 0)));
    EXPECT_TRUE(edge.pointAt(100.0).isApprox(p2(3, 4)));

    const DirectedEdge forward = s.directed(e, a), backward = s.directed(e, b);
    EXPECT_FALSE(forward.reversed);
    EXPECT_TRUE(backward.reversed);
    EXPECT_EQ(s.sourceOf(backward), b);
    EXPECT_EQ(s.targetOf(backward), a);
    EXPECT_TRUE(s.pointAt(backward, 0.0).isApprox(p2(3, 4)));
    EXPECT_TRUE(s.pointAt(backward, 2.0).isApprox(p2(3, 2)));
    const auto line = s.polyline(backward);
    ASSERT_EQ(line.size(), 3u);
    EXPECT_TRUE(line.front().isApprox(p2(3, 4)));
    EXPECT_TRUE(line.back().isApprox(p2(0, 0)));
    EXPECT_EQ(s.opposite(e, a), b);
    EXPECT_THROW(s.addEdge(a, b, {p2(0, 0)}, {1.0}), std::invalid_argument);
    EXPECT_THROW(s.addEdge(a, 7, {p2(0, 0), p2(1, 1)}, {1.0, 1.0}), std::out_of_range);
}

TEST(SkeletonGraph, ShortestPathsRespectWidthAndParallelEdges)
{
    Skeleton s;
    const std::size_t a = s.addVertex(p2(0, 0), 1), b = s.addVertex(p2(10, 0), 1),
                      c = s.addVertex(p2(20, 0), 1);
    const std::size_t narrow = straight(s, a, b, 0.1);
    const std::size_t wide = s.addEdge(a, b, {p2(0, 0), p2(5, 5), p2(10, 0)}, {1, 1, 1});
    straight(s, b, c, 1.0);
    EXPECT_EQ(s.shortestPath(a, c), (std::vector<std::size_t>{a, b, c}));
    auto edges = s.shortestPathEdges(a, c);
    ASSERT_EQ(edges.size(), 2u);
    EXPECT_EQ(edges[0].edge, narrow);
    edges = s.shortestPathEdges(a, c, 0.5);
    ASSERT_EQ(edges.size(), 2u);
    EXPECT_EQ(edges[0].edge, wide);
    EXPECT_EQ(s.shortestPathEdges(c, a, 0.5)[1].edge, wide);
    EXPECT_TRUE(s.shortestPathEdges(c, a, 0.5)[1].reversed);
    EXPECT_TRUE(s.shortestPath(a, c, 5.0).empty());
    EXPECT_EQ(s.shortestPath(b, b), (std::vector<std::size_t>{b}));
    const std::vector<double> d = s.distancesTo(c);
    EXPECT_DOUBLE_EQ(d[a], 20.0);
    EXPECT_DOUBLE_EQ(d[b], 10.0);
    EXPECT_NEAR(s.distancesTo(c, 0.5)[a], 10.0 + 2 * std::sqrt(50.0), 1e-12);
    EXPECT_TRUE(std::isinf(s.distancesTo(c, 5.0)[a]));
}

TEST(SkeletonGraph, ComponentsAndCycleRank)
{
    Skeleton s;
    std::vector<std::size_t> v;
    for (int i = 0; i < 7; ++i)
        v.push_back(s.addVertex(p2(i, i % 2), 0.5));
    straight(s, v[0], v[1], 0.5);
    straight(s, v[1], v[2], 0.5);
    straight(s, v[2], v[0], 0.5);
    straight(s, v[3], v[4], 0.5);
    straight(s, v[4], v[5], 0.5);
    straight(s, v[5], v[3], 0.5);
    straight(s, v[3], v[5], 0.5);  // parallel edge: one more cycle
    // v[6] isolated
    EXPECT_EQ(s.numComponents(), 3u);
    EXPECT_EQ(s.cycleRank(), 3);
    const auto labels = s.componentLabels();
    EXPECT_EQ(labels[0], labels[2]);
    EXPECT_NE(labels[0], labels[3]);
    EXPECT_EQ(labels[6], 2u);
    EXPECT_EQ(s.degree(v[3]), 3u);
    EXPECT_EQ(s.outEdges(v[3]).size(), 3u);
}

TEST(SkeletonGraph, NearestVertexAndPoint)
{
    Skeleton s;
    const std::size_t a = s.addVertex(p2(0, 0), 1), b = s.addVertex(p2(10, 0), 1),
                      c = s.addVertex(p2(10, 10), 0.1);
    const std::size_t ab = straight(s, a, b, 1.0, 4);
    const std::size_t bc = straight(s, b, c, 0.1);
    EXPECT_EQ(s.nearestVertex(p2(7, 1)), b);
    const SkeletonPoint p = s.nearestPoint(p2(3.5, 2));
    EXPECT_EQ(p.edge, ab);
    EXPECT_NEAR(p.arcLength, 3.5, 1e-12);
    EXPECT_NEAR(p.distance, 2.0, 1e-12);
    EXPECT_EQ(s.nearestPoint(p2(9, 8)).edge, bc);

    SkeletonPoint q;
    ASSERT_TRUE(s.nearestPoint(p2(9, 8), 0.5, {}, q));  // bc is too narrow
    EXPECT_EQ(q.edge, ab);
    // A wall along y = 1 for x < 5 hides edge ab's left half from above.
    auto visible = [](const Eigen::Vector3d& from, const Eigen::Vector3d& to)
    { return !(from.y() > 1 && to.y() < 1 && to.x() < 5); };
    ASSERT_TRUE(s.nearestPoint(p2(2, 2), 0.0, visible, q));
    EXPECT_EQ(q.edge, ab);
    EXPECT_GE(q.position.x(), 5.0 - 1e-12);
    std::size_t v = 0;
    ASSERT_TRUE(s.nearestVertex(p2(10, 9), 0.5, {}, v));
    EXPECT_EQ(v, b);
    EXPECT_FALSE(s.nearestVertex(p2(10, 9), 5.0, {}, v));
}

TEST(SkeletonGraph, SimplifiedMergesChainsAndSplitsCycles)
{
    Skeleton s;
    // A path through three degree-2 vertices, with a loop of five degree-2 vertices elsewhere.
    std::vector<std::size_t> path;
    for (int i = 0; i < 5; ++i)
        path.push_back(s.addVertex(p2(i, 0), 0.5));
    for (int i = 0; i + 1 < 5; ++i)
        straight(s, path[i], path[i + 1], 0.5, 2);
    std::vector<std::size_t> ring;
    for (int i = 0; i < 5; ++i)
        ring.push_back(s.addVertex(p2(20 + std::cos(i * 1.2566), 20 + std::sin(i * 1.2566)), 0.3));
    for (int i = 0; i < 5; ++i)
        straight(s, ring[i], ring[(i + 1) % 5], 0.3);
    const double before = s.totalLength();
    const Skeleton t = s.simplified();
    EXPECT_NEAR(t.totalLength(), before, 1e-9);
    EXPECT_EQ(t.numComponents(), 2u);
    EXPECT_EQ(t.cycleRank(), 1);
    EXPECT_EQ(t.numVertices(), 2u + 3u);
    EXPECT_EQ(t.numEdges(), 1u + 3u);
    for (const SkeletonEdge& e : t.edges())
        EXPECT_NE(e.source, e.target);
    // The path is one edge from (0,0) to (4,0) with every original point kept once.
    const SkeletonPoint p = t.nearestPoint(p2(2, 0.1));
    EXPECT_EQ(t.edge(p.edge).points.size(), 9u);
    EXPECT_NEAR(t.edge(p.edge).length(), 4.0, 1e-12);
    // Idempotent up to the extra split points it reuses.
    const Skeleton u = t.simplified();
    EXPECT_EQ(u.numVertices(), t.numVertices());
    EXPECT_EQ(u.numEdges(), t.numEdges());
}

TEST(SkeletonGraph, LoopAtAJunctionBecomesThreeEdges)
{
    Skeleton s;
    const std::size_t j = s.addVertex(p2(0, 0), 1), tip = s.addVertex(p2(-5, 0), 1);
    const std::size_t a = s.addVertex(p2(5, 5), 1), b = s.addVertex(p2(5, -5), 1);
    straight(s, tip, j, 1);
    straight(s, j, a, 1);
    straight(s, a, b, 1);
    straight(s, b, j, 1);
    const Skeleton t = s.simplified();
    EXPECT_EQ(t.cycleRank(), 1);
    EXPECT_EQ(t.numEdges(), 4u);
    for (const SkeletonEdge& e : t.edges())
        EXPECT_NE(e.source, e.target);
}

TEST(SkeletonGraph, WithoutSpursRemovesBranchesIntoCorners)
{
    Skeleton s;
    // A rectangle's medial axis: centre segment with two corner spurs at each end.
    const std::size_t l = s.addVertex(p2(1, 1), 1), r = s.addVertex(p2(5, 1), 1);
    straight(s, l, r, 1, 2);
    for (auto [v, x, y] : {std::tuple{l, 0.0, 0.0}, {l, 0.0, 2.0}, {r, 6.0, 0.0}, {r, 6.0, 2.0}})
    {
        const std::size_t c = s.addVertex(p2(x, y), 0.0);
        s.addEdge(v, c, {s.vertex(v).position, p2(x, y)}, {1.0, 0.0});
    }
    const Skeleton t = s.withoutSpurs(1e-3);
    ASSERT_EQ(t.numEdges(), 1u);
    EXPECT_NEAR(t.edge(0).length(), 4.0, 1e-12);
    EXPECT_DOUBLE_EQ(t.minWidth(), 2.0);
}

TEST(SkeletonGraph, PrunedCutsNarrowStretches)
{
    Skeleton s;
    const std::size_t a = s.addVertex(p2(0, 0), 1), b = s.addVertex(p2(4, 0), 1);
    s.addEdge(a, b, {p2(0, 0), p2(1, 0), p2(2, 0), p2(3, 0), p2(4, 0)}, {1.0, 1.0, 0.1, 1.0, 1.0});
    const Skeleton t = s.pruned(1.0);  // clearance >= 0.5 needed
    EXPECT_EQ(t.numComponents(), 2u);
    EXPECT_EQ(t.numEdges(), 2u);
    EXPECT_GE(t.minWidth(), 1.0 - 1e-12);
    // The cuts sit where the interpolated clearance is 0.5: 5/9 m from point 1 on either side.
    EXPECT_NEAR(t.totalLength(), 2 * (1.0 + 5.0 / 9.0), 1e-12);
    EXPECT_EQ(s.pruned(0.1).numEdges(), 1u);
    EXPECT_EQ(s.pruned(3.0).numVertices(), 0u);
}

TEST(SkeletonGraph, SplitAndSubdivide)
{
    Skeleton s;
    const std::size_t a = s.addVertex(p2(0, 0), 1), b = s.addVertex(p2(10, 0), 2);
    const std::size_t e = s.addEdge(a, b, {p2(0, 0), p2(10, 0)}, {1.0, 2.0});
    const std::size_t v = s.splitEdge(e, 4.0);
    EXPECT_TRUE(s.vertex(v).position.isApprox(p2(4, 0)));
    EXPECT_DOUBLE_EQ(s.vertex(v).clearance, 1.4);
    EXPECT_EQ(s.numEdges(), 2u);
    EXPECT_EQ(s.edge(e).target, v);
    EXPECT_DOUBLE_EQ(s.edge(e).length(), 4.0);
    EXPECT_DOUBLE_EQ(s.edge(1).length(), 6.0);
    EXPECT_EQ(s.degree(v), 2u);
    EXPECT_EQ(s.incidentEdges(b).size(), 1u);
    EXPECT_EQ(s.incidentEdges(b)[0], 1u);
    EXPECT_THROW(s.splitEdge(e, 0.0), std::invalid_argument);

    const Skeleton t = s.subdivided(1.5);
    EXPECT_NEAR(t.totalLength(), 10.0, 1e-12);
    EXPECT_EQ(t.numEdges(), 3u + 4u);
    for (const SkeletonEdge& edge : t.edges())
        EXPECT_LE(edge.length(), 1.5 + 1e-12);
    EXPECT_EQ(t.cycleRank(), 0);
}

TEST(SkeletonGraph, CanonicalOrderIgnoresConstructionOrder)
{
    auto build = [](bool flipped)
    {
        Skeleton s;
        std::vector<Eigen::Vector3d> pos{p2(0, 0), p2(3, 1), p2(1, 4), p2(5, 5)};
        if (flipped)
            std::reverse(pos.begin(), pos.end());
        for (const auto& p : pos)
            s.addVertex(p, p.x() / 10);
        for (auto [i, j] : {std::pair{0, 1}, {1, 2}, {2, 3}, {3, 0}, {1, 3}})
        {
            const std::size_t u = flipped ? 3 - i : i, w = flipped ? 3 - j : j;
            s.addEdge(w, u, {s.vertex(w).position, s.vertex(u).position},
                      {s.vertex(w).clearance, s.vertex(u).clearance});
        }
        return s.canonical();
    };
    EXPECT_TRUE(build(false) == build(true));
}
