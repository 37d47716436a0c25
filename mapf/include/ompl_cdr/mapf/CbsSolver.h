#pragma once

#include <cstddef>

#include "ompl_cdr/mapf/Solver.h"

namespace ompl_cdr::mapf
{
/// \brief Improvements of CbsSolver; each can be switched off to measure it.
struct CbsOptions
{
    /// \brief Branch on cardinal conflicts first, then semi-cardinal, then the rest (classified with
    /// MDDs), earliest first within a class.
    bool prioritizeConflicts{true};
    /// \brief Adopt a child's path instead of branching when it keeps the cost and has fewer conflicts.
    bool bypass{true};
    /// \brief Admissible high-level heuristic: a minimum set of agents hitting every cardinal conflict
    /// (the CG heuristic generalised to capacity conflicts); for makespan 1 if any cardinal conflict.
    bool heuristic{true};
    /// \brief Target reasoning: a conflict with an agent already parked at its goal is split by that
    /// agent's arrival time (after the conflict, or by it with the other agent kept off the goal from
    /// then on) instead of one time step at a time. Not used under the start/goal exemption.
    bool targetReasoning{true};
    /// \brief State budget of FeasibilityProver's joint search (0: cheap checks only).
    std::size_t proverStates{20000};
};

/// \brief Conflict-Based Search, optimal for the problem's objective (sum of costs or makespan).
///
/// Each high-level node holds one path per agent; a conflict involving agents A (capacity overload or a
/// caller's joint constraint) is resolved by one child per agent in A that forbids that agent its part
/// of the conflict, so the search stays complete. Low level: SpaceTimeAStar, breaking ties by conflicts
/// with the other agents; for makespan it minimises conflicts among paths within the node's makespan
/// bound. Returns Solved with optimal == true, NoSolution when FeasibilityProver (or an exhausted
/// constraint tree) proves it, otherwise GaveUp at a limit.
class CbsSolver : public Solver
{
public:
    explicit CbsSolver(CbsOptions options = {}) : options_(options) {}
    Result solve(const Problem& problem, const Limits& limits = {}) override;
    std::string name() const override { return "cbs"; }
    const CbsOptions& options() const { return options_; }

private:
    CbsOptions options_;
};
}  // namespace ompl_cdr::mapf
