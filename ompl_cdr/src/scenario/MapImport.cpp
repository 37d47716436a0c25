#include "ompl_cdr/MapImport.h"

#include <filesystem>
#include <stdexcept>

#include "ompl_cdr/RosMap.h"
#include "ompl_cdr/ScenarioLimits.h"
#include "ompl_cdr/ScenarioValidation.h"
#include "ompl_cdr/mapf/GridMap.h"
#include "ompl_cdr/mapf/MovingAiScenario.h"
#include "ompl_cdr/mapf/ParseError.h"

namespace ompl_cdr
{
namespace
{
namespace fs = std::filesystem;

[[noreturn]] void fail(const std::string& file, std::size_t line, const std::string& field,
                       const std::string& reason)
{
    throw ScenarioError(file + (line > 0 ? ":" + std::to_string(line) : "") + ": " + field + ": " + reason);
}

/// A map or .scen file larger than limits::maxFileBytes is refused before it is read.
void checkFileSize(const std::string& file)
{
    std::error_code error;
    const std::uintmax_t size = fs::file_size(file, error);
    if (!error && size > limits::maxFileBytes)
        fail(file, 0, "file",
             "the file has " + std::to_string(size) + " bytes; the limit is " +
                 std::to_string(limits::maxFileBytes) + " (" + std::to_string(limits::maxFileBytes >> 20) +
                 " MiB)");
}

OccupancyGrid loadMovingAi(const std::string& file, double cellSize)
{
    checkFileSize(file);
    mapf::GridMap map;
    try
    {
        map = mapf::GridMap::readMovingAi(file, mapf::GridLimits{limits::maxMapSide, limits::maxMapCells});
    }
    catch (const mapf::ParseError& e)  // already "file:line: field: reason"
    {
        throw ScenarioError(e.what());
    }
    OccupancyGrid grid(map.width(), map.height(), cellSize);
    for (int y = 0; y < map.height(); ++y)
        for (int x = 0; x < map.width(); ++x)
            grid.setBlocked(x, y, !map.passable(x, y));
    return grid;
}

mapf::MovingAiScenario readScen(const std::string& file)
{
    checkFileSize(file);
    try
    {
        return mapf::MovingAiScenario::read(file);
    }
    catch (const mapf::ParseError& e)
    {
        throw ScenarioError(e.what());
    }
}

std::string cellText(int x, int y)
{
    return "(" + std::to_string(x) + ", " + std::to_string(y) + ")";
}

Pose cellPose(const OccupancyGrid& grid, int x, int y)
{
    Pose p;
    p.position.head<2>() = grid.cellCentre(x, y);
    return p;
}
}  // namespace

MapFormat mapFormatFromString(const std::string& name)
{
    if (name == "auto")
        return MapFormat::Auto;
    if (name == "movingai")
        return MapFormat::MovingAi;
    if (name == "ros")
        return MapFormat::Ros;
    throw std::invalid_argument("unknown map format '" + name + "' (known: auto, movingai, ros)");
}

MapFormat resolvedMapFormat(const MapImportOptions& options)
{
    if (options.format != MapFormat::Auto)
        return options.format;
    const std::string ext = fs::path(options.file).extension().string();
    return ext == ".yaml" || ext == ".yml" ? MapFormat::Ros : MapFormat::MovingAi;
}

OccupancyGrid loadOccupancyGrid(const MapImportOptions& options)
{
    if (!(options.cellSize > 0.0) || !std::isfinite(options.cellSize))
        fail(options.file, 0, "cell size", "must be a positive number of metres");
    if (resolvedMapFormat(options) == MapFormat::Ros)
        return loadRosMap(options.file);
    return loadMovingAi(options.file, options.cellSize);
}

std::size_t scenAgentCount(const std::string& scenFile)
{
    return readScen(scenFile).entries().size();
}

std::vector<Robot> robotsFromScen(const ScenAgentsOptions& options, const OccupancyGrid& grid,
                                  const skeleton::Workspace& workspace)
{
    const mapf::MovingAiScenario scen = readScen(options.file);
    const auto& entries = scen.entries();
    if (options.agents > entries.size())
        fail(options.file, 0, "agents",
             "asked for " + std::to_string(options.agents) + " agents, but the file lists " +
                 std::to_string(entries.size()));
    Scenario team;
    team.dimension = 2;
    team.workspace = workspace;
    for (std::size_t i = 0; i < options.agents; ++i)
    {
        const auto& e = entries[i];
        if (e.width != grid.width() || e.height != grid.height())
            fail(options.file, e.line, "width/height",
                 "the entry is for a " + std::to_string(e.width) + " x " + std::to_string(e.height) +
                     " map, the map is " + std::to_string(grid.width()) + " x " +
                     std::to_string(grid.height()));
        for (const bool goal : {false, true})
        {
            const int x = goal ? e.goalX : e.startX, y = goal ? e.goalY : e.startY;
            if (x >= grid.width() || y >= grid.height() || grid.blocked(x, y))
                fail(options.file, e.line, goal ? "goal" : "start",
                     "agent " + std::to_string(i) + ": cell " + cellText(x, y) + " is " +
                         (x >= grid.width() || y >= grid.height() ? "outside the map" : "blocked"));
        }
        Robot robot;
        robot.name = "agent_" + std::to_string(i);
        robot.geometry = options.geometry;
        robot.maxSpeed = options.maxSpeed;
        robot.start = cellPose(grid, e.startX, e.startY);
        robot.goal = cellPose(grid, e.goalX, e.goalY);
        team.robots.push_back(robot);
    }
    if (auto issue = findStartGoalIssue(team))
    {
        const auto& e = entries[issue->robot];
        const int x = issue->goal ? e.goalX : e.startX, y = issue->goal ? e.goalY : e.startY;
        fail(options.file, e.line, issue->goal ? "goal" : "start",
             "agent " + std::to_string(issue->robot) + " at cell " + cellText(x, y) + ": " + issue->message);
    }
    return team.robots;
}

skeleton::Workspace mapWorkspace(const OccupancyGrid& grid, const MapImportOptions& map)
{
    skeleton::Workspace workspace = grid.workspace();
    if (workspace.boxes.size() > limits::maxMapBoxes)
        fail(map.file, 0, resolvedMapFormat(map) == MapFormat::Ros ? "image" : "map",
             "the blocked cells merge into " + std::to_string(workspace.boxes.size()) +
                 " obstacle boxes, more than the " + std::to_string(limits::maxMapBoxes) +
                 " an imported map may have");
    return workspace;
}

Scenario importMapScenario(const MapImportOptions& map, const std::optional<ScenAgentsOptions>& agents)
{
    const OccupancyGrid grid = loadOccupancyGrid(map);
    Scenario s;
    s.name = fs::path(map.file).stem().string();
    s.file = map.file;
    s.dimension = 2;
    s.workspace = mapWorkspace(grid, map);
    s.description = "imported map " + map.file;
    if (agents)
    {
        s.robots = robotsFromScen(*agents, grid, s.workspace);
        s.description += ", first " + std::to_string(agents->agents) + " agents of " + agents->file;
    }
    return s;
}
}  // namespace ompl_cdr
