#pragma once

#include <ompl/base/SpaceInformation.h>
#include <ompl/util/RandomNumbers.h>
#include <cstdint>
#include <functional>
#include <optional>

#include "ompl_cdr/CollisionChecker.h"
#include "ompl_cdr/Plan.h"
#include "ompl_cdr/Retimer.h"

namespace ompl_cdr
{
class MultiRobotProblem;

/// \brief Per-robot path shortening of a retimed plan, where the other robots' timed motions permit.
///
/// A round tries random shortcuts on each robot's own path (latest arrivals first): waypoints a and b are
/// joined by one straight move at the robot's top speed, either leaving at a's time and waiting at b, or
/// waiting at a and arriving at b's time, so every other robot keeps its timing. A shortcut is kept when
/// the robot's new motion in that window is free of the obstacles and of every other robot's timed motion.
/// The round ends with a new temporal plan graph and schedule (Retimer), which lets the shortened robots
/// and those waiting for them go earlier. Rounds repeat while they improve, time is left and the next
/// graph is likely to fit the pair-test budget (Options::pairTestBudget). The result is never longer than
/// the input, and valid whenever the input is.
class PlanShortener
{
public:
    struct Options
    {
        unsigned int triesPerRobot{4};  ///< shortcut tries per robot and round
        unsigned int rounds{6};         ///< at most this many retimings
        /// Shortcut tries of one shorten() at most (fewer rounds for larger teams, each of which costs a
        /// retiming): a work limit rather than a time limit, so a seed still fixes the result.
        unsigned int tryBudget{2000};
        /// Pair tests (Retimer::kPairTestBudget) the rounds' graph builds are meant to spend together. A
        /// round is begun only if its graph, predicted to cost as many pair tests as the last one (the first
        /// round: inputGraphPairTests), fits into what is left of this and of the retimer's budget; a
        /// prediction, so the last round's graph may go past this (the retimer's budget still bounds it). On
        /// large teams each graph costs far more than the round's shortcut tries and buys little (track N =
        /// 100: ~1e7 pair tests and 0.3-0.4 s a graph, 0.1-1% of the makespan a round, less after the anytime
        /// step); the graphs of N = 6 and k = 50 MovingAI maps cost < 1e6 and their rounds several %.
        std::uint64_t pairTestBudget{5'000'000};
        /// Pair tests of the graph the input plan was retimed on, if known (else 0): the first round's
        /// prediction.
        std::uint64_t inputGraphPairTests{0};
        std::function<bool()> stop;  ///< gives up (keeping the best plan so far) once it returns true
    };

    /// \brief Shortens plans of \a retimer's robots. Motions are checked against \a checker when it has
    /// only sphere-like robots (exact sweeps of one robot against the others), else with \a si's motion
    /// validator on composite states (every robot, so slower).
    PlanShortener(Retimer retimer, ompl::base::SpaceInformationPtr si, CollisionCheckerPtr checker,
                  Options options);
    /// \brief The shortener of \a problem's robots.
    static PlanShortener forProblem(const MultiRobotProblem& problem, Options options);

    /// \brief What CDRRRT's retime does, for any planner's plan: retime \a plan (Retimer), then shorten
    /// it; nothing if retiming found no shorter schedule. Gives up (best so far) once \a stop is true.
    static std::optional<Plan> retimeAndShorten(const MultiRobotProblem& problem, const Plan& plan,
                                                std::uint32_t seed, std::function<bool()> stop);

    void setStopCondition(std::function<bool()> stop);
    /// \brief A plan no longer than \a plan (a valid timed plan, usually retimed): \a plan itself when no
    /// shortcut made a shorter schedule, else a retimed plan with precedences. Draws from \a rng only.
    Plan shorten(const Plan& plan, ompl::RNG& rng) const;

private:
    /// One shorten()'s buffers and the robots' extents in its working plan.
    struct Scratch;

    bool stopped() const { return options_.stop && options_.stop(); }
    /// Tries one random shortcut on robot \a robot of \a plan; true (and \a plan changed) if it was kept.
    bool tryShortcut(Plan& plan, std::size_t robot, ompl::RNG& rng, Scratch& scratch) const;
    /// True if robot \a robot moving along \a candidate in [t0, t1] touches no obstacle and no other robot
    /// of \a plan.
    bool windowFree(const Plan& plan, std::size_t robot, const RobotPlan& candidate, double t0, double t1,
                    Scratch& scratch) const;
    bool windowFreeExact(const Plan& plan, std::size_t robot, const RobotPlan& candidate, double t0,
                         double t1, Scratch& scratch) const;
    bool windowFreeComposite(const Plan& plan, std::size_t robot, const RobotPlan& candidate, double t0,
                             double t1) const;

    Retimer retimer_;
    ompl::base::SpaceInformationPtr si_;
    CollisionCheckerPtr checker_;
    Options options_;
};
}  // namespace ompl_cdr
