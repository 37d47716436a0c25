#pragma once

#include <random>

#include "ompl_cdr/Plan.h"

namespace ompl_cdr
{
/// \brief Executes a plan as real robots would when they run late.
///
/// Every robot goes through its waypoints in order, each segment taking its planned duration; before it
/// leaves a waypoint it may be held up (with probability \a delayProbability, for a time uniform in
/// [0, \a maxDelay]) and, when \a honourPrecedences, it waits until every robot its precedences name has
/// reached the given waypoint. The result is the timed plan of that execution (no precedences); with no
/// delays it is the plan itself.
struct PlanReplay
{
    double maxDelay{1.0};          ///< seconds, per waypoint
    double delayProbability{0.5};  ///< chance that a robot is held up at a waypoint
    bool honourPrecedences{true};

    /// \brief One execution of \a plan with delays drawn from \a rng. Throws std::invalid_argument if the
    /// precedences form a cycle (no execution exists).
    Plan run(const Plan& plan, std::mt19937& rng) const;
};
}  // namespace ompl_cdr
