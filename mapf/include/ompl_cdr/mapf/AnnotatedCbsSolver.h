#pragma once

#include <string>

#include "ompl_cdr/mapf/AnnotatedProblem.h"
#include "ompl_cdr/mapf/Limits.h"
#include "ompl_cdr/mapf/Result.h"

namespace ompl_cdr::mapf
{
/// \brief Options of AnnotatedCbsSolver.
struct AnnotatedCbsOptions
{
    /// \brief w >= 1: solutions cost at most w times the optimum (ECBS, Barer et al. 2014); 1 is CBS.
    double suboptimality{1.0};
};

/// \brief Conflict-Based Search (Sharon et al. 2015) over annotated conflicts (AnnotatedProblem), for the
/// sum of costs; with suboptimality w > 1 it is Enhanced CBS (Barer, Sharon, Stern & Felner 2014), the
/// search Hönig et al. 2018 run on conflict-annotated roadmaps.
///
/// A conflict between agents a and b (vertex-vertex at t, vertex-edge or edge-edge from t to t + 1) gets
/// two children: one forbids a its element at t (being at the vertex, waiting at the vertex, traversing
/// the edge), the other forbids b its own. Every valid solution keeps one of the two, so the search is
/// complete, and with w = 1 optimal: the high level expands nodes in order of cost (ties: fewer
/// conflicts), the low level is A* that breaks ties by conflicts with the other agents' paths. With
/// w > 1 both levels use focal lists (fewest conflicts among nodes within w times the best lower bound).
/// Returns Solved (optimal == true for w = 1), NoSolution when the constraint tree is exhausted (e.g.
/// conflicting starts or an unreachable goal), otherwise GaveUp at a limit. Deterministic.
class AnnotatedCbsSolver
{
public:
    explicit AnnotatedCbsSolver(AnnotatedCbsOptions options = {});
    /// \brief Solves \a problem within \a limits. Throws std::invalid_argument when the problem is
    /// malformed (AnnotatedProblem::validationError()).
    Result solve(const AnnotatedProblem& problem, const Limits& limits = {}) const;
    /// \brief "cbs" (w = 1) or "ecbs".
    std::string name() const;
    const AnnotatedCbsOptions& options() const { return options_; }

private:
    AnnotatedCbsOptions options_;
};
}  // namespace ompl_cdr::mapf
