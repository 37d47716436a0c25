#pragma once

#include <memory>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/util/RandomNumbers.h>

#include "ompl_cdr/planners/RobotRoadmap.h"
#include "ompl_cdr/planners/SpaceTimeSearch.h"

namespace ompl_cdr
{
class MultiRobotProblem;

/// \brief Decoupled (prioritized) PRM baseline for a MultiRobotProblem, in the family of Sanchez & Latombe
/// (ICRA 2002, "Using a PRM planner to compare centralized and decoupled planning for multi-robot systems"),
/// with prioritized space-time search as in Silver (AIIDE 2005) and random re-prioritisation as in
/// Bennewitz, Burgard & Thrun (2002).
///
/// One PRM roadmap per robot on its own SE2/SE3 subspace (RobotRoadmap), then the robots are planned one
/// after another in priority order, each by space-time A* over its roadmap (with waits) against the timed
/// paths of the robots planned before it (SpaceTimeSearch). When a robot finds no path, the order is
/// changed (that robot first, the rest shuffled with the planner's RNG, each of them given a random start
/// delay up to max_start_delay) and planning starts over, until the termination condition. The composite path
/// is checked with the space's motion validator before it is returned. Incomplete by design: a robot planned
/// early may take the only way out of a later robot's start, and a robot whose goal lies on every route of a
/// later one blocks it for good.
class DecoupledPRM : public ompl::base::Planner
{
public:
    /// \brief A planner for \a problem (which must outlive it).
    explicit DecoupledPRM(const MultiRobotProblem& problem);
    ~DecoupledPRM() override;

    /// \brief The factory allocator.
    static ompl::base::PlannerPtr forProblem(const MultiRobotProblem& problem);

    using ompl::base::Planner::solve;
    ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
    void clear() override;
    void setup() override;
    void getPlannerData(ompl::base::PlannerData& data) const override;

    /// \brief Minimum number of vertices of each robot's roadmap (it grows further until start and goal
    /// are connected).
    void setRoadmapVertices(unsigned int vertices) { roadmapVertices_ = vertices; }
    unsigned int getRoadmapVertices() const { return roadmapVertices_; }
    /// \brief Seconds a robot waits per wait action of the space-time search (also its time rounding).
    void setWaitTime(double seconds) { waitTime_ = seconds; }
    double getWaitTime() const { return waitTime_; }
    /// \brief Search states one robot's space-time search may expand.
    void setMaxExpansions(unsigned int expansions) { maxExpansions_ = expansions; }
    unsigned int getMaxExpansions() const { return maxExpansions_; }
    /// \brief Try other priority orders after a failure (otherwise one attempt in robot order).
    void setReprioritise(bool reprioritise) { reprioritise_ = reprioritise; }
    bool getReprioritise() const { return reprioritise_; }

    /// \brief Upper bound of the random start delays a re-prioritised attempt gives each robot (seconds).
    void setMaxStartDelay(double seconds) { maxStartDelay_ = seconds; }
    double getMaxStartDelay() const { return maxStartDelay_; }

    /// \brief Priority orders tried since clear().
    unsigned int attempts() const { return attempts_; }

private:
    /// Builds the roadmaps of the robots that have none yet; false if one cannot connect start and goal.
    bool buildRoadmaps(const ompl::base::State* start, const ompl::base::State* goal,
                       const ompl::base::PlannerTerminationCondition& ptc);
    /// Plans every robot in \a order; the timed paths in robot order, or nothing.
    std::optional<std::vector<TimedPath>> planInOrder(const std::vector<unsigned int>& order,
                                                      const std::vector<double>& delays, unsigned int& failed,
                                                      const ompl::base::PlannerTerminationCondition& ptc);
    /// The next order and start delays after robot \a failed failed in \a order.
    void reprioritise(std::vector<unsigned int>& order, std::vector<double>& delays, unsigned int failed);

    const MultiRobotProblem& problem_;
    unsigned int roadmapVertices_{300};
    double waitTime_{0.5};
    unsigned int maxExpansions_{200000};
    bool reprioritise_{true};
    double maxStartDelay_{5.0};

    std::vector<std::unique_ptr<RobotRoadmap>> roadmaps_;
    std::unique_ptr<SpaceTimeSearch> search_;
    std::shared_ptr<ompl::geometric::PathGeometric> solution_;
    ompl::RNG rng_;
    unsigned int attempts_{0};
};
}  // namespace ompl_cdr
