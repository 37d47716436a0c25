#pragma once

#include <cstddef>
#include <vector>

#include "ompl_cdr/planners/TimedPath.h"

namespace ompl_cdr
{
/// \brief A CBS-MP constraint on one robot: during the window [begin, end] seconds it must keep clear of
/// robot \a other making the move it made in the conflict, from vertex \a from to vertex \a to of the
/// other's roadmap between \a moveBegin and \a moveEnd (from == to: staying there; moveEnd = +inf: resting
/// at its goal). The other robot is a moving obstacle for that window, whatever roadmap edges this robot
/// uses, so parallel roadmap edges do not each need a constraint of their own.
struct MotionConstraint
{
    unsigned int other{0};
    std::size_t from{0};
    std::size_t to{0};
    double moveBegin{0.0};
    double moveEnd{0.0};
    double begin{0.0};
    double end{0.0};
};

/// \brief The constraints of one robot in one node of CBS-MP's constraint tree (SpaceTimeSearch checks
/// them geometrically).
class MotionConstraints
{
public:
    void add(const MotionConstraint& constraint);
    /// \brief The other robot's move of constraints()[i] as a timed path (valid inside its window).
    const TimedPath& ghost(std::size_t i) const { return ghosts_[i]; }
    bool empty() const { return constraints_.empty(); }
    std::size_t size() const { return constraints_.size(); }
    const std::vector<MotionConstraint>& constraints() const { return constraints_; }

    /// \brief The latest end of a finite window, or start of an endless one (-1 when there is none): after
    /// it the constraints are the same at every time.
    double lastTime() const { return lastTime_; }
    /// \brief The ends of all finite windows, ascending: the times worth waiting until.
    const std::vector<double>& releaseTimes() const { return releases_; }

private:
    std::vector<MotionConstraint> constraints_;
    std::vector<TimedPath> ghosts_;
    std::vector<double> releases_;
    double lastTime_{-1.0};
};
}  // namespace ompl_cdr
