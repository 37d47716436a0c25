#include "ompl_cdr/skeleton/MedialAxis2D.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <string>
#include <tuple>
#include <vector>

#include <boost/polygon/polygon.hpp>
#include <boost/polygon/segment_utils.hpp>
#include <boost/polygon/voronoi.hpp>

namespace ompl_cdr::skeleton
{
namespace
{
namespace bp = boost::polygon;
using IntPoint = bp::point_data<int>;
using IntSegment = bp::segment_data<int>;
using IntPolygon = bp::polygon_data<int>;
using IntRegion = bp::polygon_with_holes_data<int>;
using IntPolygonSet = bp::polygon_set_data<int>;
using Voronoi = bp::voronoi_diagram<double>;
using Clock = std::chrono::steady_clock;

constexpr std::size_t npos = std::numeric_limits<std::size_t>::max();

double secondsSince(Clock::time_point start)
{
    return std::chrono::duration<double>(Clock::now() - start).count();
}

struct Vec2
{
    double x, y;
};

Vec2 toVec(const IntPoint& p)
{
    return {static_cast<double>(p.x()), static_cast<double>(p.y())};
}

double distance(const Vec2& a, const Vec2& b)
{
    return std::hypot(a.x - b.x, a.y - b.y);
}

double segmentDistance(const Vec2& p, const Vec2& a, const Vec2& b)
{
    const double dx = b.x - a.x, dy = b.y - a.y;
    const double len2 = dx * dx + dy * dy;
    const double t = len2 > 0.0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
    return std::hypot(a.x + t * dx - p.x, a.y + t * dy - p.y);
}

/// Maps metres to the integer grid Boost.Polygon works on, and back.
struct Grid
{
    double originX, originY, resolution;

    int snapCoordinate(double v, double origin) const
    {
        return static_cast<int>(std::llround((v - origin) / resolution));
    }
    IntPoint snap(double x, double y) const
    {
        return IntPoint(snapCoordinate(x, originX), snapCoordinate(y, originY));
    }
    Eigen::Vector3d toWorld(const Vec2& p) const
    {
        return {originX + resolution * p.x, originY + resolution * p.y, 0.0};
    }
};

void checkFinite(double v, const char* what)
{
    if (!std::isfinite(v))
        throw std::invalid_argument(std::string("MedialAxis2D: non-finite coordinate in ") + what);
}

/// A closed ring without repeated or collinear consecutive vertices (collinear ones would only add
/// zero-clearance Voronoi spurs).
template <typename It>
std::vector<IntPoint> cleanRing(It begin, It end)
{
    std::vector<IntPoint> ring(begin, end);
    if (ring.size() > 1 && ring.front() == ring.back())
        ring.pop_back();
    bool changed = true;
    while (changed && ring.size() >= 3)
    {
        changed = false;
        std::vector<IntPoint> out;
        const std::size_t n = ring.size();
        for (std::size_t i = 0; i < n; ++i)
        {
            const IntPoint& prev = ring[(i + n - 1) % n];
            const IntPoint& cur = ring[i];
            const IntPoint& next = ring[(i + 1) % n];
            const std::int64_t cross = static_cast<std::int64_t>(cur.x() - prev.x()) * (next.y() - prev.y()) -
                                       static_cast<std::int64_t>(cur.y() - prev.y()) * (next.x() - prev.x());
            if (cur == prev || cross == 0)
            {
                changed = true;
                continue;
            }
            out.push_back(cur);
        }
        // Removing vertices one pass at a time keeps each decision local; repeat until stable.
        ring.swap(out);
    }
    if (ring.size() < 3)
        ring.clear();
    return ring;
}

/// \a polygon clipped to the box [lo, hi] (Sutherland-Hodgman, one box side at a time).
std::vector<Eigen::Vector2d> clipToBox(std::vector<Eigen::Vector2d> polygon, const Eigen::Vector2d& lo,
                                       const Eigen::Vector2d& hi)
{
    for (int side = 0; side < 4 && !polygon.empty(); ++side)
    {
        const int axis = side % 2;
        const bool lower = side < 2;
        const double limit = lower ? lo[axis] : hi[axis];
        auto inside = [&](const Eigen::Vector2d& p) { return lower ? p[axis] >= limit : p[axis] <= limit; };
        std::vector<Eigen::Vector2d> out;
        for (std::size_t i = 0; i < polygon.size(); ++i)
        {
            const Eigen::Vector2d& a = polygon[i];
            const Eigen::Vector2d& b = polygon[(i + 1) % polygon.size()];
            if (inside(a))
                out.push_back(a);
            if (inside(a) != inside(b))
                out.push_back(a + (limit - a[axis]) / (b[axis] - a[axis]) * (b - a));
        }
        polygon.swap(out);
    }
    return polygon;
}

/// Point-in-free-space by ray crossing over the boundary segments, with horizontal strips so a query
/// looks only at the segments spanning its y.
class CrossingTest
{
public:
    explicit CrossingTest(const std::vector<IntSegment>& segments)
    {
        double yMin = std::numeric_limits<double>::infinity(), yMax = -yMin;
        for (const IntSegment& s : segments)
        {
            const Vec2 a = toVec(bp::low(s)), b = toVec(bp::high(s));
            if (a.y == b.y)
                continue;  // horizontal segments never cross a horizontal ray under the half-open rule
            segments_.push_back({a, b});
            yMin = std::min({yMin, a.y, b.y});
            yMax = std::max({yMax, a.y, b.y});
        }
        if (segments_.empty())
            return;
        const std::size_t count = std::clamp<std::size_t>(segments_.size() / 2, 1, 4096);
        y0_ = yMin;
        height_ = std::max((yMax - yMin) / static_cast<double>(count), 1e-9);
        strips_.resize(count);
        for (std::size_t i = 0; i < segments_.size(); ++i)
        {
            const auto [a, b] = segments_[i];
            const std::size_t lo = strip(std::min(a.y, b.y)), hi = strip(std::max(a.y, b.y));
            for (std::size_t k = lo; k <= hi; ++k)
                strips_[k].push_back(static_cast<std::uint32_t>(i));
        }
    }

