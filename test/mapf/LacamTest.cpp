// LaCAM is complete in this library's model: on tiny random instances it finds a solution exactly when
// the brute-force oracle says one exists (capacities, sizes, caller constraints, the exemption) and
// proves the others unsolvable; its solutions pass the checker; same seed, same result; and a
// SolverChain ending in it solves a corridor where CBS and PBS give up. Prioritized planning with
// restarts is valid under the full model and reproducible.
#include <gtest/gtest.h>

#include <iostream>
#include <random>

#include "BruteForce.h"
#include "TestProblems.h"
#include "ompl_cdr/mapf/CbsSolver.h"
#include "ompl_cdr/mapf/GridMap.h"
#include "ompl_cdr/mapf/LacamSolver.h"
#include "ompl_cdr/mapf/PbsSolver.h"
#include "ompl_cdr/mapf/PrioritizedSolver.h"
#include "ompl_cdr/mapf/SolverChain.h"

using namespace ompl_cdr::mapf;
using ompl_cdr::mapf::test::BruteForce;
using ompl_cdr::mapf::test::describe;

namespace
{
struct Family
{
    bool unit;
    bool constraints;
    bool exempt;
};

/// LaCAM against the oracle on \a instances tiny random instances; returns the solvable count.
int agreeWithBruteForce(unsigned seed, int instances, Family family)
{
    std::mt19937 rng(seed);
    int solvable = 0;
    for (int k = 0; k < instances; ++k)
    {
        const std::size_t vertices = std::uniform_int_distribution<std::size_t>(3, 7)(rng);
        const std::size_t agents = std::uniform_int_distribution<std::size_t>(2, 3)(rng);
        Problem p = test::randomProblem(rng, vertices, std::min(agents, vertices), family.unit,
                                        k % 2 ? Objective::Makespan : Objective::SumOfCosts);
        p.exemptStartAndGoalOccupancy = family.exempt;
        if (family.constraints)
            test::addRandomConstraints(rng, p);
        SCOPED_TRACE("seed " + std::to_string(seed) + " instance " + std::to_string(k) + "\n" + describe(p));
        const auto optimum = BruteForce::optimum(p);
        LacamOptions options;
        options.seed = static_cast<std::uint64_t>(k);
        Limits limits;
        limits.timeSeconds = 20.0;  // a safety net; the joint spaces here are tiny
        const Result r = LacamSolver(options).solve(p, limits);
        if (!optimum)
        {
            EXPECT_EQ(r.status, Status::NoSolution) << r.message;
            continue;
        }
        ++solvable;
        EXPECT_EQ(r.status, Status::Solved) << r.message;
        if (r.status != Status::Solved)
            continue;
        const CheckReport report = SolutionChecker::check(p, r.paths);
        EXPECT_TRUE(report.valid) << report.errors.front();
        EXPECT_EQ(report.sumOfCosts, r.sumOfCosts);
        EXPECT_EQ(report.makespan, r.makespan);
        EXPECT_GE(p.objective == Objective::Makespan ? report.makespan : report.sumOfCosts, *optimum);
        EXPECT_FALSE(r.optimal);
    }
    std::cout << "  " << solvable << " solvable, " << instances - solvable << " proved unsolvable\n";
    // Both answers must be exercised.
    EXPECT_GT(instances - solvable, 0);
    return solvable;
}

/// A 10x10 grid with pillars (connected); agents of sizes 0.5 and 1 on cells of capacity 1 or 2 and
/// corridors of capacity 1 or 1.5, starts and goals drawn at random (shared when capacity allows).
Problem capacityGrid(unsigned seed, int agents)
{
    std::mt19937 rng(seed);
    std::vector<std::string> rows(10, std::string(10, '.'));
    std::uniform_int_distribution<int> percent(0, 99);
    for (std::size_t r = 1; r < 10; r += 3)
        for (std::size_t c = 1; c < 10; c += 3)
            rows[r][c] = '@';
    const GridMap map = GridMap::fromRows(rows);
    const auto unit = map.toGraph();
    auto g = std::make_shared<Graph>();
    for (VertexId v = 0; v < unit->numVertices(); ++v)
        g->addVertex(percent(rng) < 30 ? 2.0 : 1.0);
    for (EdgeId e = 0; e < unit->numEdges(); ++e)
        g->addEdge(unit->edgeSource(e), unit->edgeTarget(e), percent(rng) < 30 ? 1.5 : 1.0);
    Problem p;
    p.graph = g;
    std::vector<VertexId> cells(g->numVertices());
    for (VertexId v = 0; v < cells.size(); ++v)
        cells[v] = v;
    std::shuffle(cells.begin(), cells.end(), rng);
    for (int i = 0; i < agents; ++i)
        p.agents.push_back({cells[i], cells[cells.size() - 1 - i], i % 3 == 0 ? 1.0 : 0.5});
    return p;
}

/// A corridor 0..11 with a one-vertex pocket at 5: four agents must reverse their order, one pair at a
/// time through the pocket.
Problem reversingCorridor()
{
    auto g = test::pathGraph(12);
    const VertexId pocket = g->addVertex();
    g->addEdge(5, pocket);
    return test::makeProblem(g, {{0, 11, 1.0}, {1, 10, 1.0}, {2, 9, 1.0}, {3, 8, 1.0}}, Objective::Makespan);
}

/// A junction room of capacity one robot with four dead-end arms of length 4 (a tree): two robots per
/// arm, each going to the same depth of the opposite arm.
Problem plusJunction()
{
    auto g = std::make_shared<Graph>();
    const VertexId room = g->addVertex();
    std::vector<std::vector<VertexId>> arms(4);
    for (auto& arm : arms)
        for (int d = 0; d < 4; ++d)
        {
            arm.push_back(g->addVertex());
            g->addEdge(d == 0 ? room : arm[d - 1], arm.back());
        }
    std::vector<Agent> agents;
    for (std::size_t a = 0; a < 4; ++a)
        for (int d : {3, 2})
            agents.push_back({arms[a][d], arms[(a + 2) % 4][d], 1.0});
    return test::makeProblem(g, agents, Objective::Makespan);
}
}  // namespace

