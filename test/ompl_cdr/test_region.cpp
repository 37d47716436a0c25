// Region (a ball sliding along a polyline) and DynamicRegions (DR-RRT's region bookkeeping on a query
// skeleton): intermediates at equal arc lengths, containment with penetration, uniform sampling in the
// ball, advancement past a new node, deletion at the edge's end and after tau failures, new regions at
// vertices within eta, selection in proportion to the success rate.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "ompl_cdr/planners/DynamicRegions.h"
#include "ompl_cdr/planners/Region.h"

using namespace ompl_cdr;
using Eigen::Vector3d;

namespace
{
/// An L-shaped polyline: 3 m along x, then 1 m along y (4 m of arc length).
std::vector<Vector3d> lShape()
{
    return {Vector3d(0, 0, 0), Vector3d(3, 0, 0), Vector3d(3, 1, 0)};
}

/// A straight skeleton edge with constant clearance.
void addStraightEdge(skeleton::Skeleton& s, std::size_t a, std::size_t b, double clearance = 0.5)
{
    const Vector3d& pa = s.vertex(a).position;
    const Vector3d& pb = s.vertex(b).position;
    s.addEdge(a, b, {pa, 0.5 * (pa + pb), pb}, {clearance, clearance, clearance});
}

/// start(0,0) -- junction(4,0) -- goal(4,4), plus a dead end junction -- (8,0) that the query drops.
std::shared_ptr<const skeleton::QuerySkeleton> corridorQuery()
{
    skeleton::Skeleton s(2);
    s.addVertex(Vector3d(0, 0, 0), 0.5);
    s.addVertex(Vector3d(4, 0, 0), 0.5);
    s.addVertex(Vector3d(4, 4, 0), 0.5);
    s.addVertex(Vector3d(8, 0, 0), 0.5);
    addStraightEdge(s, 0, 1);
    addStraightEdge(s, 1, 2);
    addStraightEdge(s, 1, 3);
    return std::make_shared<const skeleton::QuerySkeleton>(s, std::size_t(0), std::size_t(2), 0.3);
}

/// A ring: two ways from start (0,0) to goal (4,0), over (2,2) and over (2,-2).
std::shared_ptr<const skeleton::QuerySkeleton> ringQuery()
{
    skeleton::Skeleton s(2);
    s.addVertex(Vector3d(0, 0, 0), 0.5);
    s.addVertex(Vector3d(2, 2, 0), 0.5);
    s.addVertex(Vector3d(4, 0, 0), 0.5);
    s.addVertex(Vector3d(2, -2, 0), 0.5);
    addStraightEdge(s, 0, 1);
    addStraightEdge(s, 1, 2);
    addStraightEdge(s, 0, 3);
    addStraightEdge(s, 3, 2);
    return std::make_shared<const skeleton::QuerySkeleton>(s, std::size_t(0), std::size_t(2), 0.3);
}

DynamicRegions::Options regionOptions()
{
    DynamicRegions::Options o;
    o.robotRadius = 0.15;
    o.regionRadius = 0.3;  // reach (radius - robot radius) 0.15
    o.vertexRadius = 0.3;
    o.spacing = 0.1;
    o.maxFailures = 3;
    return o;
}
}  // namespace

TEST(Region, IntermediatesAtEqualArcLength)
{
    const Region r(lShape(), 8, 0.3);
    ASSERT_EQ(r.steps(), 8u);
    EXPECT_EQ(r.index(), 0u);
    EXPECT_TRUE(r.intermediate(0).isApprox(Vector3d(0, 0, 0)));
    EXPECT_TRUE(r.intermediate(8).isApprox(Vector3d(3, 1, 0)));
    // 0.5 m of arc per step: the 6th stop is exactly at the corner, the 7th half-way up the last leg
    EXPECT_TRUE(r.intermediate(6).isApprox(Vector3d(3, 0, 0)));
    EXPECT_TRUE(r.intermediate(7).isApprox(Vector3d(3, 0.5, 0)));
    EXPECT_TRUE(r.intermediate(1).isApprox(Vector3d(0.5, 0, 0)));
    EXPECT_DOUBLE_EQ(r.radius(), 0.3);
}

