#include "ompl_cdr/ScenarioValidation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <sstream>

namespace ompl_cdr
{
namespace
{
constexpr double kTouchTolerance = 1e-9;

std::string number(double v)
{
    std::ostringstream out;
    out.precision(6);
    out << v;
    return out.str();
}

std::string point(const Eigen::Vector3d& p, int dimension)
{
    std::string s = "(" + number(p.x()) + ", " + number(p.y());
    if (dimension == 3)
        s += ", " + number(p.z());
    return s + ")";
}

std::optional<std::string> poseProblem(const Scenario& scenario, const Robot& robot, const Pose& pose)
{
    const int dim = scenario.dimension;
    const skeleton::Workspace& ws = scenario.workspace;
    const Eigen::Vector3d& p = pose.position;
    for (int a = 0; a < dim; ++a)
        if (!(p[a] >= ws.bounds.min[a] && p[a] <= ws.bounds.max[a]))
            return "position " + point(p, dim) + " is outside the workspace bounds " +
                   point(ws.bounds.min, dim) + " .. " + point(ws.bounds.max, dim);
    const double radius = robot.geometry.boundingRadius(dim);
    const double clearance = ws.clearance(p);
    if (clearance + kTouchTolerance < radius)
    {
        if (clearance <= 0.0)
            return "position " + point(p, dim) + " is inside an obstacle or on the workspace boundary";
        return "position " + point(p, dim) + " is in collision: clearance " + number(clearance) +
               " m to the nearest obstacle or boundary is less than the robot's bounding radius " +
               number(radius) + " m";
    }
    return std::nullopt;
}

// --- reachability grid ------------------------------------------------------------------------------

/// Connected components of the cells whose centres have clearance >= threshold.
class FreeCellGrid
{
public:
    FreeCellGrid(const skeleton::Workspace& ws, double radius, double resolution)
        : ws_(ws), dim_(ws.dimension), h_(resolution), radius_(radius)
    {
        threshold_ = radius + 0.5 * h_ * std::sqrt(static_cast<double>(dim_));
        for (int a = 0; a < 3; ++a)
            size_[a] = a < dim_
                           ? std::max<long>(
                                 1, static_cast<long>(std::ceil((ws.bounds.max[a] - ws.bounds.min[a]) / h_)))
                           : 1;
        label_.assign(static_cast<std::size_t>(size_[0] * size_[1] * size_[2]), kFree);
        markBlocked();
        labelComponents();
    }

    /// The component a free-space point joins, or -1 if no neighbouring free cell is provably reachable.
    long componentOf(const Eigen::Vector3d& p) const
    {
        std::array<long, 3> c{};
        for (int a = 0; a < 3; ++a)
            c[a] = a < dim_ ? std::clamp(static_cast<long>(std::floor((p[a] - ws_.bounds.min[a]) / h_)), 0L,
                                         size_[a] - 1)
                            : 0;
        std::vector<std::pair<double, std::size_t>> candidates;
        const long dz = dim_ == 3 ? 1 : 0;
        for (long i = c[0] - 1; i <= c[0] + 1; ++i)
            for (long j = c[1] - 1; j <= c[1] + 1; ++j)
                for (long k = c[2] - dz; k <= c[2] + dz; ++k)
                {
                    if (i < 0 || j < 0 || k < 0 || i >= size_[0] || j >= size_[1] || k >= size_[2])
                        continue;
                    const std::size_t idx = index(i, j, k);
                    if (label_[idx] >= 0)
                        candidates.emplace_back((centre(i, j, k) - p).squaredNorm(), idx);
                }
        std::sort(candidates.begin(), candidates.end());
        for (const auto& [d2, idx] : candidates)
        {
            const long k = static_cast<long>(idx) / (size_[0] * size_[1]);
            const long rest = static_cast<long>(idx) % (size_[0] * size_[1]);
            if (segmentClear(p, centre(rest % size_[0], rest / size_[0], k)))
                return label_[idx];
        }
        return -1;
    }

private:
    static constexpr std::int32_t kBlocked = -2;
    static constexpr std::int32_t kFree = -1;

