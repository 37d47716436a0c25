#include "ompl_cdr/mapf/AnnotatedProblem.h"

namespace ompl_cdr::mapf
{
std::string AnnotatedProblem::validationError() const
{
    if (!graph)
        return "no graph";
    if (!annotations)
        return "no conflict annotations";
    if (annotations->numVertices() != graph->numVertices() || annotations->numEdges() != graph->numEdges())
        return "conflict annotations are for a graph of " + std::to_string(annotations->numVertices()) +
               " vertices and " + std::to_string(annotations->numEdges()) + " edges, the graph has " +
               std::to_string(graph->numVertices()) + " and " + std::to_string(graph->numEdges());
    if (!classes.empty() && classes.size() != agents.size())
        return std::to_string(classes.size()) + " agent classes for " + std::to_string(agents.size()) +
               " agents";
    for (std::size_t i = 0; i < agents.size(); ++i)
    {
        const std::string agent = "agent " + std::to_string(i);
        if (agents[i].start >= graph->numVertices())
            return agent + ": start vertex " + std::to_string(agents[i].start) + " does not exist";
        if (agents[i].goal >= graph->numVertices())
            return agent + ": goal vertex " + std::to_string(agents[i].goal) + " does not exist";
        if (agentClass(i) >= annotations->numClasses())
            return agent + ": class " + std::to_string(agentClass(i)) + " has no annotations (" +
                   std::to_string(annotations->numClasses()) + " classes)";
    }
    return {};
}
}  // namespace ompl_cdr::mapf
