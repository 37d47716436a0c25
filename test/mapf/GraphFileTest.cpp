// The --graph text format: parsing, round trips, and error messages naming file, line and field.
#include <gtest/gtest.h>

#include <sstream>

#include "ompl_cdr/mapf/GraphFile.h"
#include "ompl_cdr/mapf/ParseError.h"

using namespace ompl_cdr::mapf;

namespace
{
const char* const kSample = R"(# a corridor with a bay
vertices 3 1.0
vertex 0.6            # narrow vertex 3
edge 0 1 1.0 2.5
edge 1 2
edge 2 3 0.6
edge 1 2 0.4 7        # a parallel, narrower corridor
agent 0 3 0.5
agent 3 0
objective makespan
exempt_start_goal true
forbid_vertex 0 2 4
forbid_edge 1 0 *
forbid_joint_move * 0:1>2 1:2>2
forbid_joint_move 3 0:1>2@3
forbid_joint_position 3 0:1 1:2
)";

Problem parse(const std::string& text)
{
    std::istringstream in(text);
    return GraphFile::parse(in, "sample.graph");
}

std::string errorOf(const std::string& text)
{
    try
    {
        parse(text);
    }
    catch (const ParseError& e)
    {
        return e.what();
    }
    return "";
}
}  // namespace

TEST(GraphFile, ParsesEveryDirective)
{
    const Problem p = parse(kSample);
    const Graph& g = *p.graph;
    ASSERT_EQ(g.numVertices(), 4u);
    ASSERT_EQ(g.numEdges(), 4u);
    EXPECT_DOUBLE_EQ(g.vertexCapacity(3), 0.6);
    EXPECT_DOUBLE_EQ(g.edgeLength(0), 2.5);
    EXPECT_DOUBLE_EQ(g.edgeCapacity(1), 1.0);
    EXPECT_EQ(g.countEdges(1, 2), 2u);
    ASSERT_EQ(p.agents.size(), 2u);
    EXPECT_DOUBLE_EQ(p.agents[0].size, 0.5);
    EXPECT_DOUBLE_EQ(p.agents[1].size, 1.0);
    EXPECT_EQ(p.objective, Objective::Makespan);
    EXPECT_TRUE(p.exemptStartAndGoalOccupancy);
    ASSERT_EQ(p.constraints.vertices.size(), 1u);
    EXPECT_EQ(p.constraints.vertices[0].time, 4);
    ASSERT_EQ(p.constraints.edges.size(), 1u);
    EXPECT_EQ(p.constraints.edges[0].time, kAnyTime);
    ASSERT_EQ(p.constraints.jointMoves.size(), 2u);
    EXPECT_EQ(p.constraints.jointMoves[0].moves.size(), 2u);
    EXPECT_EQ(p.constraints.jointMoves[0].moves[1].to, 2u);
    EXPECT_EQ(p.constraints.jointMoves[1].moves[0].edge, 3u);
    EXPECT_EQ(p.constraints.jointMoves[1].time, 3);
    ASSERT_EQ(p.constraints.jointPositions.size(), 1u);
    EXPECT_EQ(p.constraints.jointPositions[0].positions[1].vertex, 2u);
    EXPECT_EQ(p.validationError(), "");
}

TEST(GraphFile, WriteThenParseIsIdentical)
{
    const Problem p = parse(kSample);
    std::ostringstream out;
    GraphFile::write(p, out);
    const Problem q = parse(out.str());
    std::ostringstream again;
    GraphFile::write(q, again);
    EXPECT_EQ(out.str(), again.str());
    EXPECT_EQ(q.graph->numEdges(), p.graph->numEdges());
    EXPECT_DOUBLE_EQ(q.graph->edgeLength(0), 2.5);
    EXPECT_EQ(q.constraints.jointMoves[1].moves[0].edge, 3u);
}

TEST(GraphFile, ErrorsNameTheLineAndField)
{
    EXPECT_EQ(errorOf("vertices 2\nedge 0 5\n"),
              "sample.graph:2: v: 5 is out of range (only 2 defined so far)");
    EXPECT_EQ(errorOf("vertices 2\nedge 0 1 -1\n"),
              "sample.graph:2: capacity: expected a finite number >= 0, got '-1'");
    EXPECT_EQ(errorOf("vertices 2\nagent 0 1 big\n"),
              "sample.graph:2: size: expected a finite number >= 0, got 'big'");
    EXPECT_EQ(errorOf("vertices 2\nedge 1 1\n"),
              "sample.graph:2: v: self-loops are not allowed (waiting is implicit)");
    EXPECT_EQ(errorOf("vertex\nfrobnicate\n"), "sample.graph:2: directive: unknown directive 'frobnicate'");
    EXPECT_EQ(errorOf("objective fastest\n"),
              "sample.graph:1: objective: expected soc or makespan, got 'fastest'");
    EXPECT_EQ(errorOf("vertices 2\nedge 0 1\nagent 0 1\nforbid_joint_move * 0:1-0\n"),
              "sample.graph:4: move: expected <agent>:<from>><to>[@edge], got '0:1-0'");
    EXPECT_EQ(errorOf("vertices 2\nagent 0 1\nforbid_vertex 1 0 3\n"),
              "sample.graph:3: agent: 1 is out of range (only 1 defined so far)");
    EXPECT_EQ(errorOf("vertices 3\nedge 0 1\nagent 0 1\nforbid_joint_move * 0:0>2\n"),
              "sample.graph: problem: forbidden joint move 0: no such edge for the move of agent 0");
    EXPECT_EQ(errorOf("vertices 2 1 1\n"), "sample.graph:1: vertices: usage: vertices <count> [capacity]");
}

TEST(GraphFile, MissingFileIsAParseError)
{
    try
    {
        GraphFile::read("/nonexistent/x.graph");
        FAIL() << "no exception";
    }
    catch (const ParseError& e)
    {
        EXPECT_EQ(e.file(), "/nonexistent/x.graph");
        EXPECT_EQ(e.field(), "file");
    }
}
