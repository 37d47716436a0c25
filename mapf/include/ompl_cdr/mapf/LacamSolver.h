#pragma once

#include <cstddef>
#include <cstdint>

#include "ompl_cdr/mapf/Solver.h"

namespace ompl_cdr::mapf
{
/// \brief Options of LacamSolver.
struct LacamOptions
{
    /// \brief Seed of the random tie-breaks (PIBT's choices among equally near steps, the order of the
    /// lazily generated successor constraints). Same problem, options and seed: same result.
    std::uint64_t seed{0};
    /// \brief Most agent positions stored over all configurations (memory cap, ~5 bytes each); the
    /// search gives up (HighLevelLimit) beyond it.
    std::uint64_t maxStoredPositions{40'000'000};
    /// \brief Iterations of NeighborhoodImprover run on the solution found (0: none). LaCAM's solutions
    /// are feasible but long; a few hundred iterations remove most detours and waits.
    std::uint64_t improveIterations{0};
    /// \brief Agents re-planned per improvement iteration.
    std::size_t neighborhoodSize{8};
    /// \brief High-level steps of the first attempt; when it ends without an answer the search restarts
    /// with the next seed (seed + 1, ...) and twice the steps, so it stays complete (0: a single attempt).
    std::uint64_t restartSteps{20000};
};

/// \brief LaCAM (Okumura, AAAI 2023): a complete search over joint configurations. The high level is a
/// depth-first search over configurations (each visited once); each configuration keeps a lazily grown
/// breadth-first tree of constraints ("agent a takes step s") over its successors, and every time it is
/// revisited the next constraint is taken and PIBT, adapted to capacities, proposes a successor that
/// obeys it. Since the constraint tree eventually enumerates every joint step, the search finds a
/// solution whenever one exists and otherwise ends with NoSolution once every reachable configuration is
/// exhausted (for unsolvable instances that can take long on big graphs: use Limits).
///
/// It works in this library's full model: vertex and edge capacities with agent sizes, parallel edges,
/// the start/goal exemption (a configuration records which agents are still unmoved and which are
/// parked at their goal for good), and every caller constraint (time-specific ones by including the time
/// in the configuration until the last constrained time). Solutions are valid but not optimal
/// (optimal == false); their paths end at each agent's final arrival, and
/// LacamOptions::improveIterations can shorten them. Attempts restart with a new seed and a doubled
/// step cap (LacamOptions::restartSteps): run lengths on puzzles vary a lot with the seed.
class LacamSolver : public Solver
{
public:
    explicit LacamSolver(LacamOptions options = {}) : options_(options) {}
    Result solve(const Problem& problem, const Limits& limits = {}) override;
    std::string name() const override { return "lacam"; }

private:
    LacamOptions options_;
};
}  // namespace ompl_cdr::mapf
