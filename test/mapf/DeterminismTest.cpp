// Same input, same output: fresh solvers and reused solvers return identical paths.
#include <gtest/gtest.h>

#include <random>

#include "TestProblems.h"
#include "ompl_cdr/mapf/CbsSolver.h"
#include "ompl_cdr/mapf/GridMap.h"
#include "ompl_cdr/mapf/PbsSolver.h"

using namespace ompl_cdr::mapf;

TEST(Determinism, RepeatedSolvesAgree)
{
    // A 12x12 grid with a few obstacles and 24 agents placed by a seeded generator.
    std::vector<std::string> rows(12, std::string(12, '.'));
    rows[3][3] = rows[3][4] = rows[7][8] = rows[8][8] = rows[5][1] = '@';
    const GridMap map = GridMap::fromRows(rows);
    Problem p;
    p.graph = map.toGraph();
    std::mt19937 rng(42);
    std::vector<VertexId> cells(map.numPassable());
    for (std::size_t i = 0; i < cells.size(); ++i)
        cells[i] = static_cast<VertexId>(i);
    std::shuffle(cells.begin(), cells.end(), rng);
    for (int i = 0; i < 24; ++i)
        p.agents.push_back({cells[i], cells[cells.size() - 1 - i], 1.0});
    for (Objective objective : {Objective::SumOfCosts, Objective::Makespan})
    {
        p.objective = objective;
        CbsSolver cbs;
        PbsSolver pbs;
        const Result c1 = cbs.solve(p), c2 = cbs.solve(p), c3 = CbsSolver().solve(p);
        ASSERT_EQ(c1.status, Status::Solved);
        EXPECT_EQ(c1.paths, c2.paths);
        EXPECT_EQ(c1.paths, c3.paths);
        EXPECT_EQ(c1.highLevelExpanded, c3.highLevelExpanded);
        const Result p1 = pbs.solve(p), p2 = PbsSolver().solve(p);
        ASSERT_EQ(p1.status, Status::Solved);
        EXPECT_EQ(p1.paths, p2.paths);
        EXPECT_TRUE(SolutionChecker::check(p, c1.paths).valid);
        EXPECT_TRUE(SolutionChecker::check(p, p1.paths).valid);
    }
}
