#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "ompl_cdr/Plan.h"
#include "ompl_cdr/Scenario.h"

namespace ompl_cdr
{
/// \brief The first thing wrong with a plan.
struct PlanViolation
{
    enum class Kind
    {
        Malformed,        ///< robots missing or unknown, times not starting at 0 or decreasing, bad makespan
        WrongStart,       ///< a robot's first pose is not its start
        TooFast,          ///< a robot exceeds its speed (or the angular speed) on a segment
        OutOfBounds,      ///< a robot leaves the workspace
        ObstacleContact,  ///< a robot touches an obstacle
        RobotContact,     ///< two robots touch
        WrongGoal         ///< a robot's final pose is not within tolerance of its goal
    };
    Kind kind{Kind::Malformed};
    double time{0.0};                 ///< seconds; the earliest time at which the violation holds
    std::vector<std::string> robots;  ///< the robot(s) involved
    std::string detail;               ///< a human-readable explanation

    /// \brief "robot-robot contact at t=3.2 s: r0, r3 (...)".
    std::string describe() const;
};

/// \brief Short machine name of a violation kind ("robot_contact", "out_of_bounds", ...).
std::string toString(PlanViolation::Kind kind);

/// \brief Checks a plan against its scenario with geometry code of its own (no FCL, no planner code).
///
/// Checked: every scenario robot appears once; times start at 0 and never decrease; makespan = the last
/// waypoint time; each robot starts at its start pose; no robot exceeds its speed or the angular speed;
/// throughout the continuous motion no robot leaves the workspace, touches an obstacle or touches another
/// robot; each robot ends within the goal tolerance. Discs and spheres are checked exactly along their
/// straight moves (capsules against polygons and boxes, closed-form closest approach between robots). Other
/// shapes (rectangles, oriented boxes, cylinders) are checked with exact static tests (polygon
/// intersection, separating axes, GJK) at instants so close that no point of any robot moves more than
/// resolution x sampleFraction between two of them. The violation reported is the earliest in time.
class PlanValidator
{
public:
    struct Options
    {
        double resolution{0.05};         ///< the planner's checking resolution, metres
        double sampleFraction{0.25};     ///< sampled checks every resolution x sampleFraction metres
        double angularSpeed{1.0};        ///< rad/s limit for robots whose rotation matters (<= 0: none)
        double goalAngleTolerance{0.1};  ///< rad, robots whose rotation matters
        double poseTolerance{1e-6};      ///< start pose match, metres / radians
        double speedTolerance{1e-6};     ///< relative slack on speed limits (round-off of timing)
    };

    /// \brief Thrown by firstViolation(plan, stop) when \a stop holds before the check is complete.
    class Stopped : public std::runtime_error
    {
    public:
        Stopped() : std::runtime_error("the plan validator was stopped (time limit) before it finished") {}
    };

    explicit PlanValidator(Scenario scenario);
    PlanValidator(Scenario scenario, Options options);
    ~PlanValidator();

    /// \brief The first violation of \a plan, or nothing if the plan is valid.
    std::optional<PlanViolation> firstViolation(const Plan& plan) const;
    /// \brief The same, asking \a stop between steps of the continuous check (tools pass their deadline);
    /// throws Stopped if it returns true, so an unfinished check never passes for a valid plan.
    std::optional<PlanViolation> firstViolation(const Plan& plan, const std::function<bool()>& stop) const;
    /// \brief True if \a plan has no violation.
    bool isValid(const Plan& plan) const { return !firstViolation(plan); }

    const Options& options() const { return options_; }
    const Scenario& scenario() const { return scenario_; }

private:
    struct Impl;
    struct Steps;
    Scenario scenario_;
    Options options_;
    std::unique_ptr<Impl> impl_;
};
}  // namespace ompl_cdr
