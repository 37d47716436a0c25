#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include "ompl_cdr/planners/RobotRoadmap.h"

namespace ompl_cdr
{
class CollisionChecker;

/// \brief A robot's timed path on its roadmap: at vertices[k] at times[k] (times[0] = 0, increasing),
/// moving along OMPL's interpolation in between, and resting at the last vertex afterwards.
struct TimedPath
{
    unsigned int robot{0};
    std::vector<std::size_t> vertices;
    std::vector<double> times;
    double endTime() const { return times.empty() ? 0.0 : times.back(); }
};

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

    /// \brief A path of robot \a robot from its roadmap vertex \a from to its roadmap goal avoiding \a fixed,
    /// leaving \a from no earlier than \a startDelay seconds, or nothing (no path within the expansions, the
    /// time horizon or \a ptc).
    std::optional<TimedPath> plan(unsigned int robot, std::size_t from, const std::vector<TimedPath>& fixed,
                                  const ompl::base::PlannerTerminationCondition& ptc,
                                  double startDelay = 0.0) const;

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

private:
    /// Segment of \a path at time \a t: vertices (u, v) and the fraction between them.
    struct Where
    {
        std::size_t u;
        std::size_t v;
        double fraction;
    };
    static Where locate(const TimedPath& path, double t);
    bool pairFree(unsigned int robot, std::size_t u, std::size_t v, double t0, double t1,
                  const TimedPath& other) const;

    const std::vector<std::unique_ptr<RobotRoadmap>>& roadmaps_;
    std::shared_ptr<const CollisionChecker> checker_;
    std::shared_ptr<const CollisionChecker> inflated_;
    double resolution_;
    double waitTime_{0.5};
    std::size_t maxExpansions_{200000};
    mutable std::size_t expansions_{0};
};

/// \brief True if every state of \a path is valid and every segment passes \a si's motion validator: the
/// check the decoupled baselines make before returning a path.
bool compositePathValid(const ompl::base::SpaceInformationPtr& si,
                        const ompl::geometric::PathGeometric& path);
}  // namespace ompl_cdr
