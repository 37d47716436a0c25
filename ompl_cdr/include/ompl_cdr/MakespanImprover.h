#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "ompl_cdr/CollisionChecker.h"
#include "ompl_cdr/Plan.h"
#include "ompl_cdr/Retimer.h"

namespace ompl_cdr
{
class MultiRobotProblem;

/// \brief Anytime makespan improvement of a timed plan by re-planning its critical robot.
///
/// Repeatedly the robot that arrives last is taken out and re-planned alone as early as possible among
/// the others' fixed timed trajectories (RobotReplanner on a FreeSpaceGraph of its size). A trajectory
/// that arrives earlier replaces the old one; the plan is then retimed along a new temporal plan graph
/// (Retimer), so robots that waited for the old one go earlier too, and the next critical robot is taken.
/// It stops when the critical robot cannot arrive earlier, the search expansions are spent (a work
/// limit: the input fixes the result), or the stop condition holds. Works on plans of sphere-like robots
/// whose rotation takes no time; others are returned as they are. The result is never longer than the
/// input and carries precedences whenever the input did.
class MakespanImprover
{
public:
    struct Options
    {
        std::uint64_t expansions{100000};  ///< space-time search expansions in all
        double spacing{0.0};               ///< lattice spacing, metres; <= 0: the robot's diameter
        std::size_t maxLattice{40000};     ///< lattice points per graph at most (coarser beyond)
        std::function<bool()> stop;        ///< gives up (best plan so far) once it returns true
    };

    /// \brief What improve() did.
    struct Report
    {
        double makespanBefore{0.0};
        double makespanAfter{0.0};
        unsigned int replans{0};   ///< critical robots re-planned
        unsigned int accepted{0};  ///< of those, arriving earlier
        std::uint64_t expansions{0};
    };

    /// \brief Improves plans of \a retimer's robots, checked with \a checker; \a guides are extra graph
    /// vertices (e.g. the skeleton roadmap's points).
    MakespanImprover(Retimer retimer, CollisionCheckerPtr checker, std::vector<Eigen::Vector3d> guides,
                     Options options);

    /// \brief The improver of \a problem's robots (its checker, no guide points).
    static MakespanImprover forProblem(const MultiRobotProblem& problem, Options options);

    /// \brief A plan no longer than \a plan (valid and timed, usually retimed); \a report says how it
    /// went.
    Plan improve(const Plan& plan, Report& report) const;

private:
    bool stopped() const { return options_.stop && options_.stop(); }
    /// The temporal plan graph's schedule of \a plan (with precedences), or nothing if stopped or no
    /// graph within the pair tests left.
    std::optional<Plan> schedule(const Plan& plan, const std::shared_ptr<std::uint64_t>& pairTestsLeft) const;

    Retimer retimer_;
    CollisionCheckerPtr checker_;
    std::vector<Eigen::Vector3d> guides_;
    Options options_;
};
}  // namespace ompl_cdr
