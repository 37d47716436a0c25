#include "ompl_cdr/mapf/MovingAiScenario.h"

#include <fstream>
#include <sstream>

#include "ompl_cdr/mapf/ParseError.h"

namespace ompl_cdr::mapf
{
namespace
{
/// Why cell (x, y) has no vertex: outside the map, or a blocked cell.
std::string cellProblem(const GridMap& map, int x, int y)
{
    const std::string cell = "cell (" + std::to_string(x) + ", " + std::to_string(y) + ")";
    if (x < 0 || y < 0 || x >= map.width() || y >= map.height())
        return cell + " is outside the " + std::to_string(map.width()) + "x" + std::to_string(map.height()) +
               " map";
    return cell + " is blocked (an obstacle cell of the map)";
}
}  // namespace

MovingAiScenario MovingAiScenario::read(const std::string& path)
{
    std::ifstream in(path);
    if (!in)
        throw ParseError(path, 0, "file", "cannot open scenario file");
    MovingAiScenario scenario;
    scenario.path_ = path;
    std::string line;
    std::size_t lineNo = 0;
    bool sawVersion = false;
    static const char* const kFields[] = {"bucket",  "map",    "width",  "height",        "start x",
                                          "start y", "goal x", "goal y", "optimal length"};
    while (std::getline(in, line))
    {
        ++lineNo;
        if (!line.empty() && line.back() == '\r')
            line.pop_back();
        if (line.find_first_not_of(" \t") == std::string::npos)
            continue;
        if (!sawVersion)
        {
            std::istringstream words(line);
            std::string key;
            double version = 0.0;
            words >> key >> version;
            if (key != "version" || !words)
                throw ParseError(path, lineNo, "version", "expected 'version 1' first, got '" + line + "'");
            sawVersion = true;
            continue;
        }
        std::istringstream words(line);
        std::vector<std::string> fields;
        std::string w;
        while (words >> w)
            fields.push_back(w);
        if (fields.size() != 9)
            throw ParseError(path, lineNo, "entry",
                             "expected 9 fields (bucket map width height sx sy gx gy length), got " +
                                 std::to_string(fields.size()));
        Entry e;
        e.line = lineNo;
        e.map = fields[1];
        int* ints[] = {&e.bucket, nullptr, &e.width, &e.height, &e.startX, &e.startY, &e.goalX, &e.goalY};
        for (int k = 0; k < 8; ++k)
        {
            if (!ints[k])
                continue;
            std::size_t used = 0;
            long value = 0;
            try
            {
                value = std::stol(fields[k], &used);
            }
            catch (const std::exception&)
            {
                used = 0;
            }
            if (used != fields[k].size() || value < 0 || value > 1000000)
                throw ParseError(path, lineNo, kFields[k],
                                 "expected a non-negative integer, got '" + fields[k] + "'");
            *ints[k] = static_cast<int>(value);
        }
        try
        {
            e.optimalLength = std::stod(fields[8]);
        }
        catch (const std::exception&)
        {
            throw ParseError(path, lineNo, kFields[8], "expected a number, got '" + fields[8] + "'");
        }
        scenario.entries_.push_back(e);
    }
    if (!sawVersion)
        throw ParseError(path, 0, "version", "empty scenario file");
    return scenario;
}

Problem MovingAiScenario::toProblem(const GridMap& map, std::shared_ptr<const Graph> graph,
                                    std::size_t numAgents) const
{
    if (numAgents > entries_.size())
        throw ParseError(path_, 0, "agents",
                         "asked for " + std::to_string(numAgents) + " agents but the file lists " +
                             std::to_string(entries_.size()));
    Problem problem;
    problem.graph = std::move(graph);
    for (std::size_t i = 0; i < numAgents; ++i)
    {
        const Entry& e = entries_[i];
        if (e.width != map.width() || e.height != map.height())
            throw ParseError(path_, e.line, "width/height",
                             "entry is for a " + std::to_string(e.width) + "x" + std::to_string(e.height) +
                                 " map, the map is " + std::to_string(map.width()) + "x" +
                                 std::to_string(map.height()));
        const VertexId s = map.vertexAt(e.startX, e.startY);
        const VertexId g = map.vertexAt(e.goalX, e.goalY);
        if (s == kNoVertex)
            throw ParseError(path_, e.line, "start", cellProblem(map, e.startX, e.startY));
        if (g == kNoVertex)
            throw ParseError(path_, e.line, "goal", cellProblem(map, e.goalX, e.goalY));
        problem.agents.push_back({s, g, 1.0});
    }
    return problem;
}
}  // namespace ompl_cdr::mapf
