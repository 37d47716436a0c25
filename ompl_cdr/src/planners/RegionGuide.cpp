#include "ompl_cdr/planners/RegionGuide.h"

#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>

namespace ob = ompl::base;

namespace ompl_cdr
{
namespace
{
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
    sampler_->sampleUniform(state);
    if (regions_->empty() || rng_.uniform01() < explore_)
        return si->isValid(state);
    const std::size_t region = regions_->select(rng_);
    ++regionSamples_;
    const int dimension = si->getStateSpace()->getType() == ob::STATE_SPACE_SE2 ? 2 : 3;
    setPosition(state, regions_->regions()[region].sample(rng_, dimension), dimension);
    if (si->satisfiesBounds(state) && si->isValid(state))
    {
        pending_ = region;
        return true;
    }
    regions_->recordExtension(region, false);
    return false;
}

void RegionGuide::added(const ob::State* state, bool connected)
{
    if (pending_)
        regions_->recordExtension(*pending_, connected);
    pending_.reset();
    if (connected)
        regions_->addNode(roadmap_.transform(state).translation());
}
}  // namespace ompl_cdr
