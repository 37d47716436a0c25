#pragma once

// The scheduling bound of a single-file corridor (docs/foundation.md, "Lower bounds"): every robot that must
// cross it is a job with a release time (it cannot reach the entry face sooner), a crossing time and a tail
// (it cannot reach its goal sooner after leaving the exit face). Crossings in opposite directions never
// overlap in time; crossings in one direction keep their order and a least spacing. The least makespan of
// that relaxed schedule is a lower bound on the makespan of every collision-free plan.

#include <chrono>
#include <vector>

namespace ompl_cdr::detail
{
struct CrossingJob
{
    int direction{1};      ///< +1 or -1 along the corridor
    double release{0.0};   ///< s: the last entry is not sooner
    double crossing{0.0};  ///< s: from the last entry to the exit
    double tail{0.0};      ///< s: from the exit to the goal
    double speed{1.0};     ///< m/s
};

struct CrossingBound
{
    double makespan{0.0};
    bool exact{false};  ///< the relaxed schedule was solved to optimality (else the pairwise bound)
};

/// \brief The bound for \a jobs; \a spacing[i][j]: the least distance along the corridor between the
/// centres of jobs i and j while both are in it. Searches at most \a nodeBudget schedule prefixes and stops
/// at \a deadline; then it returns the pairwise bound (max over opposite pairs of the better order).
CrossingBound crossingBound(const std::vector<CrossingJob>& jobs,
                            const std::vector<std::vector<double>>& spacing, std::size_t nodeBudget,
                            std::chrono::steady_clock::time_point deadline);
}  // namespace ompl_cdr::detail
