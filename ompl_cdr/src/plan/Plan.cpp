#include "ompl_cdr/Plan.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ompl_cdr/Angles.h"

namespace ompl_cdr
{
Plan Plan::fromPath(const Scenario& scenario, const MultiRobotSpace& space, const MakespanMetric& metric,
                    const ompl::geometric::PathGeometric& path)
{
    if (space.robotCount() != scenario.robots.size())
        throw std::invalid_argument("Plan::fromPath: scenario and space disagree on the robot count");
    Plan plan;
    plan.scenario = scenario.name;
    plan.dimension = scenario.dimension;
    plan.robots.resize(space.robotCount());
    for (unsigned int i = 0; i < space.robotCount(); ++i)
    {
        plan.robots[i].name = scenario.robots[i].name;
        plan.robots[i].waypoints.reserve(path.getStateCount());
    }
    double t = 0.0;
    for (std::size_t k = 0; k < path.getStateCount(); ++k)
    {
        if (k > 0)
            t += metric.segmentDuration(space, path.getState(k - 1), path.getState(k));
        for (unsigned int i = 0; i < space.robotCount(); ++i)
            plan.robots[i].waypoints.push_back({t, space.pose(path.getState(k), i)});
    }
    plan.makespan = t;
    return plan;
}

Pose RobotPlan::interpolate(const Pose& a, const Pose& b, double s, int dimension)
{
    if (dimension == 2)
    {
        Pose p = interpolatePositionYaw(a, b, s);
        p.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(p.yaw, Eigen::Vector3d::UnitZ()));
        return p;
    }
    Pose p;
    p.position = a.position + s * (b.position - a.position);
    p.orientation = a.orientation.normalized().slerp(s, b.orientation.normalized());
    return p;
}

Pose RobotPlan::poseAt(double t, int dimension) const
{
    const auto& w = waypoints;
    const auto up =
        std::upper_bound(w.begin(), w.end(), t, [](double x, const Waypoint& p) { return x < p.time; });
    if (up == w.begin())
        return w.front().pose;
    if (up == w.end())
        return w.back().pose;
    const Waypoint& a = *(up - 1);
    const Waypoint& b = *up;
    const double span = b.time - a.time;
    return interpolate(a.pose, b.pose, span > 0.0 ? (t - a.time) / span : 1.0, dimension);
}

double Plan::arrivalTime(std::size_t robot) const
{
    const auto& w = robots.at(robot).waypoints;
    if (w.empty())
        return 0.0;
    const Pose& last = w.back().pose;
    std::size_t k = w.size() - 1;
    while (k > 0 && w[k - 1].pose.position == last.position && w[k - 1].pose.yaw == last.yaw &&
           w[k - 1].pose.orientation.coeffs() == last.orientation.coeffs())
        --k;
    return w[k].time;
}

double Plan::sumOfCosts() const
{
    double total = 0.0;
    for (std::size_t i = 0; i < robots.size(); ++i)
        total += arrivalTime(i);
    return total;
}

double Plan::lastWaypointTime() const
{
    double last = 0.0;
    for (const RobotPlan& r : robots)
        if (!r.waypoints.empty())
            last = std::max(last, r.waypoints.back().time);
    return last;
}
}  // namespace ompl_cdr
