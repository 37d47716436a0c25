// Caller constraints and the start/goal exemption: solvers obey them, the checker verifies them.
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
CheckReport check(const Problem& p, const Result& r)
{
    EXPECT_EQ(r.status, Status::Solved) << r.message;
    return SolutionChecker::check(p, r.paths);
}

std::vector<VertexId> configuration(const std::vector<Path>& paths, Time t)
{
    return configurationAt(paths, t);
}

/// A 3x3 grid of unit capacities.
std::shared_ptr<Graph> grid3()
{
    auto g = std::make_shared<Graph>();
    for (int i = 0; i < 9; ++i)
        g->addVertex(1.0);
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 3; ++x)
        {
            const auto v = static_cast<VertexId>(3 * y + x);
            if (x < 2)
                g->addEdge(v, v + 1);
            if (y < 2)
                g->addEdge(v, v + 3);
        }
    return g;
}
}  // namespace

TEST(CallerConstraints, VertexConstraintMakesTheAgentWait)
{
    Problem p = makeProblem(pathGraph(3), {{0, 2, 1.0}});
    p.constraints.vertices.push_back({0, 1, 1});
    for (Solver* s : std::initializer_list<Solver*>{new CbsSolver, new PbsSolver})
    {
        std::unique_ptr<Solver> solver(s);
        const Result r = solver->solve(p);
        const CheckReport report = check(p, r);
        EXPECT_TRUE(report.valid);
        EXPECT_EQ(r.sumOfCosts, 3u);
        EXPECT_NE(r.paths[0].at(1), 1u);
    }
}

TEST(CallerConstraints, ForbiddenEdgeAtAllTimesForcesADetourOrFails)
{
    auto g = pathGraph(4);
    g->addEdge(0, 3);  // a cycle 0-1-2-3-0
    Problem p = makeProblem(g, {{0, 1, 1.0}});
    p.constraints.edges.push_back({0, 0, kAnyTime});  // edge 0 joins 0 and 1
    const Result r = CbsSolver().solve(p);
    EXPECT_TRUE(check(p, r).valid);
    EXPECT_EQ(r.sumOfCosts, 3u);
    Problem q = makeProblem(pathGraph(2), {{0, 1, 1.0}});
    q.constraints.edges.push_back({0, 0, kAnyTime});
    EXPECT_EQ(CbsSolver().solve(q).status, Status::NoSolution);
    EXPECT_EQ(PbsSolver().solve(q).status, Status::NoSolution);
}

TEST(CallerConstraints, RepeatedlyForbiddenJointMovesAreNeverTaken)
{
    // What CDR-RRT does: forbid the first composite step of each solution and ask again.
    const std::vector<Agent> agents = {{0, 8, 1.0}, {8, 0, 1.0}, {2, 6, 1.0}};
    for (bool useCbs : {true, false})
    {
        Problem p = makeProblem(grid3(), agents);
        std::uint64_t previous = 0;
        for (int round = 0; round < 6; ++round)
        {
            std::unique_ptr<Solver> solver =
                useCbs ? std::unique_ptr<Solver>(new CbsSolver) : std::make_unique<PbsSolver>();
            const Result r = solver->solve(p);
            if (!useCbs && r.status != Status::Solved)
                break;  // PBS may fail once the easy orders are gone
            const CheckReport report = check(p, r);
            ASSERT_TRUE(report.valid) << report.errors.front();
            if (useCbs)
            {
                EXPECT_GE(r.sumOfCosts, previous);
                EXPECT_EQ(BruteForce::optimum(p), r.sumOfCosts);
            }
            previous = r.sumOfCosts;
            p.constraints.jointMoves.push_back(
                ForbiddenJointMove::allAgents(configuration(r.paths, 0), configuration(r.paths, 1)));
        }
    }
}

TEST(CallerConstraints, ForbiddenJointPositionIsAvoided)
{
    Problem p = makeProblem(grid3(), {{0, 2, 1.0}, {6, 8, 1.0}});
    const Result first = CbsSolver().solve(p);
    ASSERT_TRUE(check(p, first).valid);
    // Forbid where the team is at t = 1, at every time.
    p.constraints.jointPositions.push_back(ForbiddenJointPosition::allAgents(configuration(first.paths, 1)));
    for (Solver* s : std::initializer_list<Solver*>{new CbsSolver, new PbsSolver})
    {
        std::unique_ptr<Solver> solver(s);
        const Result r = solver->solve(p);
        EXPECT_TRUE(check(p, r).valid);
        for (Time t = 0; t <= static_cast<Time>(r.makespan); ++t)
            EXPECT_NE(configuration(r.paths, t), configuration(first.paths, 1));
    }
}