TEST(Region, PointRegionAndStepCount)
{
    const Region point(lShape(), 0, 0.3);
    EXPECT_EQ(point.steps(), 0u);
    EXPECT_TRUE(point.atEnd());
    EXPECT_TRUE(point.center().isApprox(Vector3d(3, 1, 0)));

    EXPECT_EQ(Region::stepsFor(4.0, 0.5), 8u);
    EXPECT_EQ(Region::stepsFor(4.01, 0.5), 9u);
    EXPECT_EQ(Region::stepsFor(0.0, 0.5), 1u);  // at least one step, so the region moves to the end
    EXPECT_THROW(Region::stepsFor(1.0, 0.0), std::invalid_argument);
    EXPECT_THROW(Region({}, 3, 0.3), std::invalid_argument);
}

TEST(Region, AdvanceStopsAtTheEnd)
{
    Region r(lShape(), 3, 0.3);
    EXPECT_FALSE(r.atEnd());
    r.advance();
    r.advance();
    EXPECT_EQ(r.index(), 2u);
    EXPECT_FALSE(r.atEnd());
    r.advance();
    EXPECT_TRUE(r.atEnd());
    r.advance();  // no-op
    EXPECT_EQ(r.index(), 3u);
    EXPECT_TRUE(r.center().isApprox(Vector3d(3, 1, 0)));
}

TEST(Region, ContainsTheWholeRobot)
{
    const Region r({Vector3d(1, 1, 0)}, 0, 0.5);
    // penetration 1: the robot's centre must lie within radius - robot radius of the centre
    EXPECT_TRUE(r.contains(Vector3d(1.299, 1, 0), 0.2));
    EXPECT_TRUE(r.contains(Vector3d(1, 1.29, 0), 0.2));
    EXPECT_FALSE(r.contains(Vector3d(1.301, 1, 0), 0.2));
    EXPECT_FALSE(r.contains(Vector3d(1, 1, 0), 0.6));  // a robot larger than the ball never fits
    EXPECT_TRUE(r.contains(Vector3d(1.5, 1, 0), 0.0));
}

TEST(Region, SamplesAreUniformInTheBall)
{
    const Region r({Vector3d(2, -1, 0.5)}, 0, 0.4);
    ompl::RNG rng;
    rng.setLocalSeed(42);
    for (int dimension : {2, 3})
    {
        const int n = 20000;
        int inner = 0;
        Vector3d mean = Vector3d::Zero();
        for (int i = 0; i < n; ++i)
        {
            const Vector3d p = r.sample(rng, dimension);
            const Vector3d d = p - r.center();
            ASSERT_LE(d.norm(), r.radius() + 1e-12);
            if (dimension == 2)
            {
                ASSERT_EQ(d.z(), 0.0);  // a disc in the xy-plane through the centre
            }
            if (d.norm() <= 0.5 * r.radius())
                ++inner;
            mean += d;
        }
        mean /= n;
        EXPECT_LT(mean.norm(), 0.01) << dimension;
        // the inner half-radius ball holds 1/4 of a disc's area, 1/8 of a ball's volume
        const double expected = dimension == 2 ? 0.25 : 0.125;
        EXPECT_NEAR(static_cast<double>(inner) / n, expected, 0.015) << dimension;
    }
}

TEST(Region, SuccessRateHasAUniformPrior)
{
    Region r(lShape(), 1, 0.3);
    EXPECT_DOUBLE_EQ(r.successRate(), 0.5);
    r.recordSuccess();
    r.recordSuccess();
    r.recordFailure();
    EXPECT_EQ(r.successes(), 2u);
    EXPECT_EQ(r.failures(), 1u);
    EXPECT_DOUBLE_EQ(r.successRate(), 3.0 / 5.0);
    // failuresHere() restarts when the region moves on; the totals do not
    EXPECT_EQ(r.failuresHere(), 1u);
    r.advance();
    EXPECT_EQ(r.failuresHere(), 0u);
    EXPECT_EQ(r.failures(), 1u);
    r.recordFailure();
    r.advance();  // at the end: no move, so the count stays
    r.recordFailure();
    EXPECT_EQ(r.failuresHere(), 2u);
    EXPECT_EQ(r.failures(), 3u);
}

