#pragma once

#include <cstddef>
#include <string>

namespace ompl_cdr::detail
{
/// A distinct colour per robot index ("#rrggbb"), the same in the SVG picture and the HTML viewer.
std::string robotColour(std::size_t i);
}  // namespace ompl_cdr::detail
