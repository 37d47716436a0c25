#include "ompl_cdr/planners/DynamicRegions.h"

#include <stdexcept>

namespace ompl_cdr
{
DynamicRegions::DynamicRegions(std::shared_ptr<const skeleton::QuerySkeleton> query,
                               std::optional<Eigen::Vector3d> goal, const Options& options)
    : query_(std::move(query)), goal_(std::move(goal)), options_(options)
{
    if (!query_ || !query_->solvable())
        throw std::invalid_argument("DynamicRegions: the query skeleton does not connect start and goal");
    if (!(options_.spacing > 0.0))
        throw std::invalid_argument("DynamicRegions: the intermediate spacing must be positive");
    explored_.assign(query_->skeleton().numVertices(), false);
    explore(query_->startVertex());
}

void DynamicRegions::explore(std::size_t v)
{
    explored_[v] = true;
    const skeleton::Skeleton& graph = query_->skeleton();
    auto open = [&](const std::vector<Eigen::Vector3d>& polyline, double length)
    {
        regions_.emplace_back(polyline, Region::stepsFor(length, options_.spacing), options_.regionRadius);
        ++created_;
    };
    for (const skeleton::DirectedEdge& d : query_->outEdges(v))
        open(graph.polyline(d), graph.edge(d.edge).length());
    // The skeleton ends at the goal vertex, but the goal itself may lie off the skeleton (in a bay).
    if (v == query_->goalVertex() && goal_)
    {
        const Eigen::Vector3d& from = graph.vertex(v).position;
        const double length = (*goal_ - from).norm();
        if (length > options_.robotRadius)
            open({from, *goal_}, length);
    }
}

std::size_t DynamicRegions::select(ompl::RNG& rng) const
{
    double total = 0.0;
    for (const Region& region : regions_)
        total += region.successRate();
    double pick = rng.uniformReal(0.0, total);
    for (std::size_t i = 0; i + 1 < regions_.size(); ++i)
    {
        pick -= regions_[i].successRate();
        if (pick < 0.0)
            return i;
    }
    return regions_.size() - 1;
}

bool DynamicRegions::recordExtension(std::size_t i, bool success)
{
    Region& region = regions_.at(i);
    if (success)
    {
        region.recordSuccess();
        return false;
    }
    region.recordFailure();
    if ((options_.failuresSinceAdvance ? region.failuresHere() : region.failures()) <= options_.maxFailures)
        return false;
    regions_.erase(regions_.begin() + static_cast<std::ptrdiff_t>(i));
    ++failed_;
    return true;
}

void DynamicRegions::addNode(const Eigen::Vector3d& p)
{
    const skeleton::Skeleton& graph = query_->skeleton();
    const double eta2 = options_.vertexRadius * options_.vertexRadius;
    for (std::size_t v : query_->vertices())
        if (!explored_[v] && (graph.vertex(v).position - p).squaredNorm() < eta2)
            explore(v);

    std::size_t kept = 0;
    for (std::size_t i = 0; i < regions_.size(); ++i)
    {
        Region& region = regions_[i];
        bool passed = false;
        while (region.contains(p, options_.robotRadius))
        {
            if (region.atEnd())
            {
                passed = true;
                break;
            }
            region.advance();
        }
        if (passed)
        {
            ++passed_;
            continue;
        }
        if (kept != i)
            regions_[kept] = std::move(region);
        ++kept;
    }
    regions_.erase(regions_.begin() + static_cast<std::ptrdiff_t>(kept), regions_.end());
}
}  // namespace ompl_cdr
