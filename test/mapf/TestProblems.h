#pragma once
// Small graphs and problems shared by the MAPF tests.

#include <algorithm>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "ompl_cdr/mapf/GraphFile.h"
#include "ompl_cdr/mapf/Problem.h"
#include "ompl_cdr/mapf/SolutionChecker.h"

namespace ompl_cdr::mapf::test
{
/// A path 0 - 1 - ... - (n-1) with the given capacities.
inline std::shared_ptr<Graph> pathGraph(std::size_t n, double vertexCapacity = 1.0, double edgeCapacity = 1.0)
{
    auto g = std::make_shared<Graph>();
    for (std::size_t i = 0; i < n; ++i)
        g->addVertex(vertexCapacity);
    for (std::size_t i = 0; i + 1 < n; ++i)
        g->addEdge(static_cast<VertexId>(i), static_cast<VertexId>(i + 1), edgeCapacity);
    return g;
}

/// The instance in GraphFile's text form, for failure messages.
inline std::string describe(const Problem& p)
{
    std::ostringstream s;
    GraphFile::write(p, s);
    return s.str();
}

inline Problem makeProblem(std::shared_ptr<const Graph> graph, std::vector<Agent> agents,
                           Objective objective = Objective::SumOfCosts)
{
    Problem p;
    p.graph = std::move(graph);
    p.agents = std::move(agents);
    p.objective = objective;
    return p;
}

/// A random connected graph (a random spanning tree plus extra edges, some parallel) with agents;
/// capacities and sizes come from small sets so that loads often equal capacities exactly.
inline Problem randomProblem(std::mt19937& rng, std::size_t vertices, std::size_t agents, bool unit,
                             Objective objective)
{
    auto g = std::make_shared<Graph>();
    const double capacities[] = {0.5, 1.0, 1.0, 1.5, 2.0};
    const double vertexCapacities[] = {1.0, 1.0, 1.5, 2.0, 1.0};
    const double sizes[] = {0.5, 0.5, 1.0};
    std::uniform_int_distribution<int> pickCap(0, 4), pickSize(0, 2);
    for (std::size_t i = 0; i < vertices; ++i)
        g->addVertex(unit ? 1.0 : vertexCapacities[pickCap(rng)]);
    for (std::size_t i = 1; i < vertices; ++i)
    {
        std::uniform_int_distribution<std::size_t> parent(0, i - 1);
        g->addEdge(static_cast<VertexId>(parent(rng)), static_cast<VertexId>(i),
                   unit ? 1.0 : capacities[pickCap(rng)]);
    }
    std::uniform_int_distribution<std::size_t> pickVertex(0, vertices - 1);
    const std::size_t extra = std::uniform_int_distribution<std::size_t>(0, vertices / 2 + 1)(rng);
    for (std::size_t k = 0; k < extra; ++k)
    {
        const auto u = static_cast<VertexId>(pickVertex(rng));
        const auto v = static_cast<VertexId>(pickVertex(rng));
        if (u != v)
            g->addEdge(u, v, unit ? 1.0 : capacities[pickCap(rng)]);
    }
    Problem p;
    p.graph = g;
    p.objective = objective;
    std::vector<VertexId> starts, goals;
    for (std::size_t i = 0; i < agents; ++i)
    {
        Agent a;
        a.size = unit ? 1.0 : sizes[pickSize(rng)];
        // Distinct starts and goals for unit instances (standard MAPF); anything goes otherwise.
        do
            a.start = static_cast<VertexId>(pickVertex(rng));
        while (unit && std::find(starts.begin(), starts.end(), a.start) != starts.end());
        do
            a.goal = static_cast<VertexId>(pickVertex(rng));
        while (unit && std::find(goals.begin(), goals.end(), a.goal) != goals.end());
        starts.push_back(a.start);
        goals.push_back(a.goal);
        p.agents.push_back(a);
    }
    return p;
}
/// Random caller constraints of every kind on \a p: a vertex ban, an edge ban, a forbidden joint step from
/// the start configuration (often the one a solver wants), a forbidden joint position.
inline void addRandomConstraints(std::mt19937& rng, Problem& p)
{
    const auto n = p.agents.size();
    const auto V = static_cast<int>(p.graph->numVertices());
    std::uniform_int_distribution<int> pick(0, 99);
    std::uniform_int_distribution<int> vertex(0, V - 1), time(0, 4), agent(0, static_cast<int>(n) - 1);
    if (pick(rng) < 50)
        p.constraints.vertices.push_back({static_cast<std::size_t>(agent(rng)),
                                          static_cast<VertexId>(vertex(rng)), static_cast<Time>(time(rng))});
    if (pick(rng) < 30 && p.graph->numEdges() > 0)
        p.constraints.edges.push_back({static_cast<std::size_t>(agent(rng)),
                                       static_cast<EdgeId>(std::uniform_int_distribution<int>(
                                           0, static_cast<int>(p.graph->numEdges()) - 1)(rng)),
                                       pick(rng) < 50 ? kAnyTime : static_cast<Time>(time(rng))});
    if (pick(rng) < 40 && n >= 2)
    {
        // Forbid a joint step taken from the start configuration (often the one the solver wants).
        ForbiddenJointMove m;
        m.time = pick(rng) < 50 ? kAnyTime : static_cast<Time>(time(rng));
        for (std::size_t i = 0; i < n; ++i)
        {
            const Agent& a = p.agents[i];
            const auto& adj = p.graph->neighbors(a.start);
            VertexId to = a.start;
            if (!adj.empty() && pick(rng) < 70)
                to = adj[std::uniform_int_distribution<std::size_t>(0, adj.size() - 1)(rng)].vertex;
            m.moves.push_back({i, a.start, to, kAnyEdge});
        }
        p.constraints.jointMoves.push_back(m);
    }
    if (pick(rng) < 30 && n >= 2)
    {
        ForbiddenJointPosition q;
        q.time = pick(rng) < 50 ? kAnyTime : static_cast<Time>(time(rng));
        for (std::size_t i = 0; i < n; ++i)
            q.positions.push_back({i, static_cast<VertexId>(vertex(rng))});
        p.constraints.jointPositions.push_back(q);
    }
}
}  // namespace ompl_cdr::mapf::test
