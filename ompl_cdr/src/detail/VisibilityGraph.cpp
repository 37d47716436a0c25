#include "VisibilityGraph.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "ExactGeometry.h"

namespace ompl_cdr::detail
{
namespace
{
using Vec2 = Eigen::Vector2d;

double cross(const Vec2& a, const Vec2& b)
{
    return a.x() * b.y() - a.y() * b.x();
}

double orient(const Vec2& a, const Vec2& b, const Vec2& c)
{
    return cross(b - a, c - a);
}

double signedArea(const std::vector<Vec2>& v)
{
    double area = 0.0;
    for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++)
        area += cross(v[j], v[i]);
    return 0.5 * area;
}

bool isConvexCcw(const std::vector<Vec2>& v)
{
    for (std::size_t i = 0; i < v.size(); ++i)
        if (orient(v[i], v[(i + 1) % v.size()], v[(i + 2) % v.size()]) < 0.0)
            return false;
    return true;
}
}  // namespace

VisibilityGraph::VisibilityGraph(const skeleton::Workspace& workspace, double radius, double arcStep,
                                 Clock::time_point deadline)
{
    lo_ = workspace.bounds.min.head<2>().array() + radius;
    hi_ = workspace.bounds.max.head<2>().array() - radius;
    eps_ = 1e-9 * std::max(1.0, (workspace.bounds.max - workspace.bounds.min).head<2>().norm());
    for (const skeleton::Box& b : workspace.boxes)
        addConvexGrown(
            {{b.min.x(), b.min.y()}, {b.max.x(), b.min.y()}, {b.max.x(), b.max.y()}, {b.min.x(), b.max.y()}},
            radius, arcStep);
    for (const skeleton::Polygon& p : workspace.polygons)
    {
        std::vector<Vec2> v = p.vertices;
        if (v.size() < 3)
            continue;
        if (signedArea(v) < 0.0)
            std::reverse(v.begin(), v.end());
        if (isConvexCcw(v))
        {
            addConvexGrown(v, radius, arcStep);
            continue;
        }
        // A non-convex polygon grown by a disc is the polygon plus every edge grown by the disc.
        addPolygon(v, false);
        if (radius > 0.0)
            for (std::size_t i = 0; i < v.size(); ++i)
                addConvexGrown({v[i], v[(i + 1) % v.size()]}, radius, arcStep);
    }
    buildGrid();
    collectNodes();
    buildEdges(deadline);
}

void VisibilityGraph::addConvexGrown(const std::vector<Vec2>& ccw, double radius, double arcStep)
{
    std::vector<Vec2> grown;
    const std::size_t n = ccw.size();
    for (std::size_t k = 0; k < n; ++k)
    {
        const Vec2& p = ccw[k];
        const Vec2 din = p - ccw[(k + n - 1) % n], dout = ccw[(k + 1) % n] - p;
        if (radius <= 0.0 || din.squaredNorm() == 0.0 || dout.squaredNorm() == 0.0)
        {
            grown.push_back(p);
            continue;
        }
        // Outward normals of the edges into and out of p (counter-clockwise polygon).
        const double a0 = std::atan2(-din.x(), din.y());
        double sweep = std::atan2(-dout.x(), dout.y()) - a0;
        while (sweep < 0.0)
            sweep += 2.0 * M_PI;
        if (n == 2)
            sweep = M_PI;  // a segment: half a circle at each end
        const int m = sweep < 1e-12 ? 0 : std::max(1, static_cast<int>(std::ceil(sweep / arcStep)));
        for (int j = 0; j <= m; ++j)
        {
            const double a = a0 + (m == 0 ? 0.0 : sweep * j / m);
            grown.push_back(p + radius * Vec2(std::cos(a), std::sin(a)));
        }
    }
    addPolygon(std::move(grown), true);
}

