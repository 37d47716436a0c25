#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "ompl_cdr/OccupancyGrid.h"
#include "ompl_cdr/Scenario.h"

namespace ompl_cdr
{
/// \brief The map file formats importMap() reads.
enum class MapFormat
{
    Auto,      ///< from the file name: .yaml / .yml is a ROS map, anything else a MovingAI map
    MovingAi,  ///< a MovingAI benchmark .map (type octile, height, width, map, rows of . G S / @ O T W)
    Ros        ///< a ROS map_server map.yaml with its PGM or PNG image
};

/// \brief "auto", "movingai" or "ros" (throws std::invalid_argument for anything else).
MapFormat mapFormatFromString(const std::string& name);

/// \brief Which map to import and how.
struct MapImportOptions
{
    std::string file;
    MapFormat format{MapFormat::Auto};
    /// Metres per cell of a MovingAI map (a ROS map carries its own resolution). The map's lower-left
    /// corner is the origin; row 0 of the file is the top row, so the world looks like the file.
    double cellSize{1.0};
};

/// \brief The format \a options.format stands for (resolves Auto from the file name).
MapFormat resolvedMapFormat(const MapImportOptions& options);

/// \brief Reads the map as a grid: MovingAI (blocked: @ O T W) or ROS (unknown counts as occupied).
/// Throws ScenarioError naming the file and the line or field.
OccupancyGrid loadOccupancyGrid(const MapImportOptions& options);

/// \brief The workspace of \a grid read from \a map: its bounds, the blocked cells merged into boxes.
/// Throws ScenarioError naming the file when there are more than limits::maxMapBoxes boxes.
skeleton::Workspace mapWorkspace(const OccupancyGrid& grid, const MapImportOptions& map);

/// \brief Robots from the first \a agents entries of a MovingAI .scen file: starts and goals at cell centres.
struct ScenAgentsOptions
{
    std::string file;
    std::size_t agents{0};
    RobotGeometry geometry{RobotGeometry::Shape::Disc, 0.3, 0.0, Eigen::Vector3d::Zero(),
                           ""};  ///< 0.3 m disc
    double maxSpeed{1.0};
};

/// \brief The number of agents a .scen file lists (throws ScenarioError if it cannot be read).
std::size_t scenAgentCount(const std::string& scenFile);

/// \brief The robots `agent_0` … of \a options on \a grid, checked against \a workspace (the grid's, plus
/// any extra obstacles): a start or goal cell outside the grid or blocked, fewer entries than asked for, a
/// .scen made for another map size, or robots whose discs at those cells hit an obstacle, the boundary
/// or each other throw ScenarioError "scen:line: field: reason".
std::vector<Robot> robotsFromScen(const ScenAgentsOptions& options, const OccupancyGrid& grid,
                                  const skeleton::Workspace& workspace);

/// \brief A scenario of an imported map: the grid's workspace (bounds = the map rectangle, blocked cells
/// merged into boxes) and the robots of \a agents (none if absent). Named after the map file.
Scenario importMapScenario(const MapImportOptions& map, const std::optional<ScenAgentsOptions>& agents);
}  // namespace ompl_cdr
