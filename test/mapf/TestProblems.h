#pragma once
// Small graphs and problems shared by the MAPF tests.

#include <algorithm>
#include <memory>
#include <random>
#include <vector>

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
}  // namespace ompl_cdr::mapf::test
