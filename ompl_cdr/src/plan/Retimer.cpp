#include "ompl_cdr/Retimer.h"

#include <algorithm>
#include <cmath>

#include "ompl_cdr/Angles.h"
#include "ompl_cdr/ProblemFactory.h"

namespace og = ompl::geometric;

namespace ompl_cdr
{
namespace
{
/// Event times closer than this (seconds) are one composite state of Retimer::toPath.
constexpr double kEventMergeSeconds = 1e-7;
/// Relative difference below which two velocities (or rotation rates) are one.
constexpr double kSameVelocity = 1e-9;
/// Radians a 2D robot may turn between two states of Retimer::toPath: well below pi, so that the composite
/// segment's shortest rotation is the one the plan made.
constexpr double kMaxTurnPerState = 0.5 * M_PI;

/// Appends to \a times the first and last waypoint times of \a r and every waypoint time at which its
/// velocity changes (it starts, stops, turns, or changes its rotation rate).
void appendVelocityChanges(const RobotPlan& r, int dimension, std::vector<double>& times)
{
    const auto& w = r.waypoints;
    if (w.empty())
        return;
    times.push_back(w.front().time);
    double turned = 0.0;  // radians since the last time appended (2D)
    for (std::size_t k = 1; k + 1 < w.size(); ++k)
    {
        const double d0 = w[k].time - w[k - 1].time, d1 = w[k + 1].time - w[k].time;
        bool same = d0 > 0.0 && d1 > 0.0;
        if (same)
        {
            const Eigen::Vector3d v0 = (w[k].pose.position - w[k - 1].pose.position) / d0;
            const Eigen::Vector3d v1 = (w[k + 1].pose.position - w[k].pose.position) / d1;
            same = (v1 - v0).norm() <= kSameVelocity * std::max(1.0, v0.norm());
        }
        double turn = 0.0;
        if (same && dimension == 2)
        {
            const double y0 = wrapToPi(w[k].pose.yaw - w[k - 1].pose.yaw);
            const double y1 = wrapToPi(w[k + 1].pose.yaw - w[k].pose.yaw);
            same = std::abs(y1 / d1 - y0 / d0) <= kSameVelocity * std::max(1.0, std::abs(y0 / d0)) &&
                   turned + std::abs(y0) + std::abs(y1) <= kMaxTurnPerState;
            turn = std::abs(y0);
        }
        else if (same)
            same = w[k].pose.orientation.coeffs() == w[k - 1].pose.orientation.coeffs() &&
                   w[k + 1].pose.orientation.coeffs() == w[k].pose.orientation.coeffs();
        if (same)
        {
            turned += turn;
            continue;
        }
        times.push_back(w[k].time);
        turned = 0.0;
    }
    times.push_back(w.back().time);
}

/// RobotPlan::poseAt(t) for nondecreasing times \a t: \a next (0 at first) is the index of the first
/// waypoint after the previous time. In 2D the orientation (a quaternion from the yaw) is left at its
/// default: MultiRobotSpace::setPose reads only the position and the yaw there, and toPath sets ~1e6 poses at
/// N = 100.
Pose poseAtFrom(const RobotPlan& r, double t, int dimension, std::size_t& next)
{
    const auto& w = r.waypoints;
    while (next < w.size() && !(t < w[next].time))
        ++next;
    if (next == 0)
        return w.front().pose;
    if (next == w.size())
        return w.back().pose;
    const Waypoint& a = w[next - 1];
    const Waypoint& b = w[next];
    const double span = b.time - a.time;
    const double s = span > 0.0 ? (t - a.time) / span : 1.0;
    return dimension == 2 ? RobotPlan::interpolatePositionYaw(a.pose, b.pose, s)
                          : RobotPlan::interpolate(a.pose, b.pose, s, dimension);
}
}  // namespace

Retimer::Retimer(MultiRobotSpacePtr space, MakespanMetric metric, std::vector<double> radii,
                 TemporalPlanGraph::Options options)
    : space_(std::move(space)), metric_(std::move(metric)), radii_(std::move(radii)), options_(options)
{
    if (radii_.size() != space_->robotCount() || metric_.robotCount() != space_->robotCount())
        throw std::invalid_argument("Retimer: one radius and one speed per robot of the space");
    if (!options_.pairTestsLeft)
        options_.pairTestsLeft = std::make_shared<std::uint64_t>(kPairTestBudget);
}

Retimer Retimer::forProblem(const MultiRobotProblem& problem)
{
    std::vector<double> radii(problem.robotCount());
    for (std::size_t i = 0; i < radii.size(); ++i)
        radii[i] = problem.checker()->boundingRadius(i);
    return Retimer(problem.space(), problem.makespan(), radii);
}

Plan Retimer::lockstepPlan(const og::PathGeometric& path) const
{
    Plan plan;
    plan.dimension = space_->dimension();
    plan.robots.resize(space_->robotCount());
    for (RobotPlan& r : plan.robots)
        r.waypoints.reserve(path.getStateCount());
    double t = 0.0;
    for (std::size_t k = 0; k < path.getStateCount(); ++k)
    {
        if (k > 0)
            t += metric_.segmentDuration(*space_, path.getState(k - 1), path.getState(k));
        for (unsigned int i = 0; i < space_->robotCount(); ++i)
            plan.robots[i].waypoints.push_back({t, space_->pose(path.getState(k), i)});
    }
    for (unsigned int i = 0; i < space_->robotCount(); ++i)
        plan.robots[i].name = space_->getSubspace(i)->getName();
    plan.makespan = t;
    return plan;
}

std::optional<Plan> Retimer::retime(const Plan& plan, bool orLonger) const
{
    const auto graph = TemporalPlanGraph::build(plan, radii_, metric_, options_);
    if (!graph)
        return std::nullopt;
    Plan retimed = graph->schedule();
    retimed.scenario = plan.scenario;
    if (!orLonger && retimed.makespan > plan.makespan * (1.0 + 1e-12))
        return std::nullopt;
    return retimed;
}

std::optional<Plan> Retimer::retime(const og::PathGeometric& path, bool orLonger) const
{
    return retime(lockstepPlan(path), orLonger);
}

og::PathGeometric Retimer::toPath(const Plan& plan, const ompl::base::SpaceInformationPtr& si) const
{
    og::PathGeometric path(si);
    toPath(plan, path);
    return path;
}

void Retimer::toPath(const Plan& plan, og::PathGeometric& path) const
{
    // Only the times at which some robot's velocity changes need a state: in between, every robot moves
    // linearly at one velocity, which the lockstep timing of the composite segment reproduces (some robot
    // moves at its top speed throughout, as it did in each interval merged). On long plans most waypoint
    // times are not such changes (pieces of one move cut around precedences), and each composite state sets
    // every robot's pose.
    std::vector<double> times;
    for (const RobotPlan& r : plan.robots)
        appendVelocityChanges(r, plan.dimension, times);
    std::sort(times.begin(), times.end());
    // Event times of different robots that only round-off separates make one state: a segment of 1e-15 s
    // would time its robots' round-off as speed. The last time (every robot arrived) is kept.
    std::vector<double> events;
    for (double t : times)
        if (events.empty() || t > events.back() + kEventMergeSeconds)
            events.push_back(t);
    if (!times.empty() && times.back() > events.back())
        events.back() = times.back();
    // The path's own states are refilled and only the missing ones allocated: the anytime step rebuilds a
    // path about as long as the retimed one it replaces.
    const ompl::base::SpaceInformationPtr& si = path.getSpaceInformation();
    std::vector<ompl::base::State*>& states = path.getStates();
    for (std::size_t k = events.size(); k < states.size(); ++k)
        si->freeState(states[k]);
    const std::size_t kept = std::min(states.size(), events.size());
    states.resize(events.size(), nullptr);
    // The events are visited in time order: one cursor per robot instead of a search per pose.
    std::vector<std::size_t> next(plan.robots.size(), 0);
    for (std::size_t k = 0; k < events.size(); ++k)
    {
        if (k >= kept)
            states[k] = si->allocState();
        for (unsigned int i = 0; i < plan.robots.size(); ++i)
            space_->setPose(states[k], i, poseAtFrom(plan.robots[i], events[k], plan.dimension, next[i]));
    }
}
}  // namespace ompl_cdr
