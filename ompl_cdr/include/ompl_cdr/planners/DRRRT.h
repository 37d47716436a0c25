#pragma once

#include <Eigen/Core>
#include <atomic>
#include <memory>
#include <optional>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/base/StateSampler.h>
#include <ompl/datastructures/NearestNeighbors.h>
#include <ompl/util/RandomNumbers.h>

#include "ompl_cdr/planners/DynamicRegions.h"
#include "ompl_cdr/skeleton/QuerySkeleton.h"
#include "ompl_cdr/skeleton/Skeleton.h"
#include "ompl_cdr/skeleton/Workspace.h"

namespace ompl_cdr
{
class MultiRobotProblem;

/// \brief Dynamic Region-biased RRT (Denny et al. 2016; CDR-RRT paper, Algorithms 1 and 2) for one SE2 or
/// SE3 robot: an RRT whose samples are drawn from balls that slide along the query skeleton (the part of a
/// workspace skeleton that leads from the start to the goal).
///
/// Each iteration samples the goal with probability goal_bias; otherwise the whole space with probability
/// explore (or when no region is active); otherwise a region picked with probability proportional to its
/// extension success rate (position uniform in its ball, the rest of the state uniform). The nearest tree
/// node is extended towards the sample by at most range. Every new node advances each region that
/// contains it (the robot wholly inside the ball) along its edge until the region has left the node
/// behind; a region is deleted when it is passed at its edge's end, or after more than max_failures failed
/// extensions towards its samples. Unexplored query-skeleton vertices within vertex_radius of a new node
/// open one region per out-edge (the goal vertex opens one from itself to the goal position).
///
/// Works on a plain SE2StateSpace / SE3StateSpace or on a compound space with exactly one SE2/SE3
/// subspace (e.g. the one-robot MultiRobotSpace); the skeleton is in the same frame as the positions.
/// Parameters share CDRRRT's names and units (table in docs/cdrrrt.md).
///
/// @anchor gDRRRT
/// @par External documentation
/// J. Denny, R. Sandström, A. Bregger and N. M. Amato, Dynamic Region-biased Rapidly-exploring Random
/// Trees, in Algorithmic Foundations of Robotics XII (WAFR 2016), Springer, 2020.
/// @par
/// C. McBeth, J. Motes, D. Uwacu, M. Morales and N. M. Amato, Scalable Multi-robot Motion Planning for
/// Congested Environments With Topological Guidance (Algorithms 1 and 2 restate DR-RRT).
class DRRRT : public ompl::base::Planner
{
public:
    /// \brief A planner on \a si guided by \a skeleton for a robot whose bounding ball has \a robotRadius.
    /// Throws ompl::Exception naming the argument for an unsupported space, a null skeleton, a skeleton
    /// of another dimension or a radius that is not positive and finite.
    DRRRT(const ompl::base::SpaceInformationPtr& si, std::shared_ptr<const skeleton::Skeleton> skeleton,
          double robotRadius);
    /// \brief A planner for a robot of bounding radius \a robotRadius in \a workspace (the obstacles the
    /// validity checker also sees): builds the workspace skeleton pruned to the robot's diameter and
    /// attaches start and goal only to skeleton points the robot reaches in a straight line.
    DRRRT(const ompl::base::SpaceInformationPtr& si, const skeleton::Workspace& workspace,
          double robotRadius);
    ~DRRRT() override;

    /// \brief A DR-RRT for a one-robot problem of the foundation: its space information, the workspace
    /// skeleton of its scenario (pruned to the robot's diameter), its robot's bounding radius and the
    /// problem's range. Throws ompl::Exception unless the problem has exactly one robot.
    static ompl::base::PlannerPtr forProblem(const MultiRobotProblem& problem);

    using ompl::base::Planner::solve;
    ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
    void clear() override;
    void setup() override;
    void getPlannerData(ompl::base::PlannerData& data) const override;

