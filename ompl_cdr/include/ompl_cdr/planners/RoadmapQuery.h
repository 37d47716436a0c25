#pragma once

#include <memory>
#include <optional>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/geometric/PathGeometric.h>

namespace ompl_cdr
{
class RobotRoadmap;

/// \brief The query a roadmap baseline's solve() starts from (DecoupledPRM, MRdRRT): the start state and a
/// goal that can be sampled (one configuration per robot), or the status solve() returns at once.
struct RoadmapQuery
{
    /// \brief Reads \a planner's problem: a repeated solve() re-adds the stored \a solution (EXACT_SOLUTION);
    /// a goal that cannot be sampled (UNRECOGNIZED_GOAL_TYPE) or a missing or invalid start (INVALID_START)
    /// end solve() too.
    static RoadmapQuery of(const ompl::base::Planner& planner,
                           const std::shared_ptr<ompl::geometric::PathGeometric>& solution);

    /// \brief Set when solve() returns it without planning.
    std::optional<ompl::base::PlannerStatus> status;
    const ompl::base::State* start{nullptr};
    ompl::base::GoalSampleableRegion* goal{nullptr};
};

/// \brief Adds \a path to \a data as a chain of vertices from a start vertex to a goal vertex (what the
/// roadmap baselines' getPlannerData() reports of their solution).
void addPathToPlannerData(ompl::base::PlannerData& data, const ompl::geometric::PathGeometric& path);

/// \brief Sets \a data's properties `roadmap vertices` and `roadmap edges`: the sums over \a roadmaps (null
/// entries, roadmaps not built yet, count nothing).
void addRoadmapSizes(ompl::base::PlannerData& data,
                     const std::vector<std::unique_ptr<RobotRoadmap>>& roadmaps);
}  // namespace ompl_cdr
