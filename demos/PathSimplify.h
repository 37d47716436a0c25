#pragma once

#include <cstddef>
#include <functional>

#include <ompl/geometric/SimpleSetup.h>

#include "ompl_cdr/MultiRobotMotionValidator.h"

namespace ompl_cdr::tools
{
/// \brief Seconds OMPL's PathSimplifier::collapseCloseVertices may take on a path of \a states states, at
/// most. It ignores the termination condition and is cubic in the states (a pair search over a std::map of
/// all pairs per step, as many steps as states when the motion checks fail, as they do once stopped):
/// 0.1-0.27 us per states^3 on this machine under load (maze_cross_3d N = 6, 184 states: 1.2 s past
/// cdr_plan's stop, 5.2 s for --time 3); bounded by 0.3 us.
inline double collapseSecondsBound(std::size_t states)
{
    const double n = static_cast<double>(states);
    return 3e-7 * n * n * n;
}

/// \brief Paths of more states get OMPL's full simplification only after reduceVertices and shortcutPath
/// alone have cut them down to this many (an RRTConnect path of 3974 states through a 2 km hall kept
/// collapseCloseVertices busy for minutes).
constexpr std::size_t kFullSimplifyStates = 200;

/// \brief Shortcuts \a ss's solution path until \a stop: OMPL's full simplifySolution() (reduceVertices,
/// collapseCloseVertices, shortcutPath, B-spline smoothing) when the path has at most \a fullStates states
/// and collapseSecondsBound() is less than \a secondsLeft() (the seconds before \a stop), else reduceVertices
/// and shortcutPath alone (one motion check per step, stopped with \a stop) until the path is that short and
/// the time fits, or neither improves. True if the full simplification ran.
inline bool simplifyWithin(ompl::geometric::SimpleSetup& ss,
                           const ompl::base::PlannerTerminationCondition& stop,
                           const std::function<double()>& secondsLeft, std::size_t fullStates)
{
    const MultiRobotMotionValidator::ScopedStop stopChecks(ss.getSpaceInformation(), stop);
    auto& path = ss.getSolutionPath();
    const auto& simplifier = ss.getPathSimplifier();
    auto fullFits = [&]
    {
        const std::size_t n = path.getStateCount();
        return n <= fullStates && collapseSecondsBound(n) < secondsLeft();
    };
    while (!fullFits() && !stop && (simplifier->reduceVertices(path) || simplifier->shortcutPath(path)))
        ;
    if (!fullFits() || stop)
        return false;
    ss.simplifySolution(stop);
    return true;
}
}  // namespace ompl_cdr::tools
