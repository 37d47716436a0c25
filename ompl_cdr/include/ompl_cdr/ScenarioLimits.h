#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "ompl_cdr/Scenario.h"

namespace ompl_cdr
{
/// \brief A closed range a scenario number must lie in, with what it stands for (for the error message).
struct Limit
{
    double min;
    double max;
    const char* unit;  ///< "m", "m/s", "rad" or "" for counts
    const char* what;  ///< e.g. "the smallest robot size"; names the bound in messages
};

/// \brief The physical sanity limits of scenario files (docs/scenarios.md, "Limits"). They are far beyond
/// any real floor plan or robot, and small enough that the geometry stays well inside double precision
/// (1 mm features in a 10 km world keep 1e-7 relative resolution) and every derived size (grids,
/// roadmaps, obstacle lists) stays bounded.
namespace limits
{
/// Every coordinate (bounds, obstacle corners, polygon vertices, start and goal positions), metres.
inline constexpr Limit coordinate{-1e4, 1e4, "m", "coordinates lie within +-10 km"};
/// Each side of the workspace bounds, metres.
inline constexpr Limit worldSide{1e-3, 1e4, "m", "a workspace side is 1 mm .. 10 km"};
/// Each side of an obstacle box, each polygon edge, metres.
inline constexpr Limit obstacleSide{1e-3, 2e4, "m", "obstacle features are at least 1 mm"};
/// Robot radius, length and box sides, metres.
inline constexpr Limit robotSize{1e-3, 1e3, "m", "robot sizes are 1 mm .. 1 km"};
/// The cell side of an imported MovingAI map, metres.
inline constexpr Limit cellSize{1e-3, 1e3, "m", "map cells are 1 mm .. 1 km"};
/// Robot top speed, m/s.
inline constexpr Limit speed{1e-3, 1e3, "m/s", "speeds are 1 mm/s .. 1 km/s"};
/// Yaw, roll and pitch as written (they are normalised), radians.
inline constexpr Limit angle{-1e3, 1e3, "rad", "angles are within +-1000 rad"};
/// Goal tolerance, metres.
inline constexpr Limit goalTolerance{1e-6, 1e3, "m", "the goal tolerance is 1 um .. 1 km"};
/// A family's length parameter, metres.
inline constexpr Limit familyLength{1e-3, 1e4, "m", "family lengths are 1 mm .. 10 km"};
/// A family's count parameter (bay_rows).
inline constexpr Limit familyCount{1, 1024, "", "family counts are 1 .. 1024"};

/// The largest workspace side over the smallest robot bounding radius: bounds the skeleton's roadmap
/// (vertices about one robot diameter apart) and every grid over the workspace.
inline constexpr double maxExtentPerRobotRadius = 1e5;
/// Robots in a fixed file (families have their own, smaller, maxima).
inline constexpr std::size_t maxRobots = 1024;
/// Obstacle entries in a fixed file.
inline constexpr std::size_t maxObstacles = 50000;
/// Vertices of one polygon (the simplicity check and the ear-clipping triangulation are quadratic).
inline constexpr std::size_t maxPolygonVertices = 1000;

/// Cells per side of an imported map (MovingAI width and height, ROS image width and height).
inline constexpr int maxMapSide = 8192;
/// Cells of an imported map (2048 x 2048): checked on the header, before the cells are read.
inline constexpr std::size_t maxMapCells = std::size_t{1} << 22;
/// Obstacle boxes an imported map's blocked cells merge into (as many as a fixed file may list).
inline constexpr std::size_t maxMapBoxes = maxObstacles;

/// Bytes of a scenario or plan file, checked before parsing; of a map file or map image, before reading.
inline constexpr std::uintmax_t maxFileBytes = std::uintmax_t{64} << 20;
/// Nesting depth of YAML collections (a scenario needs 6; yaml-cpp's parser recurses per level).
inline constexpr int maxYamlDepth = 32;
/// YAML nodes (scalars and collections) of a scenario file: bounds the parsed tree's memory.
inline constexpr std::size_t maxScenarioNodes = 1000000;
/// YAML nodes of a plan file (1024 robots x 1000 waypoints of 5 numbers fit).
inline constexpr std::size_t maxPlanNodes = 8000000;
}  // namespace limits

/// \brief "" if \a value lies in \a limit, else what is wrong, e.g. "must be at least 0.001 m (robot sizes
/// are 1 mm .. 1 km), got 1e-09"; denormal numbers are always rejected.
std::string limitProblem(double value, const Limit& limit);

/// \brief "" if a whole scenario, however it was made (a file, an imported map, code), is within the limits
/// that do not depend on how it is written: the world (sides, coordinates of the bounds), the robot count,
/// each robot's size and speed, and the largest side over the smallest robot bounding radius
/// (limits::maxExtentPerRobotRadius). Else what is wrong.
std::string scenarioLimitProblem(const Scenario& scenario);
}  // namespace ompl_cdr
