// CBS / ECBS over conflict annotations (AnnotatedCbsSolver): optimal against CbsSolver on standard MAPF
// and against an exhaustive joint-space oracle on random annotations of every kind.

#include <gtest/gtest.h>

#include <iostream>
#include <map>
#include <optional>
#include <queue>
#include <random>

#include "TestProblems.h"
#include "ompl_cdr/mapf/AnnotatedCbsSolver.h"
#include "ompl_cdr/mapf/AnnotatedConflict.h"
#include "ompl_cdr/mapf/AnnotatedPrioritizedSolver.h"
#include "ompl_cdr/mapf/CbsSolver.h"

using namespace ompl_cdr::mapf;
using ompl_cdr::mapf::test::describe;

namespace
{
/// Exhaustive Dijkstra over (every agent's vertex, which agents have parked at their goals for good),
/// written from AnnotatedProblem's documented semantics with the annotations' own queries only. A step
/// costs one per agent not parked; parked agents wait. Returns the optimal sum of costs.
std::optional<std::uint64_t> bruteForceOptimum(const AnnotatedProblem& p)
{
    const std::size_t n = p.numAgents();
    const Graph& g = *p.graph;
    const ConflictAnnotations& notes = *p.annotations;
    struct Move
    {
        VertexId to;
        EdgeId edge;
    };
    const auto positionsFree = [&](const std::vector<VertexId>& pos)
    {
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t j = i + 1; j < n; ++j)
                if (notes.vertexVertex(pos[i], p.agentClass(i), pos[j], p.agentClass(j)))
                    return false;
        return true;
    };
    const auto stepFree = [&](const std::vector<VertexId>& from, const std::vector<Move>& moves)
    {
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t j = 0; j < n; ++j)
            {
                if (i == j)
                    continue;
                const ClassId ci = p.agentClass(i), cj = p.agentClass(j);
                const bool iMoves = moves[i].edge != kNoEdge, jMoves = moves[j].edge != kNoEdge;
                if (iMoves && jMoves && notes.edgeEdge(moves[i].edge, ci, moves[j].edge, cj))
                    return false;
                if (!iMoves && jMoves && notes.vertexEdge(from[i], ci, moves[j].edge, cj))
                    return false;
            }
        return true;
    };
    using State = std::pair<std::vector<VertexId>, std::uint32_t>;  // positions, parked mask
    std::map<State, std::uint64_t> best;
    using Item = std::pair<std::uint64_t, State>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
    std::vector<VertexId> starts;
    for (const Agent& a : p.agents)
        starts.push_back(a.start);
    if (!positionsFree(starts))
        return std::nullopt;
    const std::uint32_t all = (1u << n) - 1;
    // Any subset of the agents standing on their goals may park.
    const auto pushParkings = [&](const std::vector<VertexId>& pos, std::uint32_t parked, std::uint64_t cost)
    {
        std::uint32_t atGoal = 0;
        for (std::size_t i = 0; i < n; ++i)
            if (!(parked >> i & 1u) && pos[i] == p.agents[i].goal)
                atGoal |= 1u << i;
        for (std::uint32_t sub = atGoal;; sub = (sub - 1) & atGoal)
        {
            State s{pos, parked | sub};
            auto it = best.find(s);
            if (it == best.end() || cost < it->second)
            {
                best[s] = cost;
                open.push({cost, s});
            }
            if (sub == 0)
                break;
        }
    };
    pushParkings(starts, 0, 0);
    while (!open.empty())
    {
        const auto [cost, state] = open.top();
        open.pop();
        if (cost > best[state])
            continue;
        const auto& [pos, parked] = state;
        if (parked == all)
            return cost;
        std::vector<std::vector<Move>> options(n);
        std::uint64_t stepCost = 0;
        for (std::size_t i = 0; i < n; ++i)
        {
            options[i].push_back({pos[i], kNoEdge});
            if (parked >> i & 1u)
                continue;
            ++stepCost;
            for (const Adjacent& adj : g.neighbors(pos[i]))
                options[i].push_back({adj.vertex, adj.edge});
        }
        std::vector<std::size_t> choice(n, 0);
        while (true)
        {
            std::vector<Move> moves(n);
            std::vector<VertexId> next(n);
            for (std::size_t i = 0; i < n; ++i)
                moves[i] = options[i][choice[i]], next[i] = moves[i].to;
            if (positionsFree(next) && stepFree(pos, moves))
                pushParkings(next, parked, cost + stepCost);
            std::size_t k = 0;
            while (k < n && ++choice[k] == options[k].size())
                choice[k++] = 0;
            if (k == n)
                break;
        }
    }
    return std::nullopt;
}

