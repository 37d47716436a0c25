#include "RobotColour.h"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace ompl_cdr::detail
{
std::string robotColour(std::size_t i)
{
    // Golden-angle hue steps, alternating lightness.
    const double h = std::fmod(i * 137.508, 360.0);
    const double s = 0.75, l = i % 2 == 0 ? 0.42 : 0.55;
    const double c = (1.0 - std::abs(2.0 * l - 1.0)) * s;
    const double x = c * (1.0 - std::abs(std::fmod(h / 60.0, 2.0) - 1.0));
    const double m = l - c / 2.0;
    double r = 0, g = 0, b = 0;
    if (h < 60)
        r = c, g = x;
    else if (h < 120)
        r = x, g = c;
    else if (h < 180)
        g = c, b = x;
    else if (h < 240)
        g = x, b = c;
    else if (h < 300)
        r = x, b = c;
    else
        r = c, b = x;
    std::ostringstream out;
    out << "#" << std::hex << std::setfill('0');
    for (double v : {r, g, b})
        out << std::setw(2) << static_cast<int>(std::lround((v + m) * 255.0));
    return out.str();
}
}  // namespace ompl_cdr::detail
