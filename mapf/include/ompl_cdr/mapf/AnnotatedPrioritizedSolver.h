#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "ompl_cdr/mapf/AnnotatedProblem.h"
#include "ompl_cdr/mapf/Limits.h"
#include "ompl_cdr/mapf/Result.h"

namespace ompl_cdr::mapf
{
/// \brief Options of AnnotatedPrioritizedSolver.
struct AnnotatedPrioritizedOptions
{
    /// \brief Priority orders tried after the first one.
    std::size_t maxRestarts{1000};
    /// \brief Seed of the shuffled orders.
    std::uint64_t seed{1};
};

/// \brief Prioritized planning over annotated conflicts (AnnotatedProblem), with random restarts: agents
/// are planned one after another by space-time A*, each avoiding every annotated conflict with the paths
/// of the agents before it, including their resting at their goals and its own resting at its goal
/// afterwards. The first order is by increasing distance to goal; after a failure the failing agent goes
/// first and the others are shuffled (Bennewitz, Burgard & Thrun 2002). Incomplete: returns Solved (not
/// optimal), GaveUp with SearchExhausted after maxRestarts, or GaveUp at a limit. Deterministic for a seed.
class AnnotatedPrioritizedSolver
{
public:
    explicit AnnotatedPrioritizedSolver(AnnotatedPrioritizedOptions options = {}) : options_(options) {}
    /// \brief Solves \a problem within \a limits. Throws std::invalid_argument when it is malformed.
    Result solve(const AnnotatedProblem& problem, const Limits& limits = {}) const;
    std::string name() const { return "pp"; }

private:
    AnnotatedPrioritizedOptions options_;
};
}  // namespace ompl_cdr::mapf
