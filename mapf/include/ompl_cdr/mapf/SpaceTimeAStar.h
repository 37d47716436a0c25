#pragma once

#include <cstdint>
#include <vector>

#include "ompl_cdr/mapf/DistanceCache.h"
#include "ompl_cdr/mapf/Graph.h"
#include "ompl_cdr/mapf/LowLevelQuery.h"
#include "ompl_cdr/mapf/SearchBudget.h"

namespace ompl_cdr::mapf
{
/// \brief The low level: A* over (vertex, time) states with the cached reverse-search distance as
/// heuristic. Ties on f go to fewer soft conflicts, then to later time, then to shorter edge length, then
/// to generation order, so results are deterministic.
///
/// Past the last time at which any constraint or load changes, states at one vertex are merged, so a
/// search always terminates (NoPath when the goal can never be reached and held). Keep one instance per
/// solver: it reuses its buffers across searches. Not thread-safe.
class SpaceTimeAStar
{
public:
    SpaceTimeAStar(const Graph& graph, DistanceCache& distances);

    /// \brief Runs one search, charging each expansion to \a budget.
    LowLevelResult search(const LowLevelQuery& query, SearchBudget& budget);

    /// \brief Whether \a path satisfies the query's hard constraints and hard loads (start, steps,
    /// staying at the goal forever).
    bool satisfies(const LowLevelQuery& query, const Path& path);

private:
    struct Node
    {
        VertexId vertex;
        Time time;
        std::uint8_t flag;  ///< 0 ordinary, 1 still at the start without having moved, 2 parked at the goal
        bool stale;
        std::uint32_t conflicts;
        std::uint32_t parent;
        EdgeId edge;
        Time f;
        double length;
    };
    /// An open-list entry carrying its node's ordering keys (no indirection while sifting).
    struct OpenEntry
    {
        Time f;
        std::uint32_t conflicts;
        Time time;
        std::uint32_t node;
        double length;
    };
    struct Compare;
    struct Slot
    {
        std::uint64_t key;
        std::uint32_t node;
        std::uint32_t stamp;
    };

    std::uint32_t* findSlot(std::uint64_t key, bool insert);
    void clearSlots();

    const Graph& graph_;
    DistanceCache& distances_;
    std::vector<Node> nodes_;
    std::vector<OpenEntry> open_;
    std::vector<Slot> slots_;
    std::uint32_t stamp_{1};
    std::size_t used_{0};
};
}  // namespace ompl_cdr::mapf
