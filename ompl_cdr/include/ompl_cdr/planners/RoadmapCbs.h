#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include <ompl/base/PlannerTerminationCondition.h>

#include "ompl_cdr/mapf/Objective.h"
#include "ompl_cdr/planners/MotionConstraints.h"
#include "ompl_cdr/planners/SpaceTimeSearch.h"
#include "ompl_cdr/planners/TimedConflictFinder.h"

namespace ompl_cdr
{
class CollisionChecker;

/// \brief The two levels of CBS-MP (Solis et al. 2021) on fixed per-robot roadmaps: conflict-based search
/// in continuous time.
///
/// High level: a best-first constraint tree; a node holds one timed roadmap path per robot and is ordered
/// by the objective (makespan or sum of arrival times, the other breaking ties), then by how many robot
/// pairs collide. The node's first collision in time (TimedConflictFinder: swept discs / spheres) is split
/// into two children, each forbidding one of the two robots the move or stay it was making during the
/// collision's time window (MotionConstraint), and that robot is re-planned. Low level: SpaceTimeSearch
/// with the robot's constraints (moves, waits, waits until a window closes), minimising arrival time plus
/// a penalty per collision with the other robots' current paths (the conflict-avoidance of ECBS-style
/// searches as a soft cost; 0 gives the paper's shortest paths). The mapf library's CbsSolver
/// is not used: it works in unit time steps on one graph with capacity conflicts, while here every robot
/// has its own roadmap and time is continuous.
class RoadmapCbs
{
public:
    /// \brief How a search ended.
    enum class Outcome
    {
        Solved,     ///< a conflict-free node: paths()
        Stalled,    ///< the node budget ran out
        Exhausted,  ///< every branch ended in a robot without a path (on these roadmaps)
        Stopped     ///< the termination condition
    };

    struct Options
    {
        mapf::Objective objective{mapf::Objective::Makespan};
        double waitTime{0.5};               ///< seconds per wait action of the low level
        std::size_t maxExpansions{200000};  ///< states per low-level search
        std::size_t maxNodes{1000};         ///< constraint-tree nodes expanded per search
        /// Seconds the low level adds per collision with another robot's current path (0: plain shortest
        /// paths, as in the paper).
        double conflictPenalty{20.0};
    };

    /// \brief A search over \a roadmaps (one per robot, in robot order; start and goal set), checking
    /// robot pairs with \a checker, \a inflated (may be null) and \a resolution as TimedConflictFinder does.
    RoadmapCbs(const std::vector<std::unique_ptr<RobotRoadmap>>& roadmaps,
               std::shared_ptr<const CollisionChecker> checker,
               std::shared_ptr<const CollisionChecker> inflated, double resolution, const Options& options);

    /// \brief Runs CBS from the roadmaps' starts to their goals. \a accept, if given, has the last word on
    /// a conflict-free node (e.g. the composite validator); a rejected node is dropped.
    Outcome solve(const ompl::base::PlannerTerminationCondition& ptc,
                  const std::function<bool(const std::vector<TimedPath>&)>& accept = {});

    /// \brief Constraint-tree nodes a later solve() may expand.
    void setMaxNodes(std::size_t nodes) { options_.maxNodes = nodes; }

    /// \brief The conflict-free paths of the last Solved search (robot order).
    const std::vector<TimedPath>& paths() const { return paths_; }
    /// \brief Per robot: whether a low-level search for it failed, or it took part in a collision, in the
    /// last search (where growing its roadmap may help).
    const std::vector<bool>& troubled() const { return troubled_; }
    /// \brief The conflicts split in the last search, in the order they were split.
    const std::vector<TimedConflict>& splitConflicts() const { return split_; }

    std::size_t expandedNodes() const { return expandedNodes_; }
    std::size_t lowLevelSearches() const { return lowLevelSearches_; }
    const SpaceTimeSearch& lowLevel() const { return search_; }

private:
    struct Node
    {
        long parent{-1};
        unsigned int robot{0};
        MotionConstraint constraint;
        std::vector<TimedPath> paths;
        double primary{0.0};
        double secondary{0.0};
        std::size_t collisions{0};
        std::optional<TimedConflict> first;
    };

    /// Costs, collision count and first conflict of \a node's paths.
    void evaluate(Node& node) const;
    MotionConstraints constraintsOf(long node, unsigned int robot) const;
    /// Robot \a robot's path under \a constraints, avoiding \a others' paths (all robots but this one, in
    /// robot order; its own entry ignored) where the penalty says so.
    std::optional<TimedPath> plan(unsigned int robot, const MotionConstraints& constraints,
                                  const std::vector<TimedPath>& others,
                                  const ompl::base::PlannerTerminationCondition& ptc);

    const std::vector<std::unique_ptr<RobotRoadmap>>& roadmaps_;
    SpaceTimeSearch search_;
    TimedConflictFinder finder_;
    Options options_;
    std::vector<Node> tree_;
    std::vector<TimedPath> paths_;
    std::vector<bool> troubled_;
    std::vector<TimedConflict> split_;
    std::size_t expandedNodes_{0};
    std::size_t lowLevelSearches_{0};
};
}  // namespace ompl_cdr
