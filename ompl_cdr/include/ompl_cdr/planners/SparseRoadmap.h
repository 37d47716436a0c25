#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/SpaceInformation.h>

#include "ompl_cdr/CollisionChecker.h"
#include "ompl_cdr/mapf/Graph.h"

namespace ompl::geometric
{
class SPARStwo;
}

namespace ompl_cdr
{
class MultiRobotProblem;

/// \brief The one roadmap MAPFC plans every robot on: OMPL's SPARStwo sparse roadmap spanner (Dobson &
/// Bekris 2014) for a disc (2D) or sphere (3D) of the team's largest bounding radius, on a copy of the
/// largest robot's SE2/SE3 subspace whose rotation weighs nothing in the metric (every robot is checked
/// as its bounding disc, so orientation occupies nothing), with every robot's start and goal added as
/// vertices and connected to the roadmap vertices they see.
///
/// Validity is that disc alone against the workspace (bounds, obstacles) with the problem's safety
/// margin; motions are checked exactly (swept capsule). A vertex or edge valid for the largest disc is
/// valid for every robot of the team. SPARStwo is driven by constructRoadmap() with a failure limit in
/// this thread only (not its time-sliced, threaded solve()), so the roadmap depends on the OMPL seed only.
class SparseRoadmap
{
public:
    /// \brief SPARStwo's parameters in metres (0: the defaults documented in docs/baselines.md).
    struct Options
    {
        double sparseDelta{0.0};
        double denseDelta{0.0};
        double stretchFactor{3.0};
        unsigned int maxFailures{1000};
        /// \brief Multiplies the sparse delta (MAPFC halves it when the roadmap holds no plan).
        double deltaScale{1.0};
    };

    /// \brief An empty roadmap for \a problem (which must outlive it).
    explicit SparseRoadmap(const MultiRobotProblem& problem);
    ~SparseRoadmap();
    SparseRoadmap(const SparseRoadmap&) = delete;
    SparseRoadmap& operator=(const SparseRoadmap&) = delete;

    /// \brief Grows the spanner until SPARStwo's failure limit (again, on a later call) or \a ptc, then
    /// (re)builds the graph with the robots' starts and goals of the composite states \a start and \a goal.
    /// True when every robot's start and goal are connected by the graph; otherwise failure() says why.
    /// Stopped by \a ptc, it returns false with an empty graph (the spanner is kept for a later call).
    bool build(const ompl::base::State* start, const ompl::base::State* goal, const Options& options,
               const ompl::base::PlannerTerminationCondition& ptc);

    /// \brief The roadmap as a MAPF graph (edge length = straight-line distance).
    const std::shared_ptr<mapf::Graph>& graph() const { return graph_; }
    const std::vector<Eigen::Vector3d>& positions() const { return positions_; }
    /// \brief Vertex \a v as a state of the roadmap space (the same layout as a robot's subspace).
    const ompl::base::State* state(mapf::VertexId v) const { return states_[v]; }
    mapf::VertexId startVertex(unsigned int robot) const { return starts_[robot]; }
    mapf::VertexId goalVertex(unsigned int robot) const { return goals_[robot]; }
    /// \brief Vertices SPARStwo made (the rest of the graph's vertices are starts and goals).
    std::size_t spannerVertices() const { return spannerVertices_; }
    /// \brief The radius of the disc the roadmap is valid for (without the safety margin).
    double radius() const { return radius_; }
    /// \brief The sparse delta used, metres.
    double sparseDelta() const { return sparseDelta_; }
    /// \brief Why the last build() returned false.
    const std::string& failure() const { return failure_; }
    /// \brief True when growing further cannot help (a start or goal is invalid for the disc).
    bool failedForGood() const { return failedForGood_; }

private:
    void setUpSpanner(const ompl::base::State* start, const ompl::base::State* goal, const Options& options);
    void clearGraph();
    /// Adds the robots' starts and goals; false (failure_ set) when one is invalid or sees no vertex.
    bool addTerminals(const ompl::base::State* start, const ompl::base::State* goal);
    /// The vertex at robot substate \a state (an existing start/goal there, or a new connected one).
    std::optional<mapf::VertexId> addTerminal(const ompl::base::State* state, const std::string& what);
    bool terminalsConnected();
    mapf::VertexId addVertex(const ompl::base::State* state);
    Eigen::Vector3d positionOf(const ompl::base::State* state) const;
    bool motionFree(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const;

    const MultiRobotProblem& problem_;
    unsigned int largest_{0};
    double radius_{0.0};
    double sparseDelta_{0.0};
    CollisionCheckerPtr disc_;
    ompl::base::SpaceInformationPtr si_;
    std::shared_ptr<ompl::geometric::SPARStwo> spanner_;
    std::shared_ptr<mapf::Graph> graph_;
    std::vector<ompl::base::State*> states_;
    std::vector<Eigen::Vector3d> positions_;
    std::vector<mapf::VertexId> starts_;
    std::vector<mapf::VertexId> goals_;
    std::size_t spannerVertices_{0};
    std::string failure_;
    bool failedForGood_{false};
};
}  // namespace ompl_cdr