    bool inside(const Vec2& p) const
    {
        if (strips_.empty() || p.y < y0_ || p.y > y0_ + height_ * static_cast<double>(strips_.size()))
            return false;
        bool in = false;
        for (std::uint32_t i : strips_[strip(p.y)])
        {
            const auto& [a, b] = segments_[i];
            if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x)
                in = !in;
        }
        return in;
    }

private:
    std::size_t strip(double y) const
    {
        const double k = std::floor((y - y0_) / height_);
        return static_cast<std::size_t>(std::clamp(k, 0.0, static_cast<double>(strips_.size() - 1)));
    }

    std::vector<std::pair<Vec2, Vec2>> segments_;
    std::vector<std::vector<std::uint32_t>> strips_;
    double y0_{0.0}, height_{1.0};
};

/// The site of a Voronoi cell: a segment or one endpoint of a segment.
struct Site
{
    bool isPoint;
    Vec2 a, b;  // the point (a), or the segment a-b

    double distanceTo(const Vec2& p) const { return isPoint ? distance(p, a) : segmentDistance(p, a, b); }
};

Site siteOf(const Voronoi::cell_type& cell, const std::vector<IntSegment>& segments)
{
    const IntSegment& s = segments[cell.source_index()];
    if (cell.contains_point())
    {
        const IntPoint& p =
            cell.source_category() == bp::SOURCE_CATEGORY_SEGMENT_START_POINT ? bp::low(s) : bp::high(s);
        return {true, toVec(p), toVec(p)};
    }
    return {false, toVec(bp::low(s)), toVec(bp::high(s))};
}

/// Samples of a Voronoi edge from vertex0 to vertex1 with the clearance at each (grid units).
struct Sampled
{
    std::vector<Vec2> points;
    std::vector<double> clearances;
};

/// Parameters t (arc length along a line through \a origin with direction \a u) at which to sample a
/// curve whose clearance is quadratic-like around \a apex with minimum \a h (curvature and clearance's
/// second derivative at most 1 / h): uniform steps of sqrt(4 h tol) keep the chord's deviation and
/// the error of the interpolated clearance each under tol / 2, so a point interpolated between two
/// samples has a clearance off by less than tol. The apex is added if it lies strictly inside.
std::vector<double> sampleParameters(double t0, double t1, double apex, double h, double tolerance)
{
    std::vector<double> ts;
    const double step = std::max(std::sqrt(4.0 * std::max(h, 1e-12) * tolerance), 1e-9);
    const std::size_t pieces = std::min<std::size_t>(
        2000, std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(std::abs(t1 - t0) / step))));
    for (std::size_t k = 0; k <= pieces; ++k)
        ts.push_back(t0 + (t1 - t0) * static_cast<double>(k) / static_cast<double>(pieces));
    const double lo = std::min(t0, t1), hi = std::max(t0, t1);
    if (apex > lo && apex < hi)
    {
        ts.push_back(apex);
        std::sort(ts.begin(), ts.end());
        if (t0 > t1)
            std::reverse(ts.begin(), ts.end());
    }
    return ts;
}

