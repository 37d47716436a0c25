#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include "ompl_cdr/planners/MotionConstraints.h"
#include "ompl_cdr/planners/RobotRoadmap.h"
#include "ompl_cdr/planners/TimedPath.h"

namespace ompl_cdr
{
class CollisionChecker;

/// \brief Space-time A* for one robot on its roadmap among robots whose timed paths are fixed
/// (prioritized planning, as in Silver 2005 / the decoupled PRM of Sanchez & Latombe 2002).
///
/// Actions: traverse a roadmap edge (its duration at top speed) or wait wait_time seconds at a vertex.
/// Every action is checked continuously against every fixed robot over the overlapping time (exact
/// closest approach for two round robots, otherwise pose checks at the motion validator's resolution
/// against its inflated checker). Heuristic: the roadmap's time to goal (admissible). A search state is
/// closed per (vertex, time / wait_time rounded), so the search is complete only up to that rounding.
/// The goal is accepted once the robot can rest there for good.
class SpaceTimeSearch
{
public:
    /// \brief A search over \a roadmaps (one per robot of the problem, same order) checking robot pairs with
    /// \a checker (the problem's; inflated copies are used for robots that are not round when \a
    /// inflated is given).
    SpaceTimeSearch(const std::vector<std::unique_ptr<RobotRoadmap>>& roadmaps,
                    std::shared_ptr<const CollisionChecker> checker,
                    std::shared_ptr<const CollisionChecker> inflated, double resolution);

    void setWaitTime(double seconds) { waitTime_ = seconds; }
    void setMaxExpansions(std::size_t expansions) { maxExpansions_ = expansions; }
    /// \brief Seconds added per collision with a soft path (see plan()).
    void setConflictPenalty(double seconds) { conflictPenalty_ = seconds; }
    double conflictPenalty() const { return conflictPenalty_; }

    /// \brief A path of robot \a robot from its roadmap vertex \a from to its roadmap goal avoiding \a fixed,
    /// leaving \a from no earlier than \a startDelay seconds, or nothing (no path within the expansions, the
    /// time horizon or \a ptc). With \a constraints (CBS-MP), no move or wait breaks one and the robot
    /// rests at its goal only where no constraint follows; it may also wait until a constraint's window
    /// at its vertex has closed (not only in wait_time steps). With \a soft, every move, wait or final rest
    /// that collides with one of those paths costs conflictPenalty() seconds more: the path minimises time
    /// plus penalties.
    std::optional<TimedPath> plan(unsigned int robot, std::size_t from, const std::vector<TimedPath>& fixed,
                                  const ompl::base::PlannerTerminationCondition& ptc, double startDelay = 0.0,
                                  const MotionConstraints* constraints = nullptr,
                                  const std::vector<TimedPath>* soft = nullptr) const;

    /// \brief True if robot \a robot moving from vertex \a u at \a t0 to vertex \a v at \a t1 (u = v:
    /// waiting) stays clear of every robot in \a fixed.
    bool moveFree(unsigned int robot, std::size_t u, std::size_t v, double t0, double t1,
                  const std::vector<TimedPath>& fixed) const;

    /// \brief The composite path of \a paths (one per robot, in robot order): a composite state at every
    /// time any robot reaches a vertex, so each composite segment moves every robot linearly as its timed
    /// path does.
    std::shared_ptr<ompl::geometric::PathGeometric> compose(const ompl::base::SpaceInformationPtr& si,
                                                            const std::vector<TimedPath>& paths) const;

    /// \brief Number of search states expanded since construction.
    std::size_t expansions() const { return expansions_; }

    /// \brief Segment of a timed path at a time: vertices (u, v) and the fraction between them.
    struct Where
    {
        std::size_t u;
        std::size_t v;
        double fraction;
    };

public:
    /// \brief Where \a path is at time \a t.
    static Where locate(const TimedPath& path, double t);

private:
    struct SearchNode
    {
        std::size_t vertex;
        double time;
        long parent;
        double penalty;  ///< soft-conflict penalties so far
        bool rest;       ///< stays at the goal for good (charged)
    };
    static TimedPath reconstruct(const std::vector<SearchNode>& nodes, long last, std::size_t from,
                                 double startDelay, unsigned int robot);
    bool pairFree(unsigned int robot, std::size_t u, std::size_t v, double t0, double t1,
                  const TimedPath& other) const;
    /// pairFree over the part [from, to] of the move's time [t0, t1] only.
    bool pairFreeWithin(unsigned int robot, std::size_t u, std::size_t v, double t0, double t1,
                        const TimedPath& other, double from, double to) const;
    /// True if moving from \a u at \a t0 to \a v at \a t1 (t1 = +inf: staying at u for good) keeps clear
    /// of every constraint's robot during its window.
    bool constraintsAllow(unsigned int robot, std::size_t u, std::size_t v, double t0, double t1,
                          const MotionConstraints& constraints) const;

    const std::vector<std::unique_ptr<RobotRoadmap>>& roadmaps_;
    std::shared_ptr<const CollisionChecker> checker_;
    std::shared_ptr<const CollisionChecker> inflated_;
    double resolution_;
    double waitTime_{0.5};
    std::size_t maxExpansions_{200000};
    double conflictPenalty_{20.0};
    mutable std::size_t expansions_{0};
};

/// \brief True if every state of \a path is valid and every segment passes \a si's motion validator: the
/// check the decoupled baselines make before returning a path.
bool compositePathValid(const ompl::base::SpaceInformationPtr& si,
                        const ompl::geometric::PathGeometric& path);
}  // namespace ompl_cdr
