#include "ompl_cdr/TemporalPlanGraph.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace ompl_cdr
{
namespace
{
using Vec3 = Eigen::Vector3d;

/// Pieces shorter than this (seconds) are no motion.
constexpr double kMinDuration = 1e-9;
/// Seconds an alignment cut leaves at least on either side.
constexpr double kMinPieceSeconds = 1e-6;
/// Rounds after the refinements that only cut unorderable pairs' moves at each other's piece times.
constexpr int kAlignRounds = 2;
/// Seconds by which a piece may overlap the next in the plan's timing and still count as before it.
constexpr double kTimeSlack = 1e-9;

double pointSegmentDistance(const Vec3& p, const Vec3& a, const Vec3& b)
{
    const Vec3 ab = b - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    return (a + t * ab - p).norm();
}

/// Distance between segments [p0, p1] and [q0, q1] (closest points of two segments, clamped).
double segmentDistance(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1)
{
    const Vec3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
    const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
    if (a <= 1e-18 && e <= 1e-18)
        return r.norm();
    if (a <= 1e-18)
        return pointSegmentDistance(p0, q0, q1);
    if (e <= 1e-18)
        return pointSegmentDistance(q0, p0, p1);
    const double c = d1.dot(r), b = d1.dot(d2), denom = a * e - b * b;
    double s = denom > 1e-18 * a * e ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
    double t = (b * s + f) / e;
    if (t < 0.0)
    {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
    }
    else if (t > 1.0)
    {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
    }
    return (p0 + s * d1 - (q0 + t * d2)).norm();
}

/// Fractions 0 = f0 < f1 < ... = 1 at which a move from time \a t0 to \a t1 is cut: \a parts equal pieces,
/// also cut at the \a times inside it.
std::vector<double> cutFractions(std::size_t parts, const std::vector<double>& times, double t0, double t1)
{
    std::vector<double> at;
    for (std::size_t k = 0; k <= parts; ++k)
        at.push_back(static_cast<double>(k) / static_cast<double>(parts));
    for (double t : times)
        if (t > t0 && t < t1)
            at.push_back((t - t0) / (t1 - t0));
    std::sort(at.begin(), at.end());
    // Cuts closer than kMinPieceSeconds make no piece of their own (speeds of shorter ones drown in
    // round-off).
    const double minFraction = std::max(1e-9, kMinPieceSeconds / (t1 - t0));
    std::vector<double> kept{0.0};
    for (double f : at)
        if (f - kept.back() > minFraction && 1.0 - f > minFraction)
            kept.push_back(f);
    kept.push_back(1.0);
    return kept;
}

struct CellKey
{
    long long x, y, z;
    bool operator==(const CellKey& o) const { return x == o.x && y == o.y && z == o.z; }
};
struct CellHash
{
    std::size_t operator()(const CellKey& k) const
    {
        return static_cast<std::size_t>(k.x * 73856093LL ^ k.y * 19349663LL ^ k.z * 83492791LL);
    }
};
}  // namespace

std::optional<TemporalPlanGraph> TemporalPlanGraph::build(const Plan& plan, const std::vector<double>& radii,
                                                          const MakespanMetric& metric,
                                                          const Options& options)
{
    const std::size_t n = plan.robots.size();
    if (radii.size() != n || metric.robotCount() != n)
        throw std::invalid_argument("TemporalPlanGraph: one radius and one speed per robot of the plan");
    const int dim = plan.dimension;
    const double maxRadius = n ? *std::max_element(radii.begin(), radii.end()) : 0.0;
    double maxStep = options.maxStep;
    if (!(maxStep > 0.0))
        maxStep = n ? std::max(1e-3, 2.0 * *std::min_element(radii.begin(), radii.end())) : 1.0;

    // 1. Each robot's moves: its own segments, collinear runs at one velocity merged, waits left out, cut
    // into pieces of at most maxStep. A piece keeps the time span it had in the plan.
    auto travel = [&](std::size_t i, const Pose& a, const Pose& b)
    {
        double d = (b.position - a.position).norm();
        if (metric.countsRotation(i))
            d += rotationAngle(a, b, dim) * radii[i];
        return d;
    };
    struct Move
    {
        Pose from, to;
        double t0, t1;
    };
    std::vector<std::vector<Move>> moves(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        const auto& w = plan.robots[i].waypoints;
        for (std::size_t k = 0; k + 1 < w.size(); ++k)
        {
            if (metric.robotDuration(i, w[k].pose, w[k + 1].pose) <= kMinDuration)
                continue;
            auto& list = moves[i];
            if (!list.empty() && list.back().t1 == w[k].time && !metric.countsRotation(i))
            {
                Move& last = list.back();
                const Vec3 v0 = (last.to.position - last.from.position) / (last.t1 - last.t0);
                const Vec3 v1 = (w[k + 1].pose.position - w[k].pose.position) / (w[k + 1].time - w[k].time);
                if ((v1 - v0).norm() <= 1e-9 * std::max(1.0, v0.norm()))
                {
                    last.to = w[k + 1].pose;
                    last.t1 = w[k + 1].time;
                    continue;
                }
            }
            list.push_back({w[k].pose, w[k + 1].pose, w[k].time, w[k + 1].time});
        }
    }
    // Pieces per move; a move's pieces are cut finer where a pair cannot be ordered or one trails another.
    std::vector<std::vector<std::size_t>> cuts(n);
    for (std::size_t i = 0; i < n; ++i)
        for (const Move& m : moves[i])
            cuts[i].push_back(std::max<std::size_t>(
                1, static_cast<std::size_t>(std::ceil(travel(i, m.from, m.to) / maxStep))));
    const double finest = maxStep / 8.0;
    // Times at which a move is also cut: those of the pieces of other robots it could not be ordered with,
    // so that the two move piece by piece in step (a robot tailing another closer than a piece length is
    // orderable only so, however fine both are cut).
    std::vector<std::vector<std::vector<double>>> aligned(n);
    for (std::size_t i = 0; i < n; ++i)
        aligned[i].resize(moves[i].size());

    const auto stopped = [&options] { return options.stop && options.stop(); };
    // After the refinements, rounds that only align the moves of unorderable pairs.
    const int lastRound = options.refinements + kAlignRounds;
    for (int round = 0; round <= lastRound; ++round)
    {
        if (stopped())
            return std::nullopt;
        TemporalPlanGraph g;
        g.source_ = plan;
        g.byRobot_.assign(n, {});
        std::vector<std::pair<std::size_t, std::size_t>> origin;  // (robot, move) of every piece
        double step = 0.0;
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t m = 0; m < moves[i].size(); ++m)
            {
                const Move& mv = moves[i][m];
                const std::vector<double> at = cutFractions(cuts[i][m], aligned[i][m], mv.t0, mv.t1);
                for (std::size_t k = 0; k + 1 < at.size(); ++k)
                {
                    const double s0 = at[k], s1 = at[k + 1];
                    Piece p;
                    p.robot = i;
                    p.interval = m;
                    p.t0 = mv.t0 + s0 * (mv.t1 - mv.t0);
                    p.t1 = k + 2 == at.size() ? mv.t1 : mv.t0 + s1 * (mv.t1 - mv.t0);
                    p.from = k == 0 ? mv.from : RobotPlan::interpolate(mv.from, mv.to, s0, dim);
                    p.to = k + 2 == at.size() ? mv.to : RobotPlan::interpolate(mv.from, mv.to, s1, dim);
                    p.duration = metric.robotDuration(i, p.from, p.to);
                    if (p.duration <= kMinDuration)
                        continue;
                    step = std::max(step, (p.to.position - p.from.position).norm());
                    g.byRobot_[i].push_back(g.pieces_.size());
                    g.pieces_.push_back(std::move(p));
                    origin.push_back({i, m});
                }
            }

        // 2. Conflicting pairs from a spatial hash of the pieces' midpoints: two sweeps within collision
        // distance have midpoints within one cell of each other.
        const double cell = std::max(1e-6, step + 2.0 * maxRadius + options.clearance);
        std::unordered_map<CellKey, std::vector<std::size_t>, CellHash> grid;
        auto keyOf = [&](const Piece& p)
        {
            const Vec3 c = 0.5 * (p.from.position + p.to.position) / cell;
            return CellKey{static_cast<long long>(std::floor(c.x())),
                           static_cast<long long>(std::floor(c.y())),
                           dim == 3 ? static_cast<long long>(std::floor(c.z())) : 0};
        };
        for (std::size_t p = 0; p < g.pieces_.size(); ++p)
            grid[keyOf(g.pieces_[p])].push_back(p);
        std::vector<char> refine(g.pieces_.size(), 0);
        bool unorderable = false, refinable = false;
        const int zr = dim == 3 ? 1 : 0;
        for (std::size_t p = 0; p < g.pieces_.size(); ++p)
        {
            if (p % 256 == 0 && stopped())
                return std::nullopt;
            Piece& a = g.pieces_[p];
            const CellKey key = keyOf(a);
            for (long long dx = -1; dx <= 1; ++dx)
                for (long long dy = -1; dy <= 1; ++dy)
                    for (long long dz = -zr; dz <= zr; ++dz)
                    {
                        const auto it = grid.find({key.x + dx, key.y + dy, key.z + dz});
                        if (it == grid.end())
                            continue;
                        for (std::size_t q : it->second)
                        {
                            Piece& b = g.pieces_[q];
                            if (q <= p || b.robot == a.robot)
                                continue;
                            if (options.pairTestsLeft && (*options.pairTestsLeft)-- == 0)
                                return std::nullopt;
                            const double reach = radii[a.robot] + radii[b.robot] + options.clearance;
                            if (segmentDistance(a.from.position, a.to.position, b.from.position,
                                                b.to.position) >= reach)
                                continue;
                            if (a.t1 <= b.t0 + kTimeSlack)
                            {
                                b.after.push_back(p);
                                continue;
                            }
                            if (b.t1 <= a.t0 + kTimeSlack)
                            {
                                a.after.push_back(q);
                                continue;
                            }
                            // They overlapped in time: one waits where it stands while the other moves.
                            // (Off the other's bounding disc is enough: the plan itself may pass closer than
                            // reach, so requiring reach here would leave such pairs unorderable.)
                            const double contact = radii[a.robot] + radii[b.robot];
                            auto clear = [&](const Piece& mover, const Pose& stand) {
                                return pointSegmentDistance(stand.position, mover.from.position,
                                                            mover.to.position) >= contact;
                            };
                            const bool coarse = std::max(travel(a.robot, a.from, a.to),
                                                         travel(b.robot, b.from, b.to)) > finest;
                            bool ordered = true;
                            if (clear(a, b.from) && clear(b, a.to))
                                b.after.push_back(p);
                            else if (clear(b, a.from) && clear(a, b.to))
                                a.after.push_back(q);
                            else
                                ordered = false;
                            unorderable = unorderable || !ordered;
                            if (!ordered)
                            {
                                auto& atA = aligned[origin[p].first][origin[p].second];
                                auto& atB = aligned[origin[q].first][origin[q].second];
                                atA.insert(atA.end(), {b.t0, b.t1});
                                atB.insert(atB.end(), {a.t0, a.t1});
                            }
                            // Coarse pieces are cut finer (also ordered ones: a follower may trail by a
                            // piece); unorderable ones are also cut at each other's times (aligned).
                            if (coarse || (!ordered && round < options.refinements))
                            {
                                refine[p] = refine[q] = 1;
                                refinable = true;
                            }
                        }
                    }
        }
        if (unorderable || (refinable && round < options.refinements))
        {
            if (round == lastRound)
                return std::nullopt;
            // A move with a piece to refine is cut twice as fine.
            std::vector<std::vector<char>> finer(n);
            for (std::size_t i = 0; i < n; ++i)
                finer[i].assign(moves[i].size(), 0);
            for (std::size_t p = 0; p < g.pieces_.size(); ++p)
                if (refine[p])
                    finer[origin[p].first][origin[p].second] = 1;
            for (std::size_t i = 0; i < n; ++i)
                for (std::size_t m = 0; m < moves[i].size(); ++m)
                    if (finer[i][m] && round < options.refinements)
                        cuts[i][m] *= 2;
            continue;
        }

        // 3. Keep, per piece and other robot, only the latest piece waited for (the robot's own order implies
        // the earlier ones).
        for (Piece& p : g.pieces_)
        {
            std::sort(p.after.begin(), p.after.end(),
                      [&](std::size_t x, std::size_t y) {
                          return g.pieces_[x].robot != g.pieces_[y].robot
                                     ? g.pieces_[x].robot < g.pieces_[y].robot
                                     : x > y;
                      });
            p.after.erase(std::unique(p.after.begin(), p.after.end(),
                                      [&](std::size_t x, std::size_t y)
                                      { return g.pieces_[x].robot == g.pieces_[y].robot; }),
                          p.after.end());
            for (std::size_t q : p.after)
                g.pieces_[q].released = true;
        }
        return g;
    }
    return std::nullopt;
}