Sampled sampleEdge(const Voronoi::edge_type& edge, const std::vector<IntSegment>& segments, double tolerance)
{
    const Vec2 v0{edge.vertex0()->x(), edge.vertex0()->y()};
    const Vec2 v1{edge.vertex1()->x(), edge.vertex1()->y()};
    const Site s1 = siteOf(*edge.cell(), segments);
    const Site s2 = siteOf(*edge.twin()->cell(), segments);
    Sampled out;

    if (edge.is_curved())
    {
        // A parabola: the points equidistant from point site P and the line of segment site AB.
        const Site& point = s1.isPoint ? s1 : s2;
        const Site& segment = s1.isPoint ? s2 : s1;
        const Vec2 a = segment.a;
        const double len = distance(segment.a, segment.b);
        const Vec2 u{(segment.b.x - a.x) / len, (segment.b.y - a.y) / len};
        const Vec2 P = point.a;
        const double tP = (P.x - a.x) * u.x + (P.y - a.y) * u.y;
        Vec2 n{P.x - (a.x + tP * u.x), P.y - (a.y + tP * u.y)};
        const double hP = std::hypot(n.x, n.y);
        n = {n.x / hP, n.y / hP};
        auto param = [&](const Vec2& q) { return (q.x - a.x) * u.x + (q.y - a.y) * u.y; };
        const std::vector<double> ts = sampleParameters(param(v0), param(v1), tP, hP / 2.0, tolerance);
        for (std::size_t k = 0; k < ts.size(); ++k)
        {
            Vec2 q;
            if (k == 0)
                q = v0;  // exact vertex coordinates so edges meet at shared vertices
            else if (k + 1 == ts.size())
                q = v1;
            else
            {
                const double t = ts[k];
                const double d = ((t - tP) * (t - tP) + hP * hP) / (2.0 * hP);
                q = {a.x + t * u.x + d * n.x, a.y + t * u.y + d * n.y};
            }
            out.points.push_back(q);
            out.clearances.push_back(distance(q, P));
        }
        return out;
    }

    if (s1.isPoint && s2.isPoint)
    {
        // Bisector of two points: clearance sqrt(h^2 + s^2) is not linear, and its minimum (the
        // doorway between two corners) is at the sites' midpoint if that lies on the edge.
        const double len = distance(v0, v1);
        const Vec2 u = len > 0.0 ? Vec2{(v1.x - v0.x) / len, (v1.y - v0.y) / len} : Vec2{1.0, 0.0};
        const Vec2 mid{(s1.a.x + s2.a.x) / 2.0, (s1.a.y + s2.a.y) / 2.0};
        const double tMid = (mid.x - v0.x) * u.x + (mid.y - v0.y) * u.y;
        const std::vector<double> ts =
            sampleParameters(0.0, len, tMid, distance(s1.a, s2.a) / 2.0, tolerance);
        for (std::size_t k = 0; k < ts.size(); ++k)
        {
            const Vec2 q = k == 0               ? v0
                           : k + 1 == ts.size() ? v1
                                                : Vec2{v0.x + ts[k] * u.x, v0.y + ts[k] * u.y};
            out.points.push_back(q);
            out.clearances.push_back(distance(q, s1.a));
        }
        return out;
    }

    // Involving a segment site: clearance is linear along the edge.
    const Site& segment = s1.isPoint ? s2 : s1;
    out.points = {v0, v1};
    out.clearances = {segment.distanceTo(v0), segment.distanceTo(v1)};
    return out;
}

