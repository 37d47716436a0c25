// The space-time A* and the MDD on their own.
#include <gtest/gtest.h>

#include "TestProblems.h"
#include "ompl_cdr/mapf/Mdd.h"
#include "ompl_cdr/mapf/SpaceTimeAStar.h"

using namespace ompl_cdr::mapf;
using ompl_cdr::mapf::test::pathGraph;

namespace
{
/// An open 4x4 grid.
std::shared_ptr<Graph> grid4()
{
    auto g = std::make_shared<Graph>();
    for (int i = 0; i < 16; ++i)
        g->addVertex(1.0);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x)
        {
            const auto v = static_cast<VertexId>(4 * y + x);
            if (x < 3)
                g->addEdge(v, v + 1);
            if (y < 3)
                g->addEdge(v, v + 4);
        }
    return g;
}

LowLevelQuery query(VertexId start, VertexId goal, const ConstraintTable* table = nullptr)
{
    LowLevelQuery q;
    q.start = start;
    q.goal = goal;
    q.constraints = table;
    return q;
}
}  // namespace

TEST(LowLevel, ShortestPathAndConstraints)
{
    auto g = grid4();
    DistanceCache cache(g);
    SpaceTimeAStar astar(*g, cache);
    Limits limits;
    SearchBudget budget(limits);
    LowLevelResult r = astar.search(query(0, 15), budget);
    ASSERT_TRUE(r.found());
    EXPECT_EQ(r.path.cost(), 6);
    // Block vertex 15 (the goal) until t = 9: arrive at 10.
    ConstraintTable table;
    table.forbidPresence(15, 9);
    r = astar.search(query(0, 15, &table), budget);
    ASSERT_TRUE(r.found());
    EXPECT_EQ(r.path.cost(), 10);
    EXPECT_TRUE(astar.satisfies(query(0, 15, &table), r.path));
    // Blocked for ever from t = 3: no path, and the search ends (stationary states are merged).
    table.clear();
    table.forbidPresenceFrom(15, 3);
    r = astar.search(query(0, 15, &table), budget);
    EXPECT_EQ(r.outcome, LowLevelResult::Outcome::NoPath);
    // A wall of constraints at t = 1 around the start makes it wait in place.
    table.clear();
    table.forbidPresence(1, 1);
    table.forbidPresence(4, 1);
    r = astar.search(query(0, 15, &table), budget);
    ASSERT_TRUE(r.found());
    EXPECT_EQ(r.path.cost(), 7);
    EXPECT_EQ(r.path.at(1), 0u);
    // A forbidden wait at t = 0 too: no legal first step.
    table.forbidStep(0, 0, kAnyEdge, 0);
    r = astar.search(query(0, 15, &table), budget);
    EXPECT_EQ(r.outcome, LowLevelResult::Outcome::NoPath);
}

TEST(LowLevel, CostLimitPrunesWithoutChangingThePath)
{
    auto g = grid4();
    DistanceCache cache(g);
    SpaceTimeAStar astar(*g, cache);
    Limits limits;
    SearchBudget budget(limits);
    ConstraintTable table;
    table.forbidPresence(15, 9);  // the goal is free from t = 10: cost 10
    LowLevelQuery q = query(0, 15, &table);
    const LowLevelResult free = astar.search(q, budget);
    ASSERT_TRUE(free.found());
    ASSERT_EQ(free.path.cost(), 10);
    q.costLimit = 10;
    const LowLevelResult limited = astar.search(q, budget);
    ASSERT_TRUE(limited.found());
    EXPECT_EQ(limited.path, free.path);
    EXPECT_LE(limited.expanded, free.expanded);
    q.costLimit = 9;
    EXPECT_EQ(astar.search(q, budget).outcome, LowLevelResult::Outcome::NoPath);
}

TEST(LowLevel, AvoidsSoftConflictsForFreeAndHardLoadsAlways)
{
    auto g = grid4();
    DistanceCache cache(g);
    SpaceTimeAStar astar(*g, cache);
    Limits limits;
    SearchBudget budget(limits);
    // Another agent sits on vertex 5 until t = 2, then leaves for vertex 1 and stays there.
    const Path other{{5, 5, 5, 1}, {kNoEdge, kNoEdge, g->findEdge(5, 1)}};
    OccupancyTable occupancy(g->numVertices(), g->numEdges());
    occupancy.addPath(1, other, 1.0, false);
    // From 4 to 9 there are two shortest paths; the one through 8 avoids agent 1 at no cost.
    LowLevelQuery q = query(4, 9);
    q.agent = 0;
    q.occupancy = &occupancy;
    LowLevelResult r = astar.search(q, budget);
    ASSERT_TRUE(r.found());
    EXPECT_EQ(r.path.cost(), 2);
    EXPECT_EQ(r.conflicts, 0u);
    EXPECT_EQ(r.path.at(1), 8u);
    // From 4 to 6 the only shortest path meets it on vertex 5 at t = 1: one soft conflict.
    q.goal = 6;
    r = astar.search(q, budget);
    ASSERT_TRUE(r.found());
    EXPECT_EQ(r.path.cost(), 2);
    EXPECT_EQ(r.conflicts, 1u);
    // Allowed to arrive by t = 4, it waits for vertex 5 to clear instead.
    q.deadline = 4;
    r = astar.search(q, budget);
    ASSERT_TRUE(r.found());
    EXPECT_LE(r.path.cost(), 4);
    EXPECT_EQ(r.conflicts, 0u);
    // As a hard load agent 1 must be avoided; ending on vertex 1, where it parks, is impossible.
    AgentSet hard(2);
    hard.insert(1);
    q.hardAgents = &hard;
    q.deadline = kForever;
    r = astar.search(q, budget);
    ASSERT_TRUE(r.found());
    EXPECT_GE(r.path.cost(), 3);
    EXPECT_TRUE(astar.satisfies(q, r.path));
    q.goal = 1;
    EXPECT_EQ(astar.search(q, budget).outcome, LowLevelResult::Outcome::NoPath);
}

TEST(LowLevel, MddLevelsOfACorridorAreSingletons)
{
    auto g = pathGraph(4);
    DistanceCache cache(g);
    Limits limits;
    SearchBudget budget(limits);
    const Mdd exact(*g, cache, query(0, 3), 3, budget);
    ASSERT_FALSE(exact.empty());
    for (Time t = 0; t <= 3; ++t)
        EXPECT_TRUE(exact.onlyVertex(t, static_cast<VertexId>(t)));
    EXPECT_TRUE(exact.onlyVertex(7, 3));  // parked
    // One step of slack: the agent can wait anywhere, so levels widen.
    const Mdd slack(*g, cache, query(0, 3), 4, budget);
    EXPECT_EQ(slack.level(1), (std::vector<VertexId>{0, 1}));
    EXPECT_TRUE(slack.onlyVertex(0, 0));
    const Mdd tooShort(*g, cache, query(0, 3), 2, budget);
    EXPECT_TRUE(tooShort.empty());
}