TEST(DynamicRegions, FirstRegionsAtTheStartVertex)
{
    const DynamicRegions corridor(corridorQuery(), std::nullopt, regionOptions());
    EXPECT_TRUE(corridor.explored(corridor.query().startVertex()));
    ASSERT_EQ(corridor.regions().size(), 1u);
    EXPECT_TRUE(corridor.regions()[0].center().isApprox(Vector3d(0, 0, 0)));
    EXPECT_TRUE(
        corridor.regions()[0].intermediate(corridor.regions()[0].steps()).isApprox(Vector3d(4, 0, 0)));
    EXPECT_EQ(corridor.created(), 1u);

    // one region per out-edge of the start vertex
    const DynamicRegions ring(ringQuery(), std::nullopt, regionOptions());
    EXPECT_EQ(ring.regions().size(), 2u);
}

TEST(DynamicRegions, AdvancesUntilTheNodeIsLeftBehind)
{
    DynamicRegions d(corridorQuery(), std::nullopt, regionOptions());
    const double reach = 0.15;
    // a node outside the region does not move it
    d.addNode(Vector3d(0.5, 0, 0));
    EXPECT_EQ(d.regions()[0].index(), 0u);
    // a node inside moves it forward until the node is no longer inside, and no farther
    const Vector3d node(0.1, 0.05, 0);
    d.addNode(node);
    const Region& r = d.regions()[0];
    ASSERT_GT(r.index(), 0u);
    EXPECT_FALSE(r.contains(node, 0.15));
    EXPECT_LE((r.intermediate(r.index() - 1) - node).norm(), reach);
    EXPECT_GT(r.center().x(), node.x());
    // walking along the edge drags the region along, always just ahead of the newest node
    for (double x = 0.2; x < 3.0; x += 0.1)
    {
        d.addNode(Vector3d(x, 0, 0));
        ASSERT_EQ(d.regions().size(), 1u);
        EXPECT_GT(d.regions()[0].center().x(), x + reach - 1e-9);
        EXPECT_LT(d.regions()[0].center().x(), x + reach + 0.1 + 1e-9);
    }
    EXPECT_EQ(d.passed(), 0u);
}

TEST(DynamicRegions, PassedAtTheEdgeEndAndNewRegionsAtTheVertex)
{
    DynamicRegions d(corridorQuery(), std::nullopt, regionOptions());
    const std::size_t junction = 1;  // (4, 0): input vertex indices stay valid in the query skeleton
    ASSERT_TRUE(d.query().skeleton().vertex(junction).position.isApprox(Vector3d(4, 0, 0)));
    for (double x = 0.0; x < 3.65; x += 0.1)
        d.addNode(Vector3d(x, 0, 0));
    EXPECT_FALSE(d.explored(junction));  // 0.4 away: not yet within eta
    ASSERT_EQ(d.regions().size(), 1u);
    d.addNode(Vector3d(3.9, 0, 0));
    // the junction was explored: one new region for its only query out-edge (the dead end is not in it),
    // and the old region, reached at its edge's end, is gone
    EXPECT_TRUE(d.explored(junction));
    EXPECT_EQ(d.passed(), 1u);
    EXPECT_EQ(d.created(), 2u);
    ASSERT_EQ(d.regions().size(), 1u);
    const Region& next = d.regions()[0];
    EXPECT_TRUE(next.intermediate(0).isApprox(Vector3d(4, 0, 0)));
    EXPECT_TRUE(next.intermediate(next.steps()).isApprox(Vector3d(4, 4, 0)));
    // a node of the junction's region 3.9 is inside its first ball, so it has moved on already
    EXPECT_GT(next.index(), 0u);
    // an explored vertex never opens again
    d.addNode(Vector3d(4, 0, 0));
    EXPECT_EQ(d.created(), 2u);
}

TEST(DynamicRegions, NewRegionOnlyWithinEta)
{
    DynamicRegions::Options o = regionOptions();
    o.vertexRadius = 0.5;
    DynamicRegions d(corridorQuery(), std::nullopt, o);
    const std::size_t junction = 1;
    d.addNode(Vector3d(4, 0.51, 0));  // just outside eta
    EXPECT_FALSE(d.explored(junction));
    EXPECT_EQ(d.regions().size(), 1u);
    d.addNode(Vector3d(4, 0.49, 0));  // just inside
    EXPECT_TRUE(d.explored(junction));
    EXPECT_EQ(d.regions().size(), 2u);
    EXPECT_EQ(d.created(), 2u);
    // the dead-end vertex is not part of the query skeleton: never explored
    d.addNode(Vector3d(8, 0, 0));
    EXPECT_FALSE(d.explored(3));
}

