#pragma once

#include <vector>

namespace ompl_cdr
{
/// \brief A robot's timed path on its roadmap: at vertices[k] at times[k] (times[0] = 0, increasing),
/// moving along OMPL's interpolation in between, and resting at the last vertex afterwards.
struct TimedPath
{
    unsigned int robot{0};
    std::vector<std::size_t> vertices;
    std::vector<double> times;
    double endTime() const { return times.empty() ? 0.0 : times.back(); }
};
}  // namespace ompl_cdr
