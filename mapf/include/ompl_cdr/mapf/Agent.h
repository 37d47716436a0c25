#pragma once

#include "ompl_cdr/mapf/Types.h"

namespace ompl_cdr::mapf
{
/// \brief An agent: where it starts at time 0, where it must end (and stay), and its size (diameter).
/// An agent consumes \a size of the capacity of every vertex it occupies and every edge it traverses.
struct Agent
{
    VertexId start{0};
    VertexId goal{0};
    double size{1.0};
};
}  // namespace ompl_cdr::mapf
