// Hand-checked instances: swaps with and without a spur, rotation, and capacity semantics.
#include <gtest/gtest.h>

#include "BruteForce.h"
#include "TestProblems.h"
#include "ompl_cdr/mapf/CbsSolver.h"
#include "ompl_cdr/mapf/PbsSolver.h"

using namespace ompl_cdr::mapf;
using ompl_cdr::mapf::test::BruteForce;
using ompl_cdr::mapf::test::makeProblem;
using ompl_cdr::mapf::test::pathGraph;

namespace
{
/// A - B - C - D - E with a one-vertex spur F at C (vertices 0..4, spur 5).
std::shared_ptr<Graph> spurGraph()
{
    auto g = pathGraph(5);
    g->addVertex(1.0);
    g->addEdge(2, 5);
    return g;
}

void expectValid(const Problem& p, const Result& r)
{
    ASSERT_EQ(r.status, Status::Solved) << r.message;
    const CheckReport report = SolutionChecker::check(p, r.paths);
    EXPECT_TRUE(report.valid) << (report.errors.empty() ? "" : report.errors.front());
    EXPECT_EQ(report.sumOfCosts, r.sumOfCosts);
    EXPECT_EQ(report.makespan, r.makespan);
}
}  // namespace

TEST(HandOracle, SpurLetsTwoAgentsSwap)
{
    // Both need 4 moves; one ducks into the spur (2 extra moves) while the other waits one step at D or
    // B for it to get out of the way: soc 4 + 6 + 1 = 11; the dodger's 6 moves fix the makespan.
    for (Objective objective : {Objective::SumOfCosts, Objective::Makespan})
    {
        const Problem p = makeProblem(spurGraph(), {{0, 4, 1.0}, {4, 0, 1.0}}, objective);
        CbsSolver cbs;
        const Result r = cbs.solve(p);
        expectValid(p, r);
        EXPECT_TRUE(r.optimal);
        if (objective == Objective::SumOfCosts)
            EXPECT_EQ(r.sumOfCosts, 11u);
        else
            EXPECT_EQ(r.makespan, 6u);
        EXPECT_EQ(BruteForce::optimum(p), objective == Objective::SumOfCosts ? 11u : 6u);
        // PBS is incomplete: whichever agent gets priority takes the straight path, and the other then
        // has no way to reach the spur in time.
        PbsSolver pbs;
        const Result q = pbs.solve(p);
        EXPECT_EQ(q.status, Status::GaveUp);
        EXPECT_EQ(q.reason, StopReason::SearchExhausted);
    }
}

TEST(HandOracle, BarePathSwapIsReportedUnsolvable)
{
    const Problem p = makeProblem(pathGraph(5), {{0, 4, 1.0}, {4, 0, 1.0}});
    EXPECT_FALSE(BruteForce::optimum(p).has_value());
    Limits limits;
    limits.timeSeconds = 30.0;  // a safety net only: the prover answers at once
    CbsSolver cbs;
    const Result c = cbs.solve(p, limits);
    EXPECT_EQ(c.status, Status::NoSolution) << c.message;
    EXPECT_LT(c.highLevelExpanded, 10u);
    PbsSolver pbs;
    EXPECT_EQ(pbs.solve(p, limits).status, Status::NoSolution);
}

TEST(HandOracle, BarePathSwapWithoutProverStopsAtItsBound)
{
    // Without the joint-space proof CBS cannot prove anything; it must stop at its node bound, not loop.
    const Problem p = makeProblem(pathGraph(5), {{0, 4, 1.0}, {4, 0, 1.0}});
    CbsOptions options;
    options.proverStates = 0;
    Limits limits;
    limits.maxHighLevelExpansions = 500;
    CbsSolver cbs(options);
    const Result c = cbs.solve(p, limits);
    EXPECT_EQ(c.status, Status::GaveUp);
    EXPECT_EQ(c.reason, StopReason::HighLevelLimit);
    EXPECT_EQ(c.highLevelExpanded, 500u);
    EXPECT_GE(c.lowerBound, 8.0);
    // PBS's depth-first search over orders is finite here: every order fails.
    PbsOptions pbsOptions;
    pbsOptions.proverStates = 0;
    PbsSolver pbs(pbsOptions);
    const Result r = pbs.solve(p, limits);
    EXPECT_EQ(r.status, Status::GaveUp);
    EXPECT_EQ(r.reason, StopReason::SearchExhausted);
}

TEST(HandOracle, RotationAroundACycleIsAllowed)
{
    auto g = pathGraph(4);
    g->addEdge(3, 0);
    const Problem p = makeProblem(g, {{0, 1, 1.0}, {1, 2, 1.0}, {2, 3, 1.0}, {3, 0, 1.0}});
    CbsSolver cbs;
    const Result r = cbs.solve(p);
    expectValid(p, r);
    EXPECT_EQ(r.sumOfCosts, 4u);
    EXPECT_EQ(r.makespan, 1u);
}

