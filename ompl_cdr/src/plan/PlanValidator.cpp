#include "ompl_cdr/PlanValidator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include "detail/ExactGeometry.h"

namespace ompl_cdr
{
using exact::Vec2;
using exact::Vec3;

std::string toString(PlanViolation::Kind kind)
{
    switch (kind)
    {
        case PlanViolation::Kind::Malformed:
            return "malformed";
        case PlanViolation::Kind::WrongStart:
            return "wrong_start";
        case PlanViolation::Kind::TooFast:
            return "too_fast";
        case PlanViolation::Kind::OutOfBounds:
            return "out_of_bounds";
        case PlanViolation::Kind::ObstacleContact:
            return "obstacle_contact";
        case PlanViolation::Kind::RobotContact:
            return "robot_contact";
        case PlanViolation::Kind::WrongGoal:
            return "wrong_goal";
    }
    return "unknown";
}

std::string PlanViolation::describe() const
{
    std::ostringstream s;
    s << toString(kind) << " at t=" << time << " s";
    if (!robots.empty())
    {
        s << ":";
        for (std::size_t i = 0; i < robots.size(); ++i)
            s << (i ? ", " : " ") << robots[i];
    }
    if (!detail.empty())
        s << " (" << detail << ")";
    return s.str();
}

namespace
{
/// The validator's own model of a robot.
struct Body
{
    std::string name;
    RobotGeometry::Shape shape{RobotGeometry::Shape::Disc};
    bool round{true};  ///< disc, sphere or 2D cylinder: rotation never matters, exact swept checks
    double radius{0.0};
    double halfLength{0.0};
    Vec3 halfExtents{Vec3::Zero()};
    double bounding{0.0};
    double speed{1.0};
};

/// A robot's state over one interval of the plan: a straight move in position, a uniform rotation.
struct Move
{
    const std::vector<Waypoint>* waypoints{nullptr};
    std::size_t segment{0};   ///< index of the segment's first waypoint
    bool parked{false};       ///< past its last waypoint
    Vec3 from, to;            ///< positions at the interval's ends
    double s0{0.0}, s1{0.0};  ///< segment parameters at the interval's ends
    double travel{0.0};       ///< how far any point of the robot moves during the interval
};

double wrapAngle(double a)
{
    return std::remainder(a, 2.0 * M_PI);
}

double turnAngle(const Pose& a, const Pose& b, int dimension)
{
    if (dimension == 2)
        return std::abs(wrapAngle(b.yaw - a.yaw));
    const double dot = std::abs(a.orientation.normalized().dot(b.orientation.normalized()));
    return 2.0 * std::acos(std::min(1.0, dot));
}

Pose interpolatePose(const Pose& a, const Pose& b, double s, int dimension)
{
    Pose p;
    p.position = a.position + s * (b.position - a.position);
    if (dimension == 2)
    {
        p.yaw = wrapAngle(a.yaw + s * wrapAngle(b.yaw - a.yaw));
        p.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(p.yaw, Vec3::UnitZ()));
    }
    else
        p.orientation = a.orientation.normalized().slerp(s, b.orientation.normalized());
    return p;
}

/// The first s in [0, 1] at which a monotone predicate (false, ..., false, true, ...) turns true,
/// assuming pred(1) holds.
template <typename Pred>
double firstTrue(Pred pred)
{
    if (pred(0.0))
        return 0.0;
    double lo = 0.0, hi = 1.0;
    for (int i = 0; i < 60; ++i)
    {
        const double mid = 0.5 * (lo + hi);
        (pred(mid) ? hi : lo) = mid;
    }
    return hi;
}
}  // namespace

struct PlanValidator::Impl
{
    int dim{2};
    Vec3 bmin, bmax;
    std::vector<exact::Polygon2> polygons;  // 2D obstacles (boxes included)
    std::vector<exact::Aabb> boxes;         // 3D obstacles
    std::vector<Body> bodies;
    Options options;

    Pose poseOf(const Move& m, double s) const
    {
        const auto& w = *m.waypoints;
        if (m.parked)
            return w.back().pose;
        return interpolatePose(w[m.segment].pose, w[m.segment + 1].pose, s, dim);
    }

    // ---- static tests at one instant (shapes that are not round) ---------------------------------------
    exact::Polygon2 footprint(std::size_t i, const Pose& p) const
    {
        const Body& b = bodies[i];
        return exact::orientedRectangle(p.position.head<2>(), p.yaw, b.halfExtents.x(), b.halfExtents.y());
    }

