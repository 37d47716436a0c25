#pragma once

#include <cstddef>

#include "ompl_cdr/mapf/Solver.h"

namespace ompl_cdr::mapf
{
/// \brief Options of PbsSolver.
struct PbsOptions
{
    /// \brief State budget of FeasibilityProver's joint search (0: cheap checks only).
    std::size_t proverStates{20000};
};

/// \brief Priority-Based Search (Ma et al., AAAI 2019): depth-first search over partial priority
/// orderings. A node's paths are planned so that each agent fits together with every agent of higher
/// priority (their paths are capacity already taken, and a caller's joint constraint all of whose other
/// agents have higher priority becomes a constraint on it). The earliest conflict between two unordered
/// agents i, j is split into the children i before j and j before i; the cheaper child is explored first.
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
