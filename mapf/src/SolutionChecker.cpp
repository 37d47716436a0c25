#include "ompl_cdr/mapf/SolutionChecker.h"

#include <algorithm>
#include <map>
#include <sstream>

namespace ompl_cdr::mapf
{
namespace
{
constexpr std::size_t kMaxErrors = 100;

struct Recorder
{
    CheckReport& report;
    void operator()(const std::string& message)
    {
        if (report.errors.size() < kMaxErrors)
            report.errors.push_back(message);
    }
};

VertexId positionAt(const Path& p, Time t)
{
    return t < static_cast<Time>(p.vertices.size()) ? p.vertices[t] : p.vertices.back();
}

/// The edge used between t and t + 1, kNoEdge for a wait (also after the path ends).
EdgeId edgeAt(const Path& p, Time t)
{
    return t + 1 < static_cast<Time>(p.vertices.size()) ? p.edges[t] : kNoEdge;
}
}  // namespace

CheckReport SolutionChecker::check(const Problem& problem, const std::vector<Path>& paths)
{
    CheckReport report;
    Recorder fail{report};
    const std::string problemError = problem.validationError();
    if (!problemError.empty())
    {
        fail("invalid problem: " + problemError);
        return report;
    }
    const Graph& g = *problem.graph;
    const std::size_t n = problem.agents.size();
    if (paths.size() != n)
    {
        fail("expected " + std::to_string(n) + " paths, got " + std::to_string(paths.size()));
        return report;
    }

    // Structure: endpoints and steps.
    std::vector<Time> cost(n, 0);
    std::vector<Time> leftStart(n, 0);  // first time at which the agent is no longer "unmoved"
    bool structural = true;
    for (std::size_t i = 0; i < n; ++i)
    {
        const Path& p = paths[i];
        const std::string who = "agent " + std::to_string(i) + ": ";
        if (p.vertices.empty() || p.edges.size() + 1 != p.vertices.size())
        {
            fail(who + "malformed path (need k+1 vertices and k edges)");
            structural = false;
            continue;
        }
        if (p.vertices.front() != problem.agents[i].start)
            fail(who + "does not start at its start vertex");
        if (p.vertices.back() != problem.agents[i].goal)
            fail(who + "does not end at its goal vertex");
        for (std::size_t t = 0; t + 1 < p.vertices.size(); ++t)
        {
            const VertexId a = p.vertices[t];
            const VertexId b = p.vertices[t + 1];
            if (a >= g.numVertices() || b >= g.numVertices())
            {
                fail(who + "unknown vertex at t=" + std::to_string(t));
                structural = false;
                break;
            }
            const EdgeId e = p.edges[t];
            if (e == kNoEdge)
            {
                if (a != b)
                    fail(who + "jumps from " + std::to_string(a) + " to " + std::to_string(b) +
                         " at t=" + std::to_string(t) + " without an edge");
            }
            else if (e >= g.numEdges() || !((g.edgeSource(e) == a && g.edgeTarget(e) == b) ||
                                            (g.edgeSource(e) == b && g.edgeTarget(e) == a)))
                fail(who + "edge " + std::to_string(e) + " does not join " + std::to_string(a) + " and " +
                     std::to_string(b) + " at t=" + std::to_string(t));
        }
        Time c = static_cast<Time>(p.vertices.size()) - 1;
        while (c > 0 && p.vertices[c - 1] == p.vertices.back() && p.edges[c - 1] == kNoEdge)
            --c;
        cost[i] = c;
        Time s = 0;
        while (s + 1 < static_cast<Time>(p.vertices.size()) && p.vertices[s + 1] == p.vertices[0])
            ++s;
        leftStart[i] = s + 1 == static_cast<Time>(p.vertices.size()) ? kForever : s + 1;
    }
    if (!structural)
        return report;
    Time makespan = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        report.sumOfCosts += static_cast<std::uint64_t>(cost[i]);
        makespan = std::max(makespan, cost[i]);
    }
    report.makespan = static_cast<std::uint64_t>(makespan);

