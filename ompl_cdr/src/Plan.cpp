#include "ompl_cdr/Plan.h"

#include <stdexcept>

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
}  // namespace ompl_cdr
