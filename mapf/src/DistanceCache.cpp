#include "ompl_cdr/mapf/DistanceCache.h"

namespace ompl_cdr::mapf
{
DistanceCache::DistanceCache(std::shared_ptr<const Graph> graph) : graph_(std::move(graph)) {}

const std::vector<std::uint32_t>& DistanceCache::distancesTo(VertexId goal, double size)
{
    std::lock_guard<std::mutex> lock(mutex_);
    auto& slot = tables_[{goal, size}];
    if (slot)
        return *slot;
    const Graph& g = *graph_;
    auto table = std::make_unique<std::vector<std::uint32_t>>(g.numVertices(), kUnreachable);
    std::vector<VertexId> queue;
    queue.reserve(g.numVertices());
    (*table)[goal] = 0;
    queue.push_back(goal);
    for (std::size_t head = 0; head < queue.size(); ++head)
    {
        const VertexId v = queue[head];
        const std::uint32_t next = (*table)[v] + 1;
        for (const Adjacent& a : g.neighbors(v))
        {
            if ((*table)[a.vertex] != kUnreachable || exceedsCapacity(size, g.edgeCapacity(a.edge)) ||
                exceedsCapacity(size, g.vertexCapacity(a.vertex)))
                continue;
            (*table)[a.vertex] = next;
            queue.push_back(a.vertex);
        }
    }
    slot = std::move(table);
    return *slot;
}
}  // namespace ompl_cdr::mapf