TEST(Lacam, AgreesWithBruteForceStandardMapf)
{
    EXPECT_GT(agreeWithBruteForce(11, 150, {true, false, false}), 50);
}

TEST(Lacam, AgreesWithBruteForceCapacitiesAndSizes)
{
    EXPECT_GT(agreeWithBruteForce(12, 150, {false, false, false}), 50);
}

TEST(Lacam, AgreesWithBruteForceCallerConstraints)
{
    EXPECT_GT(agreeWithBruteForce(13, 150, {true, true, false}), 50);
    EXPECT_GT(agreeWithBruteForce(14, 150, {false, true, false}), 50);
}

TEST(Lacam, AgreesWithBruteForceExemption)
{
    EXPECT_GT(agreeWithBruteForce(15, 150, {false, false, true}), 50);
    EXPECT_GT(agreeWithBruteForce(16, 150, {false, true, true}), 50);
}

TEST(Lacam, BarePathSwapIsProvedUnsolvable)
{
    const Problem p = test::makeProblem(test::pathGraph(6), {{0, 5, 1.0}, {5, 0, 1.0}});
    const Result r = LacamSolver().solve(p);
    EXPECT_EQ(r.status, Status::NoSolution);
}

TEST(Lacam, CapacityGridsWithConstraintsAreValid)
{
    for (unsigned seed = 1; seed <= 6; ++seed)
        for (bool exempt : {false, true})
        {
            Problem p = capacityGrid(seed, 30);
            p.exemptStartAndGoalOccupancy = exempt;
            // Constraints taken from a first solution, so that they bite.
            const Result free = LacamSolver().solve(p);
            ASSERT_EQ(free.status, Status::Solved) << free.message;
            const std::vector<VertexId> at1 = configurationAt(free.paths, 1);
            p.constraints.jointMoves.push_back(
                ForbiddenJointMove::allAgents(configurationAt(free.paths, 0), at1));
            p.constraints.jointPositions.push_back(
                ForbiddenJointPosition::allAgents(configurationAt(free.paths, 2)));
            p.constraints.vertices.push_back({1, free.paths[1].at(3), 3});
            if (free.paths[2].edgeAt(0) != kNoEdge)
                p.constraints.edges.push_back({2, free.paths[2].edgeAt(0), kAnyTime});
            for (std::uint64_t improve : {0, 50})
            {
                LacamOptions options;
                options.seed = seed;
                options.improveIterations = improve;
                const Result r = LacamSolver(options).solve(p);
                ASSERT_EQ(r.status, Status::Solved) << "seed " << seed << ": " << r.message;
                const CheckReport report = SolutionChecker::check(p, r.paths);
                EXPECT_TRUE(report.valid) << "seed " << seed << ": " << report.errors.front();
                EXPECT_NE(configurationAt(r.paths, 1), at1);
            }
        }
}

TEST(Lacam, SameSeedSameResult)
{
    const Problem p = capacityGrid(7, 40);
    LacamOptions options;
    options.seed = 5;
    LacamSolver reused(options);
    const Result a = reused.solve(p), b = reused.solve(p), c = LacamSolver(options).solve(p);
    ASSERT_EQ(a.status, Status::Solved);
    EXPECT_EQ(a.paths, b.paths);
    EXPECT_EQ(a.paths, c.paths);
    EXPECT_EQ(a.highLevelExpanded, c.highLevelExpanded);
    options.seed = 6;
    const Result d = LacamSolver(options).solve(p);
    ASSERT_EQ(d.status, Status::Solved);
    EXPECT_TRUE(SolutionChecker::check(p, d.paths).valid);
}

