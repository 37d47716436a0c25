#include "ompl_cdr/mapf/GridMap.h"

#include <fstream>
#include <sstream>

#include "ompl_cdr/mapf/ParseError.h"

namespace ompl_cdr::mapf
{
namespace
{
bool passableChar(char c)
{
    return c == '.' || c == 'G' || c == 'S';
}

void stripCarriageReturn(std::string& line)
{
    if (!line.empty() && line.back() == '\r')
        line.pop_back();
}

int parseDimension(const std::string& path, std::size_t lineNo, const std::string& line,
                   const std::string& key, int maxSide)
{
    std::istringstream in(line);
    std::string word;
    long value = 0;
    in >> word >> value;
    if (word != key || !in || value <= 0)
        throw ParseError(path, lineNo, key, "expected '" + key + " <positive integer>', got '" + line + "'");
    if (value > maxSide)
        throw ParseError(path, lineNo, key,
                         std::to_string(value) + " cells, more than the " + std::to_string(maxSide) +
                             " a map side may have");
    return static_cast<int>(value);
}
}  // namespace

GridMap GridMap::readMovingAi(const std::string& path, const GridLimits& limits)
{
    std::ifstream in(path);
    if (!in)
        throw ParseError(path, 0, "file", "cannot open map file");
    std::string line;
    std::size_t lineNo = 0;
    int width = -1, height = -1;
    bool sawType = false;
    while (std::getline(in, line))
    {
        ++lineNo;
        stripCarriageReturn(line);
        if (line.empty())
            continue;
        std::istringstream words(line);
        std::string key;
        words >> key;
        if (key == "type")
            sawType = true;
        else if (key == "height")
            height = parseDimension(path, lineNo, line, "height", limits.maxSide);
        else if (key == "width")
            width = parseDimension(path, lineNo, line, "width", limits.maxSide);
        else if (key == "map")
            break;
        else
            throw ParseError(path, lineNo, "header", "unexpected line '" + line + "' before 'map'");
    }
    if (!sawType)
        throw ParseError(path, 0, "type", "missing 'type' line");
    if (height < 0)
        throw ParseError(path, 0, "height", "missing 'height' line");
    if (width < 0)
        throw ParseError(path, 0, "width", "missing 'width' line");
    const std::size_t cells = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    if (cells > limits.maxCells)
        throw ParseError(path, lineNo, "width x height",
                         std::to_string(width) + " x " + std::to_string(height) + " = " +
                             std::to_string(cells) + " cells, more than the " +
                             std::to_string(limits.maxCells) + " a map may have");
    std::vector<std::string> rows;
    while (static_cast<int>(rows.size()) < height && std::getline(in, line))
    {
        ++lineNo;
        stripCarriageReturn(line);
        if (static_cast<int>(line.size()) != width)
            throw ParseError(
                path, lineNo, "map row " + std::to_string(rows.size()),
                "expected " + std::to_string(width) + " characters, got " + std::to_string(line.size()));
        rows.push_back(line);
    }
    if (static_cast<int>(rows.size()) != height)
        throw ParseError(path, lineNo, "map",
                         "expected " + std::to_string(height) + " rows, got " + std::to_string(rows.size()));
    return fromRows(rows);
}

GridMap GridMap::fromRows(const std::vector<std::string>& rows)
{
    GridMap map;
    map.height_ = static_cast<int>(rows.size());
    map.width_ = rows.empty() ? 0 : static_cast<int>(rows.front().size());
    map.vertexOfCell_.assign(static_cast<std::size_t>(map.width_) * map.height_, kNoVertex);
    for (int y = 0; y < map.height_; ++y)
        for (int x = 0; x < map.width_; ++x)
            if (x < static_cast<int>(rows[y].size()) && passableChar(rows[y][x]))
            {
                map.vertexOfCell_[static_cast<std::size_t>(y) * map.width_ + x] =
                    static_cast<VertexId>(map.cells_.size());
                map.cells_.emplace_back(x, y);
            }
    return map;
}

bool GridMap::passable(int x, int y) const
{
    return vertexAt(x, y) != kNoVertex;
}

VertexId GridMap::vertexAt(int x, int y) const
{
    if (x < 0 || y < 0 || x >= width_ || y >= height_)
        return kNoVertex;
    return vertexOfCell_[static_cast<std::size_t>(y) * width_ + x];
}

std::shared_ptr<Graph> GridMap::toGraph() const
{
    auto graph = std::make_shared<Graph>();
    for (std::size_t i = 0; i < cells_.size(); ++i)
        graph->addVertex(1.0);
    for (const auto& [x, y] : cells_)
    {
        const VertexId v = vertexAt(x, y);
        const VertexId right = vertexAt(x + 1, y);
        const VertexId down = vertexAt(x, y + 1);
        if (right != kNoVertex)
            graph->addEdge(v, right, 1.0, 1.0);
        if (down != kNoVertex)
            graph->addEdge(v, down, 1.0, 1.0);
    }
    return graph;
}
}  // namespace ompl_cdr::mapf