    exact::Convex3 solid(std::size_t i, const Pose& p) const
    {
        const Body& b = bodies[i];
        exact::Convex3 c;
        c.centre = p.position;
        c.rotation = p.orientation.normalized().toRotationMatrix();
        c.radius = b.radius;
        c.halfLength = b.halfLength;
        c.halfExtents = b.halfExtents;
        c.kind = b.round ? exact::Convex3::Kind::Sphere
                         : (b.shape == RobotGeometry::Shape::Cylinder ? exact::Convex3::Kind::Cylinder
                                                                      : exact::Convex3::Kind::Box);
        return c;
    }

    bool outOfBounds(std::size_t i, const Pose& p) const
    {
        const Body& b = bodies[i];
        Vec3 e;
        if (b.round)
            e.setConstant(b.radius);
        else
        {
            const Eigen::Matrix3d r = p.orientation.normalized().toRotationMatrix();
            if (b.shape == RobotGeometry::Shape::Cylinder)
                for (int k = 0; k < 3; ++k)
                {
                    const double a = r(k, 2);
                    e[k] = b.radius * std::sqrt(std::max(0.0, 1.0 - a * a)) + b.halfLength * std::abs(a);
                }
            else
            {
                const Vec3 h = dim == 2 ? Vec3(b.halfExtents.x(), b.halfExtents.y(), 0.0) : b.halfExtents;
                e = r.cwiseAbs() * h;
            }
        }
        for (int k = 0; k < dim; ++k)
            if (p.position[k] - e[k] < bmin[k] || p.position[k] + e[k] > bmax[k])
                return true;
        return false;
    }

    bool hitsObstacle(std::size_t i, const Pose& p) const
    {
        const Body& b = bodies[i];
        if (dim == 2)
        {
            if (b.round)
            {
                for (const auto& poly : polygons)
                    if (exact::segmentPolygonDistance(p.position.head<2>(), p.position.head<2>(), poly) <
                        b.radius)
                        return true;
                return false;
            }
            const exact::Polygon2 fp = footprint(i, p);
            for (const auto& poly : polygons)
                if (exact::polygonsIntersect(fp, poly))
                    return true;
            return false;
        }
        const exact::Convex3 body = solid(i, p);
        for (const auto& box : boxes)
        {
            const double d = exact::pointAabbDistance(p.position, box);
            if (d >= b.bounding)
                continue;
            if (b.round)
            {
                if (d < b.radius)
                    return true;
                continue;
            }
            exact::Convex3 obstacle;
            obstacle.kind = exact::Convex3::Kind::Box;
            obstacle.centre = 0.5 * (box.min + box.max);
            obstacle.halfExtents = 0.5 * (box.max - box.min);
            const bool hit = b.shape == RobotGeometry::Shape::Box ? exact::boxesIntersect(body, obstacle)
                                                                  : exact::convexIntersect(body, obstacle);
            if (hit)
                return true;
        }
        return false;
    }

    bool touch(std::size_t i, const Pose& pi, std::size_t j, const Pose& pj) const
    {
        const Body& a = bodies[i];
        const Body& b = bodies[j];
        const double dist = (pi.position - pj.position).norm();
        if (dist >= a.bounding + b.bounding)
            return false;
        if (a.round && b.round)
            return dist < a.radius + b.radius;
        if (dim == 2)
        {
            if (a.round || b.round)
            {
                const std::size_t disc = a.round ? i : j, rect = a.round ? j : i;
                const Pose& pd = a.round ? pi : pj;
                const Pose& pr = a.round ? pj : pi;
                const exact::Polygon2 fp = footprint(rect, pr);
                return exact::segmentPolygonDistance(pd.position.head<2>(), pd.position.head<2>(), fp) <
                       bodies[disc].radius;
            }
            return exact::polygonsIntersect(footprint(i, pi), footprint(j, pj));
        }
        const exact::Convex3 ca = solid(i, pi), cb = solid(j, pj);
        if (a.shape == RobotGeometry::Shape::Box && b.shape == RobotGeometry::Shape::Box && !a.round &&
            !b.round)
            return exact::boxesIntersect(ca, cb);
        if ((a.round && b.shape == RobotGeometry::Shape::Box) ||
            (b.round && a.shape == RobotGeometry::Shape::Box))
        {
            const exact::Convex3& sphere = a.round ? ca : cb;
            const exact::Convex3& box = a.round ? cb : ca;
            const Vec3 local = box.rotation.transpose() * (sphere.centre - box.centre);
            return exact::pointAabbDistance(local, {-box.halfExtents, box.halfExtents}) < sphere.radius;
        }
        return exact::convexIntersect(ca, cb);
    }