    std::size_t index(long i, long j, long k) const
    {
        return static_cast<std::size_t>((k * size_[1] + j) * size_[0] + i);
    }

    Eigen::Vector3d centre(long i, long j, long k) const
    {
        Eigen::Vector3d c = ws_.bounds.min + h_ * Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5);
        if (dim_ == 2)
            c.z() = 0.0;
        return c;
    }

    /// Index range of cells whose centres lie within [lo, hi] along axis a.
    std::pair<long, long> range(int a, double lo, double hi) const
    {
        if (a >= dim_)
            return {0, 0};
        const long first = static_cast<long>(std::floor((lo - ws_.bounds.min[a]) / h_ - 0.5));
        const long last = static_cast<long>(std::ceil((hi - ws_.bounds.min[a]) / h_ - 0.5));
        return {std::max(0L, first), std::min(size_[a] - 1, last)};
    }

    template <typename Distance>
    void blockNear(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, Distance distance)
    {
        const auto [i0, i1] = range(0, lo.x() - threshold_, hi.x() + threshold_);
        const auto [j0, j1] = range(1, lo.y() - threshold_, hi.y() + threshold_);
        const auto [k0, k1] = range(2, lo.z() - threshold_, hi.z() + threshold_);
        for (long k = k0; k <= k1; ++k)
            for (long j = j0; j <= j1; ++j)
                for (long i = i0; i <= i1; ++i)
                {
                    const std::size_t idx = index(i, j, k);
                    if (label_[idx] != kBlocked && distance(centre(i, j, k)) < threshold_)
                        label_[idx] = kBlocked;
                }
    }

    void markBlocked()
    {
        for (long k = 0; k < size_[2]; ++k)
            for (long j = 0; j < size_[1]; ++j)
                for (long i = 0; i < size_[0]; ++i)
                {
                    const Eigen::Vector3d c = centre(i, j, k);
                    for (int a = 0; a < dim_; ++a)
                        if (c[a] - ws_.bounds.min[a] < threshold_ || ws_.bounds.max[a] - c[a] < threshold_)
                            label_[index(i, j, k)] = kBlocked;
                }
        for (const skeleton::Box& box : ws_.boxes)
            blockNear(box.min, box.max,
                      [&](const Eigen::Vector3d& c) { return box.signedDistance(c, dim_); });
        if (dim_ != 2)
            return;
        for (const skeleton::Polygon& poly : ws_.polygons)
        {
            if (poly.vertices.empty())
                continue;
            Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
            Eigen::Vector3d hi = -lo;
            for (const Eigen::Vector2d& v : poly.vertices)
            {
                lo.head<2>() = lo.head<2>().cwiseMin(v);
                hi.head<2>() = hi.head<2>().cwiseMax(v);
            }
            lo.z() = hi.z() = 0.0;
            blockNear(lo, hi, [&](const Eigen::Vector3d& c) { return poly.distance(c.head<2>()); });
        }
    }

    void labelComponents()
    {
        std::int32_t next = 0;
        std::vector<std::size_t> queue;
        const long strideJ = size_[0];
        const long strideK = size_[0] * size_[1];
        for (std::size_t seed = 0; seed < label_.size(); ++seed)
        {
            if (label_[seed] != kFree)
                continue;
            label_[seed] = next;
            queue.assign(1, seed);
            while (!queue.empty())
            {
                const long idx = static_cast<long>(queue.back());
                queue.pop_back();
                const long i = idx % strideJ;
                const long j = (idx / strideJ) % size_[1];
                const long k = idx / strideK;
                const std::array<std::pair<bool, long>, 6> neighbours{{{i > 0, idx - 1},
                                                                       {i + 1 < size_[0], idx + 1},
                                                                       {j > 0, idx - strideJ},
                                                                       {j + 1 < size_[1], idx + strideJ},
                                                                       {k > 0, idx - strideK},
                                                                       {k + 1 < size_[2], idx + strideK}}};
                for (const auto& [inside, n] : neighbours)
                    if (inside && label_[static_cast<std::size_t>(n)] == kFree)
                    {
                        label_[static_cast<std::size_t>(n)] = next;
                        queue.push_back(static_cast<std::size_t>(n));
                    }
            }
            ++next;
        }
    }