    /// \brief Largest distance (metres) the robot moves in one extension (Delta), its rotation angle times
    /// its radius counted as distance; 0 picks 0.2 x the space's extent (OMPL's RRT default).
    void setRange(double range) { maxDistance_ = range; }
    double getRange() const { return maxDistance_; }
    /// \brief Probability (epsilon) of sampling the whole space instead of a region.
    void setExplore(double explore) { explore_ = explore; }
    double getExplore() const { return explore_; }
    /// \brief Region radius as a multiple of the robot radius; must exceed 1 (a region advances only over
    /// nodes whose robot lies wholly inside it).
    void setRegionFactor(double factor) { regionFactor_ = factor; }
    double getRegionFactor() const { return regionFactor_; }
    /// \brief Failed extensions towards a region (tau) after which it is deleted.
    void setMaxFailures(unsigned int failures) { maxFailures_ = failures; }
    unsigned int getMaxFailures() const { return maxFailures_; }
    /// \brief Count only a region's failures since it last advanced against max_failures (true), or all
    /// of them as in the paper (false).
    void setFailuresSinceAdvance(bool since) { failuresSinceAdvance_ = since; }
    bool getFailuresSinceAdvance() const { return failuresSinceAdvance_; }
    /// \brief Distance (eta) from a new node within which an unexplored skeleton vertex opens regions;
    /// 0 means the region radius.
    void setVertexRadius(double radius) { vertexRadius_ = radius; }
    double getVertexRadius() const { return vertexRadius_; }
    /// \brief Arc length between a region's consecutive stops on its edge; 0 means the region's reach
    /// (region radius - robot radius), so a node at the edge of containment moves it one stop.
    void setIntermediateSpacing(double spacing) { intermediateSpacing_ = spacing; }
    double getIntermediateSpacing() const { return intermediateSpacing_; }
    /// \brief Probability of sampling the goal.
    void setGoalBias(double bias) { goalBias_ = bias; }
    double getGoalBias() const { return goalBias_; }
    /// \brief Restricts the query skeleton's start and goal attachment to skeleton points this function
    /// says are visible from the start / goal position (e.g. a Workspace::segmentFree wrapper).
    void setSkeletonVisibility(skeleton::Skeleton::VisibilityFn visible) { visible_ = std::move(visible); }

    double robotRadius() const { return robotRadius_; }
    const skeleton::Skeleton& guideSkeleton() const { return *skeleton_; }
    /// \brief The region bookkeeping of the current problem on its query skeleton (null before the first
    /// solve() after clear(), and when the skeleton cannot connect start and goal).
    const DynamicRegions* dynamicRegions() const { return regions_.get(); }

    /// \brief Iterations run since clear().
    unsigned long iterations() const { return iterations_; }
    /// \brief Samples drawn from a region since clear().
    unsigned long regionSamples() const { return regionSamples_; }

    /// \brief The position of the robot in \a state (z = 0 in 2D).
    Eigen::Vector3d position(const ompl::base::State* state) const;

private:
    struct Motion
    {
        ompl::base::State* state{nullptr};
        Motion* parent{nullptr};
    };

    void setPosition(ompl::base::State* state, const Eigen::Vector3d& p) const;
    /// Checks the space and skeleton, finds the robot's subspace; throws ompl::Exception.
    void checkArguments();
    void declareParameters();
    /// How far the robot moves from \a a to \a b: position distance + rotation angle x radius.
    double travel(const ompl::base::State* a, const ompl::base::State* b) const;
    /// Builds the query skeleton from \a start to the goal and opens the start vertex's regions.
    void startQuery(const ompl::base::State* start);
    /// Samples \a state with its position in \a region, preferring a valid state.
    void sampleInRegion(const Region& region, ompl::base::State* state);
    void freeMemory();
    double distanceFunction(const Motion* a, const Motion* b) const
    {
        return si_->distance(a->state, b->state);
    }

    std::shared_ptr<const skeleton::Skeleton> skeleton_;
    double robotRadius_;
    int dimension_{2};
    /// Index of the SE2/SE3 subspace holding the position, or -1 when the space itself is SE2/SE3.
    int component_{-1};
    /// The robot's SE2/SE3 space.
    const ompl::base::StateSpace* body_{nullptr};
    skeleton::Skeleton::VisibilityFn visible_;

    double maxDistance_{0.0};
    double explore_{0.2};
    double regionFactor_{4.0};
    unsigned int maxFailures_{20};
    bool failuresSinceAdvance_{true};
    double vertexRadius_{0.0};
    double intermediateSpacing_{0.0};
    double goalBias_{0.05};

    ompl::base::StateSamplerPtr sampler_;
    std::shared_ptr<ompl::NearestNeighbors<Motion*>> nn_;
    ompl::RNG rng_;
    Motion* lastGoalMotion_{nullptr};

    bool queryStarted_{false};
    std::unique_ptr<DynamicRegions> regions_;

    std::atomic<unsigned long> iterations_{0};
    std::atomic<unsigned long> activeRegions_{0};
    unsigned long regionSamples_{0};
};
}  // namespace ompl_cdr
