#include "ompl_cdr/LowerBound.h"

#include <algorithm>
#include <chrono>
#include <map>
#include <memory>

#include "detail/VisibilityGraph.h"
#include "ompl_cdr/MultiRobotSpace.h"

namespace ompl_cdr
{
namespace
{
using Clock = std::chrono::steady_clock;

/// Shortest-path length of a disc of \a radius from \a start to within \a tolerance of \a goal; \a graph
/// may be null (straight line).
double pathLowerBound(const Scenario& scenario, const detail::VisibilityGraph* graph, double radius,
                      const Robot& robot, Clock::time_point deadline, bool& viaGraph)
{
    const Eigen::Vector3d& s = robot.start.position;
    const Eigen::Vector3d& g = robot.goal.position;
    const double tolerance = scenario.goalTolerance;
    const double straight = (g - s).head(scenario.dimension).norm();
    viaGraph = false;
    // d(start, p) >= d(start, goal) - d(p, goal) for any p within the tolerance, and d(p, goal) is the
    // straight |p - goal| <= tolerance where the goal's clearance covers the tolerance disc.
    if (!graph || scenario.workspace.clearance(g) < radius + tolerance)
        return std::max(0.0, straight - tolerance);
    const auto d = graph->distance(s.head<2>(), g.head<2>(), deadline);
    if (!d)
        return std::max(0.0, straight - tolerance);
    viaGraph = true;
    return std::max(0.0, std::max(*d, straight) - tolerance);
}
}  // namespace

LowerBound LowerBound::compute(const Scenario& scenario, const Options& options)
{
    const auto begin = Clock::now();
    const auto deadline = begin + std::chrono::duration_cast<Clock::duration>(
                                      std::chrono::duration<double>(std::max(0.0, options.timeLimit)));
    LowerBound bound;
    // One graph per distinct radius (teams usually share one).
    std::map<double, std::unique_ptr<detail::VisibilityGraph>> graphs;
    for (const Robot& robot : scenario.robots)
    {
        const double radius = robotInscribedRadius(robot.geometry, scenario.dimension);
        const detail::VisibilityGraph* graph = nullptr;
        if (scenario.dimension == 2 && Clock::now() < deadline)
        {
            auto& slot = graphs[radius];
            if (!slot)
                slot = std::make_unique<detail::VisibilityGraph>(scenario.workspace, radius, options.arcStep,
                                                                 deadline);
            if (slot->complete())
                graph = slot.get();
        }
        bool viaGraph = false;
        const double length = pathLowerBound(scenario, graph, radius, robot, deadline, viaGraph);
        const double seconds = length / robot.maxSpeed;
        bound.robotSeconds.push_back(seconds);
        bound.method.push_back(viaGraph ? "visibility" : "straight_line");
        bound.makespan = std::max(bound.makespan, seconds);
        bound.sumOfCosts += seconds;
    }
    bound.seconds = std::chrono::duration<double>(Clock::now() - begin).count();
    return bound;
}
}  // namespace ompl_cdr
