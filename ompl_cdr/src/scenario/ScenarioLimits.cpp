#include "ompl_cdr/ScenarioLimits.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace ompl_cdr
{
namespace
{
std::string withUnit(double v, const char* unit)
{
    std::ostringstream out;
    out.precision(6);
    out << v;
    return out.str() + (*unit ? std::string(" ") + unit : std::string());
}
}  // namespace

std::string limitProblem(double value, const Limit& limit)
{
    if (std::fpclassify(value) == FP_SUBNORMAL)
    {
        std::ostringstream out;
        out << value;
        return "is a denormal number (" + out.str() +
               ", below 2.2e-308 in magnitude); write 0 or a normal number";
    }
    if (value < limit.min)
        return "must be at least " + withUnit(limit.min, limit.unit) + " (" + limit.what + "), got " +
               withUnit(value, limit.unit);
    if (value > limit.max)
        return "must be at most " + withUnit(limit.max, limit.unit) + " (" + limit.what + "), got " +
               withUnit(value, limit.unit);
    return "";
}

std::string scenarioLimitProblem(const Scenario& scenario)
{
    if (scenario.robots.size() > limits::maxRobots)
        return "at most " + std::to_string(limits::maxRobots) + " robots, got " +
               std::to_string(scenario.robots.size());
    for (const Robot& robot : scenario.robots)
    {
        const RobotGeometry& g = robot.geometry;
        double smallest = std::numeric_limits<double>::infinity(), largest = 0.0;
        if (g.shape == RobotGeometry::Shape::Box)
            for (int a = 0; a < scenario.dimension; ++a)
            {
                smallest = std::min(smallest, 2.0 * g.halfExtents[a]);
                largest = std::max(largest, 2.0 * g.halfExtents[a]);
            }
        else
            smallest = largest = g.radius;
        if (g.shape == RobotGeometry::Shape::Cylinder)
        {
            smallest = std::min(smallest, g.length);
            largest = std::max(largest, g.length);
        }
        for (const double size : {smallest, largest})
            if (const std::string problem = limitProblem(size, limits::robotSize); !problem.empty())
                return "robot '" + robot.name + "': its size " + problem;
        if (const std::string problem = limitProblem(robot.maxSpeed, limits::speed); !problem.empty())
            return "robot '" + robot.name + "': its speed " + problem;
    }
    const skeleton::Box& bounds = scenario.workspace.bounds;
    double side = 0.0;
    for (int a = 0; a < scenario.dimension; ++a)
    {
        side = std::max(side, bounds.max[a] - bounds.min[a]);
        for (const double c : {bounds.min[a], bounds.max[a]})
            if (const std::string problem = limitProblem(c, limits::coordinate); !problem.empty())
                return "the workspace bounds: a coordinate " + problem;
        if (const std::string problem = limitProblem(bounds.max[a] - bounds.min[a], limits::worldSide);
            !problem.empty())
            return "the workspace side along axis " + std::to_string(a) + " " + problem;
    }
    double radius = std::numeric_limits<double>::infinity();
    for (const Robot& robot : scenario.robots)
        radius = std::min(radius, robot.geometry.boundingRadius(scenario.dimension));
    if (!(side <= limits::maxExtentPerRobotRadius * radius))
    {
        std::ostringstream out;
        out.precision(6);
        out << "the workspace's largest side (" << side << " m) is more than "
            << limits::maxExtentPerRobotRadius << " times the smallest robot bounding radius (" << radius
            << " m): the skeleton roadmap and the grids over the workspace would be too large";
        return out.str();
    }
    return "";
}
}  // namespace ompl_cdr
