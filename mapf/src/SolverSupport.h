#pragma once

#include <memory>
#include <vector>

#include "ompl_cdr/mapf/AgentSet.h"
#include "ompl_cdr/mapf/Conflict.h"
#include "ompl_cdr/mapf/ConflictDetector.h"
#include "ompl_cdr/mapf/ConstraintTable.h"
#include "ompl_cdr/mapf/DistanceCache.h"
#include "ompl_cdr/mapf/LowLevelQuery.h"
#include "ompl_cdr/mapf/OccupancyTable.h"
#include "ompl_cdr/mapf/Path.h"
#include "ompl_cdr/mapf/Problem.h"
#include "ompl_cdr/mapf/Result.h"
#include "ompl_cdr/mapf/SearchBudget.h"

namespace ompl_cdr::mapf::detail
{
/// Paths shared between search nodes (copying a node copies pointers, not paths).
using PathPtr = std::shared_ptr<const Path>;

/// The caller's constraints indexed by agent for fast per-search table building.
class CallerIndex
{
public:
    /// \a keepGoalWaits: single-agent forbidden waits at the agent's own goal are left to conflict
    /// detection (a static ban would also forbid staying at the goal after the makespan, where the
    /// constraint does not apply); otherwise they become static bans (conservative).
    CallerIndex(const Problem& problem, bool keepGoalWaits);

    /// Adds the constraints that concern \a agent alone.
    void addTo(std::size_t agent, ConstraintTable& table) const;
    /// Clears \a table and fills it with the constraints on \a agent when the agents in \a fixed keep
    /// their \a paths: addTo(), plus each joint constraint all of whose other agents are fixed (their
    /// paths decide when the agent's part is forbidden).
    void fillGiven(std::size_t agent, const AgentSet& fixed, const std::vector<PathPtr>& paths,
                   ConstraintTable& table) const;
    /// Whether addTo() is stricter than the caller's constraints for \a agent (a converted goal wait),
    /// so that "no path" for it proves nothing.
    bool conservative(std::size_t agent) const { return conservative_[agent] != 0; }
    /// Joint constraints listing \a agent together with others (indices into the caller's lists).
    const std::vector<std::size_t>& jointMovesOf(std::size_t agent) const { return jointMoves_[agent]; }
    const std::vector<std::size_t>& jointPositionsOf(std::size_t agent) const
    {
        return jointPositions_[agent];
    }

private:
    const Problem& problem_;
    std::vector<std::vector<const VertexConstraint*>> vertices_;
    std::vector<std::vector<const EdgeConstraint*>> edges_;
    std::vector<std::vector<const AgentMove*>> soloMoves_;
    std::vector<std::vector<Time>> soloMoveTimes_;
    std::vector<std::vector<const AgentPosition*>> soloPositions_;
    std::vector<std::vector<Time>> soloPositionTimes_;
    std::vector<char> conservative_;
    std::vector<std::vector<std::size_t>> jointMoves_;
    std::vector<std::vector<std::size_t>> jointPositions_;
};

/// An OccupancyTable kept equal to a vector of shared paths: replacing one touches only the agents whose
/// path object changed.
class LoadedPaths
{
public:
    LoadedPaths(const Problem& problem, OccupancyTable& table) : problem_(problem), table_(table) {}

    /// Empties the table.
    void clear();
    /// Takes \a paths as what the table holds already.
    void adopt(const std::vector<PathPtr>& paths) { held_ = paths; }
    void replace(std::uint32_t agent, const PathPtr& path);
    void remove(std::uint32_t agent);
    /// Makes the table hold exactly \a paths.
    void sync(const std::vector<PathPtr>& paths);
    /// The conflicts among \a paths (the table is synced first).
    std::vector<Conflict> detect(const ConflictDetector& detector, const std::vector<PathPtr>& paths);

private:
    const Problem& problem_;
    OccupancyTable& table_;
    std::vector<PathPtr> held_;
};

/// Sum of costs and makespan of \a paths.
struct PathCosts
{
    std::uint64_t sumOfCosts{0};
    std::uint64_t makespan{0};
};
PathCosts costsOf(const std::vector<PathPtr>& paths);

/// The low-level query for \a agent of \a problem with hard \a constraints and the loads of \a occupancy,
/// hard for the agents in \a hard (null: all soft).
LowLevelQuery queryFor(const Problem& problem, std::uint32_t agent, const ConstraintTable& constraints,
                       const OccupancyTable& occupancy, const AgentSet* hard);

/// The objective of independent shortest paths (capacities and sizes respected, other agents and caller
/// constraints ignored): a lower bound for any solver.
double independentLowerBound(const Problem& problem, DistanceCache& cache);
/// Fills sumOfCosts and makespan from result.paths.
void computeCosts(Result& result);
/// Copies the budget's counters and clock into the result.
void recordBudget(Result& result, const SearchBudget& budget);
/// Status GaveUp with the budget's reason.
void gaveUp(Result& result, const SearchBudget& budget);
}  // namespace ompl_cdr::mapf::detail
