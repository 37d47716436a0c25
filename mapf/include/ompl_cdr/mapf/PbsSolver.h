#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>

#include "ompl_cdr/mapf/Solver.h"

namespace ompl_cdr::mapf
{
/// \brief Options of PbsSolver.
struct PbsOptions
{
    /// \brief State budget of FeasibilityProver's joint search (0: cheap checks only).
    std::size_t proverStates{20000};
    /// \brief Iterations of the anytime improvement phase run on PBS's solution (0: none, plain PBS):
    /// NeighborhoodImprover's large neighbourhood search. Each iteration removes a neighbourhood of agents
    /// and re-plans them one by one, in random order, with the same low level against all other paths as
    /// hard loads; the new paths are kept when the objective does not get worse. The result depends only
    /// on the problem, the options and \a seed, unless a time limit cuts the phase short.
    std::uint64_t improveIterations{0};
    /// \brief Wall-clock cap of the improvement phase in seconds (a safety cap; when it stops the phase
    /// before improveIterations, the result depends on the machine's speed). Limits::timeSeconds still
    /// bounds the whole solve.
    double improveSeconds{std::numeric_limits<double>::infinity()};
    /// \brief Agents removed and re-planned per improvement iteration.
    std::size_t neighborhoodSize{8};
    /// \brief Seed of the improvement phase's random choices.
    std::uint64_t seed{0};
};

/// \brief Priority-Based Search (Ma et al., AAAI 2019): depth-first search over partial priority
/// orderings. A node's paths are planned so that each agent fits together with every agent of higher
/// priority (their paths are capacity already taken, and a caller's joint constraint all of whose other
/// agents have higher priority becomes a constraint on it). The earliest conflict between two unordered
/// agents i, j is split into the children i before j and j before i; the cheaper child is explored first.
/// With PbsOptions::improveIterations > 0 an improvement phase (NeighborhoodImprover) follows.
/// Fast but incomplete and suboptimal: it returns Solved (optimal == false), NoSolution only when
/// FeasibilityProver proves it, otherwise GaveUp (SearchExhausted when the depth-first search ran out).
class PbsSolver : public Solver
{
public:
    explicit PbsSolver(PbsOptions options = {}) : options_(options) {}
    Result solve(const Problem& problem, const Limits& limits = {}) override;
    std::string name() const override { return "pbs"; }

private:
    PbsOptions options_;
};
}  // namespace ompl_cdr::mapf