void VisibilityGraph::addPolygon(std::vector<Vec2> v, bool convex)
{
    Poly poly;
    poly.v = std::move(v);
    poly.convex = convex;
    poly.min = poly.max = poly.v.front();
    for (const Vec2& p : poly.v)
    {
        poly.min = poly.min.cwiseMin(p);
        poly.max = poly.max.cwiseMax(p);
    }
    polys_.push_back(std::move(poly));
}

void VisibilityGraph::buildGrid()
{
    Vec2 lo = lo_, hi = hi_;
    for (const Poly& p : polys_)
    {
        lo = lo.cwiseMin(p.min);
        hi = hi.cwiseMax(p.max);
    }
    const Vec2 size = (hi - lo).cwiseMax(Vec2(1e-6, 1e-6));
    const double area = size.x() * size.y();
    cell_ = std::sqrt(area / static_cast<double>(std::max<std::size_t>(1, polys_.size())));
    cell_ = std::clamp(cell_, size.maxCoeff() / 512.0, size.maxCoeff());
    gridOrigin_ = lo;
    cols_ = std::max(1, static_cast<int>(std::ceil(size.x() / cell_)));
    rows_ = std::max(1, static_cast<int>(std::ceil(size.y() / cell_)));
    cells_.assign(static_cast<std::size_t>(cols_) * rows_, {});
    auto col = [&](double x)
    { return std::clamp(static_cast<int>(std::floor((x - lo.x()) / cell_)), 0, cols_ - 1); };
    auto row = [&](double y)
    { return std::clamp(static_cast<int>(std::floor((y - lo.y()) / cell_)), 0, rows_ - 1); };
    for (std::size_t k = 0; k < polys_.size(); ++k)
        for (int r = row(polys_[k].min.y() - eps_); r <= row(polys_[k].max.y() + eps_); ++r)
            for (int c = col(polys_[k].min.x() - eps_); c <= col(polys_[k].max.x() + eps_); ++c)
                cells_[static_cast<std::size_t>(r) * cols_ + c].push_back(static_cast<int>(k));
    stamp_.assign(polys_.size(), 0);
}

bool VisibilityGraph::strictlyInside(const Vec2& p, const Poly& poly) const
{
    if ((p.array() < poly.min.array()).any() || (p.array() > poly.max.array()).any())
        return false;
    bool inside = false;
    const auto& v = poly.v;
    for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++)
        if ((v[i].y() > p.y()) != (v[j].y() > p.y()) &&
            p.x() < (v[j].x() - v[i].x()) * (p.y() - v[i].y()) / (v[j].y() - v[i].y()) + v[i].x())
            inside = !inside;
    if (!inside)
        return false;
    for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++)
        if (exact::pointSegmentDistance(p, v[j], v[i]) <= eps_)
            return false;
    return true;
}

bool VisibilityGraph::insideBounds(const Vec2& p) const
{
    return (p.array() >= lo_.array() - eps_).all() && (p.array() <= hi_.array() + eps_).all();
}

void VisibilityGraph::collectNodes()
{
    // Only vertices of the convex pieces can be where a shortest path bends; those inside another piece or
    // outside the bounds are not in free space.
    for (std::size_t k = 0; k < polys_.size(); ++k)
    {
        const Poly& poly = polys_[k];
        if (!poly.convex)
            continue;
        const std::size_t n = poly.v.size();
        for (std::size_t i = 0; i < n; ++i)
        {
            const Vec2& p = poly.v[i];
            if (!insideBounds(p))
                continue;
            const int c =
                std::clamp(static_cast<int>(std::floor((p.x() - gridOrigin_.x()) / cell_)), 0, cols_ - 1);
            const int r =
                std::clamp(static_cast<int>(std::floor((p.y() - gridOrigin_.y()) / cell_)), 0, rows_ - 1);
            bool free = true, touches = false;
            for (int other : cells_[static_cast<std::size_t>(r) * cols_ + c])
            {
                if (other == static_cast<int>(k))
                    continue;
                const Poly& q = polys_[other];
                if (strictlyInside(p, q))
                {
                    free = false;
                    break;
                }
                if ((p.array() >= q.min.array() - eps_).all() && (p.array() <= q.max.array() + eps_).all())
                    for (std::size_t a = 0, b = q.v.size() - 1; a < q.v.size() && !touches; b = a++)
                        touches = exact::pointSegmentDistance(p, q.v[b], q.v[a]) <= 1e3 * eps_;
            }
            if (free)
                nodes_.push_back({p, poly.v[(i + n - 1) % n], poly.v[(i + 1) % n], !touches});
        }
    }
}

