#include "ompl_cdr/ProblemFactory.h"

#include <ompl/base/ScopedState.h>
#include <algorithm>
#include <limits>
#include <stdexcept>

#include "ompl_cdr/MultiRobotValidityChecker.h"
#include "ompl_cdr/ScenarioLoader.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace ompl_cdr
{
MultiRobotProblem::MultiRobotProblem(const Scenario& scenario, const ProblemOptions& options)
    : scenario_(scenario), options_(options), makespan_(scenario, options.angularSpeed)
{
    if (!(options_.resolution > 0.0) || !std::isfinite(options_.resolution))
        throw std::invalid_argument("ProblemOptions: resolution must be a positive number of metres");
    space_ = std::make_shared<MultiRobotSpace>(scenario_);
    checker_ = std::make_shared<CollisionChecker>(scenario_, options_.safetyMargin);
    setup_ = std::make_shared<og::SimpleSetup>(space_);
    const ob::SpaceInformationPtr& si = setup_->getSpaceInformation();
    setup_->setStateValidityChecker(std::make_shared<MultiRobotValidityChecker>(si, space_, checker_));
    motionValidator_ = std::make_shared<MultiRobotMotionValidator>(si, space_, checker_, options_.resolution,
                                                                   options_.motionCheck);
    si->setMotionValidator(motionValidator_);
    // OMPL's own resolution (a fraction of the extent) only drives PathGeometric::interpolate and the
    // like; make it about `resolution` metres of one robot's translation, as our motion validator uses.
    const Eigen::Vector3d diag = scenario_.workspace.bounds.max - scenario_.workspace.bounds.min;
    const double extent = scenario_.dimension == 2 ? diag.head<2>().norm() : diag.norm();
    si->setStateValidityCheckingResolution(std::min(1.0, options_.resolution / std::max(extent, 1e-9)));

    ob::ScopedState<> start(space_);
    space_->setStartState(start.get(), scenario_);
    setup_->setStartState(start);
    goal_ = std::make_shared<MultiRobotGoal>(si, space_, scenario_, options_.goalAngleTolerance);
    setup_->setGoal(goal_);
    if (options_.makespanObjective)
    {
        auto objective = std::make_shared<MakespanObjective>(si, space_, makespan_);
        objective->setCostThreshold(ob::Cost(std::numeric_limits<double>::infinity()));
        setup_->setOptimizationObjective(objective);
    }
    validator_ = std::make_unique<PlanValidator>(scenario_, validatorOptions());
}

ob::PlannerStatus MultiRobotProblem::solve(double seconds) const
{
    // The condition Planner::solve(double) makes: limits of a second or more are watched by a thread.
    const ob::PlannerTerminationCondition ptc =
        seconds < 1.0 ? ob::timedPlannerTerminationCondition(seconds)
                      : ob::timedPlannerTerminationCondition(seconds, std::min(seconds / 100.0, 0.1));
    const MultiRobotMotionValidator::ScopedStop stop(spaceInformation(), ptc);
    return setup_->solve(ptc);
}

Plan MultiRobotProblem::makePlan(const og::PathGeometric& path) const
{
    return Plan::fromPath(scenario_, *space_, makespan_, path);
}

PlanValidator::Options MultiRobotProblem::validatorOptions() const
{
    PlanValidator::Options o;
    o.resolution = options_.resolution;
    o.angularSpeed = options_.angularSpeed;
    o.goalAngleTolerance = options_.goalAngleTolerance;
    return o;
}

MultiRobotProblemPtr ProblemFactory::create(const Scenario& scenario, const ProblemOptions& options)
{
    MultiRobotProblemPtr problem(new MultiRobotProblem(scenario, options));
    const auto& si = problem->spaceInformation();
    ob::ScopedState<> probe(problem->space());
    problem->space()->setStartState(probe.get(), scenario);
    if (!si->isValid(probe.get()))
        throw std::invalid_argument("scenario '" + scenario.name +
                                    "': the start configuration is in collision for the planner's checker");
    const auto& mv = problem->motionValidator();
    // Discrete checking grows the robots; a start or goal closer than that to something is unusable.
    if (!mv->exact() && !mv->checkMotion(probe.get(), probe.get()))
        throw std::invalid_argument(
            "scenario '" + scenario.name +
            "': the start configuration is closer than the motion-checking margin to an "
            "obstacle or another robot; use a finer resolution");
    problem->space()->setGoalState(probe.get(), scenario);
    if (!si->isValid(probe.get()))
        throw std::invalid_argument("scenario '" + scenario.name +
                                    "': the goal configuration is in collision for the planner's checker");
    if (!mv->exact() && !mv->checkMotion(probe.get(), probe.get()))
        throw std::invalid_argument(
            "scenario '" + scenario.name +
            "': the goal configuration is closer than the motion-checking margin to an "
            "obstacle or another robot; use a finer resolution");
    mv->resetMotionCounter();
    return problem;
}

MultiRobotProblemPtr ProblemFactory::fromFile(const std::string& path, std::optional<int> robots,
                                              const ProblemOptions& options)
{
    return create(loadScenario(path, robots), options);
}
}  // namespace ompl_cdr
