#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>

#include <ompl/base/StateSampler.h>
#include <ompl/util/RandomNumbers.h>

#include "ompl_cdr/planners/DynamicRegions.h"
#include "ompl_cdr/planners/RobotRoadmap.h"

namespace ompl_cdr
{
/// \brief The sampling of a DR-PRM (dynamic region-biased PRM, the PRM counterpart of DR-RRT): a
/// RoadmapGuide that draws a robot's roadmap samples from DR-RRT's regions sliding along its query
/// skeleton (DynamicRegions), mixed with uniform samples.
///
/// With probability explore (or when no region is active) a sample is uniform in the robot's subspace;
/// otherwise a region is picked by its success rate and the sample's position is uniform in its ball (the
/// rest of the state uniform). A region sample counts as a success when its roadmap vertex got an edge,
/// and as a failure when no valid state was found in 10 tries or the vertex stayed isolated (the PRM
/// counterpart of DR-RRT's failed extension). Vertices with an edge advance the regions that contain them
/// and explore the skeleton vertices nearby, as DR-RRT's tree nodes do.
class RegionGuide : public RoadmapGuide
{
public:
    /// \brief Guidance for \a roadmap's robot (which must outlive it) by regions on \a regions' query
    /// skeleton; \a explore is the probability of a uniform sample.
    RegionGuide(const RobotRoadmap& roadmap, std::unique_ptr<DynamicRegions> regions, double explore);

    bool sample(ompl::base::State* state) override;
    void added(const ompl::base::State* state, bool joined, bool connected) override;

    const DynamicRegions& regions() const { return *regions_; }
    /// \brief Samples drawn from a region.
    unsigned long regionSamples() const { return regionSamples_; }

private:
    const RobotRoadmap& roadmap_;
    std::unique_ptr<DynamicRegions> regions_;
    double explore_;
    ompl::base::StateSamplerPtr sampler_;
    ompl::RNG rng_;
    /// The region the pending sample came from.
    std::optional<std::size_t> pending_;
    unsigned long regionSamples_{0};
};
}  // namespace ompl_cdr
