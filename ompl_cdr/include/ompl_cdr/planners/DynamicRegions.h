#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include <ompl/util/RandomNumbers.h>

#include "ompl_cdr/planners/Region.h"
#include "ompl_cdr/skeleton/QuerySkeleton.h"

namespace ompl_cdr
{
/// \brief The region bookkeeping of DR-RRT (CDR-RRT paper, Algorithm 2) on a query skeleton: which
/// regions are active, which skeleton vertices are explored, how regions advance, die and are born.
class DynamicRegions
{
public:
    struct Options
    {
        double robotRadius{0.15};  ///< radius of the robot's bounding ball (containment uses penetration 1)
        double regionRadius{0.3};  ///< radius of every region's ball
        double vertexRadius{0.3};  ///< eta: a new node this close to an unexplored vertex explores it
        double spacing{0.15};      ///< arc length between a region's consecutive intermediates
        unsigned int maxFailures{20};  ///< tau: a region is deleted once its failures exceed this
        /// Count only the failures since the region last advanced (Region::failuresHere()) against tau,
        /// instead of all its failures (the paper's NumFailures()).
        bool failuresSinceAdvance{true};
    };

    /// \brief Bookkeeping on \a query (which must be solvable); opens the regions of its start vertex.
    /// \a goal, if set, is the goal position: exploring the goal vertex then also opens a region from the
    /// vertex to it (when it is farther than the robot radius).
    DynamicRegions(std::shared_ptr<const skeleton::QuerySkeleton> query, std::optional<Eigen::Vector3d> goal,
                   const Options& options);

    const skeleton::QuerySkeleton& query() const { return *query_; }
    const Options& options() const { return options_; }
    /// \brief The active regions, oldest first.
    const std::vector<Region>& regions() const { return regions_; }
    bool empty() const { return regions_.empty(); }
    /// \brief True once vertex \a v of query().skeleton() has opened its regions.
    bool explored(std::size_t v) const { return explored_[v]; }

    /// \brief An active region, picked with probability proportional to its extension success rate.
    /// Requires !empty().
    std::size_t select(ompl::RNG& rng) const;
    /// \brief Records whether the extension towards a sample of region \a i succeeded. A region whose
    /// failures (see Options::failuresSinceAdvance) exceed maxFailures is deleted (indices of later regions
    /// shift down); returns true then.
    bool recordExtension(std::size_t i, bool success);
    /// \brief Bookkeeping for a new tree node at \a p: every unexplored query-skeleton vertex within
    /// vertexRadius of \a p opens one region per out-edge; then every region containing \a p advances
    /// until it no longer does, and a region that contains \a p at its edge's end is deleted (passed).
    void addNode(const Eigen::Vector3d& p);

    unsigned long created() const { return created_; }
    /// \brief Regions deleted after too many failures.
    unsigned long failed() const { return failed_; }
    /// \brief Regions deleted because a node reached their edge's end.
    unsigned long passed() const { return passed_; }

private:
    void explore(std::size_t v);

    std::shared_ptr<const skeleton::QuerySkeleton> query_;
    std::optional<Eigen::Vector3d> goal_;
    Options options_;
    std::vector<bool> explored_;
    std::vector<Region> regions_;
    unsigned long created_{0};
    unsigned long failed_{0};
    unsigned long passed_{0};
};
}  // namespace ompl_cdr
