#include "ExactGeometry.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace ompl_cdr::exact
{
namespace
{
double orient(const Vec2& a, const Vec2& b, const Vec2& c)
{
    return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

bool onSegment(const Vec2& a, const Vec2& b, const Vec2& p)
{
    return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) &&
           std::min(a.y(), b.y()) <= p.y() && p.y() <= std::max(a.y(), b.y());
}
}  // namespace

std::vector<Vec2> clipToBox(std::vector<Vec2> vertices, const Vec2& lo, const Vec2& hi)
{
    for (int axis = 0; axis < 2 && !vertices.empty(); ++axis)
        for (const bool upper : {false, true})
        {
            const double bound = upper ? hi[axis] : lo[axis];
            auto keep = [&](const Vec2& v) { return upper ? v[axis] <= bound : v[axis] >= bound; };
            std::vector<Vec2> out;
            for (std::size_t i = 0; i < vertices.size(); ++i)
            {
                const Vec2& from = vertices[i];
                const Vec2& to = vertices[(i + 1) % vertices.size()];
                if (keep(from))
                    out.push_back(from);
                if (keep(from) != keep(to))
                {
                    Vec2 crossing = from + (bound - from[axis]) / (to[axis] - from[axis]) * (to - from);
                    crossing[axis] = bound;
                    out.push_back(crossing);
                }
            }
            vertices = std::move(out);
        }
    return vertices;
}

Polygon2 Polygon2::make(std::vector<Vec2> vertices)
{
    Polygon2 p;
    p.vertices = std::move(vertices);
    p.min = p.max = p.vertices.front();
    for (const Vec2& v : p.vertices)
    {
        p.min = p.min.cwiseMin(v);
        p.max = p.max.cwiseMax(v);
    }
    return p;
}

double pointSegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b)
{
    const Vec2 ab = b - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    return (a + t * ab - p).norm();
}

bool segmentsIntersect(const Vec2& a0, const Vec2& a1, const Vec2& b0, const Vec2& b1)
{
    const double o1 = orient(a0, a1, b0), o2 = orient(a0, a1, b1);
    const double o3 = orient(b0, b1, a0), o4 = orient(b0, b1, a1);
    if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0)))
        return true;
    return (o1 == 0 && onSegment(a0, a1, b0)) || (o2 == 0 && onSegment(a0, a1, b1)) ||
           (o3 == 0 && onSegment(b0, b1, a0)) || (o4 == 0 && onSegment(b0, b1, a1));
}

double segmentSegmentDistance(const Vec2& a0, const Vec2& a1, const Vec2& b0, const Vec2& b1)
{
    if (segmentsIntersect(a0, a1, b0, b1))
        return 0.0;
    return std::min({pointSegmentDistance(a0, b0, b1), pointSegmentDistance(a1, b0, b1),
                     pointSegmentDistance(b0, a0, a1), pointSegmentDistance(b1, a0, a1)});
}

bool pointInPolygon(const Vec2& p, const Polygon2& poly)
{
    const auto& v = poly.vertices;
    bool inside = false;
    for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++)
        if ((v[i].y() > p.y()) != (v[j].y() > p.y()) &&
            p.x() < (v[j].x() - v[i].x()) * (p.y() - v[i].y()) / (v[j].y() - v[i].y()) + v[i].x())
            inside = !inside;
    return inside;
}

double segmentPolygonDistance(const Vec2& a, const Vec2& b, const Polygon2& poly)
{
    if (pointInPolygon(a, poly) || pointInPolygon(b, poly))
        return 0.0;
    const auto& v = poly.vertices;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++)
    {
        best = std::min(best, segmentSegmentDistance(a, b, v[j], v[i]));
        if (best == 0.0)
            break;
    }
    return best;
}

bool polygonsIntersect(const Polygon2& p, const Polygon2& q)
{
    if ((p.max.array() < q.min.array()).any() || (q.max.array() < p.min.array()).any())
        return false;
    const auto& a = p.vertices;
    const auto& b = q.vertices;
    for (std::size_t i = 0, j = a.size() - 1; i < a.size(); j = i++)
        for (std::size_t k = 0, m = b.size() - 1; k < b.size(); m = k++)
            if (segmentsIntersect(a[j], a[i], b[m], b[k]))
                return true;
    // No boundary crossing: either one contains the other or they are apart.
    return pointInPolygon(a.front(), q) || pointInPolygon(b.front(), p);
}

