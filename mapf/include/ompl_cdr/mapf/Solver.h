#pragma once

#include <memory>
#include <string>

#include "ompl_cdr/mapf/DistanceCache.h"
#include "ompl_cdr/mapf/Limits.h"
#include "ompl_cdr/mapf/Problem.h"
#include "ompl_cdr/mapf/Result.h"

namespace ompl_cdr::mapf
{
/// \brief A MAPF solver. solve() is deterministic: the same Problem and Limits (barring the clock) give
/// the same Result. Reusing one solver object for many problems on the same graph (same shared_ptr)
/// reuses its cached heuristic tables. Not thread-safe: use one solver per thread.
class Solver
{
public:
    virtual ~Solver() = default;
    /// \brief Solves \a problem within \a limits. Throws std::invalid_argument when the problem is
    /// malformed (Problem::validationError()).
    virtual Result solve(const Problem& problem, const Limits& limits = {}) = 0;
    virtual std::string name() const = 0;

protected:
    /// \brief The heuristic cache for \a problem's graph (kept while the graph stays the same).
    DistanceCache& distanceCache(const Problem& problem);

private:
    std::unique_ptr<DistanceCache> cache_;
};

/// \brief "cbs", "pbs", "pbs+cbs" (FallbackSolver), "lacam" (LacamSolver) or "chain"
/// (SolverChain::standard()) with default options; nullptr for another name.
std::unique_ptr<Solver> makeSolver(const std::string& name);
}  // namespace ompl_cdr::mapf
