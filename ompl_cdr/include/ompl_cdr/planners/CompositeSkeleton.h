#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "ompl_cdr/mapf/Constraints.h"
#include "ompl_cdr/mapf/Solver.h"
#include "ompl_cdr/mapf/SolverChain.h"
#include "ompl_cdr/planners/SkeletonRoadmap.h"

namespace ompl_cdr
{
/// \brief One step of the team along the roadmap: from composite vertex \a source to \a target, each robot
/// along its roadmap edge (mapf::kNoEdge: it waits).
struct CompositeEdge
{
    std::size_t source{0};
    std::size_t target{0};
    std::vector<mapf::EdgeId> edges;
    /// \brief Per robot the polyline it follows, in travel order (one point for a waiting robot).
    std::vector<std::vector<Eigen::Vector3d>> polylines;
};

/// \brief The lazily built composite skeleton of CDR-RRT.
///
/// A composite vertex is a tuple of roadmap vertices, one per robot, with its predecessor and the number of
/// its outgoing edges that failed. Growing from a vertex solves MAPF on the roadmap from its tuple to the
/// goal tuple under every constraint gathered so far (failed composite edges as forbidden joint moves,
/// failed composite vertices as forbidden joint positions) and queues all of the solution's composite
/// edges. Vertices neither on the current vertex's predecessor chain nor on the queue are freed at each
/// re-plan, so memory stays bounded by the chain and one MAPF solution.
class CompositeSkeleton
{
public:
    enum class GrowStatus
    {
        Grown,       ///< edges queued
        AtGoal,      ///< the vertex is the goal tuple: nothing to queue
        NoSolution,  ///< MAPF proved there is none (even after dropping every constraint) or gave up
        Terminated   ///< the termination callback fired during MAPF
    };

    /// \brief Plans for robots of diameters 2 x \a radii on \a roadmap with solver \a solver ("CBS"/"PBS").
    CompositeSkeleton(std::shared_ptr<const SkeletonRoadmap> roadmap, std::vector<double> radii,
                      const std::string& solver = "CBS");

    /// \brief "CBS" or "PBS" (case-insensitive); throws std::invalid_argument otherwise.
    void setSolver(const std::string& solver);
    const std::string& solverName() const { return solverName_; }
    /// \brief What MAPF minimises (default makespan).
    void setObjective(mapf::Objective objective) { objective_ = objective; }
    /// \brief Failed outgoing edges a vertex may have before it is forbidden and growth backtracks.
    void setMaxEdges(unsigned int maxEdges) { maxEdges_ = maxEdges; }
    /// \brief Low-level expansion budget of one call of the selected solver (a deterministic limit); when it
    /// gives up, the other solver gets 20 times as much, then LaCAM (complete) runs until \a terminate.
    void setExpansionBudget(std::uint64_t budget) { budget_ = budget; }
    /// \brief Wall-clock cap of each of the first two solvers of a call in seconds: a safety net behind the
    /// expansion budget (a solver that hits it makes the run depend on the machine's speed).
    void setTimeLimit(double seconds) { timeLimit_ = seconds; }

    /// \brief Forgets every vertex, edge and constraint.
    void clear();

    /// \brief The composite vertex of the robots' start vertices (created on first use).
    std::size_t startVertex();
    bool isGoal(std::size_t vertex) const { return tuple(vertex) == goalTuple_; }
    const std::vector<mapf::VertexId>& tuple(std::size_t vertex) const { return vertices_.at(vertex).tuple; }
    const std::vector<mapf::VertexId>& goalTuple() const { return goalTuple_; }

    /// \brief Re-plans from composite vertex \a from (dropping the queue). \a terminate ends MAPF early.
    GrowStatus grow(std::size_t from, const std::function<bool()>& terminate);
    /// \brief The front edge of the queue failed with robots \a stuck short of their places (empty: all):
    /// forbid, at any time, the joint move of the robots it involves (the stuck ones and every robot whose
    /// polyline passes within a diameter of one of theirs) so that no later guidance repeats it, count the
    /// failure at its source, forbid the source and backtrack while a vertex has too many failures, then
    /// re-plan from there. A constraint on the involved robots alone matters: one on the whole team is
    /// dodged by any other robot waiting a step longer, and MAPF returns the same motion again.
    GrowStatus failFront(const std::function<bool()>& terminate, const std::vector<std::size_t>& stuck = {});
    /// \brief The robots a failure of \a edge with robots \a stuck short of their places involves.
    std::vector<std::size_t> involvedRobots(const CompositeEdge& edge,
                                            const std::vector<std::size_t>& stuck) const;

    bool hasEdge() const { return !queue_.empty(); }
    const CompositeEdge& front() const { return queue_.front(); }
    void pop() { queue_.pop_front(); }
    std::size_t queued() const { return queue_.size(); }
    /// \brief The queued edges, front first.
    const std::deque<CompositeEdge>& queue() const { return queue_; }
    /// \brief The vertex the last re-plan started from.
    std::size_t growthVertex() const { return growthVertex_; }

    /// \brief The constraints every MAPF call gets.
    const mapf::CallerConstraints& constraints() const { return constraints_; }
    std::size_t liveVertices() const { return vertices_.size(); }

    // Statistics since clear().
    std::uint64_t mapfCalls() const { return mapfCalls_; }
    double mapfSeconds() const { return mapfSeconds_; }
    std::uint64_t edgesCreated() const { return edgesCreated_; }
    std::uint64_t failedEdges() const { return failedEdges_; }
    std::uint64_t backtracks() const { return backtracks_; }
    /// \brief Status and message of the last MAPF call ("solved", "no solution: ...").
    const std::string& lastMapfMessage() const { return lastMessage_; }
    /// \brief Name of the solver that produced the current guidance (empty before the first solution).
    const std::string& guidanceSolver() const { return guidanceSolver_; }

private:
    struct Vertex
    {
        std::vector<mapf::VertexId> tuple;
        std::size_t predecessor;
        unsigned int failures{0};
    };
    struct TupleHash
    {
        std::size_t operator()(const std::vector<mapf::VertexId>& t) const;
    };

    std::size_t vertexFor(const std::vector<mapf::VertexId>& tuple, std::size_t predecessor);
    /// The MAPF chain of one call: the selected solver, the other one, then LaCAM (complete).
    std::unique_ptr<mapf::SolverChain> makeChain() const;
    mapf::Result solveMapf(const std::vector<mapf::VertexId>& from, const std::function<bool()>& terminate);
    void collectGarbage(std::size_t from);

    std::shared_ptr<const SkeletonRoadmap> roadmap_;
    std::vector<double> radii_;
    std::string solverName_;
    mapf::Objective objective_{mapf::Objective::Makespan};
    unsigned int maxEdges_{10};
    std::uint64_t budget_{500000};
    double timeLimit_{10.0};

    std::vector<mapf::VertexId> goalTuple_;
    std::unordered_map<std::size_t, Vertex> vertices_;
    std::unordered_map<std::vector<mapf::VertexId>, std::size_t, TupleHash> index_;
    std::size_t nextId_{0};
    std::size_t start_{static_cast<std::size_t>(-1)};
    std::size_t growthVertex_{0};
    std::deque<CompositeEdge> queue_;
    mapf::CallerConstraints constraints_;

    std::uint64_t mapfCalls_{0};
    double mapfSeconds_{0.0};
    std::uint64_t edgesCreated_{0};
    std::uint64_t failedEdges_{0};
    std::uint64_t backtracks_{0};
    std::string lastMessage_;
    std::string guidanceSolver_;
};
}  // namespace ompl_cdr
