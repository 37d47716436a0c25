#pragma once

#include <Eigen/Core>
#include <memory>
#include <set>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/base/StateSampler.h>
#include <ompl/datastructures/NearestNeighbors.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/RandomNumbers.h>

#include "ompl_cdr/planners/RobotRoadmap.h"

namespace ompl_cdr
{
class MultiRobotProblem;

/// \brief Discrete RRT over the implicit tensor-product roadmap (MRdRRT; Solovey, Salzman & Halperin,
/// "Finding a needle in an exponential haystack: discrete RRT for exploration of implicit roadmaps in
/// multi-robot motion planning", IJRR 35(5), 2016).
///
/// One PRM roadmap per robot (RobotRoadmap); the composite roadmap, whose vertices are tuples of roadmap
/// vertices, is never built. Each iteration draws a composite sample (the goal with probability
/// goal_bias), takes the nearest tree vertex and moves every robot to the neighbour of its roadmap vertex
/// whose direction is closest to the sample's (the direction oracle; a robot with no neighbour within 90
/// degrees of the sample's direction stays). The composite motion is added if the space's motion validator
/// accepts it. Every connect_interval new vertices, the local connector tries to finish from the newest
/// one: the robots move one after another (in robot order, then in a random order) along their shortest
/// roadmap paths to their goals, every step checked by the motion validator.
class MRdRRT : public ompl::base::Planner
{
public:
    /// \brief A planner for \a problem (which must outlive it).
    explicit MRdRRT(const MultiRobotProblem& problem);
    ~MRdRRT() override;

    /// \brief The factory allocator.
    static ompl::base::PlannerPtr forProblem(const MultiRobotProblem& problem);

    using ompl::base::Planner::solve;
    ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
    void clear() override;
    void setup() override;
    void getPlannerData(ompl::base::PlannerData& data) const override;

    /// \brief The direction oracle for one robot: the neighbour of \a vertex in \a roadmap whose direction
    /// from it makes the smallest angle with the direction to \a target, or \a vertex itself when no
    /// neighbour lies within 90 degrees of it (or \a target is at the vertex).
    static std::size_t directionNeighbour(const RobotRoadmap& roadmap, std::size_t vertex,
                                          const Eigen::Vector3d& target);

    /// \brief Minimum number of vertices of each robot's roadmap.
    void setRoadmapVertices(unsigned int vertices) { roadmapVertices_ = vertices; }
    unsigned int getRoadmapVertices() const { return roadmapVertices_; }
    /// \brief Probability of sampling the goal.
    void setGoalBias(double bias) { goalBias_ = bias; }
    double getGoalBias() const { return goalBias_; }
    /// \brief The local connector runs from every connect_interval-th new tree vertex.
    void setConnectInterval(unsigned int interval) { connectInterval_ = interval; }
    unsigned int getConnectInterval() const { return connectInterval_; }

    /// \brief Iterations run since clear().
    unsigned long iterations() const { return iterations_; }

private:
    struct Motion
    {
        ompl::base::State* state{nullptr};
        std::vector<std::size_t> vertices;
        Motion* parent{nullptr};
    };

    bool buildRoadmaps(const ompl::base::State* start, const ompl::base::State* goal,
                       const ompl::base::PlannerTerminationCondition& ptc);
    /// Writes the roadmap states of \a vertices into the composite \a state.
    void setTuple(ompl::base::State* state, const std::vector<std::size_t>& vertices) const;
    Motion* addMotion(const std::vector<std::size_t>& vertices, Motion* parent);
    /// One tree expansion towards \a sample; the new motion or null.
    Motion* expand(const ompl::base::State* sample, ompl::base::State* work);
    /// The local connector from \a from in \a order; the composite states after \a from's, or nothing.
    bool connect(const Motion* from, const std::vector<unsigned int>& order,
                 std::vector<ompl::base::State*>& tail) const;
    /// Tries the local connector from \a from; on success adds the solution path.
    bool tryToFinish(const Motion* from);
    void freeMemory();

    const MultiRobotProblem& problem_;
    unsigned int roadmapVertices_{300};
    double goalBias_{0.05};
    unsigned int connectInterval_{1};

    std::vector<std::unique_ptr<RobotRoadmap>> roadmaps_;
    std::vector<std::size_t> goalTuple_;
    std::set<std::vector<std::size_t>> visited_;
    ompl::base::StateSamplerPtr sampler_;
    std::shared_ptr<ompl::NearestNeighbors<Motion*>> nn_;
    ompl::RNG rng_;
    std::shared_ptr<ompl::geometric::PathGeometric> solution_;
    const Motion* solutionMotion_{nullptr};
    unsigned long iterations_{0};
    unsigned long connectAttempts_{0};
};
}  // namespace ompl_cdr