bool VisibilityGraph::tangent(const Node& n, const Vec2& other) const
{
    if (!n.tangentTest)
        return true;
    const Vec2 w = other - n.p;
    const double lw = w.norm();
    if (lw <= eps_)
        return true;
    // The line through n and other supports n's polygon: both polygon neighbours on one side (lenient:
    // keeping an edge too many only costs time).
    const double a = cross(w, n.prev - n.p) / (lw * std::max(eps_, (n.prev - n.p).norm()));
    const double b = cross(w, n.next - n.p) / (lw * std::max(eps_, (n.next - n.p).norm()));
    return !((a > 1e-9 && b < -1e-9) || (a < -1e-9 && b > 1e-9));
}

bool VisibilityGraph::blocks(const Poly& poly, const Vec2& a, const Vec2& b) const
{
    if (std::max(a.x(), b.x()) < poly.min.x() || std::min(a.x(), b.x()) > poly.max.x() ||
        std::max(a.y(), b.y()) < poly.min.y() || std::min(a.y(), b.y()) > poly.max.y())
        return false;
    const auto& v = poly.v;
    const Vec2 ab = b - a;
    const double len = ab.norm();
    if (len <= eps_)
        return false;
    // A proper crossing of an edge enters the interior. Tolerances only ever let a segment through:
    // a bound that misses a blocker stays a bound.
    std::vector<double> cuts{0.0, 1.0};
    for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++)
    {
        const Vec2 &c = v[j], &d = v[i];
        const double cd = (d - c).norm();
        const double o1 = orient(a, b, c) / len, o2 = orient(a, b, d) / len;
        const double o3 = cd > 0.0 ? orient(c, d, a) / cd : 0.0, o4 = cd > 0.0 ? orient(c, d, b) / cd : 0.0;
        const double tol = 1e3 * eps_;
        if (((o1 > tol && o2 < -tol) || (o1 < -tol && o2 > tol)) &&
            ((o3 > tol && o4 < -tol) || (o3 < -tol && o4 > tol)))
            return true;
        if (std::abs(o1) <= tol)
        {
            const double t = (c - a).dot(ab) / (len * len);
            if (t > 0.0 && t < 1.0)
                cuts.push_back(t);
        }
    }
    // Otherwise the segment is inside or outside between the polygon vertices it touches.
    std::sort(cuts.begin(), cuts.end());
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k)
        if (cuts[k + 1] - cuts[k] > 1e-9 && strictlyInside(a + 0.5 * (cuts[k] + cuts[k + 1]) * ab, poly))
            return true;
    return false;
}

