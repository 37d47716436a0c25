#include "SolverSupport.h"

#include <algorithm>

namespace ompl_cdr::mapf::detail
{
CallerIndex::CallerIndex(const Problem& problem, bool keepGoalWaits) : problem_(problem)
{
    const std::size_t n = problem.agents.size();
    vertices_.resize(n);
    edges_.resize(n);
    soloMoves_.resize(n);
    soloMoveTimes_.resize(n);
    soloPositions_.resize(n);
    soloPositionTimes_.resize(n);
    jointMoves_.resize(n);
    conservative_.assign(n, 0);
    jointPositions_.resize(n);
    const auto& cc = problem.constraints;
    for (const auto& c : cc.vertices)
        vertices_[c.agent].push_back(&c);
    for (const auto& c : cc.edges)
        edges_[c.agent].push_back(&c);
    for (std::size_t k = 0; k < cc.jointMoves.size(); ++k)
    {
        const auto& c = cc.jointMoves[k];
        if (c.moves.size() == 1)
        {
            const AgentMove& m = c.moves.front();
            const bool goalWait = m.from == m.to && m.from == problem.agents[m.agent].goal;
            if (keepGoalWaits && goalWait)
                jointMoves_[m.agent].push_back(k);
            else
            {
                conservative_[m.agent] = conservative_[m.agent] || goalWait;
                soloMoves_[m.agent].push_back(&m);
                soloMoveTimes_[m.agent].push_back(c.time);
            }
            continue;
        }
        for (const AgentMove& m : c.moves)
            jointMoves_[m.agent].push_back(k);
    }
    for (std::size_t k = 0; k < cc.jointPositions.size(); ++k)
    {
        const auto& c = cc.jointPositions[k];
        if (c.positions.size() == 1)
        {
            soloPositions_[c.positions.front().agent].push_back(&c.positions.front());
            soloPositionTimes_[c.positions.front().agent].push_back(c.time);
            continue;
        }
        for (const AgentPosition& q : c.positions)
            jointPositions_[q.agent].push_back(k);
    }
}

void CallerIndex::addTo(std::size_t agent, ConstraintTable& table) const
{
    for (const VertexConstraint* c : vertices_[agent])
        table.forbidPresence(c->vertex, c->time);
    for (const EdgeConstraint* c : edges_[agent])
        table.forbidEdge(c->edge, c->time);
    for (std::size_t i = 0; i < soloMoves_[agent].size(); ++i)
    {
        const AgentMove* m = soloMoves_[agent][i];
        table.forbidStep(m->from, m->to, m->from == m->to ? kAnyEdge : m->edge, soloMoveTimes_[agent][i]);
    }
    for (std::size_t i = 0; i < soloPositions_[agent].size(); ++i)
        table.forbidPresence(soloPositions_[agent][i]->vertex, soloPositionTimes_[agent][i]);
}

void computeCosts(Result& result)
{
    result.sumOfCosts = 0;
    result.makespan = 0;
    for (const Path& p : result.paths)
    {
        const auto c = static_cast<std::uint64_t>(p.cost());
        result.sumOfCosts += c;
        result.makespan = std::max(result.makespan, c);
    }
}

void recordBudget(Result& result, const SearchBudget& budget)
{
    result.highLevelExpanded = budget.highLevelExpanded();
    result.lowLevelExpanded = budget.lowLevelExpanded();
    result.runtimeSeconds = budget.elapsedSeconds();
}

void gaveUp(Result& result, const SearchBudget& budget)
{
    result.status = Status::GaveUp;
    result.reason = budget.reason();
    result.paths.clear();
    result.message = "stopped: " + toString(budget.reason());
}
}  // namespace ompl_cdr::mapf::detail