    // ---- exact swept tests (round robots) ---------------------------------------------------------------
    /// First s at which round robot i, moving from a to b, leaves the bounds; nullopt if never.
    std::optional<double> sweptOutOfBounds(std::size_t i, const Vec3& a, const Vec3& b) const
    {
        const double r = bodies[i].radius;
        std::optional<double> first;
        for (int k = 0; k < dim; ++k)
        {
            const double lo = bmin[k] + r, hi = bmax[k] - r;
            for (int side = 0; side < 2; ++side)
            {
                // outside iff sign * (p - limit) > 0
                const double limit = side == 0 ? lo : hi;
                const double sign = side == 0 ? -1.0 : 1.0;
                const double fa = sign * (a[k] - limit), fb = sign * (b[k] - limit);
                std::optional<double> s;
                if (fa > 0.0)
                    s = 0.0;
                else if (fb > 0.0)
                    s = fa / (fa - fb);  // linear crossing
                if (s && (!first || *s < *first))
                    first = s;
            }
        }
        return first;
    }

    std::optional<double> sweptObstacle(std::size_t i, const Vec3& a, const Vec3& b) const
    {
        const double r = bodies[i].radius;
        std::optional<double> first;
        const Vec3 lo = a.cwiseMin(b).array() - r, hi = a.cwiseMax(b).array() + r;
        if (dim == 2)
        {
            for (const auto& poly : polygons)
            {
                if (poly.max.x() < lo.x() || poly.min.x() > hi.x() || poly.max.y() < lo.y() ||
                    poly.min.y() > hi.y())
                    continue;
                const Vec2 a2 = a.head<2>(), b2 = b.head<2>();
                if (exact::segmentPolygonDistance(a2, b2, poly) >= r)
                    continue;
                const double s =
                    firstTrue([&](double u)
                              { return exact::segmentPolygonDistance(a2, a2 + u * (b2 - a2), poly) < r; });
                if (!first || s < *first)
                    first = s;
            }
            return first;
        }
        for (const auto& box : boxes)
        {
            if ((box.max.array() < lo.array()).any() || (box.min.array() > hi.array()).any())
                continue;
            if (exact::segmentAabbDistance(a, b, box) >= r)
                continue;
            const double s =
                firstTrue([&](double u) { return exact::segmentAabbDistance(a, a + u * (b - a), box) < r; });
            if (!first || s < *first)
                first = s;
        }
        return first;
    }

    /// First s at which two round robots moving linearly come closer than their radii.
    std::optional<double> sweptPair(std::size_t i, const Move& mi, std::size_t j, const Move& mj) const
    {
        const double reach = bodies[i].radius + bodies[j].radius;
        const Vec3 d0 = mj.from - mi.from;
        const Vec3 v = (mj.to - mj.from) - (mi.to - mi.from);
        const double c = d0.squaredNorm() - reach * reach;
        if (c < 0.0)
            return 0.0;
        const double a = v.squaredNorm();
        const double bh = d0.dot(v);  // half of the linear coefficient
        if (a == 0.0 || bh >= 0.0)
            return std::nullopt;  // not approaching
        const double disc = bh * bh - a * c;
        if (disc <= 0.0)
            return std::nullopt;
        const double s = (-bh - std::sqrt(disc)) / a;
        if (s < 1.0)
        {
            // Strict contact only if they really get closer than the sum of radii.
            const double t = std::clamp(-bh / a, 0.0, 1.0);
            if ((d0 + t * v).squaredNorm() < reach * reach)
                return std::max(0.0, s);
        }
        return std::nullopt;
    }
};

PlanValidator::PlanValidator(Scenario scenario) : PlanValidator(std::move(scenario), Options{}) {}

