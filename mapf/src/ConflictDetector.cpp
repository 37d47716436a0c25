#include "ompl_cdr/mapf/ConflictDetector.h"

#include <algorithm>
#include <tuple>

namespace ompl_cdr::mapf
{
namespace
{
bool conflictLess(const Conflict& a, const Conflict& b)
{
    return std::tie(a.time, a.type, a.resource, a.agents) < std::tie(b.time, b.type, b.resource, b.agents);
}

/// Whether the caller's joint move is taken at t.
bool moveTaken(const ForbiddenJointMove& c, const std::vector<const Path*>& paths, Time t)
{
    for (const AgentMove& m : c.moves)
    {
        const Path& p = *paths[m.agent];
        if (p.at(t) != m.from || p.at(t + 1) != m.to)
            return false;
        if (m.from != m.to && m.edge != kAnyEdge && p.edgeAt(t) != m.edge)
            return false;
    }
    return true;
}

bool positionTaken(const ForbiddenJointPosition& c, const std::vector<const Path*>& paths, Time t)
{
    for (const AgentPosition& q : c.positions)
        if (paths[q.agent]->at(t) != q.vertex)
            return false;
    return true;
}
}  // namespace

ConflictDetector::ConflictDetector(const Problem& problem) : problem_(problem) {}

std::vector<Conflict> ConflictDetector::detect(const std::vector<const Path*>& paths,
                                               OccupancyTable& table) const
{
    table.clear();
    for (std::size_t i = 0; i < paths.size(); ++i)
        table.addPath(i, *paths[i], problem_.agents[i].size, problem_.exemptStartAndGoalOccupancy);
    return detectFilled(paths, table);
}

std::vector<Conflict> ConflictDetector::detectFilled(const std::vector<const Path*>& paths,
                                                     const OccupancyTable& table) const
{
    const Graph& g = *problem_.graph;
    std::vector<Conflict> conflicts;
    std::vector<Time> times;
    for (VertexId v : table.touchedVertices())
    {
        const auto& transient = table.vertexEntries(v);
        const auto& parked = table.parkedEntries(v);
        if (transient.size() + parked.size() < 2)
        {
            // One agent conflicts only with a vertex it does not fit.
            const auto& only = transient.empty() ? parked : transient;
            if (only.empty() || !exceedsCapacity(only.front().size, g.vertexCapacity(v)))
                continue;
        }
        times.clear();
        if (parked.empty())
        {
            // Only the times at which two or more agents meet (or one does not fit) can overload.
            const double capacity = g.vertexCapacity(v);
            for (std::size_t i = 0; i < transient.size();)
            {
                std::size_t j = i + 1;
                while (j < transient.size() && transient[j].time == transient[i].time)
                    ++j;
                if (j - i > 1 || exceedsCapacity(transient[i].size, capacity))
                    times.push_back(transient[i].time);
                i = j;
            }
        }
        else
        {
            for (const auto& e : transient)
                times.push_back(e.time);
            for (const auto& e : parked)
                times.push_back(e.time);
            std::sort(times.begin(), times.end());
            times.erase(std::unique(times.begin(), times.end()), times.end());
        }
        const double capacity = g.vertexCapacity(v);
        auto first = transient.begin();
        for (Time t : times)
        {
            // Sum first; build the agent list only for an overload (rare).
            while (first != transient.end() && first->time < t)
                ++first;
            double load = 0.0;
            auto last = first;
            for (; last != transient.end() && last->time == t; ++last)
                load += last->size;
            for (const auto& e : parked)
                if (e.time <= t)
                    load += e.size;
            if (!exceedsCapacity(load, capacity))
                continue;
            Conflict c;
            c.type = Conflict::Type::Vertex;
            c.time = t;
            c.resource = v;
            for (auto it = first; it != last; ++it)
                c.agents.push_back(it->agent);
            for (const auto& e : parked)
                if (e.time <= t)
                    c.agents.push_back(e.agent);
            std::sort(c.agents.begin(), c.agents.end());
            conflicts.push_back(std::move(c));
        }
    }
    for (EdgeId e : table.touchedEdges())
    {
        const auto& list = table.edgeEntries(e);
        const double capacity = g.edgeCapacity(e);
        for (std::size_t i = 0; i < list.size();)
        {
            std::size_t j = i;
            double load = 0.0;
            while (j < list.size() && list[j].time == list[i].time)
                load += list[j++].size;
            if (exceedsCapacity(load, capacity))
            {
                Conflict c;
                c.type = Conflict::Type::Edge;
                c.time = list[i].time;
                c.resource = e;
                for (std::size_t k = i; k < j; ++k)
                    c.agents.push_back(list[k].agent);
                conflicts.push_back(std::move(c));
            }
            i = j;
        }
    }

    Time makespan = 0;
    for (const Path* p : paths)
        makespan = std::max(makespan, p->cost());
    const auto& callers = problem_.constraints;
    for (std::size_t k = 0; k < callers.jointMoves.size(); ++k)
    {
        const auto& c = callers.jointMoves[k];
        const Time from = c.time == kAnyTime ? 0 : c.time;
        const Time to = c.time == kAnyTime ? makespan - 1 : std::min(c.time, makespan - 1);
        // Scan only the times at which the first listed agent is where the move starts.
        const Path& lead = *paths[c.moves.front().agent];
        for (Time t = from; t <= to; ++t)
        {
            if (lead.at(t) != c.moves.front().from || !moveTaken(c, paths, t))
                continue;
            Conflict conflict;
            conflict.type = Conflict::Type::JointMove;
            conflict.time = t;
            conflict.resource = static_cast<std::uint32_t>(k);
            for (const AgentMove& m : c.moves)
                conflict.agents.push_back(static_cast<std::uint32_t>(m.agent));
            std::sort(conflict.agents.begin(), conflict.agents.end());
            conflicts.push_back(std::move(conflict));
            break;
        }
    }
    for (std::size_t k = 0; k < callers.jointPositions.size(); ++k)
    {
        const auto& c = callers.jointPositions[k];
        const Time from = c.time == kAnyTime ? 0 : c.time;
        const Time to = c.time == kAnyTime ? makespan : c.time;
        const Path& lead = *paths[c.positions.front().agent];
        for (Time t = from; t <= to; ++t)
        {
            if (lead.at(t) != c.positions.front().vertex || !positionTaken(c, paths, t))
                continue;
            Conflict conflict;
            conflict.type = Conflict::Type::JointPosition;
            conflict.time = t;
            conflict.resource = static_cast<std::uint32_t>(k);
            for (const AgentPosition& q : c.positions)
                conflict.agents.push_back(static_cast<std::uint32_t>(q.agent));
            std::sort(conflict.agents.begin(), conflict.agents.end());
            conflicts.push_back(std::move(conflict));
            break;
        }
    }
    std::sort(conflicts.begin(), conflicts.end(), conflictLess);
    return conflicts;
}
}  // namespace ompl_cdr::mapf