TEST(Lacam, HonoursTerminationAndLimits)
{
    const Problem p = reversingCorridor();
    int calls = 0;
    Limits stop;
    stop.terminate = [&] { return ++calls > 3; };
    const Result r = LacamSolver().solve(p, stop);
    EXPECT_EQ(r.status, Status::GaveUp);
    EXPECT_EQ(r.reason, StopReason::Terminated);
    Limits nodes;
    nodes.maxHighLevelExpansions = 10;
    const Result q = LacamSolver().solve(p, nodes);
    EXPECT_EQ(q.status, Status::GaveUp);
    EXPECT_EQ(q.reason, StopReason::HighLevelLimit);
    EXPECT_LE(q.highLevelExpanded, 10U);
}

TEST(SolverChain, SolvesWhereCbsAndPbsGiveUp)
{
    for (const Problem& p : {reversingCorridor(), plusJunction()})
    {
        Limits limits;
        limits.maxHighLevelExpansions = 1000;
        const Result cbs = CbsSolver().solve(p, limits);
        EXPECT_EQ(cbs.status, Status::GaveUp);
        const Result pbs = PbsSolver().solve(p, limits);
        EXPECT_EQ(pbs.status, Status::GaveUp);
        EXPECT_EQ(pbs.reason, StopReason::SearchExhausted);
        const Result pp = PrioritizedSolver().solve(p, limits);
        EXPECT_EQ(pp.status, Status::GaveUp);

        SolverChain chain;
        StageLimits cbsStage;
        cbsStage.maxHighLevelExpansions = 1000;
        chain.add(std::make_unique<CbsSolver>(), cbsStage)
            .add(std::make_unique<PbsSolver>())
            .add(std::make_unique<PrioritizedSolver>())
            .add(std::make_unique<LacamSolver>());
        EXPECT_EQ(chain.name(), "cbs>pbs>pp>lacam");
        // Only against a hang: the chain took 23 s in Release on the loaded 2-core machine and ran out of
        // 60 s under scripts/sanitize.sh (LaCAM stopped by the time limit); ctest stops it at 600 s.
        Limits generous;
        generous.timeSeconds = 500.0;
        const Result r = chain.solve(p, generous);
        ASSERT_EQ(r.status, Status::Solved) << r.message;
        EXPECT_EQ(r.solver, "lacam");
        EXPECT_TRUE(SolutionChecker::check(p, r.paths).valid);
        EXPECT_GE(r.highLevelExpanded, 1000U);  // the stages' counters add up
    }

    // The standard chain answers with its first stage when that one succeeds.
    const Problem easy = test::makeProblem(test::pathGraph(4), {{0, 3, 1.0}});
    const Result e = SolverChain::standard()->solve(easy);
    ASSERT_EQ(e.status, Status::Solved);
    EXPECT_EQ(e.solver, "pp");
}

TEST(SolverChain, StopsOnTheCallersLimits)
{
    const Problem p = reversingCorridor();
    int calls = 0;
    Limits stop;
    stop.terminate = [&] { return ++calls > 5; };
    const auto chain = SolverChain::standard();
    EXPECT_EQ(chain->name(), "pp>pbs>lacam");
    const Result r = chain->solve(p, stop);
    EXPECT_EQ(r.status, Status::GaveUp);
    EXPECT_EQ(r.reason, StopReason::Terminated);
}

TEST(Prioritized, ValidUnderCapacitiesConstraintsAndExemption)
{
    for (unsigned seed = 1; seed <= 6; ++seed)
        for (bool exempt : {false, true})
        {
            Problem p = capacityGrid(seed, 30);
            p.exemptStartAndGoalOccupancy = exempt;
            const Result free = PrioritizedSolver().solve(p);
            ASSERT_EQ(free.status, Status::Solved) << free.message;
            EXPECT_TRUE(SolutionChecker::check(p, free.paths).valid);
            const std::vector<VertexId> at1 = configurationAt(free.paths, 1);
            p.constraints.jointMoves.push_back(
                ForbiddenJointMove::allAgents(configurationAt(free.paths, 0), at1));
            p.constraints.vertices.push_back({1, free.paths[1].at(3), 3});
            PrioritizedOptions options;
            options.seed = seed;
            const Result r = PrioritizedSolver(options).solve(p);
            ASSERT_EQ(r.status, Status::Solved) << r.message;
            const CheckReport report = SolutionChecker::check(p, r.paths);
            EXPECT_TRUE(report.valid) << report.errors.front();
            EXPECT_NE(configurationAt(r.paths, 1), at1);
            EXPECT_EQ(r.paths, PrioritizedSolver(options).solve(p).paths);
        }
}

TEST(Prioritized, GivesUpAfterItsRestarts)
{
    // The pocket corridor defeats every priority order: the first agent planned takes the straight way.
    PrioritizedOptions options;
    options.maxRestarts = 20;
    const Result r = PrioritizedSolver(options).solve(reversingCorridor());
    EXPECT_EQ(r.status, Status::GaveUp);
    EXPECT_EQ(r.reason, StopReason::SearchExhausted);
    EXPECT_EQ(r.highLevelExpanded, 20U);
}
