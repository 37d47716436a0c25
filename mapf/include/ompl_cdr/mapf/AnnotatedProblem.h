#pragma once

#include <memory>
#include <string>
#include <vector>

#include "ompl_cdr/mapf/Agent.h"
#include "ompl_cdr/mapf/ConflictAnnotations.h"
#include "ompl_cdr/mapf/Graph.h"

namespace ompl_cdr::mapf
{
/// \brief A MAPF instance whose conflicts are given as data (ConflictAnnotations) instead of capacities.
///
/// Time is discrete from 0; each move along an edge or wait at a vertex takes one step; agents stay at
/// their goals after their final arrival (their cost). Two agents i and j conflict when, at some time t,
/// their vertices are annotated vertex-vertex, or between t and t + 1 their edges are annotated
/// edge-edge, or one waits at a vertex annotated vertex-edge with the other's edge. The annotations of
/// agent i's class against agent j's class apply. Capacities and Agent::size are ignored. The objective
/// is the sum of costs.
struct AnnotatedProblem
{
    std::shared_ptr<const Graph> graph;
    std::vector<Agent> agents;
    /// \brief Agent i's class (empty: every agent is of class 0).
    std::vector<ClassId> classes;
    std::shared_ptr<const ConflictAnnotations> annotations;

    std::size_t numAgents() const { return agents.size(); }
    ClassId agentClass(std::size_t agent) const { return classes.empty() ? 0 : classes[agent]; }
    /// \brief An empty string when the instance is well formed, otherwise what is wrong (unknown vertex,
    /// annotations for another graph, a class without annotations, ...).
    std::string validationError() const;
};
}  // namespace ompl_cdr::mapf
