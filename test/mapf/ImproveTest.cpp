// PBS's improvement phase (PbsOptions::improveIterations, NeighborhoodImprover): valid, never worse than
// plain PBS, honours capacities, sizes, caller constraints and the exemption, and is reproducible for a seed.
#include <gtest/gtest.h>

#include <random>

#include "ompl_cdr/mapf/CbsSolver.h"
#include "ompl_cdr/mapf/GridMap.h"
#include "ompl_cdr/mapf/NeighborhoodImprover.h"
#include "ompl_cdr/mapf/PbsSolver.h"
#include "ompl_cdr/mapf/SolutionChecker.h"

using namespace ompl_cdr::mapf;

namespace
{
/// A 16x16 grid with seeded obstacles and \a agents agents with distinct starts and goals.
Problem congestedGrid(unsigned seed, int agents, Objective objective)
{
    std::mt19937 rng(seed);
    std::vector<std::string> rows(16, std::string(16, '.'));
    std::uniform_int_distribution<int> cell(0, 15), percent(0, 99);
    for (auto& row : rows)
        for (char& c : row)
            if (percent(rng) < 15)
                c = '@';
    const GridMap map = GridMap::fromRows(rows);
    Problem p;
    p.graph = map.toGraph();
    p.objective = objective;
    // Keep to the largest connected piece so that every agent can reach its goal.
    const Graph& g = *p.graph;
    std::vector<int> component(g.numVertices(), -1);
    std::vector<VertexId> best;
    for (VertexId s = 0; s < g.numVertices(); ++s)
    {
        if (component[s] >= 0)
            continue;
        std::vector<VertexId> members{s};
        component[s] = static_cast<int>(s);
        for (std::size_t head = 0; head < members.size(); ++head)
            for (const Adjacent& a : g.neighbors(members[head]))
                if (component[a.vertex] < 0)
                {
                    component[a.vertex] = static_cast<int>(s);
                    members.push_back(a.vertex);
                }
        if (members.size() > best.size())
            best = members;
    }
    std::vector<VertexId> starts = best, goals = best;
    std::shuffle(starts.begin(), starts.end(), rng);
    std::shuffle(goals.begin(), goals.end(), rng);
    for (int i = 0; i < agents; ++i)
        p.agents.push_back({starts[i], goals[i], 1.0});
    return p;
}

PbsOptions improving(std::uint64_t iterations, std::uint64_t seed)
{
    PbsOptions o;
    o.improveIterations = iterations;
    o.seed = seed;
    return o;
}

std::uint64_t valueOf(const Problem& p, const CheckReport& r)
{
    return p.objective == Objective::SumOfCosts ? r.sumOfCosts : r.makespan;
}
}  // namespace

TEST(Improve, ValidNeverWorseAndBetterOnACongestedGrid)
{
    for (Objective objective : {Objective::SumOfCosts, Objective::Makespan})
    {
        SCOPED_TRACE(toString(objective));
        const Problem p = congestedGrid(11, 60, objective);
        const Result plain = PbsSolver().solve(p);
        ASSERT_EQ(plain.status, Status::Solved) << plain.message;
        const CheckReport before = SolutionChecker::check(p, plain.paths);
        ASSERT_TRUE(before.valid);
        const Result better = PbsSolver(improving(300, 3)).solve(p);
        ASSERT_EQ(better.status, Status::Solved) << better.message;
        const CheckReport after = SolutionChecker::check(p, better.paths);
        ASSERT_TRUE(after.valid) << after.errors.front();
        EXPECT_EQ(after.sumOfCosts, better.sumOfCosts);
        EXPECT_EQ(after.makespan, better.makespan);
        EXPECT_LE(valueOf(p, after), valueOf(p, before));
        EXPECT_GE(static_cast<double>(valueOf(p, after)), better.lowerBound);
        if (objective == Objective::SumOfCosts)
        {
            EXPECT_LT(after.sumOfCosts, before.sumOfCosts) << "the repair found nothing to improve";
        }
        else if (after.makespan == before.makespan)
        {
            EXPECT_LE(after.sumOfCosts, before.sumOfCosts);
        }
    }
}