Polygon2 orientedRectangle(const Vec2& c, double yaw, double hx, double hy)
{
    const Vec2 u(std::cos(yaw), std::sin(yaw)), w(-std::sin(yaw), std::cos(yaw));
    return Polygon2::make(
        {c + hx * u + hy * w, c - hx * u + hy * w, c - hx * u - hy * w, c + hx * u - hy * w});
}

double pointAabbDistance(const Vec3& p, const Aabb& box)
{
    const Vec3 clamped = p.cwiseMax(box.min).cwiseMin(box.max);
    return (p - clamped).norm();
}

double segmentAabbDistance(const Vec3& a, const Vec3& b, const Aabb& box)
{
    const Vec3 d = b - a;
    std::array<double, 8> cuts{};
    std::size_t count = 0;
    cuts[count++] = 0.0;
    cuts[count++] = 1.0;
    for (int k = 0; k < 3; ++k)
        if (d[k] != 0.0)
            for (double bound : {box.min[k], box.max[k]})
            {
                const double t = (bound - a[k]) / d[k];
                if (t > 0.0 && t < 1.0)
                    cuts[count++] = t;
            }
    for (std::size_t i = 1; i < count; ++i)  // insertion sort of at most 8 values
        for (std::size_t j = i; j > 0 && cuts[j] < cuts[j - 1]; --j)
            std::swap(cuts[j], cuts[j - 1]);
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i + 1 < count; ++i)
    {
        const double t0 = cuts[i], t1 = cuts[i + 1];
        const double tm = 0.5 * (t0 + t1);
        // On this piece each coordinate stays below, inside or above its slab: a quadratic in t.
        double qa = 0.0, qb = 0.0, qc = 0.0;
        for (int k = 0; k < 3; ++k)
        {
            const double pk = a[k] + tm * d[k];
            double bound;
            if (pk < box.min[k])
                bound = box.min[k];
            else if (pk > box.max[k])
                bound = box.max[k];
            else
                continue;
            const double e = a[k] - bound;
            qa += d[k] * d[k];
            qb += 2.0 * e * d[k];
            qc += e * e;
        }
        auto value = [&](double t) { return std::max(0.0, (qa * t + qb) * t + qc); };
        double piece = std::min(value(t0), value(t1));
        if (qa > 0.0)
            piece = std::min(piece, value(std::clamp(-qb / (2.0 * qa), t0, t1)));
        best = std::min(best, piece);
    }
    return std::sqrt(best);
}

Vec3 Convex3::support(const Vec3& d) const
{
    switch (kind)
    {
        case Kind::Sphere:
        {
            const double n = d.norm();
            return n > 0.0 ? Vec3(centre + radius * d / n) : centre;
        }
        case Kind::Box:
        {
            const Vec3 local = rotation.transpose() * d;
            Vec3 p;
            for (int k = 0; k < 3; ++k)
                p[k] = local[k] >= 0.0 ? halfExtents[k] : -halfExtents[k];
            return centre + rotation * p;
        }
        case Kind::Cylinder:
        {
            const Vec3 local = rotation.transpose() * d;
            const double planar = std::hypot(local.x(), local.y());
            Vec3 p(0.0, 0.0, local.z() >= 0.0 ? halfLength : -halfLength);
            if (planar > 0.0)
            {
                p.x() = radius * local.x() / planar;
                p.y() = radius * local.y() / planar;
            }
            return centre + rotation * p;
        }
    }
    return centre;
}