TEST(CallerConstraints, ForbiddingTheStartOrGoalConfigurationIsProvedUnsolvable)
{
    Problem p = makeProblem(grid3(), {{0, 2, 1.0}, {6, 8, 1.0}});
    p.constraints.jointPositions.push_back(ForbiddenJointPosition::allAgents({0, 6}));
    EXPECT_EQ(CbsSolver().solve(p).status, Status::NoSolution);
    Problem q = makeProblem(grid3(), {{0, 2, 1.0}, {6, 8, 1.0}});
    q.constraints.jointPositions.push_back(ForbiddenJointPosition::allAgents({2, 8}));
    EXPECT_EQ(CbsSolver().solve(q).status, Status::NoSolution);
    EXPECT_EQ(PbsSolver().solve(q).status, Status::NoSolution);
    // Only at t = 3 it is fine: arrive later or earlier.
    q.constraints.jointPositions.back().time = 3;
    const Result r = CbsSolver().solve(q);
    EXPECT_TRUE(check(q, r).valid);
}

TEST(CallerConstraints, ForbiddenWaitAtOwnGoalOnlyCountsBeforeTheMakespan)
{
    // Agent 0 sits on its goal; it may not wait there while agent 1 still moves, so it must step out
    // and back while agent 1 crosses the grid.
    Problem p = makeProblem(grid3(), {{4, 4, 1.0}, {0, 8, 1.0}});
    ForbiddenJointMove wait;
    wait.moves.push_back({0, 4, 4, kAnyEdge});
    p.constraints.jointMoves.push_back(wait);
    for (Objective objective : {Objective::SumOfCosts, Objective::Makespan})
    {
        p.objective = objective;
        const Result r = CbsSolver().solve(p);
        EXPECT_TRUE(check(p, r).valid);
        EXPECT_EQ(BruteForce::optimum(p), objective == Objective::SumOfCosts ? r.sumOfCosts : r.makespan);
        // PBS bans that wait for all time (conservative): it may give up, but must not claim a proof.
        const Result q = PbsSolver().solve(p);
        EXPECT_NE(q.status, Status::NoSolution);
        if (q.status == Status::Solved)
        {
            EXPECT_TRUE(SolutionChecker::check(p, q.paths).valid);
        }
    }
}

TEST(Exemption, AgentsShareABayBeyondItsCapacity)
{
    // Three unit agents start in bay 0 and end in bay 4, each of capacity 1, linked by a corridor.
    const std::vector<Agent> agents = {{0, 4, 1.0}, {0, 4, 1.0}, {0, 4, 1.0}};
    Problem p = makeProblem(pathGraph(5), agents);
    const Result standard = CbsSolver().solve(p);
    EXPECT_EQ(standard.status, Status::NoSolution);
    p.exemptStartAndGoalOccupancy = true;
    for (Solver* s : std::initializer_list<Solver*>{new CbsSolver, new PbsSolver})
    {
        std::unique_ptr<Solver> solver(s);
        const Result r = solver->solve(p);
        const CheckReport report = check(p, r);
        EXPECT_TRUE(report.valid) << report.errors.front();
        EXPECT_EQ(r.sumOfCosts, 4u + 5u + 6u);  // they leave one after the other
        Problem strict = p;
        strict.exemptStartAndGoalOccupancy = false;
        EXPECT_FALSE(SolutionChecker::check(strict, r.paths).valid);
    }
}

TEST(Exemption, ReturningToTheStartOrPassingTheGoalEarlyConsumes)
{
    // Path 0 - 1 - 2 with a spur 3 at vertex 1; agent 1 starts and ends on vertex 1.
    auto g = pathGraph(3);
    g->addVertex(1.0);
    g->addEdge(1, 3);  // edge 2
    Problem p = makeProblem(g, {{0, 2, 1.0}, {1, 1, 1.0}});
    p.exemptStartAndGoalOccupancy = true;
    // Agent 1 never moves: exempt throughout, so agent 0 may pass through vertex 1.
    EXPECT_TRUE(SolutionChecker::check(p, {Path{{0, 1, 2}, {0, 1}}, Path{{1}, {}}}).valid);
    // Still unmoved at t = 1 (exempt), then it leaves and comes back for good at t = 3.
    EXPECT_TRUE(
        SolutionChecker::check(p, {Path{{0, 1, 2}, {0, 1}}, Path{{1, 1, 3, 1}, {kNoEdge, 2, 2}}}).valid);
    // Back on vertex 1 at t = 2 but leaving again: neither unmoved nor arrived for good, so it consumes.
    const Path away{{1, 3, 1, 3, 1}, {2, 2, 2, 2}};
    EXPECT_FALSE(SolutionChecker::check(p, {Path{{0, 0, 1, 2}, {kNoEdge, 0, 1}}, away}).valid);
    // Arriving on vertex 1 exactly when agent 1 arrives for good is fine.
    EXPECT_TRUE(
        SolutionChecker::check(p, {Path{{0, 0, 0, 0, 1, 2}, {kNoEdge, kNoEdge, kNoEdge, 0, 1}}, away}).valid);
    const Result r = CbsSolver().solve(p);
    EXPECT_TRUE(check(p, r).valid);
    EXPECT_EQ(r.sumOfCosts, 2u);
    const Result q = PbsSolver().solve(p);
    EXPECT_TRUE(check(p, q).valid);
}
