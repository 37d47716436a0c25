// The independent checker catches each kind of violation and recomputes costs.
#include <gtest/gtest.h>

#include "TestProblems.h"

using namespace ompl_cdr::mapf;
using ompl_cdr::mapf::test::makeProblem;
using ompl_cdr::mapf::test::pathGraph;

namespace
{
bool valid(const Problem& p, const std::vector<Path>& paths)
{
    return SolutionChecker::check(p, paths).valid;
}
}  // namespace

TEST(Checker, AcceptsAValidSolutionAndTrailingWaits)
{
    const Problem p = makeProblem(pathGraph(3), {{0, 2, 1.0}});
    const CheckReport r = SolutionChecker::check(p, {Path{{0, 1, 2, 2, 2}, {0, 1, kNoEdge, kNoEdge}}});
    EXPECT_TRUE(r.valid);
    EXPECT_EQ(r.sumOfCosts, 2u);
    EXPECT_EQ(r.makespan, 2u);
}

TEST(Checker, RejectsBrokenPaths)
{
    const Problem p = makeProblem(pathGraph(3), {{0, 2, 1.0}});
    EXPECT_FALSE(valid(p, {}));                         // wrong count
    EXPECT_FALSE(valid(p, {Path{{1, 2}, {1}}}));        // wrong start
    EXPECT_FALSE(valid(p, {Path{{0, 1}, {0}}}));        // wrong end
    EXPECT_FALSE(valid(p, {Path{{0, 2}, {kNoEdge}}}));  // jump
    EXPECT_FALSE(valid(p, {Path{{0, 1, 2}, {1, 1}}}));  // edge does not join
    EXPECT_FALSE(valid(p, {Path{{0, 1, 2}, {0}}}));     // malformed
}

TEST(Checker, RejectsCapacityViolations)
{
    const Problem p = makeProblem(pathGraph(3), {{0, 2, 1.0}, {2, 0, 1.0}});
    // Vertex conflict at t = 1 on vertex 1.
    EXPECT_FALSE(valid(p, {Path{{0, 1, 2}, {0, 1}}, Path{{2, 1, 0}, {1, 0}}}));
    // Swap along edge 0 (between t = 1 and 2) after waiting.
    const Problem q = makeProblem(pathGraph(2), {{0, 1, 1.0}, {1, 0, 1.0}});
    const CheckReport r = SolutionChecker::check(q, {Path{{0, 1}, {0}}, Path{{1, 0}, {0}}});
    EXPECT_FALSE(r.valid);
    ASSERT_FALSE(r.errors.empty());
    EXPECT_NE(r.errors.front().find("edge 0 over capacity"), std::string::npos);
    // Half-size agents may swap there.
    Problem half = q;
    half.agents[0].size = half.agents[1].size = 0.5;
    EXPECT_TRUE(valid(half, {Path{{0, 1}, {0}}, Path{{1, 0}, {0}}}));
    // A parked agent blocks its goal for ever: another agent passing later conflicts.
    const Problem park = makeProblem(pathGraph(3), {{1, 1, 1.0}, {0, 2, 1.0}});
    EXPECT_FALSE(valid(park, {Path{{1}, {}}, Path{{0, 0, 0, 1, 2}, {kNoEdge, kNoEdge, 0, 1}}}));
    Problem exempt = park;
    exempt.exemptStartAndGoalOccupancy = true;
    EXPECT_TRUE(valid(exempt, {Path{{1}, {}}, Path{{0, 0, 0, 1, 2}, {kNoEdge, kNoEdge, 0, 1}}}));
    // An agent alone on a vertex it does not fit.
    auto g = pathGraph(3);
    const Problem big = makeProblem(g, {{0, 2, 1.5}});
    EXPECT_FALSE(valid(big, {Path{{0, 1, 2}, {0, 1}}}));
}

TEST(Checker, RejectsCallerConstraintViolations)
{
    const Path a{{0, 1, 2}, {0, 1}};
    Problem p = makeProblem(pathGraph(3), {{0, 2, 1.0}});
    p.constraints.vertices.push_back({0, 1, 1});
    EXPECT_FALSE(valid(p, {a}));
    p.constraints.vertices.back().time = 2;
    EXPECT_TRUE(valid(p, {a}));
    p.constraints.vertices.clear();
    p.constraints.edges.push_back({0, 1, kAnyTime});
    EXPECT_FALSE(valid(p, {a}));
    p.constraints.edges.back().time = 0;
    EXPECT_TRUE(valid(p, {a}));
    p.constraints.edges.clear();

    Problem two = makeProblem(pathGraph(4), {{0, 1, 1.0}, {3, 2, 1.0}});
    const std::vector<Path> paths = {Path{{0, 1}, {0}}, Path{{3, 2}, {2}}};
    EXPECT_TRUE(valid(two, paths));
    two.constraints.jointMoves.push_back(ForbiddenJointMove::allAgents({0, 3}, {1, 2}));
    EXPECT_FALSE(valid(two, paths));
    two.constraints.jointMoves.back().time = 1;  // not the step taken
    EXPECT_TRUE(valid(two, paths));
    two.constraints.jointMoves.clear();
    two.constraints.jointPositions.push_back(ForbiddenJointPosition::allAgents({1, 2}));
    EXPECT_FALSE(valid(two, paths));  // the final configuration, held for ever
    two.constraints.jointPositions.back().time = 7;
    EXPECT_FALSE(valid(two, paths));  // still there at t = 7
    two.constraints.jointPositions.back() = ForbiddenJointPosition::allAgents({0, 2});
    EXPECT_TRUE(valid(two, paths));
}

TEST(Checker, CompositeStepsOfPaddedPaths)
{
    const std::vector<Path> paths = {Path{{0, 1, 2}, {0, 1}}, Path{{3}, {}}};
    EXPECT_EQ(configurationAt(paths, 1), (std::vector<VertexId>{1, 3}));
    EXPECT_EQ(configurationAt(paths, 9), (std::vector<VertexId>{2, 3}));
    EXPECT_EQ(stepAt(paths, 1), (std::vector<EdgeId>{1, kNoEdge}));
    EXPECT_EQ(stepAt(paths, 2), (std::vector<EdgeId>{kNoEdge, kNoEdge}));
}