/// Paths are walks of the graph from the starts to the goals.
void expectWalks(const AnnotatedProblem& p, const std::vector<Path>& paths)
{
    ASSERT_EQ(paths.size(), p.numAgents());
    for (std::size_t i = 0; i < paths.size(); ++i)
    {
        const Path& path = paths[i];
        ASSERT_FALSE(path.vertices.empty());
        EXPECT_EQ(path.vertices.front(), p.agents[i].start);
        EXPECT_EQ(path.vertices.back(), p.agents[i].goal);
        ASSERT_EQ(path.edges.size() + 1, path.vertices.size());
        for (std::size_t t = 0; t < path.edges.size(); ++t)
            if (path.edges[t] == kNoEdge)
                EXPECT_EQ(path.vertices[t], path.vertices[t + 1]);
            else
                EXPECT_TRUE(p.graph->joins(path.edges[t], path.vertices[t], path.vertices[t + 1]));
    }
}

/// Standard annotations plus random extra pairs of every kind between random classes.
AnnotatedProblem randomAnnotated(std::mt19937& rng, std::size_t vertices, std::size_t agents,
                                 std::size_t classes, int extraPairs)
{
    const Problem base = test::randomProblem(rng, vertices, agents, true, Objective::SumOfCosts);
    const Graph& g = *base.graph;
    auto notes = std::make_shared<ConflictAnnotations>(ConflictAnnotations::standard(g, classes));
    std::uniform_int_distribution<VertexId> vertex(0, static_cast<VertexId>(g.numVertices() - 1));
    std::uniform_int_distribution<EdgeId> edge(0, static_cast<EdgeId>(g.numEdges() - 1));
    std::uniform_int_distribution<ClassId> cls(0, static_cast<ClassId>(classes - 1));
    for (int k = 0; k < extraPairs; ++k)
    {
        switch (k % 3)
        {
            case 0:
                notes->addVertexVertex(vertex(rng), cls(rng), vertex(rng), cls(rng));
                break;
            case 1:
                notes->addVertexEdge(vertex(rng), cls(rng), edge(rng), cls(rng));
                break;
            default:
                notes->addEdgeEdge(edge(rng), cls(rng), edge(rng), cls(rng));
        }
    }
    AnnotatedProblem p;
    p.graph = base.graph;
    p.agents = base.agents;
    p.annotations = notes;
    for (std::size_t i = 0; i < agents; ++i)
        p.classes.push_back(cls(rng));
    return p;
}
}  // namespace

TEST(ConflictAnnotations, EveryPairIsStoredWithItsMirror)
{
    ConflictAnnotations notes(4, 3, 2);
    notes.addVertexVertex(0, 0, 2, 1);
    notes.addVertexEdge(3, 1, 2, 0);
    notes.addEdgeEdge(0, 0, 1, 1);
    EXPECT_TRUE(notes.vertexVertex(0, 0, 2, 1));
    EXPECT_TRUE(notes.vertexVertex(2, 1, 0, 0));
    EXPECT_FALSE(notes.vertexVertex(0, 1, 2, 0));  // other classes
    EXPECT_TRUE(notes.vertexEdge(3, 1, 2, 0));
    EXPECT_EQ(notes.edgeVertices(2, 0, 1), std::vector<VertexId>{3});
    EXPECT_FALSE(notes.vertexEdge(3, 0, 2, 1));
    EXPECT_TRUE(notes.edgeEdge(1, 1, 0, 0));
    EXPECT_EQ(notes.size(), 6u);
    EXPECT_EQ(notes.symmetryError(), "");
    EXPECT_THROW(notes.addVertexVertex(4, 0, 0, 0), std::out_of_range);
    EXPECT_THROW(notes.addEdgeEdge(0, 2, 0, 0), std::out_of_range);
    const auto standard = ConflictAnnotations::standard(*test::pathGraph(3));
    EXPECT_TRUE(standard.vertexVertex(1, 0, 1, 0));
    EXPECT_FALSE(standard.vertexVertex(1, 0, 2, 0));
    EXPECT_TRUE(standard.edgeEdge(1, 0, 1, 0));
}

TEST(ConflictAnnotations, MalformedProblemsAreRejected)
{
    AnnotatedProblem p;
    p.graph = test::pathGraph(3);
    p.agents = {{0, 2, 1.0}};
    EXPECT_NE(p.validationError(), "");  // no annotations
    p.annotations = std::make_shared<ConflictAnnotations>(4, 2);
    EXPECT_NE(p.validationError().find("graph of 4 vertices"), std::string::npos);
    p.annotations = std::make_shared<ConflictAnnotations>(ConflictAnnotations::standard(*p.graph));
    EXPECT_EQ(p.validationError(), "");
    p.classes = {1};
    EXPECT_NE(p.validationError().find("class 1"), std::string::npos);
    EXPECT_THROW(AnnotatedCbsSolver().solve(p), std::invalid_argument);
}