TEST(HandOracle, TwoHalfWidthAgentsShareAnEdgeAThirdDoesNot)
{
    // Wide vertices joined by one edge of width 1: agents of size 0.5 move 0 -> 1 together.
    auto g = std::make_shared<Graph>();
    g->addVertex(3.0);
    g->addVertex(3.0);
    g->addEdge(0, 1, 1.0);
    const Problem two = makeProblem(g, {{0, 1, 0.5}, {0, 1, 0.5}});
    CbsSolver cbs;
    const Result r2 = cbs.solve(two);
    expectValid(two, r2);
    EXPECT_EQ(r2.sumOfCosts, 2u);  // side by side in one step
    const Problem three = makeProblem(g, {{0, 1, 0.5}, {0, 1, 0.5}, {0, 1, 0.5}});
    const Result r3 = cbs.solve(three);
    expectValid(three, r3);
    EXPECT_EQ(r3.sumOfCosts, 4u);  // the third waits one step
    EXPECT_EQ(BruteForce::optimum(three), 4u);
    // Opposite directions count the same: two half-width agents may swap along the edge.
    const Problem swap = makeProblem(g, {{0, 1, 0.5}, {1, 0, 0.5}});
    const Result rs = cbs.solve(swap);
    expectValid(swap, rs);
    EXPECT_EQ(rs.sumOfCosts, 2u);
    // Full-width agents cannot swap along it; as the vertices hold both, one waits for the other.
    const Problem wide = makeProblem(g, {{0, 1, 1.0}, {1, 0, 1.0}});
    const Result rw = cbs.solve(wide);
    expectValid(wide, rw);
    EXPECT_EQ(rw.sumOfCosts, 3u);
}

TEST(HandOracle, ExactlyEqualLoadFitsDespiteRounding)
{
    // 0.15 + 0.15 = 0.30000000000000004 must fit a width of 0.3.
    auto g = std::make_shared<Graph>();
    g->addVertex(1.0);
    g->addVertex(0.3);
    g->addVertex(1.0);
    g->addEdge(0, 1, 0.3);
    g->addEdge(1, 2, 0.3);
    const Problem p = makeProblem(g, {{0, 2, 0.15}, {0, 2, 0.15}});
    CbsSolver cbs;
    const Result r = cbs.solve(p);
    expectValid(p, r);
    EXPECT_EQ(r.sumOfCosts, 4u);
}

TEST(HandOracle, VertexCapacityLimitsAJunction)
{
    // Three size-0.5 agents cross a junction of capacity 1 from a wide bay: at most two at a time.
    auto g = std::make_shared<Graph>();
    g->addVertex(2.0);  // 0 bay
    g->addVertex(1.0);  // 1 junction
    g->addVertex(2.0);  // 2 bay
    g->addEdge(0, 1, 2.0);
    g->addEdge(1, 2, 2.0);
    const Problem p = makeProblem(g, {{0, 2, 0.5}, {0, 2, 0.5}, {0, 2, 0.5}});
    CbsSolver cbs;
    const Result r = cbs.solve(p);
    expectValid(p, r);
    EXPECT_EQ(r.sumOfCosts, 7u);  // 2 + 2 + 3
    EXPECT_EQ(BruteForce::optimum(p), 7u);
}

TEST(HandOracle, AgentTooWideForACorridorGoesAround)
{
    // Square 0-1-2-3-0 where edge 0-1 is narrow: a size-1 agent from 0 to 1 must go the long way.
    auto g = std::make_shared<Graph>();
    for (int i = 0; i < 4; ++i)
        g->addVertex(1.0);
    g->addEdge(0, 1, 0.5);
    g->addEdge(1, 2, 1.0);
    g->addEdge(2, 3, 1.0);
    g->addEdge(3, 0, 1.0);
    const Problem p = makeProblem(g, {{0, 1, 1.0}, {0, 1, 0.5}});
    // The small agent cannot share vertex 0 with the big one (0.5 + 1 > 1).
    EXPECT_EQ(CbsSolver().solve(p).status, Status::NoSolution);
    g->addVertex(1.0);  // 4: a second start for the small agent
    g->addEdge(4, 0, 1.0);
    const Problem q = makeProblem(g, {{0, 1, 1.0}, {4, 1, 0.5}});
    // Only one of them can end at vertex 1: make the small one's goal vertex 4... instead check cost.
    const Problem solo = makeProblem(g, {{0, 1, 1.0}});
    const Result r = CbsSolver().solve(solo);
    expectValid(solo, r);
    EXPECT_EQ(r.sumOfCosts, 3u);
    (void)q;
}
