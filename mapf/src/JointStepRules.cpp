#include "JointStepRules.h"

#include <algorithm>

namespace ompl_cdr::mapf::detail
{
JointStepRules::JointStepRules(const Problem& problem)
    : problem_(problem),
      graph_(*problem.graph),
      vertexBans_(problem.numAgents()),
      edgeBans_(problem.numAgents()),
      goalBannedUntil_(problem.numAgents(), -1),
      vertexLoad_(graph_.numVertices(), 0.0),
      edgeLoad_(graph_.numEdges(), 0.0)
{
    horizon_ = std::max<Time>(problem.constraints.lastTime() + 1, 0);
    for (const VertexConstraint& c : problem.constraints.vertices)
    {
        vertexBans_[c.agent].emplace_back(c.vertex, c.time);
        if (c.vertex == problem.agents[c.agent].goal)
        {
            Time& until = goalBannedUntil_[c.agent];
            until = c.time == kAnyTime ? kForever : std::max(until, c.time);
        }
    }
    for (const EdgeConstraint& c : problem.constraints.edges)
        edgeBans_[c.agent].emplace_back(c.edge, c.time);
}

Configuration JointStepRules::start() const
{
    Configuration c;
    for (const Agent& a : problem_.agents)
        c.at.push_back(a.start);
    if (exempt())
        c.flags.assign(problem_.numAgents(), kUnmoved);
    return c;
}

bool JointStepRules::canParkFrom(std::size_t i, Time t) const
{
    const Time until = goalBannedUntil_[i];
    return until == kForever ? false : until < t;
}

std::uint8_t JointStepRules::flagsAfter(std::size_t i, const Configuration& c, const AgentStep& s) const
{
    if (!exempt())
        return 0;
    std::uint8_t flags = c.flags[i];
    if (s.edge != kNoEdge)
        flags &= static_cast<std::uint8_t>(~kUnmoved);
    if (s.park)
        flags |= kParked;
    return flags;
}

bool JointStepRules::loadsFit(const Configuration& c, const std::vector<AgentStep>* steps)
{
    bool fits = true;
    for (std::size_t i = 0; i < c.at.size(); ++i)
    {
        const double used = consumption(i, flagsOf(c, i));
        if (used > 0.0)
        {
            const VertexId v = c.at[i];
            if (vertexLoad_[v] == 0.0)
                touchedVertices_.push_back(v);
            vertexLoad_[v] += used;
            fits = fits && !exceedsCapacity(vertexLoad_[v], graph_.vertexCapacity(v));
        }
        if (steps && (*steps)[i].edge != kNoEdge)
        {
            const EdgeId e = (*steps)[i].edge;
            if (edgeLoad_[e] == 0.0)
                touchedEdges_.push_back(e);
            edgeLoad_[e] += problem_.agents[i].size;
            fits = fits && !exceedsCapacity(edgeLoad_[e], graph_.edgeCapacity(e));
        }
    }
    for (VertexId v : touchedVertices_)
        vertexLoad_[v] = 0.0;
    for (EdgeId e : touchedEdges_)
        edgeLoad_[e] = 0.0;
    touchedVertices_.clear();
    touchedEdges_.clear();
    return fits;
}

bool JointStepRules::jointPositionForbidden(const Configuration& c, Time t) const
{
    for (const ForbiddenJointPosition& q : problem_.constraints.jointPositions)
    {
        if (q.time != kAnyTime && q.time != t)
            continue;
        bool all = true;
        for (const AgentPosition& p : q.positions)
            if (c.at[p.agent] != p.vertex)
            {
                all = false;
                break;
            }
        if (all)
            return true;
    }
    return false;
}

bool JointStepRules::startValid(const Configuration& c)
{
    for (std::size_t i = 0; i < c.at.size(); ++i)
        for (const auto& [vertex, time] : vertexBans_[i])
            if (vertex == c.at[i] && (time == kAnyTime || time == 0))
                return false;
    return loadsFit(c, nullptr) && !jointPositionForbidden(c, 0);
}

bool JointStepRules::stepValid(const Configuration& from, const std::vector<AgentStep>& steps,
                               const Configuration& to, Time t)
{
    if (!loadsFit(to, &steps) || jointPositionForbidden(to, t + 1))
        return false;
    for (const ForbiddenJointMove& m : problem_.constraints.jointMoves)
    {
        if (m.time != kAnyTime && m.time != t)
            continue;
        bool all = true;
        for (const AgentMove& move : m.moves)
        {
            const AgentStep& s = steps[move.agent];
            if (from.at[move.agent] != move.from || to.at[move.agent] != move.to ||
                (move.from != move.to && move.edge != kAnyEdge && s.edge != move.edge))
            {
                all = false;
                break;
            }
        }
        if (all)
            return false;
    }
    return true;
}

bool JointStepRules::finished(const Configuration& c, Time t) const
{
    for (std::size_t i = 0; i < c.at.size(); ++i)
        if (c.at[i] != problem_.agents[i].goal || !canParkFrom(i, t + 1))
            return false;
    for (const ForbiddenJointPosition& q : problem_.constraints.jointPositions)
    {
        if (q.time == kAnyTime || q.time <= t)
            continue;  // checked when the configuration was reached
        bool all = true;
        for (const AgentPosition& p : q.positions)
            all = all && c.at[p.agent] == p.vertex;
        if (all)
            return false;
    }
    return true;
}
}  // namespace ompl_cdr::mapf::detail
