#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ompl_cdr/mapf/Path.h"
#include "ompl_cdr/mapf/Problem.h"

namespace ompl_cdr::mapf
{
/// \brief What SolutionChecker found.
struct CheckReport
{
    bool valid{false};
    /// \brief One line per violation (capped at 100).
    std::vector<std::string> errors;
    /// \brief Costs recomputed from the paths (final arrival at the goal; trailing waits do not count).
    std::uint64_t sumOfCosts{0};
    std::uint64_t makespan{0};
};

/// \brief Verifies a solution against a Problem independently of the solvers (its own straightforward
/// re-implementation of the semantics documented in Problem and CallerConstraints): paths start at the
/// starts and end at the goals, every step is a wait or a move along an existing edge, no vertex or edge
/// capacity is ever exceeded (with the exemption rule when enabled), and no caller constraint is broken.
/// Paths may carry trailing waits.
class SolutionChecker
{
public:
    static CheckReport check(const Problem& problem, const std::vector<Path>& paths);
};
}  // namespace ompl_cdr::mapf
