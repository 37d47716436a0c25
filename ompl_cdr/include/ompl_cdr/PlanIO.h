#pragma once

#include <iosfwd>
#include <stdexcept>
#include <string>

#include "ompl_cdr/Plan.h"

namespace ompl_cdr
{
/// \brief Thrown for an unreadable or malformed plan file; what() names the file, the key and the line.
class PlanError : public std::runtime_error
{
public:
    using std::runtime_error::runtime_error;
};

/// \brief Writes \a plan as YAML (format in docs/foundation.md):
/// \code
/// format: ompl_cdr_plan
/// version: 1
/// scenario: inlet
/// dimension: 2
/// makespan: 19.5
/// robots:
///   - name: A
///     waypoints:        # 2D: [t, x, y, yaw]   3D: [t, x, y, z, qw, qx, qy, qz]
///       - [0, -6, 1.25, 0]
/// \endcode
/// Numbers are written with 17 significant digits, so reading gives back the same doubles.
void writePlan(const Plan& plan, std::ostream& out);
/// \brief Writes \a plan to the file \a path; throws PlanError if it cannot be written.
void writePlan(const Plan& plan, const std::string& path);

/// \brief Reads a plan file. Throws PlanError on any malformed content (unknown or missing keys, wrong
/// waypoint sizes, non-finite numbers, decreasing times).
Plan readPlan(const std::string& path);
/// \brief Parses plan YAML from \a text; \a source names it in error messages.
Plan parsePlan(const std::string& text, const std::string& source = "<string>");
}  // namespace ompl_cdr