PlanValidator::PlanValidator(Scenario scenario, Options options)
    : scenario_(std::move(scenario)), options_(options), impl_(std::make_unique<Impl>())
{
    Impl& m = *impl_;
    m.options = options_;
    m.dim = scenario_.dimension;
    m.bmin = scenario_.workspace.bounds.min;
    m.bmax = scenario_.workspace.bounds.max;
    // Obstacles are clipped to the bounds grown by more than any robot's reach: a robot touching what is cut
    // off is out of bounds anyway, and the exact predicates keep their precision on huge obstacles (a box to
    // x = 1e30 would swamp the robots' coordinates in every cross product).
    double reach = 0.0;
    for (const Robot& r : scenario_.robots)
        reach = std::max(reach, r.geometry.boundingRadius(m.dim));
    const Eigen::Vector3d lo = m.bmin.array() - (2.0 * reach + 1.0);
    const Eigen::Vector3d hi = m.bmax.array() + (2.0 * reach + 1.0);
    for (const skeleton::Box& b : scenario_.workspace.boxes)
    {
        const Eigen::Vector3d bmin = b.min.cwiseMax(lo), bmax = b.max.cwiseMin(hi);
        if (!((bmax - bmin).head(m.dim).array() >= 0.0).all())
            continue;
        if (m.dim == 2)
            m.polygons.push_back(exact::Polygon2::make(
                {{bmin.x(), bmin.y()}, {bmax.x(), bmin.y()}, {bmax.x(), bmax.y()}, {bmin.x(), bmax.y()}}));
        else
            m.boxes.push_back({bmin, bmax});
    }
    if (m.dim == 2)
        for (const skeleton::Polygon& p : scenario_.workspace.polygons)
        {
            std::vector<exact::Vec2> clipped = exact::clipToBox(p.vertices, lo.head<2>(), hi.head<2>());
            if (clipped.size() >= 3)
                m.polygons.push_back(exact::Polygon2::make(std::move(clipped)));
        }
    for (const Robot& r : scenario_.robots)
    {
        Body b;
        b.name = r.name;
        b.shape = r.geometry.shape;
        b.speed = r.maxSpeed;
        b.round = r.geometry.shape == RobotGeometry::Shape::Disc ||
                  r.geometry.shape == RobotGeometry::Shape::Sphere ||
                  (r.geometry.shape == RobotGeometry::Shape::Cylinder && m.dim == 2);
        b.radius = r.geometry.radius;
        b.halfLength = 0.5 * r.geometry.length;
        b.halfExtents = r.geometry.halfExtents;
        if (b.round)
            b.bounding = b.radius;
        else if (b.shape == RobotGeometry::Shape::Cylinder)
            b.bounding = std::hypot(b.radius, b.halfLength);
        else
            b.bounding = m.dim == 2 ? b.halfExtents.head<2>().norm() : b.halfExtents.norm();
        m.bodies.push_back(b);
    }
}

PlanValidator::~PlanValidator() = default;

namespace
{
using Kind = PlanViolation::Kind;
using Tracks = std::vector<const std::vector<Waypoint>*>;

PlanViolation violation(Kind kind, double time, std::vector<std::string> robots, std::string detail)
{
    return PlanViolation{kind, time, std::move(robots), std::move(detail)};
}

/// The earliest violation found within one interval of the plan, by fraction of the interval.
class EarliestInInterval
{
public:
    EarliestInInterval(double start, double span) : start_(start), span_(span) {}
    /// A violation at fraction \a frac (if any) replaces the current one when it is earlier.
    void consider(std::optional<double> frac, Kind kind, std::vector<std::string> who, const char* what)
    {
        if (frac && (!best_ || *frac < *best_))
        {
            best_ = frac;
            found_ = violation(kind, start_ + *frac * span_, std::move(who), what);
        }
    }
    /// True when a violation at \a frac or earlier is already known (later samples are pointless).
    bool before(double frac) const { return best_ && frac >= *best_; }
    const std::optional<PlanViolation>& found() const { return found_; }

private:
    double start_, span_;
    std::optional<double> best_;
    std::optional<PlanViolation> found_;
};

/// The distinct waypoint times of all robots, sorted (a plan that never moves gets one empty interval).
std::vector<double> intervalTimes(const Tracks& tracks)
{
    std::vector<double> times;
    for (const auto* w : tracks)
        for (const Waypoint& p : *w)
            times.push_back(p.time);
    std::sort(times.begin(), times.end());
    times.erase(std::unique(times.begin(), times.end()), times.end());
    if (times.size() == 1)
        times.push_back(times.front());  // check the start configuration
    return times;
}
}  // namespace

/// The steps of firstViolation(), in the order they run.
struct PlanValidator::Steps
{
    const Scenario& scenario;
    const Options& options;
    const Impl& m;
    std::size_t n;
    const std::function<bool()>& stop;

