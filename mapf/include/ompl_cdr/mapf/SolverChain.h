#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "ompl_cdr/mapf/Solver.h"

namespace ompl_cdr::mapf
{
/// \brief What one stage of a SolverChain may use, on top of what is left of the chain's own Limits.
struct StageLimits
{
    /// \brief Share of the chain's remaining wall-clock time (when the chain has a finite time limit).
    double timeShare{1.0};
    /// \brief Wall-clock cap of the stage in seconds.
    double maxSeconds{std::numeric_limits<double>::infinity()};
    std::uint64_t maxHighLevelExpansions{std::numeric_limits<std::uint64_t>::max()};
    std::uint64_t maxLowLevelExpansions{std::numeric_limits<std::uint64_t>::max()};
};

/// \brief Runs solvers in turn until one answers: a solution, or a proof that none exists (NoSolution
/// from any stage is a proof). A stage that gives up for its own reasons (its StageLimits, an incomplete
/// search running out) hands over to the next; the chain stops when its own Limits are used up or
/// Limits::terminate fires. Ending the chain with a complete solver (LacamSolver) makes it complete
/// within the caller's limits. Result::solver names the stage that produced the result, counters are
/// summed over the stages run, and the message lists each stage's outcome.
class SolverChain : public Solver
{
public:
    SolverChain() = default;
    /// \brief Appends a stage; returns *this.
    SolverChain& add(std::unique_ptr<Solver> solver, StageLimits limits = {});
    std::size_t size() const { return stages_.size(); }

    Result solve(const Problem& problem, const Limits& limits = {}) override;
    /// \brief The stage names joined by '>' (e.g. "pp>pbs>lacam").
    std::string name() const override;

    /// \brief The default chain: prioritized planning with random restarts (a quarter of the time;
    /// fastest, usually answers), then PBS (a third of what is left), then LaCAM with the rest.
    /// \a seed seeds the randomised stages.
    static std::unique_ptr<SolverChain> standard(std::uint64_t seed = 0);

private:
    struct Stage
    {
        std::unique_ptr<Solver> solver;
        StageLimits limits;
    };
    Limits stageLimits(const Stage& stage, const Limits& limits, double elapsed, const Result& spent) const;
    std::vector<Stage> stages_;
};
}  // namespace ompl_cdr::mapf