namespace
{
/// Support of the Minkowski difference a - b.
Vec3 supportDiff(const Convex3& a, const Convex3& b, const Vec3& d)
{
    return a.support(d) - b.support(-d);
}

Vec3 tripleCross(const Vec3& a, const Vec3& b, const Vec3& c)
{
    return a.cross(b).cross(c);
}

/// Simplex points with the newest last. Updates the simplex and the search direction; true if the simplex
/// contains the origin.
bool lineCase(std::array<Vec3, 4>& s, int& n, Vec3& d)
{
    const Vec3 a = s[n - 1], b = s[n - 2];
    const Vec3 ab = b - a, ao = -a;
    if (ab.dot(ao) > 0.0)
    {
        d = tripleCross(ab, ao, ab);
        if (d.squaredNorm() < 1e-30)
            return true;  // origin on the segment
        s[0] = b;
        s[1] = a;
        n = 2;
    }
    else
    {
        s[0] = a;
        n = 1;
        d = ao;
    }
    return false;
}

bool triangleCase(std::array<Vec3, 4>& s, int& n, Vec3& d)
{
    const Vec3 a = s[2], b = s[1], c = s[0];
    const Vec3 ab = b - a, ac = c - a, ao = -a;
    const Vec3 abc = ab.cross(ac);
    if (abc.cross(ac).dot(ao) > 0.0)
    {
        if (ac.dot(ao) > 0.0)
        {
            s[0] = c;
            s[1] = a;
            n = 2;
            d = tripleCross(ac, ao, ac);
            return d.squaredNorm() < 1e-30;
        }
        s[0] = b;
        s[1] = a;
        n = 2;
        return lineCase(s, n, d);
    }
    if (ab.cross(abc).dot(ao) > 0.0)
    {
        s[0] = b;
        s[1] = a;
        n = 2;
        return lineCase(s, n, d);
    }
    const double side = abc.dot(ao);
    if (side > 0.0)
    {
        s[0] = c;
        s[1] = b;
        s[2] = a;
        d = abc;
    }
    else if (side < 0.0)
    {
        s[0] = b;
        s[1] = c;
        s[2] = a;
        d = -abc;
    }
    else
        return true;  // origin in the triangle
    n = 3;
    return false;
}

bool tetrahedronCase(std::array<Vec3, 4>& s, int& n, Vec3& d)
{
    const Vec3 a = s[3], b = s[2], c = s[1], dd = s[0];
    const Vec3 ab = b - a, ac = c - a, ad = dd - a, ao = -a;
    Vec3 abc = ab.cross(ac), acd = ac.cross(ad), adb = ad.cross(ab);
    // Face normals pointing away from the opposite vertex.
    if (abc.dot(ad) > 0.0)
        abc = -abc;
    if (acd.dot(ab) > 0.0)
        acd = -acd;
    if (adb.dot(ac) > 0.0)
        adb = -adb;
    if (abc.dot(ao) > 0.0)
    {
        s[0] = c;
        s[1] = b;
        s[2] = a;
    }
    else if (acd.dot(ao) > 0.0)
    {
        s[0] = dd;
        s[1] = c;
        s[2] = a;
    }
    else if (adb.dot(ao) > 0.0)
    {
        s[0] = b;
        s[1] = dd;
        s[2] = a;
    }
    else
        return true;  // origin inside the tetrahedron
    n = 3;
    return triangleCase(s, n, d);
}
}  // namespace

bool convexIntersect(const Convex3& a, const Convex3& b)
{
    Vec3 d = a.centre - b.centre;
    if (d.squaredNorm() < 1e-24)
        d = Vec3::UnitX();
    std::array<Vec3, 4> s;
    int n = 0;
    s[n++] = supportDiff(a, b, d);
    d = -s[0];
    constexpr int maxIterations = 200;
    for (int it = 0; it < maxIterations; ++it)
    {
        if (d.squaredNorm() < 1e-30)
            return true;  // the origin lies on the simplex
        const Vec3 p = supportDiff(a, b, d);
        if (p.dot(d) < 0.0)
            return false;  // the difference does not reach past the origin along d: separated
        s[n++] = p;
        bool contains = false;
        if (n == 2)
            contains = lineCase(s, n, d);
        else if (n == 3)
            contains = triangleCase(s, n, d);
        else
            contains = tetrahedronCase(s, n, d);
        if (contains)
            return true;
    }
    return true;  // no separating direction found: report contact rather than miss one
}

bool boxesIntersect(const Convex3& a, const Convex3& b)
{
    const Eigen::Matrix3d& ra = a.rotation;
    const Eigen::Matrix3d& rb = b.rotation;
    const Vec3 t = b.centre - a.centre;
    std::array<Vec3, 15> axes;
    int count = 0;
    for (int i = 0; i < 3; ++i)
        axes[count++] = ra.col(i);
    for (int i = 0; i < 3; ++i)
        axes[count++] = rb.col(i);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
        {
            const Vec3 c = ra.col(i).cross(rb.col(j));
            if (c.squaredNorm() > 1e-20)  // parallel edges add nothing the face axes miss
                axes[count++] = c.normalized();
        }
    for (int k = 0; k < count; ++k)
    {
        const Vec3& l = axes[k];
        double reachA = 0.0, reachB = 0.0;
        for (int i = 0; i < 3; ++i)
        {
            reachA += a.halfExtents[i] * std::abs(ra.col(i).dot(l));
            reachB += b.halfExtents[i] * std::abs(rb.col(i).dot(l));
        }
        if (std::abs(t.dot(l)) > reachA + reachB)
            return false;
    }
    return true;
}
}  // namespace ompl_cdr::exact
