#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "ompl_cdr/mapf/DistanceCache.h"
#include "ompl_cdr/mapf/OccupancyTable.h"
#include "ompl_cdr/mapf/Path.h"
#include "ompl_cdr/mapf/Problem.h"
#include "ompl_cdr/mapf/SearchBudget.h"

namespace ompl_cdr::mapf
{
/// \brief Options of NeighborhoodImprover.
struct NeighborhoodImproverOptions
{
    /// \brief Neighbourhoods to remove and re-plan.
    std::uint64_t iterations{0};
    /// \brief Wall-clock cap in seconds (a safety cap; when it stops the search before \a iterations, the
    /// result depends on the machine's speed).
    double seconds{std::numeric_limits<double>::infinity()};
    /// \brief Agents removed and re-planned per iteration (at least 2, at most all).
    std::size_t neighborhoodSize{8};
    /// \brief Seed of the random choices.
    std::uint64_t seed{0};
};

/// \brief What one NeighborhoodImprover::improve() run did.
struct ImprovementReport
{
    /// \brief The result had conflicts and was dropped for the input (a guard; not expected to happen).
    bool discarded{false};
    /// \brief Objective before and after (makespan or sum of costs, as Problem::objective says).
    std::uint64_t initialCost{0};
    std::uint64_t finalCost{0};
    std::uint64_t iterations{0};
    /// \brief Iterations whose re-planned paths were kept.
    std::uint64_t accepted{0};
    std::uint64_t lowLevelCalls{0};
    /// \brief Per neighbourhood choice (delayed agent, junctions, random): times chosen and total gain.
    std::uint64_t tried[3]{0, 0, 0};
    std::uint64_t gained[3]{0, 0, 0};

    /// \brief One line for Result::message.
    std::string summary() const;
};

/// \brief Improves a valid solution by large neighbourhood search (after MAPF-LNS, Li et al., IJCAI 2021):
/// each iteration removes a neighbourhood of agents and re-plans them one by one, in random order, with
/// SpaceTimeAStar against all other paths as hard loads and under the caller's constraints; the new paths
/// are kept when the objective does not get worse (makespan first, sum of costs breaking ties, for
/// Objective::Makespan). Neighbourhoods are chosen adaptively (ALNS) among a delayed agent and those in
/// the way of a shorter path for it, the agents around a random junction, and random agents.
///
/// The result is never worse than the input and depends only on the problem, the options and the input
/// (and the table's entry order, see improve()), unless the time cap or the budget cuts the search short.
class NeighborhoodImprover
{
public:
    /// \brief \a distances must be for \a problem's graph; it is shared with the caller's low level.
    NeighborhoodImprover(const Problem& problem, DistanceCache& distances,
                         NeighborhoodImproverOptions options = {});

    /// \brief Improves \a paths (one per agent, a valid solution) in place, charging \a budget.
    /// Throws std::invalid_argument when the number of paths is not the number of agents.
    ImprovementReport improve(std::vector<Path>& paths, SearchBudget& budget);

    /// \brief The same on shared paths already loaded into \a table (exactly these, agent i's under id i),
    /// which holds the returned paths afterwards. A solver that has such a table saves rebuilding it; the
    /// neighbourhood choices read its entry order, which depends on the order paths were added.
    ImprovementReport improve(std::vector<std::shared_ptr<const Path>>& paths, OccupancyTable& table,
                              SearchBudget& budget);

private:
    void checkCount(std::size_t numPaths) const;

    const Problem& problem_;
    DistanceCache& distances_;
    NeighborhoodImproverOptions options_;
};
}  // namespace ompl_cdr::mapf
