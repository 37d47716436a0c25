#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "ompl_cdr/Scenario.h"

namespace ompl_cdr
{
/// \brief One problem with a robot's start or goal, found by findStartGoalIssue().
struct StartGoalIssue
{
    std::size_t robot{0};  ///< index into Scenario::robots
    bool goal{false};      ///< false: the start pose, true: the goal pose
    std::string message;   ///< what is wrong, without file or key
};

/// \brief The first bad start or goal: outside the bounds, closer to an obstacle or the boundary than the
/// robot's bounding radius (Workspace::clearance), or overlapping another robot's start (resp. goal)
/// by bounding radii. Touching exactly is allowed.
std::optional<StartGoalIssue> findStartGoalIssue(const Scenario& scenario);

/// \brief Throws ScenarioError naming robots[i].start / robots[i].goal if findStartGoalIssue() finds one.
void validateScenario(const Scenario& scenario);

/// \brief For each robot, true if its goal is proven reachable from its start, for that robot alone
/// (other robots ignored), by a grid search at \a resolution metres.
///
/// Sound but conservative: a grid cell is free only if its centre's clearance is at least the bounding
/// radius plus half the cell diagonal, so a path through free cells is a real collision-free path. The
/// start and goal are joined to a neighbouring free cell by a straight segment checked with the exact
/// clearance. False means "not proven" (e.g. a passage narrower than the resolution can resolve).
std::vector<bool> verifyReachability(const Scenario& scenario, double resolution = 0.05);
}  // namespace ompl_cdr
