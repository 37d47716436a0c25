#include "ompl_cdr/mapf/SolverChain.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "ompl_cdr/mapf/LacamSolver.h"
#include "ompl_cdr/mapf/PbsSolver.h"
#include "ompl_cdr/mapf/PrioritizedSolver.h"

namespace ompl_cdr::mapf
{
SolverChain& SolverChain::add(std::unique_ptr<Solver> solver, StageLimits limits)
{
    if (!solver)
        throw std::invalid_argument("mapf::SolverChain: a stage needs a solver");
    stages_.push_back({std::move(solver), limits});
    return *this;
}

std::string SolverChain::name() const
{
    std::string n;
    for (const Stage& s : stages_)
        n += (n.empty() ? "" : ">") + s.solver->name();
    return n.empty() ? "chain" : n;
}

Limits SolverChain::stageLimits(const Stage& stage, const Limits& limits, double elapsed,
                                const Result& spent) const
{
    const auto rest = [](std::uint64_t total, std::uint64_t used)
    { return total == std::numeric_limits<std::uint64_t>::max() ? total : total - std::min(total, used); };
    Limits l;
    l.terminate = limits.terminate;
    const double remaining = std::max(0.0, limits.timeSeconds - elapsed);
    l.timeSeconds = std::min(stage.limits.maxSeconds,
                             std::isfinite(remaining) ? remaining * stage.limits.timeShare : remaining);
    l.maxHighLevelExpansions = std::min(stage.limits.maxHighLevelExpansions,
                                        rest(limits.maxHighLevelExpansions, spent.highLevelExpanded));
    l.maxLowLevelExpansions = std::min(stage.limits.maxLowLevelExpansions,
                                       rest(limits.maxLowLevelExpansions, spent.lowLevelExpanded));
    return l;
}

Result SolverChain::solve(const Problem& problem, const Limits& limits)
{
    if (stages_.empty())
        throw std::invalid_argument("mapf::SolverChain: no stages");
    const auto start = std::chrono::steady_clock::now();
    const auto elapsed = [&]
    { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
    Result spent;  // the counters of the stages run so far
    std::string log;
    Result r;
    for (std::size_t k = 0; k < stages_.size(); ++k)
    {
        const Stage& stage = stages_[k];
        r = stage.solver->solve(problem, stageLimits(stage, limits, elapsed(), spent));
        spent.highLevelExpanded += r.highLevelExpanded;
        spent.highLevelGenerated += r.highLevelGenerated;
        spent.lowLevelExpanded += r.lowLevelExpanded;
        spent.lowLevelCalls += r.lowLevelCalls;
        r.solver = stage.solver->name();
        log += (log.empty() ? "" : "; ") + r.solver + ": " + toString(r.status) +
               (r.reason == StopReason::None ? "" : " (" + toString(r.reason) + ")") +
               (r.message.empty() ? "" : ", " + r.message);
        if (r.status != Status::GaveUp)
            break;
        // The caller's own limits end the chain; a stage's own cap or an incomplete search hands over.
        const bool callerStop = r.reason == StopReason::Terminated ||
                                (limits.terminate && limits.terminate()) || elapsed() >= limits.timeSeconds ||
                                spent.highLevelExpanded >= limits.maxHighLevelExpansions ||
                                spent.lowLevelExpanded >= limits.maxLowLevelExpansions;
        if (callerStop)
        {
            if (r.reason != StopReason::Terminated)
                r.reason = elapsed() >= limits.timeSeconds            ? StopReason::TimeLimit
                           : (limits.terminate && limits.terminate()) ? StopReason::Terminated
                           : spent.highLevelExpanded >= limits.maxHighLevelExpansions
                               ? StopReason::HighLevelLimit
                               : StopReason::LowLevelLimit;
            break;
        }
    }
    r.highLevelExpanded = spent.highLevelExpanded;
    r.highLevelGenerated = spent.highLevelGenerated;
    r.lowLevelExpanded = spent.lowLevelExpanded;
    r.lowLevelCalls = spent.lowLevelCalls;
    r.runtimeSeconds = elapsed();
    r.message = log;
    return r;
}

std::unique_ptr<SolverChain> SolverChain::standard(std::uint64_t seed)
{
    auto chain = std::make_unique<SolverChain>();
    StageLimits pp;
    pp.timeShare = 0.25;
    StageLimits pbs;
    pbs.timeShare = 1.0 / 3.0;
    PrioritizedOptions restarts;
    restarts.seed = seed;
    LacamOptions lacam;
    lacam.seed = seed;
    chain->add(std::make_unique<PrioritizedSolver>(restarts), pp)
        .add(std::make_unique<PbsSolver>(), pbs)
        .add(std::make_unique<LacamSolver>(lacam));
    return chain;
}
}  // namespace ompl_cdr::mapf
