#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include <ompl/util/RandomNumbers.h>

#include "ompl_cdr/planners/Region.h"

namespace ompl_cdr
{
/// \brief A composite region of CDR-RRT: one Region per robot along that robot's part of a composite
/// edge, all with the same number of intermediates so that the robots advance in lockstep. A robot that
/// waits on the edge has a region fixed at its vertex.
class CompositeRegion
{
public:
    /// \brief Regions along \a polylines (one per robot, in travel order; a single point for a waiting
    /// robot), ball radius regionFactor x radii[i], split into Region::stepsFor(longest polyline,
    /// \a spacing) steps.
    CompositeRegion(const std::vector<std::vector<Eigen::Vector3d>>& polylines,
                    const std::vector<double>& radii, double regionFactor, double spacing);

    std::size_t robotCount() const { return regions_.size(); }
    std::size_t steps() const { return regions_.front().steps(); }
    std::size_t index() const { return regions_.front().index(); }
    bool atEnd() const { return regions_.front().atEnd(); }
    /// \brief Robot \a robot's ball centre at the current intermediate.
    const Eigen::Vector3d& center(std::size_t robot) const { return regions_[robot].center(); }
    const Region& region(std::size_t robot) const { return regions_[robot]; }

    /// \brief Robot \a robot at \a p lies wholly inside its ball (penetration 1).
    bool contains(std::size_t robot, const Eigen::Vector3d& p) const
    {
        return regions_[robot].contains(p, radii_[robot]);
    }
    /// \brief Every robot lies wholly inside its ball: the composite region touches the configuration.
    bool containsAll(const std::vector<Eigen::Vector3d>& positions) const;

    /// \brief Advances every robot's region by one intermediate (no-op at the end).
    void advance();
    /// \brief Advances by the minimum number of intermediates after which the region no longer contains
    /// \a positions, or up to the end; returns how many intermediates it moved.
    std::size_t advancePast(const std::vector<Eigen::Vector3d>& positions);

    /// \brief A position for robot \a robot uniformly distributed over the centres its ball accepts
    /// (within radius - robot radius of the centre), so that a configuration reached exactly counts as
    /// inside. In the xy-plane when \a dimension is 2.
    Eigen::Vector3d sample(std::size_t robot, ompl::RNG& rng, int dimension) const;

    void recordSuccess() { ++successes_; }
    void recordFailure() { ++failures_; }
    unsigned int successes() const { return successes_; }
    unsigned int failures() const { return failures_; }
    unsigned int attempts() const { return successes_ + failures_; }

private:
    std::vector<Region> regions_;
    std::vector<double> radii_;
    unsigned int successes_{0};
    unsigned int failures_{0};
};
}  // namespace ompl_cdr