    // Capacities. After the makespan and the last explicit constraint time nothing changes.
    const Time horizon = std::max(makespan, problem.constraints.lastTime()) + 1;
    const bool exempt = problem.exemptStartAndGoalOccupancy;
    for (Time t = 0; t <= horizon; ++t)
    {
        std::map<VertexId, double> vertexLoad;
        std::map<EdgeId, double> edgeLoad;
        for (std::size_t i = 0; i < n; ++i)
        {
            const Path& p = paths[i];
            const VertexId v = positionAt(p, t);
            const bool unmoved = t < leftStart[i];
            const bool arrived = t >= cost[i];
            if (!(exempt && (unmoved || arrived)))
                vertexLoad[v] += problem.agents[i].size;
            const EdgeId e = edgeAt(p, t);
            if (e != kNoEdge)
                edgeLoad[e] += problem.agents[i].size;
        }
        for (const auto& [v, load] : vertexLoad)
            if (exceedsCapacity(load, g.vertexCapacity(v)))
            {
                std::ostringstream s;
                s << "vertex " << v << " over capacity at t=" << t << " (load " << load << " > "
                  << g.vertexCapacity(v) << ")";
                fail(s.str());
            }
        for (const auto& [e, load] : edgeLoad)
            if (exceedsCapacity(load, g.edgeCapacity(e)))
            {
                std::ostringstream s;
                s << "edge " << e << " over capacity between t=" << t << " and " << t + 1 << " (load " << load
                  << " > " << g.edgeCapacity(e) << ")";
                fail(s.str());
            }
    }

    // Caller constraints.
    const auto& cc = problem.constraints;
    for (const auto& c : cc.vertices)
        for (Time t = 0; t <= horizon; ++t)
            if ((c.time == kAnyTime || c.time == t) && positionAt(paths[c.agent], t) == c.vertex)
            {
                fail("agent " + std::to_string(c.agent) + " at forbidden vertex " + std::to_string(c.vertex) +
                     " at t=" + std::to_string(t));
                break;
            }
    for (const auto& c : cc.edges)
        for (Time t = 0; t <= horizon; ++t)
            if ((c.time == kAnyTime || c.time == t) && edgeAt(paths[c.agent], t) == c.edge)
            {
                fail("agent " + std::to_string(c.agent) + " traverses forbidden edge " +
                     std::to_string(c.edge) + " at t=" + std::to_string(t));
                break;
            }
    for (std::size_t k = 0; k < cc.jointMoves.size(); ++k)
    {
        const auto& c = cc.jointMoves[k];
        for (Time t = 0; t < makespan; ++t)
        {
            if (c.time != kAnyTime && c.time != t)
                continue;
            bool all = true;
            for (const AgentMove& m : c.moves)
            {
                const Path& p = paths[m.agent];
                const bool sameStep = positionAt(p, t) == m.from && positionAt(p, t + 1) == m.to;
                const bool sameEdge = m.from == m.to || m.edge == kAnyEdge || edgeAt(p, t) == m.edge;
                all = all && sameStep && sameEdge;
            }
            if (all)
            {
                fail("forbidden joint move " + std::to_string(k) + " taken at t=" + std::to_string(t));
                break;
            }
        }
    }
    for (std::size_t k = 0; k < cc.jointPositions.size(); ++k)
    {
        const auto& c = cc.jointPositions[k];
        for (Time t = 0; t <= horizon; ++t)
        {
            if (c.time != kAnyTime && c.time != t)
                continue;
            bool all = true;
            for (const AgentPosition& q : c.positions)
                all = all && positionAt(paths[q.agent], t) == q.vertex;
            if (all)
            {
                fail("forbidden joint position " + std::to_string(k) + " occupied at t=" + std::to_string(t));
                break;
            }
        }
    }
    report.valid = report.errors.empty();
    return report;
}
}  // namespace ompl_cdr::mapf
