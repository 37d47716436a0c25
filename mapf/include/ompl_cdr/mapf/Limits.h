#pragma once

#include <cstdint>
#include <functional>
#include <limits>

namespace ompl_cdr::mapf
{
/// \brief When a solver must give up. Each limit is honoured inside both search levels (the low level
/// checks every few hundred expansions), so a solve returns promptly once one is hit.
struct Limits
{
    /// \brief Wall-clock budget in seconds for one solve() call.
    double timeSeconds{std::numeric_limits<double>::infinity()};
    /// \brief Most high-level nodes (CBS constraint-tree nodes, PBS priority nodes) to expand.
    std::uint64_t maxHighLevelExpansions{std::numeric_limits<std::uint64_t>::max()};
    /// \brief Most low-level (space-time A*) expansions summed over the whole solve.
    std::uint64_t maxLowLevelExpansions{std::numeric_limits<std::uint64_t>::max()};
    /// \brief Returns true when the caller wants the solve to stop (e.g. wrapping an OMPL
    /// PlannerTerminationCondition). Called often; must be cheap and thread-safe w.r.t. the caller.
    std::function<bool()> terminate;
};
}  // namespace ompl_cdr::mapf
