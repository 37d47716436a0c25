#include "ompl_cdr/mapf/Constraints.h"

#include <algorithm>

namespace ompl_cdr::mapf
{
ForbiddenJointMove ForbiddenJointMove::allAgents(const std::vector<VertexId>& from,
                                                 const std::vector<VertexId>& to, Time time)
{
    ForbiddenJointMove move;
    move.time = time;
    const std::size_t n = std::min(from.size(), to.size());
    for (std::size_t i = 0; i < n; ++i)
        move.moves.push_back({i, from[i], to[i], kAnyEdge});
    return move;
}

ForbiddenJointPosition ForbiddenJointPosition::allAgents(const std::vector<VertexId>& vertices, Time time)
{
    ForbiddenJointPosition position;
    position.time = time;
    for (std::size_t i = 0; i < vertices.size(); ++i)
        position.positions.push_back({i, vertices[i]});
    return position;
}

Time CallerConstraints::lastTime() const
{
    Time last = -1;
    for (const auto& c : vertices)
        last = std::max(last, c.time);
    for (const auto& c : edges)
        last = std::max(last, c.time);
    for (const auto& c : jointMoves)
        last = std::max(last, c.time);
    for (const auto& c : jointPositions)
        last = std::max(last, c.time);
    return last;
}
}  // namespace ompl_cdr::mapf
