#include "ompl_cdr/LowerBound.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <optional>
#include <set>

#include "detail/BoxDistances.h"
#include "detail/Corridors.h"
#include "detail/CrossingSchedule.h"
#include "detail/FreeSpaceCells.h"
#include "detail/VisibilityGraph.h"
#include "ompl_cdr/MultiRobotSpace.h"

namespace ompl_cdr
{
namespace
{
using Clock = std::chrono::steady_clock;
using detail::CellBox;
using Field = detail::BoxDistances::Field;

// At most this many corridors are tried (longest first), with this many schedule prefixes each.
constexpr std::size_t kMaxCorridors = 64;
constexpr std::size_t kScheduleNodes = 200000;

/// Everything computed once per robot radius.
struct RadiusModel
{
    std::unique_ptr<detail::VisibilityGraph> graph;   ///< 2D: exact shortest paths
    std::unique_ptr<detail::FreeSpaceCells> cells;    ///< a superset of the free centres
    std::unique_ptr<detail::BoxDistances> distances;  ///< path-length lower bounds over the cells
};

/// A corridor as seen by one radius: the centres' part of it and which side every free cell outside it is.
struct CorridorView
{
    CellBox inside;                     ///< the centres' region in the corridor
    std::vector<int> component;         ///< per cell, outside the corridor
    std::set<int> lowMouth, highMouth;  ///< components at the low and the high end face
    bool cut{false};                    ///< no component touches both ends
};

/// Where the end faces of the other corridors lie as seen from one corridor Q (per radius): per (P, end of P)
/// kOutside if every cell meeting P's centre region's end face is outside Q's, with kLow / kHigh if one of
/// them is in a component of U without Q that meets Q's low / high end face.
constexpr unsigned char kOutside = 1, kLow = 2, kHigh = 4;
using FaceSides = std::vector<unsigned char>;  // index (q * corridors + p) * 2 + (high end of p)

using Crossers = std::vector<std::optional<detail::CrossingJob>>;  // per robot

class BoundComputation
{
public:
    BoundComputation(const Scenario& scenario, const LowerBound::Options& options, Clock::time_point deadline)
        : s_(scenario), options_(options), deadline_(deadline)
    {
    }

    LowerBound run();

private:
    RadiusModel& model(double radius, bool withCells);
    /// The path-length field from a robot's start (or goal region), made on first use.
    const std::optional<Field>& field(std::size_t robot, bool fromGoal);
    double pathLength(std::size_t robot, std::string& method);
    std::optional<CellBox> centreRegion(const detail::Corridor& corridor, double radius) const;
    std::optional<CorridorView> view(const detail::Corridor& corridor, double radius);
    std::optional<detail::CrossingJob> crossingJob(std::size_t robot, const detail::Corridor& corridor,
                                                   const CorridorView& view);
    Crossers crossers(std::size_t corridor, std::map<double, FaceSides>& sides);
    void recordSides(std::size_t corridor, double radius, const CorridorView& view, FaceSides& sides) const;
    /// Raises releases and tails along chains of corridors; per corridor whether a job changed.
    std::vector<char> chainCrossings(std::vector<Crossers>& crossing,
                                     const std::map<double, FaceSides>& sides) const;
    double corridorBound(const detail::Corridor& corridor, const Crossers& crossing, std::size_t& jobCount);
    double lowerDistance(const std::optional<Field>& field, double radius, const CellBox& from,
                         const CellBox& to) const;
    CellBox start(std::size_t robot) const;
    CellBox goal(std::size_t robot) const;

