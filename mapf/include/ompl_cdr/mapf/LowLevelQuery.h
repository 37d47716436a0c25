#pragma once

#include <cstddef>
#include <cstdint>

#include "ompl_cdr/mapf/AgentSet.h"
#include "ompl_cdr/mapf/ConstraintTable.h"
#include "ompl_cdr/mapf/OccupancyTable.h"
#include "ompl_cdr/mapf/Path.h"

namespace ompl_cdr::mapf
{
/// \brief One single-agent search request: the agent, its hard constraints, and the other agents' paths.
struct LowLevelQuery
{
    std::size_t agent{0};
    VertexId start{0};
    VertexId goal{0};
    double size{1.0};
    /// \brief Problem::exemptStartAndGoalOccupancy.
    bool exempt{false};
    /// \brief Hard constraints (may be null).
    const ConstraintTable* constraints{nullptr};
    /// \brief Other agents' paths (may be null). Loads of agents in \a hardAgents must fit together with
    /// this agent; the rest are only avoided when it costs nothing (the conflict-avoidance tie-break).
    const OccupancyTable* occupancy{nullptr};
    const AgentSet* hardAgents{nullptr};
    /// \brief kForever: find a shortest path (fewest conflicts among those). Otherwise: the path with the
    /// fewest conflicts among all arriving by \a deadline (used for makespan).
    Time deadline{kForever};
    /// \brief No path costing more than this is wanted (kForever: no limit): states whose f exceeds it are
    /// pruned, NoPath when every path costs more. Unlike \a deadline it leaves the search order alone.
    Time costLimit{kForever};
};

/// \brief What a single-agent search returned.
struct LowLevelResult
{
    enum class Outcome
    {
        Found,
        NoPath,  ///< proved: no path satisfies the hard constraints (within the deadline)
        Aborted  ///< the SearchBudget ran out
    };
    Outcome outcome{Outcome::NoPath};
    Path path;
    /// \brief Soft conflicts along the path (with the non-hard occupancy).
    std::uint32_t conflicts{0};
    std::uint64_t expanded{0};

    bool found() const { return outcome == Outcome::Found; }
};
}  // namespace ompl_cdr::mapf