    void stopIfAsked() const
    {
        if (stop && stop())
            throw Stopped();
    }

    /// Every kStopStride-th sample asks the stop condition (a sampled move may have ~10^6 instants).
    static constexpr std::size_t kStopStride = 1024;

    /// Dimension, robot names, times; fills \a tracks (scenario order).
    std::optional<PlanViolation> structure(const Plan& plan, Tracks& tracks) const
    {
        if (plan.dimension != m.dim)
            return violation(Kind::Malformed, 0.0, {},
                             "plan dimension " + std::to_string(plan.dimension) + " but scenario dimension " +
                                 std::to_string(m.dim));
        std::map<std::string, std::size_t> byName;
        for (std::size_t k = 0; k < plan.robots.size(); ++k)
            if (!byName.emplace(plan.robots[k].name, k).second)
                return violation(Kind::Malformed, 0.0, {plan.robots[k].name}, "robot listed twice");
        tracks.assign(n, nullptr);
        for (std::size_t i = 0; i < n; ++i)
        {
            auto it = byName.find(scenario.robots[i].name);
            if (it == byName.end())
                return violation(Kind::Malformed, 0.0, {scenario.robots[i].name},
                                 "robot missing from the plan");
            tracks[i] = &plan.robots[it->second].waypoints;
            byName.erase(it);
        }
        if (!byName.empty())
            return violation(Kind::Malformed, 0.0, {byName.begin()->first}, "robot not in the scenario");
        double lastTime = 0.0;
        for (std::size_t i = 0; i < n; ++i)
        {
            if (auto v = timeline(*tracks[i], scenario.robots[i].name))
                return v;
            lastTime = std::max(lastTime, tracks[i]->back().time);
        }
        if (std::abs(plan.makespan - lastTime) > 1e-6 * std::max(1.0, lastTime))
        {
            std::ostringstream s;
            s << "makespan " << plan.makespan << " but the last waypoint is at t=" << lastTime;
            return violation(Kind::Malformed, 0.0, {}, s.str());
        }
        return std::nullopt;
    }

    /// One robot's waypoints: some, finite, from t = 0, never back in time.
    static std::optional<PlanViolation> timeline(const std::vector<Waypoint>& w, const std::string& name)
    {
        if (w.empty())
            return violation(Kind::Malformed, 0.0, {name}, "no waypoints");
        if (std::abs(w.front().time) > 1e-9)
            return violation(Kind::Malformed, 0.0, {name}, "first waypoint is not at t=0");
        for (std::size_t k = 0; k < w.size(); ++k)
        {
            if (!std::isfinite(w[k].time) || !w[k].pose.position.allFinite())
                return violation(Kind::Malformed, 0.0, {name}, "non-finite waypoint " + std::to_string(k));
            if (k > 0 && w[k].time < w[k - 1].time)
                return violation(Kind::Malformed, w[k - 1].time, {name},
                                 "waypoint " + std::to_string(k) + " goes back in time");
        }
        return std::nullopt;
    }

    std::optional<PlanViolation> starts(const Tracks& tracks) const
    {
        for (std::size_t i = 0; i < n; ++i)
        {
            const Robot& r = scenario.robots[i];
            const Pose& first = tracks[i]->front().pose;
            const double offset = (first.position - r.start.position).head(m.dim).norm();
            const bool turned =
                !m.bodies[i].round && turnAngle(first, r.start, m.dim) > options.poseTolerance;
            if (offset > options.poseTolerance || turned)
            {
                std::ostringstream s;
                s << "first pose is " << offset << " m" << (turned ? " and a rotation" : "")
                  << " away from the start";
                return violation(Kind::WrongStart, 0.0, {r.name}, s.str());
            }
        }
        return std::nullopt;
    }

