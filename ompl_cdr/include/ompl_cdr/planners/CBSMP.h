#pragma once

#include <memory>
#include <string>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/geometric/PathGeometric.h>

#include "ompl_cdr/mapf/Objective.h"
#include "ompl_cdr/planners/RegionGuide.h"
#include "ompl_cdr/planners/RoadmapCbs.h"
#include "ompl_cdr/planners/RobotRoadmap.h"
#include "ompl_cdr/skeleton/Skeleton.h"

namespace ompl_cdr
{
class MultiRobotProblem;

/// \brief CBS-MP (Solis, Motes, Sandström and Amato 2021): conflict-based search for multi-robot motion
/// planning on per-robot roadmaps, for a MultiRobotProblem.
///
/// 1. Each robot gets a DR-PRM roadmap on its own SE2/SE3 subspace (RobotRoadmap grown with a
///    RegionGuide: DR-RRT's regions sliding along the robot's query skeleton bias the samples, a share
///    `explore` is uniform) until its start and goal are connected and it has roadmap_vertices vertices.
/// 2. RoadmapCbs: CBS in continuous time over the roadmaps; the low level is space-time A* honouring
///    the robot's move/stay constraints in time windows, the high level splits the first collision of
///    swept discs / spheres (the validator's geometry).
/// 3. When CBS cannot go on (every branch lacks a path) or stalls (ct_budget nodes), the roadmaps of the
///    robots that failed or collided grow by roadmap_growth vertices, the budget doubles, and CBS starts
///    again; until the termination condition.
/// The composed path is checked with the space's validity checker and motion validator before it is
/// returned. Seeded and single-threaded: the same seed gives the same plan.
///
/// @anchor gCBSMP
/// @par External documentation
/// I. Solis, J. Motes, R. Sandström and N. M. Amato, Representation-Optimal Multi-Robot Motion Planning
/// Using Conflict-Based Search, IEEE Robotics and Automation Letters 6(3), 2021.
/// @par
/// R. Sandström, D. Uwacu, J. Denny and N. M. Amato, Topology-Guided Roadmap Construction with Dynamic
/// Region Sampling, IEEE Robotics and Automation Letters 5(4), 2020 (DR-PRM).
class CBSMP : public ompl::base::Planner
{
public:
    /// \brief A planner for \a problem (which must outlive it) guided by \a skeleton (in the workspace's
    /// frame; may be null: unguided PRM roadmaps).
    CBSMP(const MultiRobotProblem& problem, std::shared_ptr<const skeleton::Skeleton> skeleton);
    ~CBSMP() override;

    /// \brief The factory allocator: the scenario's workspace skeleton for the smallest robot.
    static ompl::base::PlannerPtr forProblem(const MultiRobotProblem& problem);

    using ompl::base::Planner::solve;
    ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
    void clear() override;
    void setup() override;
    void getPlannerData(ompl::base::PlannerData& data) const override;

    /// \brief Minimum vertices of each robot's first roadmap (it grows on until start and goal connect).
    void setRoadmapVertices(unsigned int vertices) { roadmapVertices_ = vertices; }
    unsigned int getRoadmapVertices() const { return roadmapVertices_; }
    /// \brief Longest roadmap edge (metres a robot moves along one edge).
    void setRange(double metres) { range_ = metres; }
    double getRange() const { return range_; }
    /// \brief Vertices added to a robot's roadmap each time it grows.
    void setRoadmapGrowth(unsigned int vertices) { roadmapGrowth_ = vertices; }
    unsigned int getRoadmapGrowth() const { return roadmapGrowth_; }
    /// \brief Seconds per wait action of the low level (also its closed-set time rounding).
    void setWaitTime(double seconds) { waitTime_ = seconds; }
    double getWaitTime() const { return waitTime_; }
    /// \brief States one low-level search may expand.
    void setMaxExpansions(unsigned int expansions) { maxExpansions_ = expansions; }
    unsigned int getMaxExpansions() const { return maxExpansions_; }
    /// \brief Constraint-tree nodes expanded before the roadmaps grow (doubles after every growth).
    void setCtBudget(unsigned int nodes) { ctBudget_ = nodes; }
    unsigned int getCtBudget() const { return ctBudget_; }
    /// \brief Seconds the low level adds per collision with another robot's current path (0: shortest
    /// paths only, as in the paper).
    void setConflictPenalty(double seconds) { conflictPenalty_ = seconds; }
    double getConflictPenalty() const { return conflictPenalty_; }
    /// \brief What CBS minimises: "makespan" or "soc" (sum of arrival times); the other breaks ties.
    void setMapfObjective(const std::string& objective);
    std::string getMapfObjective() const;
    /// \brief Probability (epsilon) of a uniform roadmap sample instead of a region sample.
    void setExplore(double explore) { explore_ = explore; }
    double getExplore() const { return explore_; }
    /// \brief Region radius as a multiple of the robot's bounding radius (> 1).
    void setRegionFactor(double factor) { regionFactor_ = factor; }
    double getRegionFactor() const { return regionFactor_; }
    /// \brief Failed samples (invalid or not connected) after which a region is deleted (tau).
    void setMaxFailures(unsigned int failures) { maxFailures_ = failures; }
    unsigned int getMaxFailures() const { return maxFailures_; }

    /// \brief Roadmap samples drawn from a region (all robots) since clear().
    unsigned long regionSamples() const;
    /// \brief The robots' roadmaps (empty before solve() and after clear()).
    const std::vector<std::unique_ptr<RobotRoadmap>>& roadmaps() const { return roadmaps_; }

private:
    /// Builds every robot's roadmap; false if one could not connect start and goal before \a ptc.
    bool buildRoadmaps(const ompl::base::State* start, const ompl::base::State* goal,
                       const ompl::base::PlannerTerminationCondition& ptc);
    /// DR-PRM guidance for robot \a robot, or null when its query skeleton does not connect.
    std::unique_ptr<RegionGuide> makeGuide(unsigned int robot, const ompl::base::State* start,
                                           const ompl::base::State* goal) const;
    /// Grows the roadmaps of the robots flagged in \a which (all when none is).
    void growRoadmaps(std::vector<bool> which, const ompl::base::PlannerTerminationCondition& ptc);
    /// The composite path of \a paths if it passes the validity checker and motion validator.
    std::shared_ptr<ompl::geometric::PathGeometric> compose(const std::vector<TimedPath>& paths) const;

    const MultiRobotProblem& problem_;
    std::shared_ptr<const skeleton::Skeleton> skeleton_;
    unsigned int roadmapVertices_{200};
    unsigned int roadmapGrowth_{100};
    double range_{1.0};
    double waitTime_{0.5};
    unsigned int maxExpansions_{100000};
    unsigned int ctBudget_{200};
    double conflictPenalty_{20.0};
    mapf::Objective objective_{mapf::Objective::Makespan};
    double explore_{0.2};
    double regionFactor_{4.0};
    unsigned int maxFailures_{20};

    std::vector<std::unique_ptr<RobotRoadmap>> roadmaps_;
    std::vector<std::unique_ptr<RegionGuide>> guides_;
    std::unique_ptr<RoadmapCbs> cbs_;
    std::shared_ptr<ompl::geometric::PathGeometric> solution_;
    unsigned int searches_{0};
    unsigned int growths_{0};
};
}  // namespace ompl_cdr
