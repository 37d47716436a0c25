#pragma once

// Shortest paths of a disc among 2D obstacles, as a lower bound: the obstacles are grown by the disc's
// radius with every rounded corner replaced by a polygon inscribed in its arc (vertices on the arc), so
// the grown obstacles are a subset of the true configuration-space obstacles and the visibility-graph
// shortest path among them is never longer than the true shortest path.

#include <Eigen/Core>
#include <chrono>
#include <optional>
#include <vector>

#include "ompl_cdr/skeleton/Workspace.h"

namespace ompl_cdr::detail
{
class VisibilityGraph
{
public:
    using Vec2 = Eigen::Vector2d;
    using Clock = std::chrono::steady_clock;

    /// \brief Grows the obstacles of \a workspace by \a radius; corners get arcs of at most \a arcStep rad
    /// per inscribed chord. Stops at \a deadline (then complete() is false).
    VisibilityGraph(const skeleton::Workspace& workspace, double radius, double arcStep,
                    Clock::time_point deadline);

    /// \brief True if the graph was built before the deadline (only then are distances lower bounds).
    bool complete() const { return complete_; }
    std::size_t vertexCount() const { return nodes_.size(); }

    /// \brief Length of the shortest path from \a a to \a b among the grown obstacles, or nothing if the
    /// deadline passed first or \a b cannot be reached.
    std::optional<double> distance(const Vec2& a, const Vec2& b, Clock::time_point deadline) const;

private:
    struct Poly
    {
        std::vector<Vec2> v;
        Vec2 min, max;
        bool convex{true};
    };
    struct Node
    {
        Vec2 p;
        Vec2 prev, next;         ///< neighbours on its (convex) polygon
        bool tangentTest{true};  ///< false where the vertex touches another polygon: every edge is kept
    };

    void addConvexGrown(const std::vector<Vec2>& ccw, double radius, double arcStep);
    void addPolygon(std::vector<Vec2> v, bool convex);
    void buildGrid();
    void collectNodes();
    void buildEdges(Clock::time_point deadline);
    bool tangent(const Node& n, const Vec2& other) const;
    bool visible(const Vec2& a, const Vec2& b) const;
    bool blocks(const Poly& poly, const Vec2& a, const Vec2& b) const;
    bool strictlyInside(const Vec2& p, const Poly& poly) const;
    bool insideBounds(const Vec2& p) const;

    Vec2 lo_, hi_;  ///< where the disc's centre may be
    double eps_{1e-9};
    std::vector<Poly> polys_;
    std::vector<Node> nodes_;
    std::vector<std::vector<std::pair<int, double>>> adjacency_;
    bool complete_{false};

    // Uniform grid over the bounds: the polygons whose box meets each cell.
    Vec2 gridOrigin_;
    double cell_{1.0};
    int cols_{1}, rows_{1};
    std::vector<std::vector<int>> cells_;
    mutable std::vector<unsigned> stamp_;
    mutable unsigned stampNow_{0};
};
}  // namespace ompl_cdr::detail