bool VisibilityGraph::visible(const Vec2& a, const Vec2& b) const
{
    if (++stampNow_ == 0)
    {
        std::fill(stamp_.begin(), stamp_.end(), 0u);
        stampNow_ = 1;
    }
    auto cellOf = [&](const Vec2& p, int& c, int& r)
    {
        c = std::clamp(static_cast<int>(std::floor((p.x() - gridOrigin_.x()) / cell_)), 0, cols_ - 1);
        r = std::clamp(static_cast<int>(std::floor((p.y() - gridOrigin_.y()) / cell_)), 0, rows_ - 1);
    };
    int c, r, ce, re;
    cellOf(a, c, r);
    cellOf(b, ce, re);
    const Vec2 d = b - a;
    const int sc = d.x() > 0 ? 1 : -1, sr = d.y() > 0 ? 1 : -1;
    const double inf = std::numeric_limits<double>::infinity();
    double tx = d.x() != 0.0 ? (gridOrigin_.x() + (c + (sc > 0 ? 1 : 0)) * cell_ - a.x()) / d.x() : inf;
    double ty = d.y() != 0.0 ? (gridOrigin_.y() + (r + (sr > 0 ? 1 : 0)) * cell_ - a.y()) / d.y() : inf;
    const double dx = d.x() != 0.0 ? cell_ / std::abs(d.x()) : inf,
                 dy = d.y() != 0.0 ? cell_ / std::abs(d.y()) : inf;
    for (int guard = 0; guard < cols_ + rows_ + 4; ++guard)
    {
        for (int k : cells_[static_cast<std::size_t>(r) * cols_ + c])
        {
            if (stamp_[k] == stampNow_)
                continue;
            stamp_[k] = stampNow_;
            if (blocks(polys_[k], a, b))
                return false;
        }
        if (c == ce && r == re)
            break;
        if (tx < ty)
        {
            c += sc;
            tx += dx;
        }
        else
        {
            r += sr;
            ty += dy;
        }
        if (c < 0 || c >= cols_ || r < 0 || r >= rows_)
            break;
    }
    return true;
}

void VisibilityGraph::buildEdges(Clock::time_point deadline)
{
    adjacency_.assign(nodes_.size(), {});
    for (std::size_t u = 0; u < nodes_.size(); ++u)
    {
        if ((u & 31) == 0 && Clock::now() > deadline)
            return;
        for (std::size_t v = u + 1; v < nodes_.size(); ++v)
        {
            if (!tangent(nodes_[u], nodes_[v].p) || !tangent(nodes_[v], nodes_[u].p) ||
                !visible(nodes_[u].p, nodes_[v].p))
                continue;
            const double w = (nodes_[u].p - nodes_[v].p).norm();
            adjacency_[u].push_back({static_cast<int>(v), w});
            adjacency_[v].push_back({static_cast<int>(u), w});
        }
    }
    complete_ = true;
}

std::optional<double> VisibilityGraph::distance(const Vec2& a, const Vec2& b,
                                                Clock::time_point deadline) const
{
    if (!complete_)
        return std::nullopt;
    if (visible(a, b))
        return (b - a).norm();
    const int n = static_cast<int>(nodes_.size());
    std::vector<char> seesGoal(nodes_.size(), 0);
    std::vector<double> g(nodes_.size(), std::numeric_limits<double>::infinity());
    using Entry = std::pair<double, int>;  // (f, node)
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
    for (int v = 0; v < n; ++v)
    {
        if ((v & 63) == 0 && Clock::now() > deadline)
            return std::nullopt;
        seesGoal[v] = tangent(nodes_[v], b) && visible(nodes_[v].p, b);
        if (tangent(nodes_[v], a) && visible(a, nodes_[v].p))
        {
            g[v] = (nodes_[v].p - a).norm();
            open.push({g[v] + (b - nodes_[v].p).norm(), v});
        }
    }
    double best = std::numeric_limits<double>::infinity();
    std::size_t pops = 0;
    while (!open.empty())
    {
        const auto [f, u] = open.top();
        open.pop();
        if (f >= best)
            break;
        if ((++pops & 255) == 0 && Clock::now() > deadline)
            return std::nullopt;
        const double gu = g[u];
        if (f > gu + (b - nodes_[u].p).norm() + 1e-12)
            continue;  // stale entry
        if (seesGoal[u])
            best = std::min(best, gu + (b - nodes_[u].p).norm());
        for (const auto& [v, w] : adjacency_[u])
            if (gu + w < g[v])
            {
                g[v] = gu + w;
                open.push({g[v] + (b - nodes_[v].p).norm(), v});
            }
    }
    if (!std::isfinite(best))
        return std::nullopt;
    return best;
}
}  // namespace ompl_cdr::detail
