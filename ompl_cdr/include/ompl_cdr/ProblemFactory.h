#pragma once

#include <ompl/geometric/SimpleSetup.h>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "ompl_cdr/CollisionChecker.h"
#include "ompl_cdr/Makespan.h"
#include "ompl_cdr/MultiRobotGoal.h"
#include "ompl_cdr/MultiRobotMotionValidator.h"
#include "ompl_cdr/MultiRobotSpace.h"
#include "ompl_cdr/Plan.h"
#include "ompl_cdr/PlanValidator.h"
#include "ompl_cdr/Scenario.h"

namespace ompl_cdr
{
/// \brief Settings of a multi-robot OMPL problem.
struct ProblemOptions
{
    /// Metres any point of a robot may move between two checked states (discrete motion checking; also the
    /// step of lastValid searches). The validator samples at a quarter of it.
    double resolution{0.05};
    /// Extension range of RRT-family baselines in OMPL's composite metric (the sum of the robots' SE2/SE3
    /// distances). OMPL's default, 0.2 x the composite extent, grows with the team size; this one does not.
    /// <= 0 keeps OMPL's default.
    double range{4.0};
    /// rad/s, for robots whose rotation matters (boxes, 3D cylinders): makespan and speed validation.
    double angularSpeed{1.0};
    /// rad, goal orientation tolerance for robots whose rotation matters.
    double goalAngleTolerance{0.1};
    /// Metres every robot is grown by in the planner's checks (covers FCL's narrowphase tolerance).
    double safetyMargin{1e-5};
    /// Install the makespan objective (cost threshold +inf: planners still stop at their first solution).
    bool makespanObjective{true};
    /// Exact continuous motion checks when every robot is round; Discrete forces inflated discrete checks.
    MultiRobotMotionValidator::Mode motionCheck{MultiRobotMotionValidator::Mode::Auto};
    /// Asked while a planner is built for the problem (PlannerFactory: the workspace skeleton); true stops
    /// the build with skeleton::SkeletonTerminated. Tools set it to their time limit. Empty: never stops.
    std::function<bool()> stopPreparation;
};

/// \brief A scenario turned into a ready OMPL problem: the composite space, the checkers, start, goal and
/// objective on a SimpleSetup, plus what is needed to time and validate its solutions.
class MultiRobotProblem
{
public:
    const Scenario& scenario() const { return scenario_; }
    const ProblemOptions& options() const { return options_; }
    const MultiRobotSpacePtr& space() const { return space_; }
    const ompl::base::SpaceInformationPtr& spaceInformation() const { return setup_->getSpaceInformation(); }
    /// \brief The SimpleSetup with space, validity checker, motion validator, start, goal and objective.
    const ompl::geometric::SimpleSetupPtr& setup() const { return setup_; }
    /// \brief The planner-side FCL checker (robots grown by the safety margin only).
    const CollisionCheckerPtr& checker() const { return checker_; }
    const std::shared_ptr<MultiRobotMotionValidator>& motionValidator() const { return motionValidator_; }
    const std::shared_ptr<MultiRobotGoal>& goal() const { return goal_; }
    const MakespanMetric& makespan() const { return makespan_; }
    /// \brief Number of robots.
    unsigned int robotCount() const { return space_->robotCount(); }

    /// \brief setup()->solve(seconds), with the motion checks stopping at the same limit
    /// (MultiRobotMotionValidator::ScopedStop), so that any planner, stock OMPL ones too, returns on time.
    ompl::base::PlannerStatus solve(double seconds) const;

    /// \brief Times \a path into a plan (robots in lockstep at their top speeds).
    Plan makePlan(const ompl::geometric::PathGeometric& path) const;
    /// \brief Validator options matching this problem (resolution, angular speed, goal angle tolerance).
    PlanValidator::Options validatorOptions() const;
    /// \brief The independent validator for this problem's scenario.
    const PlanValidator& validator() const { return *validator_; }

private:
    friend class ProblemFactory;
    MultiRobotProblem(const Scenario& scenario, const ProblemOptions& options);

    Scenario scenario_;
    ProblemOptions options_;
    MultiRobotSpacePtr space_;
    CollisionCheckerPtr checker_;
    std::shared_ptr<MultiRobotMotionValidator> motionValidator_;
    std::shared_ptr<MultiRobotGoal> goal_;
    MakespanMetric makespan_;
    ompl::geometric::SimpleSetupPtr setup_;
    std::unique_ptr<PlanValidator> validator_;
};

using MultiRobotProblemPtr = std::shared_ptr<MultiRobotProblem>;

/// \brief Builds MultiRobotProblems.
class ProblemFactory
{
public:
    /// \brief The problem for \a scenario. Throws std::invalid_argument if the scenario's start or goal is
    /// invalid for the planner's checker.
    static MultiRobotProblemPtr create(const Scenario& scenario, const ProblemOptions& options = {});
    /// \brief Loads \a path with loadScenario (team size \a robots for a family) and builds its problem.
    /// Throws ScenarioError for bad scenario input.
    static MultiRobotProblemPtr fromFile(const std::string& path, std::optional<int> robots = std::nullopt,
                                         const ProblemOptions& options = {});
};
}  // namespace ompl_cdr