TEST(Improve, SameSeedSameResult)
{
    const Problem p = congestedGrid(5, 50, Objective::SumOfCosts);
    PbsSolver reused(improving(150, 42));
    const Result a = reused.solve(p), b = reused.solve(p), c = PbsSolver(improving(150, 42)).solve(p);
    ASSERT_EQ(a.status, Status::Solved);
    EXPECT_EQ(a.paths, b.paths);
    EXPECT_EQ(a.paths, c.paths);
    EXPECT_EQ(a.lowLevelExpanded, c.lowLevelExpanded);
    EXPECT_EQ(a.message, c.message);
    // Another seed explores other neighbourhoods; whatever it finds is valid and no worse than PBS.
    const Result d = PbsSolver(improving(150, 43)).solve(p);
    ASSERT_EQ(d.status, Status::Solved);
    EXPECT_TRUE(SolutionChecker::check(p, d.paths).valid);
    EXPECT_LE(d.sumOfCosts, PbsSolver().solve(p).sumOfCosts);
}

TEST(Improve, ZeroIterationsIsPlainPbs)
{
    const Problem p = congestedGrid(5, 40, Objective::SumOfCosts);
    const Result plain = PbsSolver().solve(p), zero = PbsSolver(improving(0, 9)).solve(p);
    EXPECT_EQ(plain.paths, zero.paths);
    EXPECT_EQ(plain.message, zero.message);
}

TEST(Improve, CapacitiesSizesCallerConstraintsAndExemption)
{
    // A grid of capacity-2 cells with capacity-1 "doors" and edges, agents of sizes 0.5 and 1, caller
    // constraints taken from the unconstrained solution (so that they bite), and the exemption.
    const GridMap map = GridMap::fromRows(std::vector<std::string>(10, std::string(10, '.')));
    const auto unit = map.toGraph();
    auto g = std::make_shared<Graph>();
    std::mt19937 rng(17);
    std::uniform_int_distribution<int> percent(0, 99);
    for (VertexId v = 0; v < unit->numVertices(); ++v)
        g->addVertex(percent(rng) < 30 ? 1.0 : 2.0);
    for (EdgeId e = 0; e < unit->numEdges(); ++e)
    {
        g->addEdge(unit->edgeSource(e), unit->edgeTarget(e), percent(rng) < 50 ? 1.0 : 1.5);
    }
    for (bool exempt : {false, true})
    {
        SCOPED_TRACE(exempt ? "exempt" : "not exempt");
        Problem p;
        p.graph = g;
        p.exemptStartAndGoalOccupancy = exempt;
        std::vector<VertexId> starts(g->numVertices()), goals;
        for (VertexId v = 0; v < g->numVertices(); ++v)
            starts[v] = v;
        goals = starts;
        std::shuffle(starts.begin(), starts.end(), rng);
        std::shuffle(goals.begin(), goals.end(), rng);
        for (int i = 0; i < 30; ++i)
            p.agents.push_back({starts[i], goals[i], i % 3 == 0 ? 1.0 : 0.5});
        const Result free = PbsSolver().solve(p);
        ASSERT_EQ(free.status, Status::Solved) << free.message;
        // Forbid what the free solution does: agent 0's position at t = 2, agent 1's first edge for ever,
        // and agents 2 and 3 being where they are at t = 3 at the same time.
        const Path& p0 = free.paths[0];
        p.constraints.vertices.push_back({0, p0.at(2), 2});
        for (Time t = 0; t < free.paths[1].cost(); ++t)
            if (free.paths[1].edgeAt(t) != kNoEdge)
            {
                p.constraints.edges.push_back({1, free.paths[1].edgeAt(t), kAnyTime});
                break;
            }
        p.constraints.jointPositions.push_back(
            {{{2, free.paths[2].at(3)}, {3, free.paths[3].at(3)}}, kAnyTime});
        ForbiddenJointMove move;
        move.time = kAnyTime;
        move.moves = {{4, free.paths[4].at(0), free.paths[4].at(1), kAnyEdge},
                      {5, free.paths[5].at(0), free.paths[5].at(1), kAnyEdge}};
        p.constraints.jointMoves.push_back(move);
        for (Objective objective : {Objective::SumOfCosts, Objective::Makespan})
        {
            p.objective = objective;
            const Result plain = PbsSolver().solve(p);
            ASSERT_EQ(plain.status, Status::Solved) << plain.message;
            const Result better = PbsSolver(improving(200, 1)).solve(p);
            ASSERT_EQ(better.status, Status::Solved) << better.message;
            const CheckReport report = SolutionChecker::check(p, better.paths);
            ASSERT_TRUE(report.valid) << report.errors.front();
            EXPECT_LE(valueOf(p, report), valueOf(p, SolutionChecker::check(p, plain.paths)));
        }
    }
}

