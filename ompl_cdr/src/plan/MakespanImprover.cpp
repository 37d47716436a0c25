#include "ompl_cdr/MakespanImprover.h"

#include <algorithm>
#include <map>
#include <memory>

#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>

#include "ompl_cdr/FreeSpaceGraph.h"
#include "ompl_cdr/ProblemFactory.h"
#include "ompl_cdr/RobotReplanner.h"

namespace ob = ompl::base;

namespace ompl_cdr
{
namespace
{
/// Seconds the critical robot must arrive earlier for its new trajectory to count.
constexpr double kMinGain = 1e-3;

/// The robot that arrives last (the lowest index among equals).
std::size_t criticalRobot(const Plan& plan)
{
    std::size_t critical = 0;
    for (std::size_t i = 1; i < plan.robots.size(); ++i)
        if (plan.arrivalTime(i) > plan.arrivalTime(critical))
            critical = i;
    return critical;
}
}  // namespace

MakespanImprover::MakespanImprover(Retimer retimer, CollisionCheckerPtr checker,
                                   std::vector<Eigen::Vector3d> guides, Options options)
    : retimer_(std::move(retimer)),
      checker_(std::move(checker)),
      guides_(std::move(guides)),
      options_(std::move(options))
{
}

MakespanImprover MakespanImprover::forProblem(const MultiRobotProblem& problem, Options options)
{
    return MakespanImprover(Retimer::forProblem(problem), problem.checker(), {}, std::move(options));
}

std::optional<Plan> MakespanImprover::schedule(const Plan& plan,
                                               const std::shared_ptr<std::uint64_t>& pairTestsLeft) const
{
    TemporalPlanGraph::Options options;
    options.stop = options_.stop;
    options.pairTestsLeft = pairTestsLeft;
    const auto graph = TemporalPlanGraph::build(plan, retimer_.radii(), retimer_.metric(), options);
    if (!graph)
        return std::nullopt;
    Plan scheduled = graph->schedule();
    scheduled.scenario = plan.scenario;
    return scheduled;
}

Plan MakespanImprover::improve(const Plan& plan, Report& report) const
{
    report = Report{};
    report.makespanBefore = report.makespanAfter = plan.makespan;
    if (!checker_ || !checker_->allSpheres() || plan.robots.size() != checker_->robotCount())
        return plan;
    const MakespanMetric& metric = retimer_.metric();
    RobotReplanner::Options replanOptions;
    replanOptions.stop = options_.stop;
    const RobotReplanner replanner(checker_, metric, replanOptions);
    // One graph per robot size, built when a robot of that size first becomes critical.
    std::map<double, std::unique_ptr<FreeSpaceGraph>> graphs;
    auto graphFor = [&](std::size_t robot) -> FreeSpaceGraph*
    {
        auto& graph = graphs[checker_->boundingRadius(robot)];
        if (!graph)
        {
            const double spacing =
                options_.spacing > 0.0 ? options_.spacing : 2.0 * checker_->boundingRadius(robot);
            graph = std::make_unique<FreeSpaceGraph>(
                checker_, robot, retimer_.space()->positionBounds(static_cast<unsigned int>(robot)),
                plan.dimension, spacing, plan.robots[robot].waypoints.front().pose.position, guides_,
                options_.maxLattice, options_.stop);
        }
        return graph->complete() ? graph.get() : nullptr;
    };

    Plan best = plan;
    Plan work = plan;
    bool scheduled = true;  // work is best, or the schedule of a plan tried already
    std::uint64_t expansionsLeft = options_.expansions;
    auto pairTestsLeft = std::make_shared<std::uint64_t>(Retimer::kPairTestBudget);
    // A new temporal plan graph and schedule of work, kept if it beats the best: robots that waited for
    // the old trajectories go earlier. The graph orders robots that passed each other at the same time one
    // after the other, so the schedule may also be longer than work (then the search goes on from work,
    // whose makespan only falls). True if the search goes on from a new schedule.
    auto reschedule = [&]
    {
        scheduled = true;
        auto retimed = schedule(work, pairTestsLeft);
        if (!retimed || retimed->makespan >= best.makespan)
            return false;
        best = *retimed;
        work = std::move(*retimed);
        return true;
    };
    while (expansionsLeft > 0 && !stopped())
    {
        // The critical robot, alone among the others' fixed trajectories.
        const std::size_t critical = criticalRobot(work);
        FreeSpaceGraph* graph = metric.countsRotation(critical) ? nullptr : graphFor(critical);
        if (!graph)
            break;
        const std::uint64_t before = expansionsLeft;
        auto replanned =
            replanner.replan(work, critical, *graph, work.arrivalTime(critical) - kMinGain, expansionsLeft);
        report.expansions += before - expansionsLeft;
        ++report.replans;
        if (replanned)
        {
            ++report.accepted;
            work.robots[critical] = std::move(*replanned);
            for (RobotPlan& r : work.robots)
                r.precedences.clear();  // they belonged to the old timing
            work.makespan = work.lastWaypointTime();
            scheduled = false;
        }
        // Stuck: the makespan is the critical robot's. Scheduling only here (a graph build costs far more
        // than a search) may still let it go earlier.
        else if (scheduled || !reschedule())
            break;
    }
    if (!scheduled && !stopped())
        reschedule();
    best.scenario = plan.scenario;
    report.makespanAfter = best.makespan;
    return best;
}
}  // namespace ompl_cdr
