#pragma once

#include <memory>
#include <string>
#include <vector>

#include "ompl_cdr/mapf/Agent.h"
#include "ompl_cdr/mapf/Constraints.h"
#include "ompl_cdr/mapf/Graph.h"
#include "ompl_cdr/mapf/Objective.h"

namespace ompl_cdr::mapf
{
/// \brief A MAPF instance on a capacity graph.
///
/// Time is discrete from 0; each move along an edge or wait at a vertex takes one step. Agents stay at
/// their goals after their final arrival. Occupancy: at time t an agent at vertex v consumes its size of
/// v's capacity; between t and t + 1 an agent moving along edge e (either direction) consumes its size of
/// e's capacity (and not of either endpoint); a waiting agent consumes only its vertex. A solution is
/// valid when no vertex or edge load ever exceeds its capacity (exceedsCapacity()) and no caller
/// constraint is broken. Unit sizes and capacities give standard MAPF with vertex and swap conflicts
/// (following and rotations allowed).
///
/// exemptStartAndGoalOccupancy (default false): when true, an agent consumes no vertex capacity
///  - at its start vertex at times 0..tau, where tau is the last time before its first move (all times
///    if it never moves), and
///  - at its goal vertex at times >= its cost (its final arrival), i.e. once it has arrived for good.
/// A later return to its start, or a visit to its goal before the final arrival, consumes as usual;
/// edges are never exempt, and VertexConstraint still forbids presence. This lets several agents begin
/// in, or finish in, the same bay even beyond its capacity.
struct Problem
{
    std::shared_ptr<const Graph> graph;
    std::vector<Agent> agents;
    Objective objective{Objective::SumOfCosts};
    bool exemptStartAndGoalOccupancy{false};
    CallerConstraints constraints;

    std::size_t numAgents() const { return agents.size(); }
    /// \brief An empty string when the instance is well formed, otherwise what is wrong (bad vertex or
    /// edge index, negative size, unknown agent in a constraint, ...).
    std::string validationError() const;
};
}  // namespace ompl_cdr::mapf
