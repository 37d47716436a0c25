#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>

#include "SkeletonTestUtil.h"
#include "ompl_cdr/skeleton/MedialAxis2D.h"
#include "ompl_cdr/skeleton/QuerySkeleton.h"
#include "ompl_cdr/skeleton/SkeletonIO.h"
#include "ompl_cdr/skeleton/SkeletonSvg.h"

using namespace ompl_cdr::skeleton;
using namespace ompl_cdr::skeleton::test;

namespace
{
std::string errorOf(const std::string& text)
{
    std::istringstream in(text);
    try
    {
        loadSkeleton(in, "test.skel");
    }
    catch (const SkeletonIOError& e)
    {
        return e.what();
    }
    return "";
}
}  // namespace

TEST(SkeletonIO, SaveThenLoadIsIdentical)
{
    Workspace ws = warehouse(3, 1.3);
    Polygon triangle;
    triangle.vertices = {{0.4, 0.4}, {1.0, 0.5}, {0.6, 1.0}};
    ws.polygons.push_back(triangle);  // curved edges: many sampled points with arbitrary digits
    const Skeleton s = computeMedialAxis2D(ws);
    ASSERT_GT(s.numEdges(), 10u);
    std::stringstream buffer;
    saveSkeleton(s, buffer);
    const Skeleton loaded = loadSkeleton(buffer, "buffer");
    EXPECT_TRUE(loaded == s);
    for (std::size_t e = 0; e < s.numEdges(); ++e)
        EXPECT_EQ(loaded.edge(e).arcLengths, s.edge(e).arcLengths);

    const std::string path = std::string(OMPL_CDR_BINARY_DIR) + "/test_skeleton_io.skel";
    saveSkeleton(s, path);
    EXPECT_TRUE(loadSkeleton(path) == s);
    std::remove(path.c_str());

    Skeleton three(3);
    three.addVertex({1, 2, 3}, 0.25);
    three.addVertex({1, 2, 4}, 0.5);
    three.addEdge(0, 1, {{1, 2, 3}, {1.1, 2, 3.5}, {1, 2, 4}}, {0.25, 0.3, 0.5});
    std::stringstream b3;
    saveSkeleton(three, b3);
    EXPECT_TRUE(loadSkeleton(b3) == three);
}

TEST(SkeletonIO, BadFilesNameFileLineAndProblem)
{
    EXPECT_NE(errorOf("").find("test.skel:0: unexpected end of file"), std::string::npos) << errorOf("");
    EXPECT_NE(errorOf("skeleton 1\n").find("test.skel:1: expected 'ompl_cdr_skeleton'"), std::string::npos);
    EXPECT_NE(errorOf("ompl_cdr_skeleton 2\n").find("unsupported version"), std::string::npos);
    const std::string head = "ompl_cdr_skeleton 1\n# a comment\ndimension 2\nvertices 2\n0 0 0 1\n1 0 0 1\n";
    EXPECT_NE(
        errorOf(head + "edges 1\n0 5 2\n0 0 0 1\n1 0 0 1\n").find("test.skel:8: edge 0 refers to a vertex"),
        std::string::npos);
    EXPECT_NE(errorOf(head + "edges 1\n0 1 2\n0 0 0 1\n1 zero 0 1\n")
                  .find("test.skel:10: y is not a finite number"),
              std::string::npos);
    EXPECT_NE(errorOf(head + "edges 1\n0 1 1\n0 0 0 1\n").find("at least 2 points"), std::string::npos);
    EXPECT_NE(errorOf(head + "edges 0\nextra\n").find("unexpected content"), std::string::npos);
    EXPECT_NE(errorOf(head + "edges 1\n0 1 2\n0 0 0 1\n").find("unexpected end of file"), std::string::npos);
    EXPECT_NE(errorOf("ompl_cdr_skeleton 1\ndimension 4\n").find("dimension must be 2 or 3"),
              std::string::npos);
    EXPECT_NE(errorOf(head.substr(0, head.size() - 8) + "0 0 0 -1\n").find("clearance must not be negative"),
              std::string::npos);
    EXPECT_EQ(errorOf(head + "edges 0\n"), "");
    EXPECT_THROW(loadSkeleton("/nonexistent/dir/file.skel"), SkeletonIOError);
}

TEST(SkeletonSvg, DrawsWorkspaceSkeletonAndLegend)
{
    const Workspace ws = workspace2(0, 0, 10, 10, {box2(2, 2, 8, 8)});
    const Skeleton s = computeMedialAxis2D(ws);
    const QuerySkeleton q(s, {1, 5, 0}, {9, 5, 0});
    SkeletonSvgOptions options;
    options.query = &q;
    options.markers.push_back({{1, 5, 0}, 0.15, "blue", true, "start"});
    options.title = "ring";
    const std::string svg = skeletonSvg(ws, s, options);
    EXPECT_EQ(svg.rfind("<svg", 0), 0u);
    EXPECT_NE(svg.find("</svg>"), std::string::npos);
    auto count = [&](const std::string& what)
    {
        std::size_t n = 0;
        for (std::size_t at = svg.find(what); at != std::string::npos; at = svg.find(what, at + 1))
            ++n;
        return n;
    };
    EXPECT_EQ(count("class=\"edge\""), s.numEdges());
    EXPECT_EQ(count("class=\"vertex\""), s.numVertices());
    EXPECT_EQ(count("class=\"obstacle\""), 1u);
    EXPECT_EQ(count("class=\"query\""), q.numEdges());
    EXPECT_EQ(count("class=\"marker\""), 1u);
    EXPECT_NE(svg.find(">start</text>"), std::string::npos);
    // y is flipped: the obstacle's top (y = 8) is 2 m below the picture's top edge (20 px margin).
    EXPECT_NE(svg.find("class=\"obstacle\" x=\"220.00\" y=\"220.00\" width=\"600.00\""), std::string::npos);
}
