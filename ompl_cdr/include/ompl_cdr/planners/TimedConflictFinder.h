#pragma once

#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "ompl_cdr/planners/MotionConstraints.h"
#include "ompl_cdr/planners/SpaceTimeSearch.h"

namespace ompl_cdr
{
class CollisionChecker;

/// \brief The first collision of two robots' timed roadmap paths and the constraint CBS-MP imposes on
/// each: keep clear of the other robot's move (or stay) during the collision's time window.
struct TimedConflict
{
    std::array<unsigned int, 2> robots{};
    /// \brief When the collision starts (seconds).
    double time{0.0};
    /// \brief constraints[i]: for robots[i], the other robot's move or stay, window [time, end of the
    /// collision] (to +inf when the other rests at its goal then).
    std::array<MotionConstraint, 2> constraints{};
};

/// \brief Continuous robot-robot collision checks of timed roadmap paths, with the validator's geometry:
/// between the times at which either robot reaches a vertex both move linearly, so for two round robots
/// the collision times are the exact roots of a quadratic (the swept discs / spheres of
/// CollisionChecker::sweptPairFree); robots that are not round are checked in poses at the motion
/// validator's resolution against its inflated checker (as SpaceTimeSearch does).
class TimedConflictFinder
{
public:
    /// \brief A finder over \a roadmaps (one per robot) with the problem's \a checker; \a inflated (may be
    /// null) for robots that are not round, posed every \a resolution metres.
    TimedConflictFinder(const std::vector<std::unique_ptr<RobotRoadmap>>& roadmaps,
                        std::shared_ptr<const CollisionChecker> checker,
                        std::shared_ptr<const CollisionChecker> inflated, double resolution);

    /// \brief The first collision of \a a and \a b (each robot resting at its last vertex after its path),
    /// or nothing if they never touch.
    std::optional<TimedConflict> first(const TimedPath& a, const TimedPath& b) const;

private:
    /// The part [lo, hi] of [0, 1] in which the two robots collide while moving linearly over one piece
    /// of time (empty: lo > hi).
    std::pair<double, double> collisionWithin(const TimedPath& a, const TimedPath& b, double t0,
                                              double t1) const;
    /// The move or stay of \a path at time \a t, as a constraint on another robot, without window.
    static MotionConstraint actionAt(const TimedPath& path, double t);

    const std::vector<std::unique_ptr<RobotRoadmap>>& roadmaps_;
    std::shared_ptr<const CollisionChecker> checker_;
    std::shared_ptr<const CollisionChecker> inflated_;
    double resolution_;
};
}  // namespace ompl_cdr