    /// The earliest segment on which a robot exceeds its speed or the angular speed.
    std::optional<PlanViolation> speeds(const Tracks& tracks) const
    {
        std::optional<PlanViolation> tooFast;
        const bool limitTurns = options.angularSpeed > 0.0 && std::isfinite(options.angularSpeed);
        for (std::size_t i = 0; i < n; ++i)
        {
            const auto& w = *tracks[i];
            const Body& b = m.bodies[i];
            for (std::size_t k = 0; k + 1 < w.size(); ++k)
            {
                if (tooFast && w[k].time >= tooFast->time)
                    break;
                const double dt = w[k + 1].time - w[k].time;
                const double dist = (w[k + 1].pose.position - w[k].pose.position).norm();
                const double turn = b.round ? 0.0 : turnAngle(w[k].pose, w[k + 1].pose, m.dim);
                std::ostringstream s;
                if (dt <= 0.0)
                {
                    if (dist > options.poseTolerance || turn > options.poseTolerance)
                        s << "jumps " << dist << " m in no time (waypoint " << k << ")";
                }
                else if (dist / dt > b.speed * (1.0 + options.speedTolerance) + 1e-12)
                    s << "moves at " << dist / dt << " m/s, limit " << b.speed << " (waypoint " << k << ")";
                else if (limitTurns &&
                         turn / dt > options.angularSpeed * (1.0 + options.speedTolerance) + 1e-12)
                    s << "turns at " << turn / dt << " rad/s, limit " << options.angularSpeed << " (waypoint "
                      << k << ")";
                if (!s.str().empty())
                {
                    tooFast = violation(Kind::TooFast, w[k].time, {b.name}, s.str());
                    break;
                }
            }
        }
        return tooFast;
    }

    /// The earliest contact or bounds violation of the continuous motion (not past \a notAfter).
    std::optional<PlanViolation> motion(const Tracks& tracks, std::optional<double> notAfter) const
    {
        const std::vector<double> times = intervalTimes(tracks);
        std::vector<Move> moves(n);
        for (std::size_t iv = 0; iv + 1 < times.size(); ++iv)
        {
            const double ta = times[iv], tb = times[iv + 1];
            if (notAfter && ta > *notAfter)
                break;
            stopIfAsked();
            for (std::size_t i = 0; i < n; ++i)
                moves[i] = moveOver(*tracks[i], i, ta, tb);
            EarliestInInterval earliest(ta, tb - ta);
            robotsAlone(moves, earliest);
            robotPairs(moves, earliest);
            if (earliest.found())
                return earliest.found();
        }
        return std::nullopt;
    }

    /// Robot \a i over [ta, tb]: on one straight segment of its track, or parked after its last waypoint.
    Move moveOver(const std::vector<Waypoint>& w, std::size_t i, double ta, double tb) const
    {
        Move mv;
        mv.waypoints = &w;
        const auto up =
            std::upper_bound(w.begin(), w.end(), ta, [](double t, const Waypoint& p) { return t < p.time; });
        mv.parked = up == w.end();
        if (mv.parked)
        {
            mv.from = mv.to = w.back().pose.position;
            return mv;
        }
        mv.segment = static_cast<std::size_t>(up - w.begin()) - 1;
        const double t0 = w[mv.segment].time, t1 = w[mv.segment + 1].time;
        mv.s0 = (ta - t0) / (t1 - t0);
        mv.s1 = (tb - t0) / (t1 - t0);
        const Pose pa = m.poseOf(mv, mv.s0), pb = m.poseOf(mv, mv.s1);
        mv.from = pa.position;
        mv.to = pb.position;
        mv.travel = (mv.to - mv.from).norm();
        if (!m.bodies[i].round)
            mv.travel += turnAngle(pa, pb, m.dim) * m.bodies[i].bounding;
        return mv;
    }

    Pose poseAt(const Move& mv, double frac) const { return m.poseOf(mv, mv.s0 + frac * (mv.s1 - mv.s0)); }

