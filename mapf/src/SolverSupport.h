#pragma once

#include <memory>
#include <vector>

#include "ompl_cdr/mapf/ConstraintTable.h"
#include "ompl_cdr/mapf/Problem.h"
#include "ompl_cdr/mapf/Result.h"
#include "ompl_cdr/mapf/SearchBudget.h"

namespace ompl_cdr::mapf::detail
{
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

/// Fills sumOfCosts and makespan from result.paths.
void computeCosts(Result& result);
/// Copies the budget's counters and clock into the result.
void recordBudget(Result& result, const SearchBudget& budget);
/// Status GaveUp with the budget's reason.
void gaveUp(Result& result, const SearchBudget& budget);
}  // namespace ompl_cdr::mapf::detail