    /// Sphere tracing with the exact clearance: every step stays inside a ball known to be free.
    bool segmentClear(const Eigen::Vector3d& from, const Eigen::Vector3d& to) const
    {
        const Eigen::Vector3d delta = to - from;
        const double length = delta.norm();
        if (length == 0.0)
            return true;
        const Eigen::Vector3d dir = delta / length;
        double travelled = 0.0;
        for (int step = 0; step < 10000; ++step)
        {
            const double margin = ws_.clearance(from + travelled * dir) - radius_;
            if (margin < 1e-7)
                return false;
            travelled += margin;
            if (travelled >= length)
                return true;
        }
        return false;
    }

    const skeleton::Workspace& ws_;
    int dim_;
    double h_;
    double radius_;
    double threshold_{0.0};
    std::array<long, 3> size_{};
    std::vector<std::int32_t> label_;  // kBlocked, kFree (unlabelled) or a component id
};
}  // namespace

std::optional<StartGoalIssue> findStartGoalIssue(const Scenario& scenario)
{
    const auto& robots = scenario.robots;
    for (std::size_t i = 0; i < robots.size(); ++i)
    {
        if (auto problem = poseProblem(scenario, robots[i], robots[i].start))
            return StartGoalIssue{i, false, *problem};
        if (auto problem = poseProblem(scenario, robots[i], robots[i].goal))
            return StartGoalIssue{i, true, *problem};
    }
    for (bool goal : {false, true})
    {
        const char* which = goal ? "goal" : "start";
        for (std::size_t j = 0; j < robots.size(); ++j)
            for (std::size_t i = 0; i < j; ++i)
            {
                const Pose& a = goal ? robots[i].goal : robots[i].start;
                const Pose& b = goal ? robots[j].goal : robots[j].start;
                const double distance = (a.position - b.position).head(scenario.dimension).norm();
                const double radii = robots[i].geometry.boundingRadius(scenario.dimension) +
                                     robots[j].geometry.boundingRadius(scenario.dimension);
                if (distance + kTouchTolerance < radii)
                    return StartGoalIssue{j, goal,
                                          std::string("overlaps the ") + which + " of robots[" +
                                              std::to_string(i) + "] '" + robots[i].name + "': centres " +
                                              number(distance) + " m apart, bounding radii add up to " +
                                              number(radii) + " m"};
            }
    }
    return std::nullopt;
}

void validateScenario(const Scenario& scenario)
{
    if (auto issue = findStartGoalIssue(scenario))
        throw ScenarioError((scenario.file.empty() ? std::string("scenario") : scenario.file) + ": robots[" +
                            std::to_string(issue->robot) + "]." + (issue->goal ? "goal" : "start") + ": " +
                            issue->message);
}

std::vector<bool> verifyReachability(const Scenario& scenario, double resolution)
{
    std::map<double, FreeCellGrid> grids;
    std::vector<bool> reachable;
    reachable.reserve(scenario.robots.size());
    for (const Robot& robot : scenario.robots)
    {
        const double radius = robot.geometry.boundingRadius(scenario.dimension);
        auto it = grids.find(radius);
        if (it == grids.end())
            it = grids
                     .emplace(std::piecewise_construct, std::forward_as_tuple(radius),
                              std::forward_as_tuple(scenario.workspace, radius, resolution))
                     .first;
        const long start = it->second.componentOf(robot.start.position);
        const long goal = it->second.componentOf(robot.goal.position);
        reachable.push_back(start >= 0 && start == goal);
    }
    return reachable;
}
}  // namespace ompl_cdr
