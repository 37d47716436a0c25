// CBS against exhaustive joint-space search on tiny random graphs, for both objectives; PBS, plain and
// with its improvement phase, is checked for validity and never beats the optimum; the improvement
// never makes PBS's solution worse.
#include <gtest/gtest.h>

#include <iostream>
#include <random>

#include "BruteForce.h"
#include "TestProblems.h"
#include "ompl_cdr/mapf/CbsSolver.h"
#include "ompl_cdr/mapf/PbsSolver.h"

using namespace ompl_cdr::mapf;
using ompl_cdr::mapf::test::BruteForce;
using ompl_cdr::mapf::test::describe;

namespace
{
struct Stats
{
    int solvable = 0;
    int unsolvable = 0;
    int cbsSolved = 0;
    int pbsSolved = 0;
    int improved = 0;  ///< instances where the improvement phase lowered PBS's objective
};

Stats runSuite(unsigned seed, int instances, bool unit, bool constraints, bool exempt, Objective objective)
{
    Stats stats;
    std::mt19937 rng(seed);
    for (int k = 0; k < instances; ++k)
    {
        const std::size_t vertices = std::uniform_int_distribution<std::size_t>(3, 7)(rng);
        const std::size_t agents = std::uniform_int_distribution<std::size_t>(2, 3)(rng);
        Problem p = test::randomProblem(rng, vertices, std::min(agents, vertices), unit, objective);
        p.exemptStartAndGoalOccupancy = exempt;
        if (constraints)
            test::addRandomConstraints(rng, p);
        SCOPED_TRACE("seed " + std::to_string(seed) + " instance " + std::to_string(k));
        const auto optimum = BruteForce::optimum(p);
        Limits limits;
        limits.maxHighLevelExpansions = 5000;
        CbsSolver cbs;
        const Result r = cbs.solve(p, limits);
        PbsSolver pbs;
        const Result q = pbs.solve(p, limits);
        PbsOptions improveOptions;
        improveOptions.improveIterations = 20;
        improveOptions.neighborhoodSize = 2;
        improveOptions.seed = static_cast<std::uint64_t>(k);
        const Result qi = PbsSolver(improveOptions).solve(p, limits);
        // The improvement phase starts from PBS's solution: same status.
        EXPECT_EQ(qi.status, q.status);
        if (!optimum)
        {
            ++stats.unsolvable;
            EXPECT_NE(r.status, Status::Solved);
            EXPECT_NE(q.status, Status::Solved);
            EXPECT_NE(qi.status, Status::Solved);
            continue;
        }
        ++stats.solvable;
        EXPECT_NE(r.status, Status::NoSolution) << r.message;
        EXPECT_NE(q.status, Status::NoSolution) << q.message;
        // CBS is exponential in the worst case: on a few congested tiny trees it needs more nodes than
        // the test allows. It may then give up at that limit, never for another reason.
        if (r.status == Status::GaveUp)
        {
            EXPECT_EQ(r.reason, StopReason::HighLevelLimit) << describe(p);
        }
        if (r.status == Status::Solved)
        {
            ++stats.cbsSolved;
            const CheckReport report = SolutionChecker::check(p, r.paths);
            EXPECT_TRUE(report.valid) << report.errors.front();
            const std::uint64_t value =
                objective == Objective::SumOfCosts ? report.sumOfCosts : report.makespan;
            EXPECT_EQ(value, *optimum) << describe(p);
            EXPECT_TRUE(r.optimal);
        }
        if (q.status == Status::Solved)
        {
            ++stats.pbsSolved;
            const CheckReport report = SolutionChecker::check(p, q.paths);
            EXPECT_TRUE(report.valid) << report.errors.front();
            const std::uint64_t value =
                objective == Objective::SumOfCosts ? report.sumOfCosts : report.makespan;
            EXPECT_GE(value, *optimum);
        }
        if (q.status == Status::Solved && qi.status == Status::Solved)
        {
            const CheckReport plain = SolutionChecker::check(p, q.paths);
            const CheckReport report = SolutionChecker::check(p, qi.paths);
            EXPECT_TRUE(report.valid) << report.errors.front() << "\n" << describe(p);
            const auto value = [&](const CheckReport& c)
            { return objective == Objective::SumOfCosts ? c.sumOfCosts : c.makespan; };
            EXPECT_GE(value(report), *optimum);
            EXPECT_LE(value(report), value(plain)) << describe(p);
            if (objective == Objective::Makespan && report.makespan == plain.makespan)
            {
                EXPECT_LE(report.sumOfCosts, plain.sumOfCosts);
            }
            stats.improved += value(report) < value(plain) ? 1 : 0;
        }
    }
    std::cout << "  " << stats.solvable << " solvable (CBS solved " << stats.cbsSolved << ", PBS "
              << stats.pbsSolved << ", improved by the PBS repair " << stats.improved << "), "
              << stats.unsolvable << " unsolvable\n";
    // The limit bites rarely.
    EXPECT_GE(stats.cbsSolved * 100, stats.solvable * 97) << stats.cbsSolved << " of " << stats.solvable;
    return stats;
}
}  // namespace

TEST(BruteForce, StandardMapfSumOfCosts)
{
    const Stats s = runSuite(1, 300, true, false, false, Objective::SumOfCosts);
    EXPECT_GT(s.solvable, 60);
}

TEST(BruteForce, StandardMapfMakespan)
{
    const Stats s = runSuite(2, 300, true, false, false, Objective::Makespan);
    EXPECT_GT(s.solvable, 60);
}

TEST(BruteForce, CapacitiesAndSizesSumOfCosts)
{
    const Stats s = runSuite(3, 300, false, false, false, Objective::SumOfCosts);
    EXPECT_GT(s.solvable, 30);
}

TEST(BruteForce, CapacitiesAndSizesMakespan)
{
    const Stats s = runSuite(4, 300, false, false, false, Objective::Makespan);
    EXPECT_GT(s.solvable, 30);
}

TEST(BruteForce, CallerConstraintsSumOfCosts)
{
    const Stats s = runSuite(5, 300, false, true, false, Objective::SumOfCosts);
    EXPECT_GT(s.solvable, 20);
}

TEST(BruteForce, CallerConstraintsMakespan)
{
    const Stats s = runSuite(6, 300, true, true, false, Objective::Makespan);
    EXPECT_GT(s.solvable, 20);
}

TEST(BruteForce, ExemptStartsAndGoalsSumOfCosts)
{
    const Stats s = runSuite(7, 300, false, true, true, Objective::SumOfCosts);
    EXPECT_GT(s.solvable, 30);
}

TEST(BruteForce, ExemptStartsAndGoalsMakespan)
{
    const Stats s = runSuite(8, 300, false, false, true, Objective::Makespan);
    EXPECT_GT(s.solvable, 30);
}