    const Scenario& s_;
    const LowerBound::Options& options_;
    Clock::time_point deadline_;
    std::vector<detail::Corridor> corridors_;
    std::map<double, RadiusModel> models_;
    std::vector<double> radius_;
    struct LazyField
    {
        bool made{false};
        std::optional<Field> value;
    };
    std::vector<LazyField> fromStart_, fromGoal_;
};

CellBox BoundComputation::start(std::size_t robot) const
{
    Eigen::Vector3d p = s_.robots[robot].start.position;
    p.tail(3 - s_.dimension).setZero();
    return CellBox::point(p);
}

CellBox BoundComputation::goal(std::size_t robot) const
{
    // The cube around the goal that holds the tolerance ball: the robot ends somewhere in it.
    Eigen::Vector3d p = s_.robots[robot].goal.position, t = Eigen::Vector3d::Constant(s_.goalTolerance);
    p.tail(3 - s_.dimension).setZero();
    t.tail(3 - s_.dimension).setZero();
    return {p - t, p + t};
}

RadiusModel& BoundComputation::model(double radius, bool withCells)
{
    RadiusModel& m = models_[radius];
    const int dim = s_.dimension;
    if (dim == 2 && !m.graph && Clock::now() < deadline_)
        m.graph =
            std::make_unique<detail::VisibilityGraph>(s_.workspace, radius, options_.arcStep, deadline_);
    if (!withCells || m.cells || Clock::now() > deadline_)
        return m;
    // Every corridor's centre region must be a union of cells.
    std::array<std::vector<double>, 3> cuts;
    const double grown = detail::FreeSpaceCells::grownRadius(radius);
    for (const detail::Corridor& c : corridors_)
        for (int k = 0; k < dim; ++k)
        {
            const double inset = k == c.axis ? 0.0 : grown;
            cuts[k].push_back(c.box.lo[k] + inset);
            cuts[k].push_back(c.box.hi[k] - inset);
        }
    m.cells = std::make_unique<detail::FreeSpaceCells>(s_.workspace, dim, radius, cuts, deadline_);
    if (m.cells->complete())
        m.distances = std::make_unique<detail::BoxDistances>(*m.cells, deadline_);
    return m;
}

const std::optional<Field>& BoundComputation::field(std::size_t robot, bool fromGoal)
{
    LazyField& slot = (fromGoal ? fromGoal_ : fromStart_)[robot];
    if (!slot.made)
    {
        slot.made = true;
        const RadiusModel& m = model(radius_[robot], true);
        if (m.distances && m.distances->complete())
            slot.value = m.distances->from(fromGoal ? goal(robot) : start(robot), deadline_);
    }
    return slot.value;
}

double BoundComputation::lowerDistance(const std::optional<Field>& field, double radius, const CellBox& from,
                                       const CellBox& to) const
{
    double d = from.distance(to);
    const RadiusModel& m = models_.at(radius);
    if (field && m.distances && m.distances->complete())
    {
        const double viaCells = m.distances->to(*field, to);
        if (std::isfinite(viaCells))
            d = std::max(d, viaCells);
    }
    return d;
}

double BoundComputation::pathLength(std::size_t robot, std::string& method)
{
    const Robot& r = s_.robots[robot];
    const RadiusModel& m = models_.at(radius_[robot]);
    const double tolerance = s_.goalTolerance;
    const double straight = (r.goal.position - r.start.position).head(s_.dimension).norm();
    double length = std::max(0.0, straight - tolerance);
    method = "straight_line";
    // d(start, p) >= d(start, goal) - d(p, goal) for any p within the tolerance, and d(p, goal) is the
    // straight |p - goal| <= tolerance where the goal's clearance covers the tolerance disc.
    if (m.graph && m.graph->complete() &&
        s_.workspace.clearance(r.goal.position) >= radius_[robot] + tolerance)
        if (const auto d =
                m.graph->distance(r.start.position.head<2>(), r.goal.position.head<2>(), deadline_))
        {
            length = std::max(length, std::max(*d, straight) - tolerance);
            method = "visibility";
        }
    if (s_.dimension == 3 && field(robot, false))
    {
        const double d = lowerDistance(field(robot, false), radius_[robot], start(robot), goal(robot));
        if (d > length)
        {
            length = d;
            method = "cells";
        }
    }
    return length;
}

/// The end face of a corridor's centre region \a inside at its \a high (else low) end.
CellBox endFace(const CellBox& inside, int axis, bool high)
{
    CellBox face = inside;
    (high ? face.lo[axis] : face.hi[axis]) = high ? inside.hi[axis] : inside.lo[axis];
    return face;
}

std::optional<CellBox> BoundComputation::centreRegion(const detail::Corridor& corridor, double radius) const
{
    CellBox inside = corridor.box;
    const double grown = detail::FreeSpaceCells::grownRadius(radius);
    for (int k = 0; k < s_.dimension; ++k)
        if (k != corridor.axis)
        {
            inside.lo[k] += grown;
            inside.hi[k] -= grown;
            if (inside.lo[k] > inside.hi[k])
                return std::nullopt;  // the robot does not fit
        }
    return inside;
}

std::optional<CorridorView> BoundComputation::view(const detail::Corridor& corridor, double radius)
{
    const RadiusModel& m = model(radius, true);
    if (!m.cells || !m.cells->complete())
        return std::nullopt;
    const std::optional<CellBox> inside = centreRegion(corridor, radius);
    if (!inside)
        return std::nullopt;
    CorridorView v;
    v.inside = *inside;
    v.component = m.cells->components(&v.inside, deadline_);
    if (v.component.empty())
        return std::nullopt;
    const int a = corridor.axis;
    for (const bool high : {false, true})
    {
        for (std::size_t c : m.cells->cellsMeeting(endFace(v.inside, a, high)))
            if (v.component[c] >= 0)
                (high ? v.highMouth : v.lowMouth).insert(v.component[c]);
    }
    v.cut =
        std::none_of(v.lowMouth.begin(), v.lowMouth.end(), [&](int c) { return v.highMouth.count(c) > 0; });
    return v;
}

std::optional<detail::CrossingJob> BoundComputation::crossingJob(std::size_t robot,
                                                                 const detail::Corridor& corridor,
                                                                 const CorridorView& v)
{
    const RadiusModel& m = models_.at(radius_[robot]);
    auto labels = [&](const CellBox& region, std::set<int>& out)
    {
        for (std::size_t c : m.cells->cellsMeeting(region))
        {
            if (v.component[c] < 0)
                return false;  // the region reaches into the corridor
            out.insert(v.component[c]);
        }
        return !out.empty();
    };
    std::set<int> from, to;
    if (!labels(start(robot), from) || !labels(goal(robot), to))
        return std::nullopt;
    auto meets = [](const std::set<int>& x, const std::set<int>& y)
    { return std::any_of(x.begin(), x.end(), [&](int c) { return y.count(c) > 0; }); };
    if (meets(from, to))
        return std::nullopt;  // start and goal may be joined outside the corridor
    int direction = 0;
    if (!meets(from, v.highMouth) && !meets(to, v.lowMouth))
        direction = 1;
    else if (!meets(from, v.lowMouth) && !meets(to, v.highMouth))
        direction = -1;
    else
        return std::nullopt;
    const CellBox entry = endFace(v.inside, corridor.axis, direction < 0);
    const CellBox exit = endFace(v.inside, corridor.axis, direction > 0);
    const double speed = s_.robots[robot].maxSpeed;
    detail::CrossingJob job;
    job.direction = direction;
    job.speed = speed;
    job.release = lowerDistance(field(robot, false), radius_[robot], start(robot), entry) / speed;
    job.crossing = corridor.length() / speed;
    job.tail = lowerDistance(field(robot, true), radius_[robot], goal(robot), exit) / speed;
    return job;
}

Crossers BoundComputation::crossers(std::size_t q, std::map<double, FaceSides>& sides)
{
    const detail::Corridor& corridor = corridors_[q];
    std::map<double, std::optional<CorridorView>> views;
    Crossers out(s_.robots.size());
    for (std::size_t i = 0; i < s_.robots.size(); ++i)
    {
        auto it = views.find(radius_[i]);
        if (it == views.end())
        {
            it = views.emplace(radius_[i], view(corridor, radius_[i])).first;
            if (it->second && it->second->cut)
                recordSides(q, radius_[i], *it->second, sides[radius_[i]]);
        }
        if (it->second && it->second->cut)
            out[i] = crossingJob(i, corridor, *it->second);
    }
    return out;
}

void BoundComputation::recordSides(std::size_t q, double radius, const CorridorView& v,
                                   FaceSides& sides) const
{
    const std::size_t n = corridors_.size();
    sides.resize(n * n * 2, 0);
    const RadiusModel& m = models_.at(radius);
    for (std::size_t p = 0; p < n; ++p)
    {
        const std::optional<CellBox> region = p == q ? std::nullopt : centreRegion(corridors_[p], radius);
        if (!region)
            continue;
        for (const bool high : {false, true})
        {
            const std::vector<std::size_t> cells =
                m.cells->cellsMeeting(endFace(*region, corridors_[p].axis, high));
            unsigned char bits = cells.empty() ? 0 : kOutside;
            for (std::size_t c : cells)
            {
                if (v.component[c] < 0)
                {
                    bits = 0;  // the face reaches into Q
                    break;
                }
                bits |= (v.lowMouth.count(v.component[c]) ? kLow : 0) |
                        (v.highMouth.count(v.component[c]) ? kHigh : 0);
            }
            sides[(q * n + p) * 2 + (high ? 1 : 0)] = bits;
        }
    }
}

std::vector<char> BoundComputation::chainCrossings(std::vector<Crossers>& crossing,
                                                   const std::map<double, FaceSides>& sides) const
{
    // A robot that crosses corridors P and Q, where the end face by which it leaves P lies outside Q in
    // components of U without Q that do not meet the face by which it leaves Q, leaves P before it last
    // enters Q (docs/foundation.md, "Chains of corridors"): Q's release and P's tail grow by the other's
    // crossing and the distance between those faces.
    const std::size_t n = corridors_.size();  // sides are indexed by all corridors, crossing may be fewer
    std::vector<char> changed(crossing.size(), 0);
    for (std::size_t i = 0; i < s_.robots.size(); ++i)
    {
        const auto found = sides.find(radius_[i]);
        if (found == sides.end())
            continue;
        const FaceSides& side = found->second;
        std::vector<std::size_t> crossed;
        for (std::size_t q = 0; q < crossing.size(); ++q)
            if (crossing[q][i])
                crossed.push_back(q);
        struct Link
        {
            std::size_t p, q;
            double seconds;  // from leaving P to the last entry into Q
        };
        std::vector<Link> links;
        for (std::size_t p : crossed)
            for (std::size_t q : crossed)
            {
                if (p == q || side.size() != n * n * 2)
                    continue;
                const detail::CrossingJob &jp = *crossing[p][i], &jq = *crossing[q][i];
                const unsigned char bits = side[(q * n + p) * 2 + (jp.direction > 0 ? 1 : 0)];
                if (!(bits & kOutside) || (bits & (jq.direction > 0 ? kHigh : kLow)))
                    continue;
                const std::optional<CellBox> rp = centreRegion(corridors_[p], radius_[i]),
                                             rq = centreRegion(corridors_[q], radius_[i]);
                const CellBox exit = endFace(*rp, corridors_[p].axis, jp.direction > 0);
                const CellBox entry = endFace(*rq, corridors_[q].axis, jq.direction < 0);
                links.push_back({p, q, exit.distance(entry) / s_.robots[i].maxSpeed});
            }
        // Longest paths over these links (they cannot form a cycle in a solvable scenario; the passes are
        // capped anyway, and every value reached is a valid bound).
        for (std::size_t pass = 0; pass < crossed.size() && !links.empty(); ++pass)
        {
            bool grew = false;
            for (const Link& l : links)
            {
                detail::CrossingJob &jp = *crossing[l.p][i], &jq = *crossing[l.q][i];
                const double release = jp.release + jp.crossing + l.seconds;
                const double tail = l.seconds + jq.crossing + jq.tail;
                if (release > jq.release + 1e-12)
                {
                    jq.release = release;
                    changed[l.q] = 1;
                    grew = true;
                }
                if (tail > jp.tail + 1e-12)
                {
                    jp.tail = tail;
                    changed[l.p] = 1;
                    grew = true;
                }
            }
            if (!grew)
                break;
        }
    }
    return changed;
}

double BoundComputation::corridorBound(const detail::Corridor& corridor, const Crossers& crossing,
                                       std::size_t& jobCount)
{
    std::vector<std::pair<double, detail::CrossingJob>> candidates;  // (radius, job)
    for (std::size_t i = 0; i < s_.robots.size(); ++i)
        if (crossing[i])
            candidates.push_back({radius_[i], *crossing[i]});
    // Centres side by side in a cross-section: at most the section's width less both grown radii apart
    // per axis. Single-file if that is below the sum of the radii; the gap along the corridor is the rest.
    auto squaredGap = [&](double ra, double rb)
    {
        double across = 0.0;
        for (int k = 0; k < s_.dimension; ++k)
            if (k != corridor.axis)
            {
                const double side = corridor.box.hi[k] - corridor.box.lo[k] -
                                    detail::FreeSpaceCells::grownRadius(ra) -
                                    detail::FreeSpaceCells::grownRadius(rb);
                across += side * side;
            }
        return (ra + rb) * (ra + rb) - across;
    };
    // The larger a pair's radii, the less room: keep the largest robots while the smallest of them are
    // single-file among themselves.
    std::stable_sort(candidates.begin(), candidates.end(),
                     [](const auto& x, const auto& y) { return x.first > y.first; });
    std::vector<detail::CrossingJob> jobs;
    std::vector<double> radii;
    for (const auto& [r, job] : candidates)
    {
        if (squaredGap(r, r) <= 0.0)
            break;
        jobs.push_back(job);
        radii.push_back(r);
    }
    jobCount = jobs.size();
    if (jobs.empty())
        return 0.0;
    std::vector<std::vector<double>> spacing(jobs.size(), std::vector<double>(jobs.size()));
    for (std::size_t i = 0; i < jobs.size(); ++i)
        for (std::size_t j = 0; j < jobs.size(); ++j)
            spacing[i][j] = std::min(corridor.length(), std::sqrt(squaredGap(radii[i], radii[j])));
    return detail::crossingBound(jobs, spacing, kScheduleNodes, deadline_).makespan;
}

LowerBound BoundComputation::run()
{
    const auto begin = Clock::now();
    LowerBound bound;
    double largest = 0.0;
    for (const Robot& robot : s_.robots)
    {
        radius_.push_back(robotInscribedRadius(robot.geometry, s_.dimension));
        largest = std::max(largest, radius_.back());
    }
    fromStart_.resize(s_.robots.size());
    fromGoal_.resize(s_.robots.size());
    // 2D: the exact per-robot bounds come first; the corridors (which shape the cells) are only known after.
    // Two robots fit side by side in a section at least twice the sum of their radii wide.
    const bool planar = s_.dimension == 2;
    if (!planar)  // the cells need the corridors first: a quarter of the time at most
        corridors_ = detail::findCorridors(s_.workspace, s_.dimension, 4.0 * largest, kMaxCorridors,
                                           Clock::now() + (deadline_ - Clock::now()) / 4);
    for (std::size_t i = 0; i < s_.robots.size(); ++i)
    {
        model(radius_[i], !planar);
        std::string method;
        const double seconds = pathLength(i, method) / s_.robots[i].maxSpeed;
        bound.robotSeconds.push_back(seconds);
        bound.method.push_back(method);
        bound.makespan = std::max(bound.makespan, seconds);
        bound.sumOfCosts += seconds;
    }
    if (planar && Clock::now() < deadline_)
        corridors_ =
            detail::findCorridors(s_.workspace, s_.dimension, 4.0 * largest, kMaxCorridors, deadline_);
    // Every corridor on its own first (what a deadline leaves is as before), then the chained jobs of the
    // corridors they changed; both are bounds.
    std::vector<Crossers> crossing;
    std::map<double, FaceSides> sides;  // per radius
    auto schedule = [&](std::size_t q)
    {
        std::size_t jobs = 0;
        const double b = corridorBound(corridors_[q], crossing[q], jobs);
        if (b > bound.corridorMakespan)
        {
            bound.corridorMakespan = b;
            bound.corridorRobots = jobs;
        }
    };
    for (std::size_t q = 0; q < corridors_.size() && Clock::now() < deadline_; ++q)
    {
        crossing.push_back(crossers(q, sides));
        schedule(q);
    }
    if (options_.chainCorridors && Clock::now() < deadline_)
    {
        const std::vector<char> changed = chainCrossings(crossing, sides);
        for (std::size_t q = 0; q < crossing.size() && Clock::now() < deadline_; ++q)
            if (changed[q])
                schedule(q);
    }
    bound.makespan = std::max(bound.makespan, bound.corridorMakespan);
    bound.seconds = std::chrono::duration<double>(Clock::now() - begin).count();
    return bound;
}
}  // namespace

LowerBound LowerBound::compute(const Scenario& scenario, const Options& options)
{
    const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                             std::chrono::duration<double>(std::max(0.0, options.timeLimit)));
    return BoundComputation(scenario, options, deadline).run();
}
}  // namespace ompl_cdr
