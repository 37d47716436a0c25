// MovingAI .map/.scen reading, and small benchmark instances solved and checked.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "ompl_cdr/mapf/CbsSolver.h"
#include "ompl_cdr/mapf/DistanceCache.h"
#include "ompl_cdr/mapf/MovingAiScenario.h"
#include "ompl_cdr/mapf/ParseError.h"
#include "ompl_cdr/mapf/PbsSolver.h"
#include "ompl_cdr/mapf/SolutionChecker.h"

using namespace ompl_cdr::mapf;
namespace fs = std::filesystem;

namespace
{
const std::string kBenchmark = std::string(OMPL_CDR_SHARED_DIR) + "/mapf-benchmark";

/// Writes \a text to a file of the current test's own folder in the build tree (not /tmp: other build trees
/// run this test at the same time, and ctest runs the tests of this file as parallel processes).
std::string writeTemp(const std::string& name, const std::string& text)
{
    const testing::TestInfo* test = testing::UnitTest::GetInstance()->current_test_info();
    const fs::path dir = fs::path(OMPL_CDR_BINARY_DIR) / "test_mapf_tmp" /
                         (std::string(test->test_suite_name()) + "." + test->name());
    fs::create_directories(dir);
    const fs::path path = dir / name;
    std::ofstream(path) << text;
    return path.string();
}

std::string errorOf(const std::function<void()>& f)
{
    try
    {
        f();
    }
    catch (const ParseError& e)
    {
        return e.what();
    }
    return "";
}

std::uint64_t sumOfShortestPaths(const Problem& p)
{
    DistanceCache cache(p.graph);
    std::uint64_t sum = 0;
    for (const Agent& a : p.agents)
        sum += cache.distancesTo(a.goal, a.size)[a.start];
    return sum;
}
}  // namespace

TEST(MovingAi, GridGraphIsFourConnected)
{
    const GridMap map = GridMap::fromRows({"..@.", ".T..", "G.S.", "WO.."});
    EXPECT_EQ(map.width(), 4);
    EXPECT_EQ(map.height(), 4);
    EXPECT_EQ(map.numPassable(), 12u);
    EXPECT_FALSE(map.passable(2, 0));
    EXPECT_TRUE(map.passable(0, 2));  // 'G'
    EXPECT_TRUE(map.passable(2, 2));  // 'S'
    EXPECT_EQ(map.vertexAt(-1, 0), kNoVertex);
    const auto g = map.toGraph();
    EXPECT_EQ(g->numVertices(), 12u);
    // Horizontal pairs: rows 1 + 1 + 3 + 1; vertical pairs: columns 2 + 0 + 2 + 3.
    EXPECT_EQ(g->numEdges(), 13u);
    const VertexId v = map.vertexAt(3, 1);
    EXPECT_EQ(map.cellOf(v), std::make_pair(3, 1));
    EXPECT_EQ(g->neighbors(v).size(), 3u);
}

TEST(MovingAi, BadFilesNameTheField)
{
    const std::string noWidth = writeTemp("a.map", "type octile\nheight 2\nmap\n..\n..\n");
    EXPECT_EQ(errorOf([&] { GridMap::readMovingAi(noWidth); }), noWidth + ": width: missing 'width' line");
    const std::string shortRow = writeTemp("b.map", "type octile\nheight 2\nwidth 2\nmap\n..\n.\n");
    EXPECT_EQ(errorOf([&] { GridMap::readMovingAi(shortRow); }),
              shortRow + ":6: map row 1: expected 2 characters, got 1");
    const std::string badScen = writeTemp("c.scen", "version 1\n0\tx.map\t2\t2\t0\t0\t1\tone\t1.0\n");
    EXPECT_EQ(errorOf([&] { MovingAiScenario::read(badScen); }),
              badScen + ":2: goal y: expected a non-negative integer, got 'one'");
    const std::string fields = writeTemp("d.scen", "version 1\n0\tx.map\t2\t2\t0\t0\n");
    EXPECT_EQ(errorOf([&] { MovingAiScenario::read(fields); }),
              fields + ":2: entry: expected 9 fields (bucket map width height sx sy gx gy length), got 6");
    // A start on a blocked cell.
    const std::string blocked = writeTemp("e.scen", "version 1\n0\tx.map\t2\t2\t1\t0\t0\t1\t1.0\n");
    const GridMap map = GridMap::fromRows({".@", ".."});
    const MovingAiScenario scen = MovingAiScenario::read(blocked);
    EXPECT_EQ(errorOf([&] { scen.toProblem(map, map.toGraph(), 1); }),
              blocked + ":2: start: cell (1, 0) is blocked (an obstacle cell of the map)");
    // The first bad entry is reported, and says whether the cell is outside or blocked.
    const std::string outside =
        writeTemp("f.scen", "version 1\n0\tx.map\t2\t2\t0\t0\t0\t5\t1.0\n0\tx.map\t2\t2\t1\t0\t0\t1\t1.0\n");
    EXPECT_EQ(errorOf([&] { MovingAiScenario::read(outside).toProblem(map, map.toGraph(), 2); }),
              outside + ":2: goal: cell (0, 5) is outside the 2x2 map");
    EXPECT_EQ(errorOf([&] { scen.toProblem(map, map.toGraph(), 2); }),
              blocked + ": agents: asked for 2 agents but the file lists 1");
}

