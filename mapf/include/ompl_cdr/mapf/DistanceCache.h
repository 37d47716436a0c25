#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <utility>
#include <vector>

#include "ompl_cdr/mapf/Graph.h"

namespace ompl_cdr::mapf
{
/// \brief Cached true distances (in moves) to a goal for agents of a given size: a reverse breadth-first
/// search from the goal over the vertices and edges the agent fits (the goal itself always counts). This
/// is the low level's heuristic. Thread-safe; returned tables stay valid for the cache's lifetime.
class DistanceCache
{
public:
    /// \brief Distance of an unreachable vertex.
    static constexpr std::uint32_t kUnreachable = UINT32_MAX;

    explicit DistanceCache(std::shared_ptr<const Graph> graph);

    const std::shared_ptr<const Graph>& graph() const { return graph_; }
    /// \brief Moves from every vertex to \a goal for an agent of \a size (kUnreachable where none).
    const std::vector<std::uint32_t>& distancesTo(VertexId goal, double size);

private:
    std::shared_ptr<const Graph> graph_;
    std::mutex mutex_;
    std::map<std::pair<VertexId, double>, std::unique_ptr<std::vector<std::uint32_t>>> tables_;
};
}  // namespace ompl_cdr::mapf