    /// Sampled instants over an interval in which a point moves \a travel: none farther apart than the step.
    std::size_t samples(double travel) const
    {
        const double step = options.resolution * options.sampleFraction;
        return std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(travel / step)));
    }

    /// Each robot against the bounds and the obstacles: exact sweeps for round robots, sampled otherwise.
    void robotsAlone(const std::vector<Move>& moves, EarliestInInterval& earliest) const
    {
        for (std::size_t i = 0; i < n; ++i)
        {
            const Body& b = m.bodies[i];
            const Move& mv = moves[i];
            if (b.round)
            {
                earliest.consider(m.sweptOutOfBounds(i, mv.from, mv.to), Kind::OutOfBounds, {b.name},
                                  "leaves the workspace");
                earliest.consider(m.sweptObstacle(i, mv.from, mv.to), Kind::ObstacleContact, {b.name},
                                  "touches an obstacle");
                continue;
            }
            const std::size_t k = samples(mv.travel);
            for (std::size_t s = 0; s <= k; ++s)
            {
                const double frac = static_cast<double>(s) / k;
                if (earliest.before(frac))
                    break;
                if (s % kStopStride == kStopStride - 1)
                    stopIfAsked();
                const Pose p = poseAt(mv, frac);
                if (m.outOfBounds(i, p))
                    earliest.consider(frac, Kind::OutOfBounds, {b.name}, "leaves the workspace");
                else if (m.hitsObstacle(i, p))
                    earliest.consider(frac, Kind::ObstacleContact, {b.name}, "touches an obstacle");
            }
        }
    }

    /// Robot pairs whose swept boxes overlap: closed-form closest approach for two round robots, sampled
    /// static tests otherwise.
    void robotPairs(const std::vector<Move>& moves, EarliestInInterval& earliest) const
    {
        for (std::size_t i = 0; i < n; ++i)
        {
            const Move& mi = moves[i];
            const Body& bi = m.bodies[i];
            const Vec3 loI = mi.from.cwiseMin(mi.to).array() - bi.bounding;
            const Vec3 hiI = mi.from.cwiseMax(mi.to).array() + bi.bounding;
            stopIfAsked();
            for (std::size_t j = i + 1; j < n; ++j)
            {
                const Move& mj = moves[j];
                const Body& bj = m.bodies[j];
                const Vec3 loJ = mj.from.cwiseMin(mj.to).array() - bj.bounding;
                const Vec3 hiJ = mj.from.cwiseMax(mj.to).array() + bj.bounding;
                if ((hiI.head(m.dim).array() < loJ.head(m.dim).array()).any() ||
                    (hiJ.head(m.dim).array() < loI.head(m.dim).array()).any())
                    continue;
                if (bi.round && bj.round)
                {
                    earliest.consider(m.sweptPair(i, mi, j, mj), Kind::RobotContact, {bi.name, bj.name},
                                      "robots touch");
                    continue;
                }
                const std::size_t k = samples(std::max(mi.travel, mj.travel));
                for (std::size_t s = 0; s <= k; ++s)
                {
                    const double frac = static_cast<double>(s) / k;
                    if (earliest.before(frac))
                        break;
                    if (s % kStopStride == kStopStride - 1)
                        stopIfAsked();
                    if (m.touch(i, poseAt(mi, frac), j, poseAt(mj, frac)))
                        earliest.consider(frac, Kind::RobotContact, {bi.name, bj.name}, "robots touch");
                }
            }
        }
    }

    std::optional<PlanViolation> goals(const Plan& plan, const Tracks& tracks) const
    {
        for (std::size_t i = 0; i < n; ++i)
        {
            const Robot& r = scenario.robots[i];
            const Waypoint& last = tracks[i]->back();
            const double offset = (last.pose.position - r.goal.position).head(m.dim).norm();
            const double turn = m.bodies[i].round ? 0.0 : turnAngle(last.pose, r.goal, m.dim);
            if (offset > scenario.goalTolerance + 1e-9 || turn > options.goalAngleTolerance + 1e-9)
            {
                std::ostringstream s;
                s << "ends " << offset << " m from its goal (tolerance " << scenario.goalTolerance << ")";
                if (turn > options.goalAngleTolerance + 1e-9)
                    s << ", turned " << turn << " rad away";
                return violation(Kind::WrongGoal, plan.makespan, {r.name}, s.str());
            }
        }
        return std::nullopt;
    }
};

std::optional<PlanViolation> PlanValidator::firstViolation(const Plan& plan) const
{
    return firstViolation(plan, nullptr);
}

std::optional<PlanViolation> PlanValidator::firstViolation(const Plan& plan,
                                                           const std::function<bool()>& stop) const
{
    const Steps steps{scenario_, options_, *impl_, scenario_.robots.size(), stop};
    Tracks tracks;
    if (auto v = steps.structure(plan, tracks))
        return v;
    if (auto v = steps.starts(tracks))
        return v;
    // Speeds and the continuous motion are both checked; the earlier violation is reported.
    const std::optional<PlanViolation> tooFast = steps.speeds(tracks);
    const std::optional<PlanViolation> spatial =
        steps.motion(tracks, tooFast ? std::optional<double>(tooFast->time) : std::nullopt);
    if (tooFast && (!spatial || tooFast->time <= spatial->time))
        return tooFast;
    if (spatial)
        return spatial;
    return steps.goals(plan, tracks);
}
}  // namespace ompl_cdr