/// Union-find for contracting zero-length Voronoi edges (degenerate vertices of degree > 3).
struct DisjointSets
{
    std::vector<std::size_t> parent;
    explicit DisjointSets(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
    std::size_t find(std::size_t v)
    {
        while (parent[v] != v)
            v = parent[v] = parent[parent[v]];
        return v;
    }
    void unite(std::size_t a, std::size_t b)
    {
        a = find(a);
        b = find(b);
        if (a != b)
            parent[std::max(a, b)] = std::min(a, b);
    }
};
}  // namespace

Skeleton MedialAxis2D::compute(const Workspace& workspace, MedialAxis2DStats* stats) const
{
    if (workspace.dimension != 2)
        throw std::invalid_argument("MedialAxis2D: workspace dimension is " +
                                    std::to_string(workspace.dimension) + ", expected 2");
    const Box& bounds = workspace.bounds;
    for (int i = 0; i < 2; ++i)
    {
        checkFinite(bounds.min[i], "bounds");
        checkFinite(bounds.max[i], "bounds");
    }
    if (!(bounds.max.x() > bounds.min.x() && bounds.max.y() > bounds.min.y()))
        throw std::invalid_argument(
            "MedialAxis2D: workspace bounds are empty (max must exceed min in x and y)");
    if (!(options_.resolution > 0.0) || !(options_.arcTolerance > 0.0))
        throw std::invalid_argument("MedialAxis2D: resolution and arcTolerance must be positive");

    const auto start = Clock::now();
    MedialAxis2DStats localStats;
    MedialAxis2DStats& st = stats ? *stats : localStats;
    st = MedialAxis2DStats{};

    const double extent = std::max(bounds.max.x() - bounds.min.x(), bounds.max.y() - bounds.min.y());
    const Grid grid{bounds.min.x(), bounds.min.y(), std::max(options_.resolution, extent / double(1 << 28))};
    st.resolution = grid.resolution;

    // ---- free space = bounds minus the union of the obstacles, on the integer grid ----
    using namespace boost::polygon::operators;
    IntPolygonSet obstacles;
    for (std::size_t i = 0; i < workspace.boxes.size(); ++i)
    {
        const Box& box = workspace.boxes[i];
        for (int k = 0; k < 2; ++k)
        {
            checkFinite(box.min[k], "a box obstacle");
            checkFinite(box.max[k], "a box obstacle");
        }
        const IntPoint lo = grid.snap(std::max(box.min.x(), bounds.min.x() - extent),
                                      std::max(box.min.y(), bounds.min.y() - extent));
        const IntPoint hi = grid.snap(std::min(box.max.x(), bounds.max.x() + extent),
                                      std::min(box.max.y(), bounds.max.y() + extent));
        if (hi.x() > lo.x() && hi.y() > lo.y())
            obstacles.insert(bp::rectangle_data<int>(lo.x(), lo.y(), hi.x(), hi.y()));
    }
    for (std::size_t i = 0; i < workspace.polygons.size(); ++i)
    {
        const Polygon& polygon = workspace.polygons[i];
        if (polygon.vertices.size() < 3)
            throw std::invalid_argument("MedialAxis2D: polygon obstacle " + std::to_string(i) + " has " +
                                        std::to_string(polygon.vertices.size()) +
                                        " vertices, needs at least 3");
        for (const Eigen::Vector2d& v : polygon.vertices)
        {
            checkFinite(v.x(), "a polygon obstacle");
            checkFinite(v.y(), "a polygon obstacle");
        }
        // Only what is near the bounds matters, and the grid must not overflow: clip to the bounds
        // grown by their extent (Sutherland-Hodgman; exact for any simple polygon against a box, the
        // slivers it may leave along the clip lines lie far outside the bounds).
        const std::vector<Eigen::Vector2d> clipped =
            clipToBox(polygon.vertices, {bounds.min.x() - extent, bounds.min.y() - extent},
                      {bounds.max.x() + extent, bounds.max.y() + extent});
        std::vector<IntPoint> ring;
        for (const Eigen::Vector2d& v : clipped)
            ring.push_back(grid.snap(v.x(), v.y()));
        ring = cleanRing(ring.begin(), ring.end());
        if (ring.size() >= 3)
        {
            IntPolygon p;
            p.set(ring.begin(), ring.end());
            obstacles.insert(p);
        }
    }
    const IntPoint boundsHi = grid.snap(bounds.max.x(), bounds.max.y());
    IntPolygonSet free;
    free.insert(bp::rectangle_data<int>(0, 0, boundsHi.x(), boundsHi.y()));
    free -= obstacles;
    std::vector<IntRegion> regions;
    free.get(regions);

    std::vector<IntSegment> segments;
    auto addRing = [&](const std::vector<IntPoint>& ring)
    {
        for (std::size_t i = 0; i < ring.size(); ++i)
            segments.emplace_back(ring[i], ring[(i + 1) % ring.size()]);
    };
    for (const IntRegion& region : regions)
    {
        const std::size_t before = segments.size();
        addRing(cleanRing(region.begin(), region.end()));
        if (segments.size() > before)
            ++st.freeRegions;
        for (auto hole = region.begin_holes(); hole != region.end_holes(); ++hole)
        {
            const std::size_t beforeHole = segments.size();
            addRing(cleanRing(hole->begin(), hole->end()));
            if (segments.size() > beforeHole)
                ++st.holes;
        }
    }
    // The union's rings meet only at vertices, but snapping its intersection points to the grid could
    // in principle make two boundary segments cross; the Voronoi builder's input must not. Splitting
    // at every intersection guarantees it (and changes nothing when there is none).
    {
        std::vector<IntSegment> split;
        bp::intersect_segments(split, segments.begin(), segments.end());
        for (IntSegment& seg : split)
            if (bp::high(seg) < bp::low(seg))
                seg = IntSegment(bp::high(seg), bp::low(seg));
        auto less = [](const IntSegment& a, const IntSegment& b)
        {
            return std::make_tuple(bp::low(a).x(), bp::low(a).y(), bp::high(a).x(), bp::high(a).y()) <
                   std::make_tuple(bp::low(b).x(), bp::low(b).y(), bp::high(b).x(), bp::high(b).y());
        };
        std::sort(split.begin(), split.end(), less);
        split.erase(std::unique(split.begin(), split.end()), split.end());
        split.erase(std::remove_if(split.begin(), split.end(),
                                   [](const IntSegment& seg) { return bp::low(seg) == bp::high(seg); }),
                    split.end());
        segments.swap(split);
    }
    st.inputSegments = segments.size();
    st.unionSeconds = secondsSince(start);
    checkTermination(options_.terminate, "the obstacle union");

    // ---- Voronoi diagram of the boundary segments ----
    const auto voronoiStart = Clock::now();
    Voronoi vd;
    bp::construct_voronoi(segments.begin(), segments.end(), &vd);
    st.voronoiSeconds = secondsSince(voronoiStart);
    checkTermination(options_.terminate, "the Voronoi diagram");

    // ---- keep primary finite edges inside free space; sample them ----
    const auto graphStart = Clock::now();
    const CrossingTest crossing(segments);
    const double tolerance = options_.arcTolerance / grid.resolution;
    const Voronoi::vertex_type* firstVertex = vd.vertices().empty() ? nullptr : &vd.vertices().front();
    auto vertexIndex = [&](const Voronoi::vertex_type* v)
    { return static_cast<std::size_t>(v - firstVertex); };

    struct RawEdge
    {
        std::size_t v0, v1;
        Sampled samples;
        double length;
    };
    std::vector<RawEdge> raw;
    for (const Voronoi::edge_type& edge : vd.edges())
    {
        if (edge.twin() < &edge)
            continue;  // each twin pair once
        if (++st.voronoiEdges % 1024 == 0)
            checkTermination(options_.terminate, "the sampling of the Voronoi edges");
        if (!edge.is_primary() || !edge.is_finite())
            continue;
        Sampled samples = sampleEdge(edge, segments, tolerance);
        // A Voronoi edge never crosses an input segment, so one interior point tells on which side it lies.
        const std::size_t mid = samples.points.size() / 2;
        Vec2 probe = samples.points[mid];
        double probeClearance = samples.clearances[mid];
        if (samples.points.size() == 2)
        {
            probe = {(samples.points[0].x + samples.points[1].x) / 2.0,
                     (samples.points[0].y + samples.points[1].y) / 2.0};
            probeClearance = siteOf(*edge.cell(), segments).distanceTo(probe);
        }
        if (!(probeClearance > 1e-7) || !crossing.inside(probe))
            continue;
        double length = 0.0;
        for (std::size_t k = 1; k < samples.points.size(); ++k)
            length += distance(samples.points[k - 1], samples.points[k]);
        raw.push_back({vertexIndex(edge.vertex0()), vertexIndex(edge.vertex1()), std::move(samples), length});
    }
    st.keptEdges = raw.size();

    // Contract zero-length edges: several Voronoi vertices at one place are one skeleton vertex.
    DisjointSets sets(vd.vertices().size());
    for (const RawEdge& e : raw)
        if (e.length < 1e-6)
            sets.unite(e.v0, e.v1);

    Skeleton graph(2);
    std::vector<std::size_t> index(vd.vertices().size(), npos);
    auto vertexFor = [&](std::size_t v, const Vec2& position, double clearance)
    {
        const std::size_t root = sets.find(v);
        if (index[root] == npos)
            index[root] = graph.addVertex(grid.toWorld(position), clearance * grid.resolution);
        return index[root];
    };
    for (const RawEdge& e : raw)
    {
        if (e.length < 1e-6)
            continue;
        const std::size_t a = vertexFor(e.v0, e.samples.points.front(), e.samples.clearances.front());
        const std::size_t b = vertexFor(e.v1, e.samples.points.back(), e.samples.clearances.back());
        std::vector<Eigen::Vector3d> points;
        std::vector<double> clearances;
        for (std::size_t k = 0; k < e.samples.points.size(); ++k)
        {
            points.push_back(grid.toWorld(e.samples.points[k]));
            clearances.push_back(e.samples.clearances[k] * grid.resolution);
        }
        // Edges meeting at a vertex share its exact position and clearance.
        points.front() = graph.vertex(a).position;
        clearances.front() = graph.vertex(a).clearance;
        points.back() = graph.vertex(b).position;
        clearances.back() = graph.vertex(b).clearance;
        graph.addEdge(a, b, std::move(points), std::move(clearances));
    }

    // Where obstacles touch at a point, the medial axis runs through that point with clearance 0,
    // joining regions (or closing cycles) that the free space, an open set, does not join. Cutting it
    // there turns each side into what it is for its region: a spur into a corner, pruned next.
    checkTermination(options_.terminate, "the skeleton graph");
    const double pinch = 0.01 * grid.resolution;
    Skeleton result = graph.pruned(2.0 * pinch).withoutSpurs(std::max(options_.spurClearance, pinch));
    if (options_.minWidth > 0.0)
        result = result.pruned(options_.minWidth);
    st.graphSeconds = secondsSince(graphStart);
    return result;
}

Skeleton computeMedialAxis2D(const Workspace& workspace, const MedialAxis2DOptions& options)
{
    return MedialAxis2D(options).compute(workspace);
}
}  // namespace ompl_cdr::skeleton
