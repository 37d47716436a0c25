#include "ompl_cdr/planners/RegionGuide.h"

#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>

namespace ob = ompl::base;

namespace ompl_cdr
{
namespace
{
/// Tries a region sample gets to be a valid state (DR-RRT's kRegionSampleAttempts).
constexpr int kRegionSampleAttempts = 10;

void setPosition(ob::State* state, const Eigen::Vector3d& p, int dimension)
{
    if (dimension == 2)
        state->as<ob::SE2StateSpace::StateType>()->setXY(p.x(), p.y());
    else
        state->as<ob::SE3StateSpace::StateType>()->setXYZ(p.x(), p.y(), p.z());
}
}  // namespace

RegionGuide::RegionGuide(const RobotRoadmap& roadmap, std::unique_ptr<DynamicRegions> regions, double explore)
    : roadmap_(roadmap),
      regions_(std::move(regions)),
      explore_(explore),
      sampler_(roadmap.spaceInformation()->allocStateSampler())
{
}

bool RegionGuide::sample(ob::State* state)
{
    const auto& si = roadmap_.spaceInformation();
    pending_.reset();
    if (regions_->empty() || rng_.uniform01() < explore_)
    {
        sampler_->sampleUniform(state);
        return si->isValid(state);
    }
    const std::size_t region = regions_->select(rng_);
    ++regionSamples_;
    const int dimension = si->getStateSpace()->getType() == ob::STATE_SPACE_SE2 ? 2 : 3;
    // As DR-RRT's sampleInRegion: a few tries for a valid state; a region fails by samples that cannot be
    // connected, not by the walls inside its ball.
    for (int attempt = 0; attempt < kRegionSampleAttempts; ++attempt)
    {
        sampler_->sampleUniform(state);
        setPosition(state, regions_->regions()[region].sample(rng_, dimension), dimension);
        if (si->satisfiesBounds(state) && si->isValid(state))
        {
            pending_ = region;
            return true;
        }
    }
    regions_->recordExtension(region, false);
    return false;
}

void RegionGuide::added(const ob::State* state, bool joined, bool /*connected*/)
{
    if (pending_)
        regions_->recordExtension(*pending_, joined);
    pending_.reset();
    // DR-PRM advances a region once a sample in it is connected to the roadmap (not necessarily to the
    // start: measured on maze_cross_3d N = 2 seed 1, start-connected advancing lost the only region after
    // 20 isolated samples and needed 10481 vertices, 6.2 s; this rule 8686 vertices, 4.1 s).
    if (joined)
        regions_->addNode(roadmap_.transform(state).translation());
}
}  // namespace ompl_cdr