TEST(MovingAi, ReadsTheBenchmarkMaps)
{
    if (!fs::exists(kBenchmark))
        GTEST_SKIP() << "MovingAI benchmark data not found at " << kBenchmark;
    for (const std::string name : {"random-32-32-10", "random-32-32-20", "den312d", "warehouse-10-20-10-2-1"})
    {
        const GridMap map = GridMap::readMovingAi(kBenchmark + "/" + name + "/" + name + ".map");
        const MovingAiScenario scen =
            MovingAiScenario::read(kBenchmark + "/" + name + "/" + name + "-random-1.scen");
        ASSERT_GE(scen.entries().size(), 100u) << name;
        const Problem p = scen.toProblem(map, map.toGraph(), 100);
        EXPECT_EQ(p.validationError(), "") << name;
        EXPECT_EQ(p.agents.size(), 100u);
    }
    const GridMap map = GridMap::readMovingAi(kBenchmark + "/random-32-32-10/random-32-32-10.map");
    EXPECT_EQ(map.width(), 32);
    EXPECT_EQ(map.height(), 32);
    const MovingAiScenario scen =
        MovingAiScenario::read(kBenchmark + "/random-32-32-10/random-32-32-10-random-1.scen");
    // First line of the file: "3 random-32-32-10.map 32 32 11 6 7 18 13.65685425".
    const auto& e = scen.entries().front();
    EXPECT_EQ(e.bucket, 3);
    EXPECT_EQ(e.map, "random-32-32-10.map");
    EXPECT_EQ(e.startX, 11);
    EXPECT_EQ(e.startY, 6);
    EXPECT_EQ(e.goalX, 7);
    EXPECT_EQ(e.goalY, 18);
    EXPECT_NEAR(e.optimalLength, 13.65685425, 1e-9);
    const Problem p = scen.toProblem(map, map.toGraph(), 1);
    EXPECT_EQ(p.agents[0].start, map.vertexAt(11, 6));
    EXPECT_EQ(p.agents[0].goal, map.vertexAt(7, 18));
}

TEST(MovingAi, SmallBenchmarkInstanceIsSolvedAndChecked)
{
    if (!fs::exists(kBenchmark))
        GTEST_SKIP() << "MovingAI benchmark data not found at " << kBenchmark;
    const std::string dir = kBenchmark + "/random-32-32-10/";
    const GridMap map = GridMap::readMovingAi(dir + "random-32-32-10.map");
    const MovingAiScenario scen = MovingAiScenario::read(dir + "random-32-32-10-random-1.scen");
    const Problem p = scen.toProblem(map, map.toGraph(), 20);
    const std::uint64_t bound = sumOfShortestPaths(p);
    Limits limits;
    limits.timeSeconds = 60.0;
    const Result cbs = CbsSolver().solve(p, limits);
    ASSERT_EQ(cbs.status, Status::Solved);
    EXPECT_TRUE(cbs.optimal);
    const CheckReport report = SolutionChecker::check(p, cbs.paths);
    EXPECT_TRUE(report.valid);
    EXPECT_EQ(report.sumOfCosts, cbs.sumOfCosts);
    EXPECT_GE(cbs.sumOfCosts, bound);
    const Result pbs = PbsSolver().solve(p, limits);
    ASSERT_EQ(pbs.status, Status::Solved);
    EXPECT_TRUE(SolutionChecker::check(p, pbs.paths).valid);
    EXPECT_GE(pbs.sumOfCosts, cbs.sumOfCosts);
    EXPECT_DOUBLE_EQ(pbs.lowerBound, static_cast<double>(bound));
}