TEST(DynamicRegions, DeletedAfterTauFailures)
{
    DynamicRegions d(ringQuery(), std::nullopt, regionOptions());  // tau = 3
    ASSERT_EQ(d.regions().size(), 2u);
    const Vector3d secondEnd = d.regions()[1].intermediate(d.regions()[1].steps());
    for (int i = 0; i < 10; ++i)
        EXPECT_FALSE(d.recordExtension(0, true));  // successes never delete
    for (int i = 0; i < 3; ++i)
        EXPECT_FALSE(d.recordExtension(0, false));
    EXPECT_EQ(d.regions().size(), 2u);
    EXPECT_TRUE(d.recordExtension(0, false));  // the 4th failure exceeds tau
    ASSERT_EQ(d.regions().size(), 1u);
    EXPECT_EQ(d.failed(), 1u);
    EXPECT_TRUE(d.regions()[0].intermediate(d.regions()[0].steps()).isApprox(secondEnd));
}

TEST(DynamicRegions, FailuresSinceAdvanceOrInTotal)
{
    // tau = 3 counted since the last advance: failures spread over a moving region never delete it
    DynamicRegions moving(corridorQuery(), std::nullopt, regionOptions());
    double x = 0.0;
    for (int round = 0; round < 5; ++round)
    {
        for (int i = 0; i < 3; ++i)
            EXPECT_FALSE(moving.recordExtension(0, false));
        moving.addNode(Vector3d(x, 0, 0));  // advances the region
        x += 0.2;
    }
    EXPECT_EQ(moving.regions().size(), 1u);
    EXPECT_EQ(moving.regions()[0].failures(), 15u);

    // the paper's count: the 4th failure in total deletes it, however far it got
    DynamicRegions::Options o = regionOptions();
    o.failuresSinceAdvance = false;
    DynamicRegions total(corridorQuery(), std::nullopt, o);
    for (int i = 0; i < 3; ++i)
        EXPECT_FALSE(total.recordExtension(0, false));
    total.addNode(Vector3d(0, 0, 0));
    ASSERT_GT(total.regions()[0].index(), 0u);
    EXPECT_TRUE(total.recordExtension(0, false));
    EXPECT_TRUE(total.empty());
    EXPECT_EQ(total.failed(), 1u);
}

TEST(DynamicRegions, SelectionFollowsTheSuccessRate)
{
    DynamicRegions::Options o = regionOptions();
    o.maxFailures = 1000;
    DynamicRegions d(ringQuery(), std::nullopt, o);
    for (int i = 0; i < 7; ++i)
        d.recordExtension(0, true);  // rate 8/9
    for (int i = 0; i < 7; ++i)
        d.recordExtension(1, false);  // rate 1/9
    ompl::RNG rng;
    rng.setLocalSeed(7);
    int first = 0;
    const int n = 20000;
    for (int i = 0; i < n; ++i)
        first += d.select(rng) == 0 ? 1 : 0;
    EXPECT_NEAR(static_cast<double>(first) / n, 8.0 / 9.0, 0.01);
}

TEST(DynamicRegions, GoalVertexOpensARegionToTheGoal)
{
    const Vector3d goal(5, 4, 0);  // 1 m beside the goal vertex (4, 4)
    DynamicRegions d(corridorQuery(), goal, regionOptions());
    d.addNode(Vector3d(4, 0, 0));    // explores the junction
    d.addNode(Vector3d(4, 3.8, 0));  // explores the goal vertex
    EXPECT_TRUE(d.explored(d.query().goalVertex()));
    bool towardsGoal = false;
    for (const Region& r : d.regions())
        towardsGoal = towardsGoal || r.intermediate(r.steps()).isApprox(goal);
    EXPECT_TRUE(towardsGoal);

    EXPECT_THROW(DynamicRegions(nullptr, std::nullopt, regionOptions()), std::invalid_argument);
}
