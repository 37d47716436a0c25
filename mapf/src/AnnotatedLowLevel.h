#pragma once

#include <cstdint>
#include <optional>
#include <unordered_set>
#include <vector>

#include "ompl_cdr/mapf/AnnotatedConflict.h"
#include "ompl_cdr/mapf/AnnotatedProblem.h"
#include "ompl_cdr/mapf/Path.h"
#include "ompl_cdr/mapf/SearchBudget.h"

namespace ompl_cdr::mapf
{
/// What one agent must not do at one time: be at a vertex, traverse an edge, or wait at a vertex.
struct AnnotatedConstraint
{
    enum class Kind : std::uint8_t
    {
        Vertex,  ///< not at vertex \a element at \a time
        Edge,    ///< not traversing edge \a element from \a time to \a time + 1
        Wait     ///< not waiting at vertex \a element from \a time to \a time + 1
    };
    std::size_t agent{0};
    Kind kind{Kind::Vertex};
    std::uint32_t element{0};
    Time time{0};
};

/// One agent's constraints, indexed for the search.
class AgentConstraintTable
{
public:
    AgentConstraintTable(const std::vector<AnnotatedConstraint>& constraints, std::size_t agent,
                         VertexId goal);
    bool forbidden(AnnotatedConstraint::Kind kind, std::uint32_t element, Time time) const;
    /// The earliest time from which the agent may stay at its goal for good.
    Time goalFreeFrom() const { return goalFreeFrom_; }
    /// The latest constrained time (-1 when none).
    Time lastTime() const { return lastTime_; }

private:
    static std::uint64_t key(AnnotatedConstraint::Kind kind, std::uint32_t element, Time time);
    std::unordered_set<std::uint64_t> keys_;
    Time goalFreeFrom_{0};
    Time lastTime_{-1};
};

/// A path of a low-level search and the lower bound it proves on the agent's cost under its constraints.
struct LowLevelPath
{
    Path path;
    Time lowerBound{0};
};

/// Focal space-time A* for one agent of an AnnotatedProblem (Barer et al. 2014, ECBS's low level): the
/// open list is ordered by f = time + distance to goal; among states with f <= w * min f the one with
/// the fewest conflicts with the other agents' paths is expanded first. w = 1 gives A* that breaks ties
/// by conflicts (CBS's low level with a conflict avoidance table). Times past every constraint and every
/// other path's end are merged, so the search is finite and fails when no path exists.
class AnnotatedLowLevel
{
public:
    AnnotatedLowLevel(const AnnotatedProblem& problem, double suboptimality);
    /// Agent \a agent's path under \a table, with fewest conflicts with \a others (its own entry and
    /// empty paths are ignored) among paths within the bound; nothing when no path exists or \a budget
    /// ran out. \a distances: moves from every vertex to the agent's goal. With \a othersAreObstacles
    /// no conflict with \a others is allowed at all, also while the agent rests at its goal afterwards
    /// (prioritized planning).
    std::optional<LowLevelPath> plan(std::size_t agent, const std::vector<std::uint32_t>& distances,
                                     const AgentConstraintTable& table, const std::vector<Path>& others,
                                     SearchBudget& budget, bool othersAreObstacles = false) const;

private:
    /// The earliest time from which \a agent can rest at its goal without conflicting with \a others
    /// (kForever if one of them ends in conflict with it).
    Time restFreeFrom(std::size_t agent, const std::vector<Path>& others) const;
    std::uint32_t stepConflicts(std::size_t agent, const AgentStep& step, Time t,
                                const std::vector<Path>& others) const;

    const AnnotatedProblem& problem_;
    double suboptimality_;
    AnnotatedConflictFinder finder_;
};
}  // namespace ompl_cdr::mapf
