#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ompl_cdr/mapf/Path.h"

namespace ompl_cdr::mapf
{
/// \brief Outcome of a solve.
enum class Status
{
    Solved,      ///< paths hold a valid solution
    NoSolution,  ///< proved: no valid solution exists
    GaveUp       ///< neither: a limit was hit or an incomplete search ran out (see StopReason)
};

/// \brief Why a solve ended without Solved/NoSolution, or None.
enum class StopReason
{
    None,
    TimeLimit,
    HighLevelLimit,
    LowLevelLimit,
    Terminated,      ///< Limits::terminate returned true
    SearchExhausted  ///< an incomplete solver (PBS) explored everything it could without success
};

std::string toString(Status status);
std::string toString(StopReason reason);

/// \brief A solve's result and statistics.
struct Result
{
    Status status{Status::GaveUp};
    StopReason reason{StopReason::None};
    /// \brief One path per agent (empty unless Solved); see Path for the padded semantics.
    std::vector<Path> paths;
    std::uint64_t sumOfCosts{0};
    std::uint64_t makespan{0};
    /// \brief A proven lower bound on the optimal objective value. CBS: the best f of its open list (equal
    /// to the cost when Solved, which proves optimality); PBS: the bound from independent shortest paths.
    double lowerBound{0.0};
    /// \brief True when the returned solution is proven optimal for the problem's objective.
    bool optimal{false};
    std::uint64_t highLevelExpanded{0};
    std::uint64_t highLevelGenerated{0};
    std::uint64_t lowLevelExpanded{0};
    std::uint64_t lowLevelCalls{0};
    double runtimeSeconds{0.0};
    /// \brief Human-readable detail (why NoSolution was proved, which limit was hit).
    std::string message;
    /// \brief Which solver produced this result: set by SolverChain and FallbackSolver to the name() of
    /// the stage that answered (e.g. "lacam"); empty when a single solver was called directly.
    std::string solver;

    bool solved() const { return status == Status::Solved; }
};
}  // namespace ompl_cdr::mapf
