#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "ompl_cdr/mapf/GridMap.h"
#include "ompl_cdr/mapf/Problem.h"

namespace ompl_cdr::mapf
{
/// \brief A MovingAI .scen file: "version 1", then one tab-separated line per agent: bucket, map file,
/// width, height, start x, start y, goal x, goal y, optimal length (8-connected; not a 4-connected oracle).
class MovingAiScenario
{
public:
    struct Entry
    {
        int bucket{0};
        std::string map;
        int width{0};
        int height{0};
        int startX{0};
        int startY{0};
        int goalX{0};
        int goalY{0};
        double optimalLength{0.0};
        std::size_t line{0};  ///< where it was read
    };

    /// \brief Throws ParseError naming the file, line and field.
    static MovingAiScenario read(const std::string& path);

    const std::string& path() const { return path_; }
    const std::vector<Entry>& entries() const { return entries_; }

    /// \brief The standard MAPF instance of the first \a numAgents entries on \a map, whose graph is
    /// \a graph (from map.toGraph()). Throws ParseError if there are fewer entries, if an entry's size
    /// does not match the map, or if a start/goal cell is blocked.
    Problem toProblem(const GridMap& map, std::shared_ptr<const Graph> graph, std::size_t numAgents) const;

private:
    std::string path_;
    std::vector<Entry> entries_;
};
}  // namespace ompl_cdr::mapf
