#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace ompl_cdr::mapf
{
/// \brief Index of a graph vertex.
using VertexId = std::uint32_t;
/// \brief Index of an undirected graph edge.
using EdgeId = std::uint32_t;
/// \brief A discrete time step; every move and every wait takes one step.
using Time = std::int32_t;

/// \brief No vertex.
inline constexpr VertexId kNoVertex = std::numeric_limits<VertexId>::max();
/// \brief The "edge" of a wait in a Path (waiting uses no edge).
inline constexpr EdgeId kNoEdge = std::numeric_limits<EdgeId>::max();
/// \brief In a constraint: any edge joining the two vertices.
inline constexpr EdgeId kAnyEdge = std::numeric_limits<EdgeId>::max() - 1;
/// \brief In a constraint: at every time step.
inline constexpr Time kAnyTime = -1;
/// \brief A time later than any other; "forever".
inline constexpr Time kForever = std::numeric_limits<Time>::max();

/// \brief The capacity rule used by every solver and by the checker: a load (sum of agent sizes) fits a
/// capacity when load <= capacity; "exactly equal fits". A relative tolerance of 1e-9 absorbs rounding,
/// so that 0.15 + 0.15 fits 0.3.
inline bool exceedsCapacity(double load, double capacity)
{
    return load > capacity + 1e-9 * std::max(1.0, std::abs(capacity));
}
}  // namespace ompl_cdr::mapf