TEST(AnnotatedCbs, StandardAnnotationsMatchCbsOptimum)
{
    std::mt19937 rng(15);
    int solved = 0;
    for (int k = 0; k < 60; ++k)
    {
        const Problem base = test::randomProblem(rng, 9, 2 + k % 3, true, Objective::SumOfCosts);
        AnnotatedProblem p;
        p.graph = base.graph;
        p.agents = base.agents;
        p.annotations = std::make_shared<ConflictAnnotations>(ConflictAnnotations::standard(*base.graph));
        Limits limits;
        limits.maxHighLevelExpansions = 20000;
        const Result reference = CbsSolver().solve(base, limits);
        const Result annotated = AnnotatedCbsSolver().solve(p, limits);
        SCOPED_TRACE(describe(base));
        if (reference.status == Status::Solved)
        {
            ASSERT_EQ(annotated.status, Status::Solved) << annotated.message;
            EXPECT_TRUE(annotated.optimal);
            EXPECT_EQ(annotated.sumOfCosts, reference.sumOfCosts);
            expectWalks(p, annotated.paths);
            EXPECT_EQ(AnnotatedConflictFinder(p).count(annotated.paths), 0u);
            ++solved;
        }
        else
            EXPECT_NE(annotated.status, Status::Solved);
    }
    EXPECT_GE(solved, 30);
}

TEST(AnnotatedCbs, OptimalAgainstExhaustiveSearchOnRandomAnnotations)
{
    std::mt19937 rng(2018);
    int solvable = 0, unsolvable = 0, cbsGaveUp = 0, ecbsGaveUp = 0;
    for (int k = 0; k < 150; ++k)
    {
        const AnnotatedProblem p = randomAnnotated(rng, 7, 2 + k % 2, 1 + k % 2, 3 + k % 7);
        const auto optimum = bruteForceOptimum(p);
        Limits limits;
        // Unsolvable instances only have to be not Solved: a short search shows it.
        limits.maxHighLevelExpansions = optimum ? 3000 : 200;
        const Result cbs = AnnotatedCbsSolver().solve(p, limits);
        const Result ecbs = AnnotatedCbsSolver({1.5}).solve(p, limits);
        SCOPED_TRACE("instance " + std::to_string(k));
        if (!optimum)
        {
            ++unsolvable;
            EXPECT_NE(cbs.status, Status::Solved);
            EXPECT_NE(ecbs.status, Status::Solved);
            continue;
        }
        ++solvable;
        // Swaps on trees need long detours: CBS may hit its node limit (never a wrong answer).
        if (cbs.status == Status::GaveUp)
            ++cbsGaveUp;
        else
        {
            ASSERT_EQ(cbs.status, Status::Solved) << cbs.message;
            EXPECT_EQ(cbs.sumOfCosts, *optimum);
            EXPECT_TRUE(cbs.optimal);
            expectWalks(p, cbs.paths);
            EXPECT_EQ(AnnotatedConflictFinder(p).count(cbs.paths), 0u);
        }
        if (ecbs.status == Status::GaveUp)
            ++ecbsGaveUp;
        else
        {
            ASSERT_EQ(ecbs.status, Status::Solved) << ecbs.message;
            EXPECT_LE(static_cast<double>(ecbs.sumOfCosts), 1.5 * static_cast<double>(*optimum) + 1e-9);
            EXPECT_LE(ecbs.lowerBound, static_cast<double>(*optimum));
            expectWalks(p, ecbs.paths);
            EXPECT_EQ(AnnotatedConflictFinder(p).count(ecbs.paths), 0u);
        }
    }
    std::cout << solvable << " solvable, " << unsolvable << " unsolvable; node limit hit by CBS " << cbsGaveUp
              << ", ECBS " << ecbsGaveUp << "\n";
    EXPECT_LE(cbsGaveUp * 10, solvable);
    EXPECT_LE(ecbsGaveUp * 10, solvable);
    EXPECT_GE(solvable, 80);
    EXPECT_GE(unsolvable, 1);
}

