#include "ompl_cdr/CollisionChecker.h"

#include "ompl_cdr/Scenario.h"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace ompl_cdr
{
namespace
{
using Vec2 = Eigen::Vector2d;

double cross(const Vec2& o, const Vec2& a, const Vec2& b)
{
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

bool insideTriangle(const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& c)
{
    // Counter-clockwise triangle; points on the boundary count as inside so that no ear hides a vertex.
    return cross(a, b, p) >= 0.0 && cross(b, c, p) >= 0.0 && cross(c, a, p) >= 0.0;
}

/// Ear-clipping triangulation of a simple polygon (either orientation); triangles come out counter-clockwise.
std::vector<std::array<Vec2, 3>> triangulate(std::vector<Vec2> v)
{
    double area = 0.0;
    for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++)
        area += v[j].x() * v[i].y() - v[i].x() * v[j].y();
    if (area < 0.0)
        std::reverse(v.begin(), v.end());
    std::vector<std::array<Vec2, 3>> triangles;
    std::vector<std::size_t> idx(v.size());
    for (std::size_t i = 0; i < idx.size(); ++i)
        idx[i] = i;
    const double eps = 1e-12 * std::max(1.0, std::abs(area));
    while (idx.size() > 3)
    {
        bool clipped = false;
        for (std::size_t k = 0; k < idx.size() && !clipped; ++k)
        {
            const std::size_t ip = idx[(k + idx.size() - 1) % idx.size()];
            const std::size_t ic = idx[k];
            const std::size_t in = idx[(k + 1) % idx.size()];
            const double turn = cross(v[ip], v[ic], v[in]);
            if (std::abs(turn) <= eps)
            {
                idx.erase(idx.begin() + static_cast<std::ptrdiff_t>(k));  // collinear vertex: drop it
                clipped = true;
                break;
            }
            if (turn < 0.0)
                continue;  // reflex
            bool empty = true;
            for (std::size_t m : idx)
                if (m != ip && m != ic && m != in && insideTriangle(v[m], v[ip], v[ic], v[in]))
                {
                    empty = false;
                    break;
                }
            if (!empty)
                continue;
            triangles.push_back({v[ip], v[ic], v[in]});
            idx.erase(idx.begin() + static_cast<std::ptrdiff_t>(k));
            clipped = true;
        }
        if (!clipped)
            throw std::invalid_argument("CollisionChecker: polygon obstacle is not simple");
    }
    if (idx.size() == 3 && std::abs(cross(v[idx[0]], v[idx[1]], v[idx[2]])) > eps)
        triangles.push_back({v[idx[0]], v[idx[1]], v[idx[2]]});
    return triangles;
}

std::shared_ptr<fcl::Convexd> prism(const std::array<Vec2, 3>& t, double zLow, double zHigh)
{
    auto vertices = std::make_shared<std::vector<fcl::Vector3d>>();
    for (double z : {zLow, zHigh})
        for (const Vec2& p : t)
            vertices->emplace_back(p.x(), p.y(), z);
    // Faces as [count, indices...], outward normals (counter-clockwise seen from outside).
    auto faces = std::make_shared<std::vector<int>>(
        std::vector<int>{3, 0, 2, 1, 3, 3, 4, 5, 4, 0, 1, 4, 3, 4, 1, 2, 5, 4, 4, 2, 0, 3, 5});
    return std::make_shared<fcl::Convexd>(vertices, 5, faces);
}

/// \a polygon (convex) clipped to the box [lo, hi] (Sutherland-Hodgman, one side at a time).
std::vector<Vec2> clipConvex(std::vector<Vec2> polygon, const Vec2& lo, const Vec2& hi)
{
    for (int axis = 0; axis < 2; ++axis)
        for (const double sign : {1.0, -1.0})
        {
            const double limit = sign > 0.0 ? hi[axis] : lo[axis];
            const auto inside = [&](const Vec2& p) { return sign * (p[axis] - limit) <= 0.0; };
            std::vector<Vec2> kept;
            for (std::size_t i = 0; i < polygon.size(); ++i)
            {
                const Vec2& a = polygon[i];
                const Vec2& b = polygon[(i + 1) % polygon.size()];
                if (inside(a))
                    kept.push_back(a);
                if (inside(a) != inside(b))
                {
                    const double t = (limit - a[axis]) / (b[axis] - a[axis]);
                    Vec2 cut = a + t * (b - a);
                    cut[axis] = limit;
                    kept.push_back(cut);
                }
            }
            polygon = std::move(kept);
        }
    return polygon;
}

std::shared_ptr<fcl::CollisionGeometryd> makeGeometry(const CollisionChecker::RobotShape& s)
{
    if (s.sphere)
        return std::make_shared<fcl::Sphered>(s.radius);
    if (s.shape == RobotGeometry::Shape::Cylinder)
        return std::make_shared<fcl::Cylinderd>(s.radius, 2.0 * s.halfLength);
    return std::make_shared<fcl::Boxd>(2.0 * s.halfExtents);
}

struct CollideData
{
    fcl::CollisionRequestd request;
    bool hit{false};
};

bool collideCallback(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* raw)
{
    auto* data = static_cast<CollideData*>(raw);
    if (data->hit)
        return true;
    fcl::CollisionResultd result;
    fcl::collide(a, b, data->request, result);
    data->hit = result.isCollision();
    return data->hit;
}

std::atomic<std::uint64_t> nextCheckerId{1};

/// Half extents of the axis-aligned box around a grown robot shape at rotation \a r.
Eigen::Vector3d aabbHalfExtents(const CollisionChecker::RobotShape& s, const Eigen::Matrix3d& r)
{
    if (s.sphere)
        return Eigen::Vector3d::Constant(s.radius);
    if (s.shape == RobotGeometry::Shape::Cylinder)
    {
        Eigen::Vector3d e;
        const Eigen::Vector3d axis = r.col(2);
        for (int k = 0; k < 3; ++k)
            e[k] = s.radius * std::sqrt(std::max(0.0, 1.0 - axis[k] * axis[k])) +
                   s.halfLength * std::abs(axis[k]);
        return e;
    }
    return r.cwiseAbs() * s.halfExtents;
}
}  // namespace

/// The static obstacles, shared by a checker and its inflated copies.
struct CollisionChecker::Obstacles
{
    std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects;
    fcl::DynamicAABBTreeCollisionManagerd manager;
};

namespace
{
/// Per-thread FCL objects of a checker's robots. FCL's CollisionObject writes into its geometry, so every
/// thread gets its own geometries and objects; a few checkers (a problem's plain and inflated ones)
/// alternate.
struct ThreadObjects
{
    struct Entry
    {
        std::uint64_t owner{0};
        std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects;
    };
    std::vector<std::unique_ptr<Entry>> entries;  // stable addresses while entries come and go
};
}  // namespace

namespace
{
std::vector<RobotGeometry> geometriesOf(const Scenario& scenario)
{
    std::vector<RobotGeometry> out;
    out.reserve(scenario.robots.size());
    for (const Robot& r : scenario.robots)
        out.push_back(r.geometry);
    return out;
}

/// The scenario's dimension is the robots' (a hand-built scenario may leave its workspace's at 2).
skeleton::Workspace workspaceOf(const Scenario& scenario)
{
    skeleton::Workspace workspace = scenario.workspace;
    workspace.dimension = scenario.dimension;
    return workspace;
}
}  // namespace

CollisionChecker::CollisionChecker(const Scenario& scenario, double safetyMargin)
    : CollisionChecker(workspaceOf(scenario), geometriesOf(scenario), safetyMargin)
{
}

std::shared_ptr<CollisionChecker> CollisionChecker::forDiscs(const skeleton::Workspace& workspace,
                                                             const std::vector<double>& radii,
                                                             double safetyMargin)
{
    std::vector<RobotGeometry> robots(radii.size());
    for (std::size_t i = 0; i < radii.size(); ++i)
    {
        robots[i].shape =
            workspace.dimension == 3 ? RobotGeometry::Shape::Sphere : RobotGeometry::Shape::Disc;
        robots[i].radius = radii[i];
    }
    return std::make_shared<CollisionChecker>(workspace, std::move(robots), safetyMargin);
}

CollisionChecker::CollisionChecker(const skeleton::Workspace& workspace, std::vector<RobotGeometry> robots,
                                   double safetyMargin)
    : dimension_(workspace.dimension), geometries_(std::move(robots))
{
    if (dimension_ != 2 && dimension_ != 3)
        throw std::invalid_argument("CollisionChecker: dimension must be 2 or 3");
    boundsMin_ = workspace.bounds.min;
    boundsMax_ = workspace.bounds.max;
    double maxRobot = 0.0;
    for (const RobotGeometry& g : geometries_)
        maxRobot = std::max(maxRobot, g.boundingRadius(dimension_));
    buildRobots(std::vector<double>(geometries_.size(), safetyMargin));

    auto obstacles = std::make_shared<Obstacles>();
    // 2D prisms reach well beyond any robot's z extent, so the check is the planar one.
    const double zHalf = 2.0 * maxRobot + 1.0;
    // Robots never leave the bounds (inBounds), so obstacles are clipped to the bounds grown by more than
    // any robot: same answers, and FCL never sees the huge boxes (half extents and centres far from the
    // robots) whose round-off loses contacts and whose overflow breaks its AABB tree.
    const Eigen::Vector3d clipLo = boundsMin_.array() - zHalf;
    const Eigen::Vector3d clipHi = boundsMax_.array() + zHalf;
    for (const skeleton::Box& b : workspace.boxes)
    {
        Eigen::Vector3d lo = b.min.cwiseMax(clipLo), hi = b.max.cwiseMin(clipHi);
        if (dimension_ == 2)
        {
            lo.z() = -zHalf;
            hi.z() = zHalf;
        }
        if (!((hi - lo).minCoeff() > 0.0))
            continue;  // entirely outside the grown bounds
        auto box = std::make_shared<fcl::Boxd>(hi - lo);
        fcl::Transform3d tf = fcl::Transform3d::Identity();
        tf.translation() = 0.5 * (lo + hi);
        obstacles->objects.push_back(std::make_unique<fcl::CollisionObjectd>(box, tf));
    }
    if (dimension_ == 2)
        for (const skeleton::Polygon& poly : workspace.polygons)
            for (const auto& tri : triangulate(poly.vertices))
            {
                const std::vector<Vec2> piece =
                    clipConvex({tri[0], tri[1], tri[2]}, clipLo.head<2>(), clipHi.head<2>());
                for (std::size_t k = 1; k + 1 < piece.size(); ++k)
                    if (std::abs(cross(piece[0], piece[k], piece[k + 1])) > 0.0)
                        obstacles->objects.push_back(std::make_unique<fcl::CollisionObjectd>(
                            prism({piece[0], piece[k], piece[k + 1]}, -zHalf, zHalf)));
            }
    std::vector<fcl::CollisionObjectd*> raw;
    for (auto& o : obstacles->objects)
        raw.push_back(o.get());
    obstacles->manager.registerObjects(raw);
    obstacles->manager.setup();
    obstacles_ = obstacles;
}

CollisionChecker::~CollisionChecker() = default;

void CollisionChecker::buildRobots(const std::vector<double>& growth)
{
    id_ = nextCheckerId++;
    robots_.clear();
    allSpheres_ = true;
    double maxBounding = 0.0;
    for (std::size_t i = 0; i < geometries_.size(); ++i)
    {
        const RobotGeometry& g = geometries_[i];
        RobotShape s;
        s.shape = g.shape;
        s.growth = growth[i];
        const bool sphereLike = g.shape == RobotGeometry::Shape::Disc ||
                                g.shape == RobotGeometry::Shape::Sphere ||
                                (g.shape == RobotGeometry::Shape::Cylinder && dimension_ == 2);
        s.sphere = sphereLike;
        if (sphereLike)
        {
            s.radius = g.radius + s.growth;
            s.boundingRadius = s.radius;
        }
        else if (g.shape == RobotGeometry::Shape::Cylinder)
        {
            s.radius = g.radius + s.growth;
            s.halfLength = 0.5 * g.length + s.growth;
            s.boundingRadius = std::hypot(s.radius, s.halfLength);
        }
        else
        {
            s.halfExtents = g.halfExtents + Eigen::Vector3d::Constant(s.growth);
            if (dimension_ == 2)
            {
                s.halfExtents.z() = s.halfExtents.head<2>().minCoeff();  // a slab at z = 0
                s.boundingRadius = s.halfExtents.head<2>().norm();
            }
            else
                s.boundingRadius = s.halfExtents.norm();
        }
        s.geometry = makeGeometry(s);
        allSpheres_ = allSpheres_ && s.sphere;
        maxBounding = std::max(maxBounding, s.boundingRadius);
        robots_.push_back(s);
    }
    cellSize_ = std::max(2.0 * maxBounding, 1e-6);
}

std::shared_ptr<CollisionChecker> CollisionChecker::inflated(const std::vector<double>& extra) const
{
    if (extra.size() != robots_.size())
        throw std::invalid_argument("CollisionChecker::inflated: one value per robot expected");
    std::shared_ptr<CollisionChecker> copy(new CollisionChecker());
    copy->dimension_ = dimension_;
    copy->boundsMin_ = boundsMin_;
    copy->boundsMax_ = boundsMax_;
    copy->obstacles_ = obstacles_;
    copy->geometries_ = geometries_;
    std::vector<double> growth(robots_.size());
    for (std::size_t i = 0; i < robots_.size(); ++i)
        growth[i] = robots_[i].growth + extra[i];
    copy->buildRobots(growth);
    return copy;
}

std::size_t CollisionChecker::obstacleObjectCount() const
{
    return obstacles_->objects.size();
}

CollisionChecker::ObjectList& CollisionChecker::threadObjects() const
{
    thread_local ThreadObjects cache;
    for (auto& e : cache.entries)
        if (e->owner == id_)
            return e->objects;
    constexpr std::size_t maxEntries = 16;
    if (cache.entries.size() >= maxEntries)
        cache.entries.erase(cache.entries.begin());
    auto entry = std::make_unique<ThreadObjects::Entry>();
    entry->owner = id_;
    for (const RobotShape& s : robots_)
        entry->objects.push_back(std::make_unique<fcl::CollisionObjectd>(makeGeometry(s)));
    cache.entries.push_back(std::move(entry));
    return cache.entries.back()->objects;
}

bool CollisionChecker::inBounds(std::size_t robot, const Eigen::Isometry3d& pose) const
{
    const Eigen::Vector3d e = aabbHalfExtents(robots_[robot], pose.linear());
    const Eigen::Vector3d& c = pose.translation();
    for (int k = 0; k < dimension_; ++k)
        if (c[k] - e[k] < boundsMin_[k] || c[k] + e[k] > boundsMax_[k])
            return false;
    return true;
}

bool CollisionChecker::collidesWithObstacles(fcl::CollisionObjectd& object, std::size_t robot,
                                             const Eigen::Isometry3d& pose) const
{
    if (robots_[robot].sphere)
        object.setTransform(Eigen::Matrix3d::Identity(), pose.translation());
    else
        object.setTransform(pose.linear(), pose.translation());
    object.computeAABB();
    CollideData data;
    obstacles_->manager.collide(&object, &data, collideCallback);
    return data.hit;
}

bool CollisionChecker::obstacleFree(std::size_t robot, const Eigen::Isometry3d& pose) const
{
    return !collidesWithObstacles(*threadObjects()[robot], robot, pose);
}

bool CollisionChecker::robotValid(std::size_t robot, const Eigen::Isometry3d& pose) const
{
    return inBounds(robot, pose) && obstacleFree(robot, pose);
}

bool CollisionChecker::pairFreeWith(ObjectList& objects, std::size_t a, const Eigen::Isometry3d& poseA,
                                    std::size_t b, const Eigen::Isometry3d& poseB) const
{
    const RobotShape& sa = robots_[a];
    const RobotShape& sb = robots_[b];
    const double d2 = (poseA.translation() - poseB.translation()).squaredNorm();
    const double reach = sa.boundingRadius + sb.boundingRadius;
    if (d2 >= reach * reach)
        return true;
    if (sa.sphere && sb.sphere)
        return false;  // bounding balls are the shapes
    fcl::CollisionObjectd& oa = *objects[a];
    fcl::CollisionObjectd& ob = *objects[b];
    oa.setTransform(poseA.linear(), poseA.translation());
    ob.setTransform(poseB.linear(), poseB.translation());
    oa.computeAABB();
    ob.computeAABB();
    fcl::CollisionRequestd request;
    fcl::CollisionResultd result;
    fcl::collide(&oa, &ob, request, result);
    return !result.isCollision();
}

bool CollisionChecker::pairFree(std::size_t a, const Eigen::Isometry3d& poseA, std::size_t b,
                                const Eigen::Isometry3d& poseB) const
{
    return pairFreeWith(threadObjects(), a, poseA, b, poseB);
}

namespace
{
constexpr int cellBits = 21;
constexpr std::int64_t cellOffset = std::int64_t{1} << (cellBits - 1);
constexpr std::uint64_t cellMask = (std::uint64_t{1} << cellBits) - 1;

std::uint64_t cellKey(std::int64_t x, std::int64_t y, std::int64_t z)
{
    // Coordinates wrap modulo 2^21: far-apart cells may share a key, which only adds candidates.
    return ((static_cast<std::uint64_t>(x + cellOffset) & cellMask) << (2 * cellBits)) |
           ((static_cast<std::uint64_t>(y + cellOffset) & cellMask) << cellBits) |
           (static_cast<std::uint64_t>(z + cellOffset) & cellMask);
}
}  // namespace

bool CollisionChecker::robotPairsFree(const std::vector<Eigen::Isometry3d>& poses, ObjectList& objects) const
{
    const std::size_t n = robots_.size();
    constexpr std::size_t allPairsBelow = 16;  // below this, sorting costs more than testing every pair
    if (n < allPairsBelow)
    {
        for (std::size_t a = 0; a + 1 < n; ++a)
            for (std::size_t b = a + 1; b < n; ++b)
                if (!pairFreeWith(objects, a, poses[a], b, poses[b]))
                    return false;
        return true;
    }
    // Spatial hash: cells of twice the largest bounding radius, so touching robots are in adjacent cells.
    thread_local std::vector<std::pair<std::uint64_t, std::uint32_t>> cells;
    thread_local std::vector<std::array<std::int64_t, 3>> coords;
    cells.resize(n);
    coords.resize(n);
    const double inv = 1.0 / cellSize_;
    for (std::size_t i = 0; i < n; ++i)
    {
        const Eigen::Vector3d& p = poses[i].translation();
        coords[i] = {static_cast<std::int64_t>(std::floor(p.x() * inv)),
                     static_cast<std::int64_t>(std::floor(p.y() * inv)),
                     dimension_ == 3 ? static_cast<std::int64_t>(std::floor(p.z() * inv)) : 0};
        cells[i] = {cellKey(coords[i][0], coords[i][1], coords[i][2]), static_cast<std::uint32_t>(i)};
    }
    std::sort(cells.begin(), cells.end());
    const int dz = dimension_ == 3 ? 1 : 0;
    for (std::size_t a = 0; a < n; ++a)
    {
        const auto& c = coords[a];
        for (int ox = -1; ox <= 1; ++ox)
            for (int oy = -1; oy <= 1; ++oy)
                for (int oz = -dz; oz <= dz; ++oz)
                {
                    const std::uint64_t key = cellKey(c[0] + ox, c[1] + oy, c[2] + oz);
                    auto it =
                        std::lower_bound(cells.begin(), cells.end(), std::make_pair(key, std::uint32_t{0}));
                    for (; it != cells.end() && it->first == key; ++it)
                    {
                        const std::size_t b = it->second;
                        if (b > a && !pairFreeWith(objects, a, poses[a], b, poses[b]))
                            return false;
                    }
                }
    }
    return true;
}

bool CollisionChecker::isValid(const std::vector<Eigen::Isometry3d>& poses) const
{
    const std::size_t n = robots_.size();
    if (poses.size() != n)
        throw std::invalid_argument("CollisionChecker::isValid: one pose per robot expected");
    for (std::size_t i = 0; i < n; ++i)
        if (!inBounds(i, poses[i]))
            return false;
    auto& objects = threadObjects();
    if (!robotPairsFree(poses, objects))
        return false;
    for (std::size_t i = 0; i < n; ++i)
        if (collidesWithObstacles(*objects[i], i, poses[i]))
            return false;
    return true;
}

bool CollisionChecker::sphereInBounds(std::size_t robot, const Eigen::Vector3d& p) const
{
    const double r = robots_[robot].radius;
    for (int k = 0; k < dimension_; ++k)
        if (p[k] - r < boundsMin_[k] || p[k] + r > boundsMax_[k])
            return false;
    return true;
}

bool CollisionChecker::sweptFree(std::size_t robot, const Eigen::Vector3d& from,
                                 const Eigen::Vector3d& to) const
{
    const RobotShape& s = robots_[robot];
    if (!s.sphere)
        throw std::logic_error("CollisionChecker::sweptFree: robot is not sphere-like");
    // The bounds are convex: both ends inside means the whole capsule is inside.
    if (!sphereInBounds(robot, from) || !sphereInBounds(robot, to))
        return false;
    const Eigen::Vector3d delta = to - from;
    const double length = delta.norm();
    if (length < 1e-12)
        return !collidesWithObstacles(*threadObjects()[robot], robot,
                                      Eigen::Isometry3d(Eigen::Translation3d(from)));
    fcl::CollisionObjectd capsule(
        std::make_shared<fcl::Capsuled>(s.radius, length),
        Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), delta).toRotationMatrix(),
        0.5 * (from + to));
    CollideData data;
    obstacles_->manager.collide(&capsule, &data, collideCallback);
    return !data.hit;
}

