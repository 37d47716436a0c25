#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "ompl_cdr/mapf/Types.h"

namespace ompl_cdr::mapf
{
/// \brief A violation found in a set of paths: too much agent size on one vertex or edge at one time, or
/// a caller's forbidden joint move/position taken. Resolving it needs at least one of \a agents to act
/// differently at \a time, which is what CBS branches on.
struct Conflict
{
    enum class Type : std::uint8_t
    {
        Vertex,        ///< load on vertex \a resource at \a time exceeds its capacity
        Edge,          ///< load on edge \a resource between \a time and \a time + 1 exceeds its capacity
        JointMove,     ///< CallerConstraints::jointMoves[\a resource] taken between \a time and \a time + 1
        JointPosition  ///< CallerConstraints::jointPositions[\a resource] occupied at \a time
    };
    Type type{Type::Vertex};
    Time time{0};
    std::uint32_t resource{0};
    /// \brief The agents involved (sorted): those consuming the resource, or those listed by the caller
    /// constraint.
    std::vector<std::uint32_t> agents;
};
}  // namespace ompl_cdr::mapf
