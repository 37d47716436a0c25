#pragma once

#include <memory>
#include <optional>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/RandomNumbers.h>

#include "ompl_cdr/mapf/AnnotatedProblem.h"
#include "ompl_cdr/mapf/Path.h"
#include "ompl_cdr/mapf/Result.h"
#include "ompl_cdr/planners/SparseRoadmap.h"

namespace ompl_cdr
{
class MultiRobotProblem;

/// \brief MAPF/C: multi-agent path finding with conflict annotations on one sparse roadmap (Hönig,
/// Preiss, Kumar, Sukhatme & Ayanian, "Trajectory Planning for Quadrotor Swarms", IEEE T-RO 34(4), 2018,
/// section IV: roadmap, conflict annotation, discrete planning with ECBS).
///
/// 1. A SPARStwo roadmap for a disc/sphere of the team's largest bounding radius (SparseRoadmap), every
///    robot's start and goal connected to it.
/// 2. Every vertex and edge annotated with the vertices and edges it conflicts with for the robots' radii
///    (RoadmapAnnotator: robot discs at vertices, swept discs along edges; vertex-vertex, vertex-edge,
///    edge-edge; one relation per pair of robot sizes).
/// 3. CBS (suboptimality 1, optimal for the sum of steps) or ECBS (w > 1) over the annotated graph
///    (mapf::AnnotatedCbsSolver) within mapf_budget low-level expansions, then prioritized planning with
///    random restarts on the same annotations (mapf::AnnotatedPrioritizedSolver, 100 orders; if none works
///    the roadmap is rebuilt with half the sparse delta and step 2 follows again): CBS cannot get past
///    head-on meetings in single-file corridors in useful time (each split delays one robot by one step),
///    prioritized planning lets one robot wait for the other at once.
/// 4. The discrete plan as a composite path: one state per time step, every robot at its vertex of that
///    step, so each composite segment moves every robot along its roadmap edge (or keeps it waiting).
///    The path is checked with the space's validity checker and motion validator; if a segment fails (the
///    annotations are exact for discs, so only round-off or non-round robots' discrete checks could
///    cause it), the colliding pair's elements at that step are annotated as conflicting and the MAPF
///    search runs again. A path is returned only after it passed.
class MAPFC : public ompl::base::Planner
{
public:
    /// \brief A planner for \a problem (which must outlive it).
    explicit MAPFC(const MultiRobotProblem& problem);
    ~MAPFC() override;

    /// \brief The factory allocator.
    static ompl::base::PlannerPtr forProblem(const MultiRobotProblem& problem);

    using ompl::base::Planner::solve;
    ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
    void clear() override;
    void getPlannerData(ompl::base::PlannerData& data) const override;

    /// \brief SPARStwo's visibility range Δ, metres (0: 4 × the largest bounding radius).
    void setSparseDelta(double metres) { roadmapOptions_.sparseDelta = metres; }
    double getSparseDelta() const { return roadmapOptions_.sparseDelta; }
    /// \brief SPARStwo's interface support tolerance δ, metres (0: OMPL's default, 0.001 × extent).
    void setDenseDelta(double metres) { roadmapOptions_.denseDelta = metres; }
    double getDenseDelta() const { return roadmapOptions_.denseDelta; }
    /// \brief SPARStwo's stretch factor t.
    void setStretchFactor(double t) { roadmapOptions_.stretchFactor = t; }
    double getStretchFactor() const { return roadmapOptions_.stretchFactor; }
    /// \brief Consecutive samples SPARStwo may fail to add before the roadmap counts as complete.
    void setRoadmapFailures(unsigned int failures) { roadmapOptions_.maxFailures = failures; }
    unsigned int getRoadmapFailures() const { return roadmapOptions_.maxFailures; }
    /// \brief w of ECBS: plans cost at most w × the optimal sum of steps (default 1.2); 1 runs CBS (optimal).
    void setSuboptimality(double w) { suboptimality_ = w; }
    double getSuboptimality() const { return suboptimality_; }
    /// \brief Thousands of low-level expansions per robot each CBS/ECBS call may use (a deterministic cap,
    /// not a clock); prioritized planning follows.
    void setMapfBudget(unsigned int thousands) { mapfBudget_ = thousands; }
    unsigned int getMapfBudget() const { return mapfBudget_; }

    /// \brief The roadmap (null before solve()).
    const SparseRoadmap* roadmap() const { return roadmap_.get(); }
    /// \brief The annotated MAPF problem on the roadmap (empty before solve()).
    const mapf::AnnotatedProblem& mapfProblem() const { return mapfProblem_; }
    /// \brief The robots' discrete paths of the returned plan (empty without one).
    const std::vector<mapf::Path>& discretePlan() const { return discretePlan_; }

private:
    /// Builds the roadmap and the annotated MAPF problem; false if \a ptc or the roadmap cannot connect.
    bool prepare(const ompl::base::State* start, const ompl::base::State* goal,
                 const ompl::base::PlannerTerminationCondition& ptc);
    /// Rebuilds roadmap and annotations with half the sparse delta; false as prepare().
    bool refineRoadmap(const ompl::base::State* start, const ompl::base::State* goal,
                       const ompl::base::PlannerTerminationCondition& ptc);
    /// Robot classes: one per distinct bounding radius (grown by the checker's margin).
    std::vector<double> classRadii();
    /// CBS/ECBS within mapf_budget, then prioritized planning with restarts.
    mapf::Result solveDiscrete(const ompl::base::PlannerTerminationCondition& ptc);
    /// The composite path of the discrete \a paths: one state per time step.
    std::shared_ptr<ompl::geometric::PathGeometric> compose(const std::vector<mapf::Path>& paths,
                                                            const ompl::base::State* start,
                                                            const ompl::base::State* goal) const;
    /// Annotates the robot pair that collides on the first invalid step of \a path; false if none
    /// collides with another robot (an obstacle contact cannot be fixed by annotations).
    bool annotateMissedContact(const ompl::geometric::PathGeometric& path,
                               const std::vector<mapf::Path>& paths);

    const MultiRobotProblem& problem_;
    SparseRoadmap::Options roadmapOptions_;
    double suboptimality_{1.2};
    unsigned int mapfBudget_{20};

    std::unique_ptr<SparseRoadmap> roadmap_;
    std::shared_ptr<mapf::ConflictAnnotations> annotations_;
    mapf::AnnotatedProblem mapfProblem_;
    std::vector<mapf::Path> discretePlan_;
    std::shared_ptr<ompl::geometric::PathGeometric> solution_;
    ompl::RNG rng_;
    std::string mapfSolver_;  ///< the stage that answered last
    unsigned int mapfCalls_{0};
    unsigned int repairs_{0};
    unsigned int refinements_{0};
    std::uint64_t mapfNodes_{0};
    double mapfSeconds_{0.0};
};
}  // namespace ompl_cdr
