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

void CallerIndex::fillGiven(std::size_t agent, const AgentSet& fixed, const std::vector<PathPtr>& paths,
                            ConstraintTable& table) const
{
    table.clear();
    addTo(agent, table);
    const auto& cc = problem_.constraints;
    for (std::size_t k : jointMoves_[agent])
    {
        const ForbiddenJointMove& c = cc.jointMoves[k];
        const AgentMove* mine = nullptr;
        Time last = 0;
        bool ready = true;
        for (const AgentMove& m : c.moves)
        {
            if (m.agent == agent)
                mine = &m;
            else if (!fixed.contains(m.agent))
                ready = false;
            else
                last = std::max(last, paths[m.agent]->cost());
        }
        if (!ready || !mine)
            continue;
        const auto othersTake = [&](Time t)
        {
            for (const AgentMove& m : c.moves)
            {
                if (m.agent == agent)
                    continue;
                const Path& p = *paths[m.agent];
                if (p.at(t) != m.from || p.at(t + 1) != m.to ||
                    (m.from != m.to && m.edge != kAnyEdge && p.edgeAt(t) != m.edge))
                    return false;
            }
            return true;
        };
        const EdgeId edge = mine->from == mine->to ? kAnyEdge : mine->edge;
        if (c.time != kAnyTime)
        {
            if (othersTake(c.time))
                table.forbidStep(mine->from, mine->to, edge, c.time);
            continue;
        }
        for (Time t = 0; t < last; ++t)
            if (othersTake(t))
                table.forbidStep(mine->from, mine->to, edge, t);
        // From `last` on the others wait at their goals for ever (conservative for an all-wait tuple).
        if (othersTake(last))
            table.forbidStepFrom(mine->from, mine->to, edge, last);
    }
    for (std::size_t k : jointPositions_[agent])
    {
        const ForbiddenJointPosition& c = cc.jointPositions[k];
        const AgentPosition* mine = nullptr;
        Time last = 0;
        bool ready = true;
        for (const AgentPosition& q : c.positions)
        {
            if (q.agent == agent)
                mine = &q;
            else if (!fixed.contains(q.agent))
                ready = false;
            else
                last = std::max(last, paths[q.agent]->cost());
        }
        if (!ready || !mine)
            continue;
        const auto othersThere = [&](Time t)
        {
            for (const AgentPosition& q : c.positions)
                if (q.agent != agent && paths[q.agent]->at(t) != q.vertex)
                    return false;
            return true;
        };
        if (c.time != kAnyTime)
        {
            if (othersThere(c.time))
                table.forbidPresence(mine->vertex, c.time);
            continue;
        }
        for (Time t = 0; t < last; ++t)
            if (othersThere(t))
                table.forbidPresence(mine->vertex, t);
        if (othersThere(last))
            table.forbidPresenceFrom(mine->vertex, last);
    }
}

void LoadedPaths::clear()
{
    table_.clear();
    held_.assign(problem_.agents.size(), nullptr);
}

void LoadedPaths::replace(std::uint32_t agent, const PathPtr& path)
{
    if (held_[agent] == path)
        return;
    if (held_[agent])
        table_.removePath(agent, *held_[agent]);
    table_.addPath(agent, *path, problem_.agents[agent].size, problem_.exemptStartAndGoalOccupancy);
    held_[agent] = path;
}

void LoadedPaths::remove(std::uint32_t agent)
{
    if (held_[agent])
        table_.removePath(agent, *held_[agent]);
    held_[agent] = nullptr;
}

void LoadedPaths::sync(const std::vector<PathPtr>& paths)
{
    for (std::uint32_t i = 0; i < paths.size(); ++i)
        replace(i, paths[i]);
}

std::vector<Conflict> LoadedPaths::detect(const ConflictDetector& detector, const std::vector<PathPtr>& paths)
{
    sync(paths);
    std::vector<const Path*> raw(paths.size());
    for (std::size_t i = 0; i < paths.size(); ++i)
        raw[i] = paths[i].get();
    return detector.detectFilled(raw, table_);
}

PathCosts costsOf(const std::vector<PathPtr>& paths)
{
    PathCosts costs;
    for (const auto& p : paths)
    {
        const auto c = static_cast<std::uint64_t>(p->cost());
        costs.sumOfCosts += c;
        costs.makespan = std::max(costs.makespan, c);
    }
    return costs;
}

LowLevelQuery queryFor(const Problem& problem, std::uint32_t agent, const ConstraintTable& constraints,
                       const OccupancyTable& occupancy, const AgentSet* hard)
{
    LowLevelQuery q;
    q.agent = agent;
    q.start = problem.agents[agent].start;
    q.goal = problem.agents[agent].goal;
    q.size = problem.agents[agent].size;
    q.exempt = problem.exemptStartAndGoalOccupancy;
    q.constraints = &constraints;
    q.occupancy = &occupancy;
    q.hardAgents = hard;
    return q;
}

double independentLowerBound(const Problem& problem, DistanceCache& cache)
{
    double sum = 0.0, longest = 0.0;
    for (const Agent& agent : problem.agents)
    {
        const std::vector<std::uint32_t>& distance = cache.distancesTo(agent.goal, agent.size);
        std::uint32_t d = distance[agent.start];
        if (d == DistanceCache::kUnreachable)  // an exempt start the agent does not fit: one move out
            for (const Adjacent& a : problem.graph->neighbors(agent.start))
                if (distance[a.vertex] != DistanceCache::kUnreachable)
                    d = std::min(d, distance[a.vertex] + 1);
        if (d == DistanceCache::kUnreachable)
            continue;
        sum += d;
        longest = std::max(longest, static_cast<double>(d));
    }
    return problem.objective == Objective::Makespan ? longest : sum;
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