std::size_t TemporalPlanGraph::edgeCount() const
{
    std::size_t e = 0;
    for (const Piece& p : pieces_)
        e += p.after.size();
    return e;
}

Plan TemporalPlanGraph::schedule() const
{
    // Earliest start of every piece (Kahn's order over own-robot order and the precedence edges).
    const std::size_t count = pieces_.size();
    std::vector<std::size_t> ownPrev(count, count), indegree(count, 0);
    std::vector<std::vector<std::size_t>> successors(count);
    for (const auto& chain : byRobot_)
        for (std::size_t k = 1; k < chain.size(); ++k)
        {
            ownPrev[chain[k]] = chain[k - 1];
            successors[chain[k - 1]].push_back(chain[k]);
            ++indegree[chain[k]];
        }
    for (std::size_t p = 0; p < count; ++p)
        for (std::size_t q : pieces_[p].after)
        {
            successors[q].push_back(p);
            ++indegree[p];
        }
    std::vector<double> start(count, 0.0), end(count, 0.0);
    std::vector<std::size_t> ready;
    for (std::size_t p = 0; p < count; ++p)
        if (indegree[p] == 0)
            ready.push_back(p);
    std::size_t done = 0;
    while (!ready.empty())
    {
        const std::size_t p = ready.back();
        ready.pop_back();
        ++done;
        double s = ownPrev[p] < count ? end[ownPrev[p]] : 0.0;
        for (std::size_t q : pieces_[p].after)
            s = std::max(s, end[q]);
        start[p] = s;
        end[p] = s + pieces_[p].duration;
        for (std::size_t q : successors[p])
            if (--indegree[q] == 0)
                ready.push_back(q);
    }
    if (done != count)
        throw std::logic_error("TemporalPlanGraph: the precedence edges form a cycle");

    // Waypoints: pieces of one move run back to back merge, unless a precedence starts or ends
    // between them.
    Plan out;
    out.scenario = source_.scenario;
    out.dimension = source_.dimension;
    out.robots.resize(byRobot_.size());
    std::vector<std::size_t> departs(count), arrives(count);
    for (std::size_t i = 0; i < byRobot_.size(); ++i)
    {
        RobotPlan& r = out.robots[i];
        r.name = source_.robots[i].name;
        r.waypoints.push_back({0.0, source_.robots[i].waypoints.front().pose});
        std::size_t last = count;
        for (std::size_t p : byRobot_[i])
        {
            const Piece& piece = pieces_[p];
            const bool merge = last < count && !pieces_[last].released && piece.after.empty() &&
                               pieces_[last].interval == piece.interval && start[p] <= end[last];
            if (merge)
            {
                r.waypoints.back() = {end[p], piece.to};
                departs[p] = departs[last];
            }
            else
            {
                if (start[p] > r.waypoints.back().time)
                    r.waypoints.push_back({start[p], r.waypoints.back().pose});
                departs[p] = r.waypoints.size() - 1;
                r.waypoints.push_back({end[p], piece.to});
            }
            arrives[p] = r.waypoints.size() - 1;
            last = p;
        }
        // A robot whose plan ends at a pose it only turned to (free for round robots) keeps that pose.
        const Pose& final = source_.robots[i].waypoints.back().pose;
        if ((final.position - r.waypoints.back().pose.position).norm() <= 1e-12)
            r.waypoints.back().pose = final;
        out.makespan = std::max(out.makespan, r.waypoints.back().time);
    }
    for (std::size_t p = 0; p < count; ++p)
        for (std::size_t q : pieces_[p].after)
            out.robots[pieces_[p].robot].precedences.push_back({departs[p], pieces_[q].robot, arrives[q]});
    for (RobotPlan& r : out.robots)
        std::sort(
            r.precedences.begin(), r.precedences.end(),
            [](const Precedence& a, const Precedence& b)
            { return std::tie(a.waypoint, a.robot, a.reached) < std::tie(b.waypoint, b.robot, b.reached); });
    return out;
}
}  // namespace ompl_cdr
