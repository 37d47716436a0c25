#pragma once

// Exact geometric predicates used by PlanValidator. Deliberately independent of FCL and of the planner's
// CollisionChecker, so that the validator is a second opinion rather than the same code run twice.

#include <Eigen/Geometry>
#include <vector>

namespace ompl_cdr::exact
{
using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;

/// A simple 2D polygon with its bounding box.
struct Polygon2
{
    std::vector<Vec2> vertices;
    Vec2 min, max;
    static Polygon2 make(std::vector<Vec2> vertices);
};

/// The part of simple polygon \a vertices inside the box [lo, hi] (Sutherland-Hodgman). For a non-convex
/// polygon the result may run along the box sides between its pieces: callers clip with a box larger than
/// anything they test, so those edges are never touched.
std::vector<Vec2> clipToBox(std::vector<Vec2> vertices, const Vec2& lo, const Vec2& hi);

/// Distance from \a p to segment [a, b].
double pointSegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b);
/// True if segments [a0, a1] and [b0, b1] share a point (touching counts).
bool segmentsIntersect(const Vec2& a0, const Vec2& a1, const Vec2& b0, const Vec2& b1);
/// Distance between two segments (0 if they intersect).
double segmentSegmentDistance(const Vec2& a0, const Vec2& a1, const Vec2& b0, const Vec2& b1);
/// Even-odd point-in-polygon test (boundary points may go either way; callers pair it with distances).
bool pointInPolygon(const Vec2& p, const Polygon2& poly);
/// Distance from segment [a, b] to the filled polygon: 0 if the segment enters it.
double segmentPolygonDistance(const Vec2& a, const Vec2& b, const Polygon2& poly);
/// True if two filled polygons share a point (touching counts).
bool polygonsIntersect(const Polygon2& p, const Polygon2& q);
/// The rectangle with centre \a c, rotation \a yaw and half sizes \a hx, \a hy.
Polygon2 orientedRectangle(const Vec2& c, double yaw, double hx, double hy);

/// An axis-aligned box.
struct Aabb
{
    Vec3 min, max;
};
/// Distance from \a p to the box (0 inside).
double pointAabbDistance(const Vec3& p, const Aabb& box);
/// Exact distance from segment [a, b] to the box: the squared distance is piecewise quadratic in the
/// segment parameter, with pieces split where a coordinate crosses a slab face.
double segmentAabbDistance(const Vec3& a, const Vec3& b, const Aabb& box);

/// A convex 3D body given by its support mapping, for GJK.
struct Convex3
{
    enum class Kind
    {
        Sphere,
        Box,
        Cylinder
    };
    Kind kind{Kind::Sphere};
    Vec3 centre{Vec3::Zero()};
    Eigen::Matrix3d rotation{Eigen::Matrix3d::Identity()};  ///< body -> world
    Vec3 halfExtents{Vec3::Zero()};                         ///< box
    double radius{0.0};                                     ///< sphere, cylinder
    double halfLength{0.0};                                 ///< cylinder (along body z)

    /// The point of the body farthest along \a d.
    Vec3 support(const Vec3& d) const;
};

/// GJK boolean test: true if the two convex bodies share a point (up to round-off).
bool convexIntersect(const Convex3& a, const Convex3& b);

/// True if oriented box \a a and oriented box \a b overlap (separating axis theorem, 15 axes).
bool boxesIntersect(const Convex3& a, const Convex3& b);
}  // namespace ompl_cdr::exact
