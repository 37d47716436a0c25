#pragma once

#include <vector>

#include "ompl_cdr/mapf/DistanceCache.h"
#include "ompl_cdr/mapf/Graph.h"
#include "ompl_cdr/mapf/LowLevelQuery.h"
#include "ompl_cdr/mapf/SearchBudget.h"

namespace ompl_cdr::mapf
{
/// \brief Multi-valued decision diagram: for each time 0..depth, the vertices on at least one path that
/// satisfies a query's hard constraints and reaches the goal (to stay) by time depth. CBS uses its
/// singleton levels to tell cardinal conflicts (every such path is hit) from the rest.
class Mdd
{
public:
    /// \brief Builds the MDD of \a query for arrival by \a depth; empty() if there is no such path or the
    /// budget ran out (aborted() tells which).
    Mdd(const Graph& graph, DistanceCache& distances, const LowLevelQuery& query, Time depth,
        SearchBudget& budget);

    bool empty() const { return levels_.empty(); }
    bool aborted() const { return aborted_; }
    Time depth() const { return static_cast<Time>(levels_.size()) - 1; }
    /// \brief Sorted distinct vertices at time \a t (the goal for t > depth()).
    const std::vector<VertexId>& level(Time t) const;
    /// \brief Whether every path of the MDD is at \a v at \a t.
    bool onlyVertex(Time t, VertexId v) const;

private:
    std::vector<std::vector<VertexId>> levels_;
    std::vector<VertexId> goalLevel_;
    bool aborted_{false};
};
}  // namespace ompl_cdr::mapf
