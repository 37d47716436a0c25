#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include <ompl/util/RandomNumbers.h>

namespace ompl_cdr
{
/// \brief A workspace sampling region of DR-RRT / CDR-RRT: a ball that slides along a polyline (a skeleton
/// edge travelled in one direction) in discrete steps, stopping at evenly spaced intermediates.
class Region
{
public:
    /// \brief A region on \a polyline with \a steps equal arc-length pieces (steps + 1 intermediates,
    /// the first at polyline.front(), the last at polyline.back()). \a steps may be 0 (a region at a point).
    Region(const std::vector<Eigen::Vector3d>& polyline, std::size_t steps, double radius);

    /// \brief The number of pieces an edge of \a length is split into for an intermediate \a spacing.
    static std::size_t stepsFor(double length, double spacing);

    std::size_t steps() const { return intermediates_.size() - 1; }
    std::size_t index() const { return index_; }
    const Eigen::Vector3d& center() const { return intermediates_[index_]; }
    const Eigen::Vector3d& intermediate(std::size_t i) const { return intermediates_[i]; }
    double radius() const { return radius_; }

    /// \brief True once the region sits at the last intermediate.
    bool atEnd() const { return index_ + 1 == intermediates_.size(); }
    /// \brief Moves to the next intermediate (no-op at the end); starts a new failuresHere() count.
    void advance();

    /// \brief True if a robot of \a robotRadius at \a p lies wholly inside the ball (penetration 1:
    /// its centre within radius - robotRadius of the region's centre).
    bool contains(const Eigen::Vector3d& p, double robotRadius) const;

    /// \brief A point uniformly distributed in the ball (a disc in the xy-plane when \a dimension is 2).
    Eigen::Vector3d sample(ompl::RNG& rng, int dimension) const;

    void recordSuccess() { ++successes_; }
    void recordFailure()
    {
        ++failures_;
        ++failuresHere_;
    }
    unsigned int successes() const { return successes_; }
    unsigned int failures() const { return failures_; }
    /// \brief Failures since the region last advanced (all of them if it never did).
    unsigned int failuresHere() const { return failuresHere_; }
    /// \brief Extension success rate with a uniform prior, (s + 1) / (s + f + 2), so new regions get picked.
    double successRate() const { return (successes_ + 1.0) / (successes_ + failures_ + 2.0); }

private:
    std::vector<Eigen::Vector3d> intermediates_;
    double radius_;
    std::size_t index_{0};
    unsigned int successes_{0};
    unsigned int failures_{0};
    unsigned int failuresHere_{0};
};
}  // namespace ompl_cdr
