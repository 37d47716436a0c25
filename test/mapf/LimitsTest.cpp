// Limits are honoured inside both search levels, and results say which one stopped the search.
#include <gtest/gtest.h>

#include "TestProblems.h"
#include "ompl_cdr/mapf/CbsSolver.h"
#include "ompl_cdr/mapf/PbsSolver.h"

using namespace ompl_cdr::mapf;
using ompl_cdr::mapf::test::makeProblem;
using ompl_cdr::mapf::test::pathGraph;

namespace
{
/// One agent that must walk a long corridor: a single low-level search of ~20000 expansions.
Problem longWalk()
{
    return makeProblem(pathGraph(20000), {{0, 19999, 1.0}});
}
}  // namespace

TEST(Limits, TerminationCallbackStopsTheLowLevelMidSearch)
{
    for (bool useCbs : {true, false})
    {
        std::unique_ptr<Solver> solver =
            useCbs ? std::unique_ptr<Solver>(new CbsSolver) : std::unique_ptr<Solver>(new PbsSolver);
        int calls = 0;
        Limits limits;
        limits.terminate = [&calls] { return ++calls > 5; };
        const Result r = solver->solve(longWalk(), limits);
        EXPECT_EQ(r.status, Status::GaveUp);
        EXPECT_EQ(r.reason, StopReason::Terminated);
        EXPECT_LT(r.lowLevelExpanded, 19999u);  // stopped inside the single search
        EXPECT_TRUE(r.paths.empty());
    }
}

TEST(Limits, LowLevelExpansionLimit)
{
    Limits limits;
    limits.maxLowLevelExpansions = 1000;
    const Result r = PbsSolver().solve(longWalk(), limits);
    EXPECT_EQ(r.status, Status::GaveUp);
    EXPECT_EQ(r.reason, StopReason::LowLevelLimit);
    EXPECT_EQ(r.lowLevelExpanded, 1000u);
    limits.maxLowLevelExpansions = 30000;
    EXPECT_EQ(PbsSolver().solve(longWalk(), limits).status, Status::Solved);
}

TEST(Limits, TimeLimitIsReported)
{
    Limits limits;
    limits.timeSeconds = 1e-9;
    const Result r = CbsSolver().solve(longWalk(), limits);
    EXPECT_EQ(r.status, Status::GaveUp);
    EXPECT_EQ(r.reason, StopReason::TimeLimit);
}

TEST(Limits, CallbackIsConsultedByTheHighLevel)
{
    // A swap with a spur needs several CBS nodes; stopping at once must still leave a clear status.
    auto g = pathGraph(5);
    g->addVertex(1.0);
    g->addEdge(2, 5);
    const Problem p = makeProblem(g, {{0, 4, 1.0}, {4, 0, 1.0}});
    Limits limits;
    bool stop = false;
    limits.terminate = [&stop] { return stop; };
    CbsSolver cbs;
    EXPECT_EQ(cbs.solve(p, limits).status, Status::Solved);
    stop = true;
    const Result r = cbs.solve(p, limits);
    EXPECT_EQ(r.status, Status::GaveUp);
    EXPECT_EQ(r.reason, StopReason::Terminated);
}

TEST(Limits, MalformedProblemsThrow)
{
    Problem p = makeProblem(pathGraph(3), {{0, 7, 1.0}});
    EXPECT_THROW(CbsSolver().solve(p), std::invalid_argument);
    EXPECT_THROW(PbsSolver().solve(p), std::invalid_argument);
    p.agents[0].goal = 2;
    p.constraints.vertices.push_back({3, 1, 0});  // unknown agent
    EXPECT_NE(p.validationError(), "");
    EXPECT_THROW(CbsSolver().solve(p), std::invalid_argument);
}

TEST(Fallback, CbsAnswersWhenPbsRunsOutOfOrders)
{
    // The spur swap: PBS exhausts both orders, CBS solves it.
    auto g = pathGraph(5);
    g->addVertex(1.0);
    g->addEdge(2, 5);
    const Problem p = makeProblem(g, {{0, 4, 1.0}, {4, 0, 1.0}});
    auto solver = makeSolver("pbs+cbs");
    ASSERT_TRUE(solver);
    EXPECT_EQ(solver->name(), "pbs+cbs");
    const Result r = solver->solve(p);
    ASSERT_EQ(r.status, Status::Solved);
    EXPECT_TRUE(r.optimal);
    EXPECT_EQ(r.sumOfCosts, 11u);
    EXPECT_NE(r.message.find("pbs gave up"), std::string::npos);
    // Where PBS succeeds CBS never runs.
    const Problem easy = makeProblem(pathGraph(3), {{0, 2, 1.0}});
    const Result e = solver->solve(easy);
    EXPECT_EQ(e.status, Status::Solved);
    EXPECT_EQ(e.message, "pbs");
    // A proof from PBS (here: its prover) is final too.
    const Problem swap = makeProblem(pathGraph(5), {{0, 4, 1.0}, {4, 0, 1.0}});
    EXPECT_EQ(solver->solve(swap).status, Status::NoSolution);
}