bool CollisionChecker::sweptPairFree(std::size_t a, const Eigen::Vector3d& a0, const Eigen::Vector3d& a1,
                                     std::size_t b, const Eigen::Vector3d& b0,
                                     const Eigen::Vector3d& b1) const
{
    // Relative motion of b seen from a is linear too: minimise |d0 + t v| over t in [0, 1].
    const Eigen::Vector3d d0 = b0 - a0;
    const Eigen::Vector3d v = (b1 - b0) - (a1 - a0);
    const double vv = v.squaredNorm();
    const double t = vv > 0.0 ? std::clamp(-d0.dot(v) / vv, 0.0, 1.0) : 0.0;
    const double reach = robots_[a].radius + robots_[b].radius;
    return (d0 + t * v).squaredNorm() >= reach * reach;
}

bool CollisionChecker::isMotionValid(const std::vector<Eigen::Vector3d>& from,
                                     const std::vector<Eigen::Vector3d>& to) const
{
    const std::size_t n = robots_.size();
    if (!allSpheres_)
        throw std::logic_error("CollisionChecker::isMotionValid: every robot must be sphere-like");
    if (from.size() != n || to.size() != n)
        throw std::invalid_argument("CollisionChecker::isMotionValid: one position per robot expected");
    for (std::size_t i = 0; i < n; ++i)
        if (!sphereInBounds(i, from[i]) || !sphereInBounds(i, to[i]))
            return false;
    // Sweep and prune on x over each robot's swept box.
    thread_local std::vector<std::pair<double, std::uint32_t>> order;
    thread_local std::vector<Eigen::Vector3d> lo, hi;
    order.resize(n);
    lo.resize(n);
    hi.resize(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        const double r = robots_[i].radius;
        lo[i] = from[i].cwiseMin(to[i]).array() - r;
        hi[i] = from[i].cwiseMax(to[i]).array() + r;
        order[i] = {lo[i].x(), static_cast<std::uint32_t>(i)};
    }
    std::sort(order.begin(), order.end());
    for (std::size_t k = 0; k < n; ++k)
    {
        const std::size_t a = order[k].second;
        for (std::size_t m = k + 1; m < n && order[m].first < hi[a].x(); ++m)
        {
            const std::size_t b = order[m].second;
            bool overlap = true;
            for (int d = 1; d < dimension_; ++d)
                overlap = overlap && lo[b][d] < hi[a][d] && lo[a][d] < hi[b][d];
            if (overlap && !sweptPairFree(a, from[a], to[a], b, from[b], to[b]))
                return false;
        }
    }
    for (std::size_t i = 0; i < n; ++i)
        if (!sweptFree(i, from[i], to[i]))
            return false;
    return true;
}
}  // namespace ompl_cdr
