#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "ompl_cdr/skeleton/Skeleton.h"
#include "ompl_cdr/skeleton/Workspace.h"

namespace ompl_cdr::skeleton::test
{
inline Box box2(double x0, double y0, double x1, double y1)
{
    Box b;
    b.min = {x0, y0, 0.0};
    b.max = {x1, y1, 0.0};
    return b;
}

inline Workspace workspace2(double x0, double y0, double x1, double y1, std::vector<Box> boxes = {})
{
    Workspace ws;
    ws.dimension = 2;
    ws.bounds = box2(x0, y0, x1, y1);
    ws.boxes = std::move(boxes);
    return ws;
}

/// Every polyline point and vertex lies in free space with the clearance the workspace gives there.
inline void expectClearancesMatch(const Skeleton& skeleton, const Workspace& ws, double tolerance = 1e-3)
{
    for (std::size_t v = 0; v < skeleton.numVertices(); ++v)
    {
        const SkeletonVertex& vertex = skeleton.vertex(v);
        EXPECT_NEAR(vertex.clearance, ws.clearance(vertex.position), tolerance) << "vertex " << v;
        EXPECT_TRUE(ws.isFree(vertex.position)) << "vertex " << v;
    }
    for (std::size_t e = 0; e < skeleton.numEdges(); ++e)
    {
        const SkeletonEdge& edge = skeleton.edge(e);
        for (std::size_t i = 0; i < edge.points.size(); ++i)
        {
            ASSERT_NEAR(edge.clearances[i], ws.clearance(edge.points[i]), tolerance)
                << "edge " << e << " point " << i << " at " << edge.points[i].transpose();
            ASSERT_GT(ws.clearance(edge.points[i]), 0.0) << "edge " << e << " point " << i;
        }
    }
}

/// The "warehouse" of the tests: \a columns x 2 shelf blocks (a cross aisle through the middle),
/// aisles of width \a aisle between the columns and around the blocks.
inline Workspace warehouse(int columns, double aisle, double shelfWidth = 1.0, double shelfLength = 6.0)
{
    const double width = columns * shelfWidth + (columns + 1) * aisle;
    const double height = 2 * shelfLength + 3 * aisle;
    Workspace ws = workspace2(0.0, 0.0, width, height);
    for (int c = 0; c < columns; ++c)
    {
        const double x = aisle + c * (shelfWidth + aisle);
        ws.boxes.push_back(box2(x, aisle, x + shelfWidth, aisle + shelfLength));
        ws.boxes.push_back(box2(x, 2 * aisle + shelfLength, x + shelfWidth, 2 * aisle + 2 * shelfLength));
    }
    return ws;
}
}  // namespace ompl_cdr::skeleton::test
