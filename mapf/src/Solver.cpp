#include "ompl_cdr/mapf/Solver.h"

#include "ompl_cdr/mapf/CbsSolver.h"
#include "ompl_cdr/mapf/FallbackSolver.h"
#include "ompl_cdr/mapf/LacamSolver.h"
#include "ompl_cdr/mapf/PbsSolver.h"
#include "ompl_cdr/mapf/PrioritizedSolver.h"
#include "ompl_cdr/mapf/SolverChain.h"

namespace ompl_cdr::mapf
{
DistanceCache& Solver::distanceCache(const Problem& problem)
{
    if (!cache_ || cache_->graph() != problem.graph)
        cache_ = std::make_unique<DistanceCache>(problem.graph);
    return *cache_;
}

std::unique_ptr<Solver> makeSolver(const std::string& name)
{
    if (name == "cbs")
        return std::make_unique<CbsSolver>();
    if (name == "pbs")
        return std::make_unique<PbsSolver>();
    if (name == "pbs+cbs")
        return std::make_unique<FallbackSolver>(std::make_unique<PbsSolver>(), std::make_unique<CbsSolver>());
    if (name == "chain")
        return SolverChain::standard();
    if (name == "pp")
        return std::make_unique<PrioritizedSolver>();
    if (name == "lacam")
        return std::make_unique<LacamSolver>();
    return nullptr;
}
}  // namespace ompl_cdr::mapf