TEST(Improve, ImproverOnItsOwnImprovesAnyValidSolution)
{
    // Independent of PBS: plain PBS's solution, and CBS's makespan-optimal one (where only the sum of
    // costs can drop), improved through the public API on a fresh table.
    const Problem p = congestedGrid(11, 60, Objective::SumOfCosts);
    DistanceCache cache(p.graph);
    NeighborhoodImproverOptions options;
    options.iterations = 300;
    options.seed = 3;
    const Result plain = PbsSolver().solve(p);
    ASSERT_EQ(plain.status, Status::Solved) << plain.message;
    std::vector<Path> paths = plain.paths;
    const Limits unlimited;
    SearchBudget budget(unlimited);
    const ImprovementReport report = NeighborhoodImprover(p, cache, options).improve(paths, budget);
    const CheckReport after = SolutionChecker::check(p, paths);
    ASSERT_TRUE(after.valid) << after.errors.front();
    EXPECT_FALSE(report.discarded);
    EXPECT_EQ(report.initialCost, plain.sumOfCosts);
    EXPECT_EQ(report.finalCost, after.sumOfCosts);
    EXPECT_LT(after.sumOfCosts, plain.sumOfCosts) << report.summary();
    EXPECT_EQ(report.iterations, options.iterations);
    EXPECT_GE(report.lowLevelCalls, report.accepted);

    // Same input and seed, same output.
    std::vector<Path> again = plain.paths;
    SearchBudget budget2(unlimited);
    EXPECT_EQ(NeighborhoodImprover(p, cache, options).improve(again, budget2).summary(), report.summary());
    EXPECT_EQ(again, paths);

    Problem small = congestedGrid(4, 12, Objective::Makespan);
    const Result cbs = CbsSolver().solve(small);
    ASSERT_EQ(cbs.status, Status::Solved) << cbs.message;
    std::vector<Path> cbsPaths = cbs.paths;
    DistanceCache smallCache(small.graph);
    SearchBudget budget3(unlimited);
    const ImprovementReport r = NeighborhoodImprover(small, smallCache, options).improve(cbsPaths, budget3);
    const CheckReport checked = SolutionChecker::check(small, cbsPaths);
    ASSERT_TRUE(checked.valid) << checked.errors.front();
    EXPECT_EQ(checked.makespan, cbs.makespan);
    EXPECT_LE(checked.sumOfCosts, cbs.sumOfCosts);
    EXPECT_EQ(r.finalCost, checked.makespan);

    std::vector<Path> tooFew(paths.begin(), paths.begin() + 3);
    EXPECT_THROW(NeighborhoodImprover(p, cache, options).improve(tooFew, budget), std::invalid_argument);
}
