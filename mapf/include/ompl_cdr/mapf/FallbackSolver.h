#pragma once

#include <memory>
#include <string>

#include "ompl_cdr/mapf/Solver.h"

namespace ompl_cdr::mapf
{
/// \brief Runs a fast incomplete solver and, only when it runs out of options by itself
/// (StopReason::SearchExhausted, e.g. PBS on a narrow inlet where both priority orders fail), a
/// complete one with what is left of the limits. makeSolver("pbs+cbs") builds PBS then CBS.
/// Counters of both runs are added; the message says which solver answered.
class FallbackSolver : public Solver
{
public:
    FallbackSolver(std::unique_ptr<Solver> first, std::unique_ptr<Solver> second);
    Result solve(const Problem& problem, const Limits& limits = {}) override;
    std::string name() const override { return first_->name() + "+" + second_->name(); }

private:
    std::unique_ptr<Solver> first_;
    std::unique_ptr<Solver> second_;
};
}  // namespace ompl_cdr::mapf
