#pragma once

#include <cstddef>
#include <cstdint>

#include "ompl_cdr/mapf/Solver.h"

namespace ompl_cdr::mapf
{
/// \brief Options of PrioritizedSolver.
struct PrioritizedOptions
{
    /// \brief Priority orders tried before giving up (the first one, then random restarts).
    std::uint64_t maxRestarts{100};
    /// \brief Seed of the restarts' random orders.
    std::uint64_t seed{0};
};

/// \brief Prioritized planning with random restarts (Silver 2005; restarts after Bennewitz et al. 2002):
/// agents are planned one at a time with SpaceTimeAStar, each against the paths of all agents planned
/// before it as hard loads (and under the caller's constraints: a joint one is imposed on the last of
/// its agents to be planned). The first order puts agents with shorter shortest paths first (measured: lower
/// sums of costs than longest-first on the MovingAI maps); when an agent finds no path the search restarts
/// with a new random order in which that agent comes first. Fast and incomplete: Solved (not optimal) or
/// GaveUp (SearchExhausted after maxRestarts orders, or a limit); NoSolution only when FeasibilityProver's
/// cheap checks prove it.
class PrioritizedSolver : public Solver
{
public:
    explicit PrioritizedSolver(PrioritizedOptions options = {}) : options_(options) {}
    Result solve(const Problem& problem, const Limits& limits = {}) override;
    std::string name() const override { return "pp"; }

private:
    PrioritizedOptions options_;
};
}  // namespace ompl_cdr::mapf
