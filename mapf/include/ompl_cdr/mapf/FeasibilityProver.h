#pragma once

#include <cstddef>
#include <string>

#include "ompl_cdr/mapf/DistanceCache.h"
#include "ompl_cdr/mapf/Problem.h"
#include "ompl_cdr/mapf/SearchBudget.h"

namespace ompl_cdr::mapf
{
/// \brief Tries to prove that a Problem has no solution, so that solvers can say NoSolution instead of
/// searching until a limit (CBS never terminates by itself on an unsolvable instance).
///
/// Cheap checks run always: an agent that cannot reach its goal, agents whose shared start or goal
/// overloads it (without the exemption), a caller constraint forbidding a start or the final
/// configuration. For small instances a breadth-first search of the joint configuration space follows
/// (a relaxation: time-specific constraints are dropped and, under the exemption, start and goal
/// vertices are unlimited); if it cannot reach the goal configuration, no solution exists.
class FeasibilityProver
{
public:
    struct Verdict
    {
        bool infeasible{false};
        /// \brief Why, when infeasible.
        std::string reason;
    };

    /// \brief \a maxStates bounds the joint search (0 disables it); it is skipped when the joint space
    /// may be larger.
    static Verdict prove(const Problem& problem, DistanceCache& distances, std::size_t maxStates,
                         SearchBudget& budget);
};
}  // namespace ompl_cdr::mapf
