#include "ompl_cdr/Retimer.h"

#include <algorithm>

#include "ompl_cdr/ProblemFactory.h"

namespace og = ompl::geometric;

namespace ompl_cdr
{
namespace
{
/// Event times closer than this (seconds) are one composite state of Retimer::toPath.
constexpr double kEventMergeSeconds = 1e-7;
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

std::optional<Plan> Retimer::retime(const Plan& plan) const
{
    const auto graph = TemporalPlanGraph::build(plan, radii_, metric_, options_);
    if (!graph)
        return std::nullopt;
    Plan retimed = graph->schedule();
    retimed.scenario = plan.scenario;
    if (retimed.makespan > plan.makespan * (1.0 + 1e-12))
        return std::nullopt;
    return retimed;
}

std::optional<Plan> Retimer::retime(const og::PathGeometric& path) const
{
    return retime(lockstepPlan(path));
}

og::PathGeometric Retimer::toPath(const Plan& plan, const ompl::base::SpaceInformationPtr& si) const
{
    std::vector<double> times;
    for (const RobotPlan& r : plan.robots)
        for (const Waypoint& w : r.waypoints)
            times.push_back(w.time);
    std::sort(times.begin(), times.end());
    // Event times of different robots that only round-off separates make one state: a segment of 1e-15 s
    // would time its robots' round-off as speed. The last time (every robot arrived) is kept.
    std::vector<double> events;
    for (double t : times)
        if (events.empty() || t > events.back() + kEventMergeSeconds)
            events.push_back(t);
    if (!times.empty() && times.back() > events.back())
        events.back() = times.back();
    og::PathGeometric path(si);
    ompl::base::State* state = si->allocState();
    for (double t : events)
    {
        for (unsigned int i = 0; i < plan.robots.size(); ++i)
            space_->setPose(state, i, plan.robots[i].poseAt(t, plan.dimension));
        path.append(state);
    }
    si->freeState(state);
    return path;
}
}  // namespace ompl_cdr