TEST(AnnotatedCbs, WaitingNextToAnEdgeIsAConflict)
{
    // Corridor 0-1-2-3 with a pocket 4 off vertex 1, and vertex 5 off vertex 4 (deeper in the pocket).
    // A waiting robot at 4 still blocks edge 1-2 (vertex-edge annotation); at 5 it does not.
    auto g = test::pathGraph(4);
    g->addVertex();
    g->addVertex();
    const EdgeId pocket = g->addEdge(1, 4);
    g->addEdge(4, 5);
    auto notes = std::make_shared<ConflictAnnotations>(ConflictAnnotations::standard(*g));
    notes->addVertexEdge(4, 0, g->findEdge(1, 2), 0);
    notes->addVertexEdge(4, 0, g->findEdge(0, 1), 0);
    notes->addVertexVertex(4, 0, 1, 0);
    notes->addVertexEdge(1, 0, pocket, 0);
    AnnotatedProblem p;
    p.graph = g;
    p.agents = {{0, 3, 1.0}, {3, 0, 1.0}};
    p.annotations = notes;
    const Result r = AnnotatedCbsSolver().solve(p);
    ASSERT_EQ(r.status, Status::Solved) << r.message;
    EXPECT_EQ(r.sumOfCosts, *bruteForceOptimum(p));
    EXPECT_EQ(AnnotatedConflictFinder(p).count(r.paths), 0u);
    bool usesDeepPocket = false;
    for (const Path& path : r.paths)
        usesDeepPocket |= std::find(path.vertices.begin(), path.vertices.end(), 5) != path.vertices.end();
    EXPECT_TRUE(usesDeepPocket);
}

TEST(AnnotatedCbs, ConflictingStartsHaveNoSolutionAndLimitsStopTheSearch)
{
    auto g = test::pathGraph(3);
    auto notes = std::make_shared<ConflictAnnotations>(ConflictAnnotations::standard(*g));
    notes->addVertexVertex(0, 0, 2, 0);
    AnnotatedProblem p;
    p.graph = g;
    p.agents = {{0, 1, 1.0}, {2, 2, 1.0}};
    p.annotations = notes;
    EXPECT_EQ(AnnotatedCbsSolver().solve(p).status, Status::NoSolution);

    // A swap on a bare path: the constraint tree never empties, the limits end it.
    p.annotations = std::make_shared<ConflictAnnotations>(ConflictAnnotations::standard(*g));
    p.agents = {{0, 2, 1.0}, {2, 0, 1.0}};
    Limits limits;
    limits.maxHighLevelExpansions = 200;
    const Result r = AnnotatedCbsSolver().solve(p, limits);
    EXPECT_EQ(r.status, Status::GaveUp);
    EXPECT_EQ(r.reason, StopReason::HighLevelLimit);
    limits = {};
    limits.terminate = [] { return true; };
    EXPECT_EQ(AnnotatedCbsSolver().solve(p, limits).reason, StopReason::Terminated);
}

TEST(AnnotatedPrioritized, ValidOnRandomAnnotationsAndLetsTheCorridorSwapWait)
{
    std::mt19937 rng(7);
    int solved = 0;
    for (int k = 0; k < 60; ++k)
    {
        const AnnotatedProblem p = randomAnnotated(rng, 8, 2 + k % 3, 1 + k % 2, 2 + k % 5);
        const Result r = AnnotatedPrioritizedSolver({50, 3}).solve(p);
        if (r.status != Status::Solved)
            continue;
        ++solved;
        expectWalks(p, r.paths);
        EXPECT_EQ(AnnotatedConflictFinder(p).count(r.paths), 0u) << "instance " << k;
        const auto optimum = bruteForceOptimum(p);
        ASSERT_TRUE(optimum.has_value());
        EXPECT_GE(r.sumOfCosts, *optimum);
    }
    EXPECT_GE(solved, 30);

    // A corridor 0..9 with a pocket 2 - 10 - 11; 10 touches vertex 2 and both corridor edges at 2, so
    // the agent going 0 -> 9 must duck to 11 while the other comes through: agent 1 first (agent 0 first
    // fails, agent 1 then goes first).
    auto g = test::pathGraph(10);
    g->addVertex();
    g->addVertex();
    g->addEdge(2, 10);
    g->addEdge(10, 11);
    auto notes = std::make_shared<ConflictAnnotations>(ConflictAnnotations::standard(*g));
    notes->addVertexVertex(10, 0, 2, 0);
    notes->addVertexEdge(10, 0, g->findEdge(1, 2), 0);
    notes->addVertexEdge(10, 0, g->findEdge(2, 3), 0);
    AnnotatedProblem corridor;
    corridor.graph = g;
    corridor.agents = {{0, 9, 1.0}, {9, 0, 1.0}};
    corridor.annotations = notes;
    const Result r = AnnotatedPrioritizedSolver().solve(corridor);
    ASSERT_EQ(r.status, Status::Solved) << r.message;
    EXPECT_EQ(r.message, "2 priority orders");
    EXPECT_EQ(AnnotatedConflictFinder(corridor).count(r.paths), 0u);
    EXPECT_NE(std::find(r.paths[0].vertices.begin(), r.paths[0].vertices.end(), 11),
              r.paths[0].vertices.end());
    EXPECT_GE(r.sumOfCosts, *bruteForceOptimum(corridor));
}
