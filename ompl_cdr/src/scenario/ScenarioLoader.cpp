#include "ompl_cdr/ScenarioLoader.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <utility>
#include <vector>

#include "detail/YamlLimits.h"
#include "ompl_cdr/MapImport.h"
#include "ompl_cdr/RobotModel.h"
#include "ompl_cdr/ScenarioFamilies.h"
#include "ompl_cdr/ScenarioLimits.h"
#include "ompl_cdr/ScenarioValidation.h"

namespace ompl_cdr
{
namespace
{
namespace fs = std::filesystem;

std::string number(double v)
{
    std::ostringstream out;
    out.precision(6);
    out << v;
    return out.str();
}

/// The scenario file being read: reports errors as "file:line:column: key: message".
class Source
{
public:
    explicit Source(std::string file) : file_(std::move(file)) {}

    [[noreturn]] void fail(const std::string& key, const YAML::Mark& mark, const std::string& message) const
    {
        std::string where = file_;
        if (!mark.is_null())
            where += ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
        throw ScenarioError(where + ": " + (key.empty() ? "" : key + ": ") + message);
    }

    const std::string& file() const { return file_; }

    /// A path written in the file, taken relative to the file's directory.
    std::string resolve(const std::string& path) const
    {
        const fs::path p(path);
        return p.is_absolute() ? p.string() : (fs::path(file_).parent_path() / p).lexically_normal().string();
    }

private:
    std::string file_;
};

/// A YAML node and its path from the document root, e.g. robots[2].start.
struct Value
{
    YAML::Node node;
    std::string key;
};

std::string describe(const YAML::Node& node)
{
    switch (node.Type())
    {
        case YAML::NodeType::Null:
            return "nothing";
        case YAML::NodeType::Scalar:
            return "'" + node.Scalar() + "'";
        case YAML::NodeType::Sequence:
            return "a sequence";
        case YAML::NodeType::Map:
            return "a mapping";
        default:
            return "an undefined value";
    }
}

std::string child(const std::string& key, const std::string& name)
{
    return key.empty() ? name : key + "." + name;
}

std::string element(const std::string& key, std::size_t i)
{
    return key + "[" + std::to_string(i) + "]";
}

/// A YAML mapping whose keys are checked against the allowed ones; duplicate keys are errors.
class Mapping
{
public:
    Mapping(const Source& source, const Value& value, const std::vector<std::string>& allowed)
        : source_(source), value_(value)
    {
        if (!value.node.IsMap())
            source.fail(value.key, value.node.Mark(), "expected a mapping, got " + describe(value.node));
        for (auto it = value.node.begin(); it != value.node.end(); ++it)
        {
            const YAML::Node k = it->first;
            const YAML::Node v = it->second;
            if (!k.IsScalar())
                source.fail(value.key, k.Mark(), "keys must be plain names, got " + describe(k));
            const std::string name = k.Scalar();
            bool known = false;
            for (const std::string& a : allowed)
                known = known || a == name;
            if (!known)
            {
                std::string list;
                for (const std::string& a : allowed)
                    list += (list.empty() ? "" : ", ") + a;
                source.fail(child(value.key, name), k.Mark(),
                            "unknown key '" + name + "' (allowed: " + list + ")");
            }
            for (const auto& entry : entries_)
                if (entry.first == name)
                    source.fail(child(value.key, name), k.Mark(),
                                "duplicate key '" + name + "' (first at line " +
                                    std::to_string(entry.second.keyMark.line + 1) + ")");
            entries_.push_back({name, Entry{k.Mark(), Value{v, child(value.key, name)}}});
        }
    }

    std::optional<Value> get(const std::string& name) const
    {
        for (const auto& entry : entries_)
            if (entry.first == name)
                return entry.second.value;
        return std::nullopt;
    }

    Value require(const std::string& name) const
    {
        if (auto v = get(name))
            return *v;
        source_.fail(child(value_.key, name), value_.node.Mark(), "missing required key '" + name + "'");
    }

    bool has(const std::string& name) const { return get(name).has_value(); }

    /// Where the key (not the value) \a name is written.
    YAML::Mark keyMark(const std::string& name) const
    {
        for (const auto& entry : entries_)
            if (entry.first == name)
                return entry.second.keyMark;
        return value_.node.Mark();
    }

    std::vector<std::string> keys() const
    {
        std::vector<std::string> result;
        for (const auto& entry : entries_)
            result.push_back(entry.first);
        return result;
    }

    const Value& value() const { return value_; }

private:
    struct Entry
    {
        YAML::Mark keyMark;
        Value value;
    };
    const Source& source_;
    Value value_;
    std::vector<std::pair<std::string, Entry>> entries_;
};

std::vector<Value> sequence(const Source& source, const Value& v)
{
    if (!v.node.IsSequence())
        source.fail(v.key, v.node.Mark(), "expected a sequence, got " + describe(v.node));
    std::vector<Value> items;
    for (std::size_t i = 0; i < v.node.size(); ++i)
        items.push_back(Value{v.node[i], element(v.key, i)});
    return items;
}

double finiteNumber(const Source& source, const Value& v)
{
    if (!v.node.IsScalar())
        source.fail(v.key, v.node.Mark(), "expected a number, got " + describe(v.node));
    double x = 0.0;
    try
    {
        x = v.node.as<double>();
    }
    catch (const YAML::Exception&)
    {
        source.fail(v.key, v.node.Mark(), "expected a number, got " + describe(v.node));
    }
    if (!std::isfinite(x))
        source.fail(v.key, v.node.Mark(), "must be finite, got " + describe(v.node));
    if (std::fpclassify(x) == FP_SUBNORMAL)
        source.fail(v.key, v.node.Mark(), limitProblem(x, limits::coordinate));
    return x;
}

/// A number within \a limit; for a limit above zero, zero and negative numbers are "not positive".
double limitedNumber(const Source& source, const Value& v, const Limit& limit)
{
    const double x = finiteNumber(source, v);
    if (limit.min > 0.0 && x <= 0.0)
        source.fail(v.key, v.node.Mark(), "must be positive, got " + number(x));
    const std::string problem = limitProblem(x, limit);
    if (!problem.empty())
        source.fail(v.key, v.node.Mark(), problem);
    return x;
}

int wholeNumber(const Source& source, const Value& v)
{
    const double x = finiteNumber(source, v);
    if (x != std::floor(x) || std::abs(x) > 1e9)
        source.fail(v.key, v.node.Mark(), "expected a whole number, got " + describe(v.node));
    return static_cast<int>(x);
}

std::string text(const Source& source, const Value& v)
{
    if (!v.node.IsScalar())
        source.fail(v.key, v.node.Mark(), "expected a string, got " + describe(v.node));
    return v.node.Scalar();
}

/// The numbers of a sequence of one of \a sizes: the first \a leading within \a lead, the others within
/// \a rest.
std::vector<double> numbers(const Source& source, const Value& v, const std::string& expected,
                            std::initializer_list<std::size_t> sizes, const Limit& lead, std::size_t leading,
                            const Limit& rest)
{
    const std::vector<Value> items = sequence(source, v);
    bool sizeOk = false;
    for (std::size_t s : sizes)
        sizeOk = sizeOk || items.size() == s;
    if (!sizeOk)
        source.fail(v.key, v.node.Mark(),
                    "expected " + expected + ", got " + std::to_string(items.size()) + " number(s)");
    std::vector<double> result;
    for (const Value& item : items)
        result.push_back(limitedNumber(source, item, result.size() < leading ? lead : rest));
    return result;
}

Eigen::Vector3d point(const Source& source, const Value& v, int dimension)
{
    const std::vector<double> xs =
        numbers(source, v, dimension == 2 ? "a 2D point [x, y]" : "a 3D point [x, y, z]",
                {std::size_t(dimension)}, limits::coordinate, 3, limits::coordinate);
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    for (int i = 0; i < dimension; ++i)
        p[i] = xs[i];
    return p;
}

const char* axisName(int a)
{
    return a == 0 ? "x" : a == 1 ? "y" : "z";
}

/// A {min, max} box with max > min on every axis and sides within \a side.
skeleton::Box box(const Source& source, const Value& v, int dimension, const Limit& side)
{
    const Mapping m(source, v, {"min", "max"});
    const Value maxValue = m.require("max");
    skeleton::Box b{point(source, m.require("min"), dimension), point(source, maxValue, dimension)};
    for (int a = 0; a < dimension; ++a)
        if (!(b.max[a] > b.min[a]))
            source.fail(maxValue.key, maxValue.node.Mark(),
                        std::string("the size along ") + axisName(a) + " must be positive (max " +
                            number(b.max[a]) + " <= min " + number(b.min[a]) + ")");
    for (int a = 0; a < dimension; ++a)
    {
        const std::string problem = limitProblem(b.max[a] - b.min[a], side);
        if (!problem.empty())
            source.fail(maxValue.key, maxValue.node.Mark(),
                        std::string("the size along ") + axisName(a) + " " + problem);
    }
    return b;
}

bool segmentsCross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                   const Eigen::Vector2d& d)
{
    // Disjoint bounding boxes first: most edge pairs of a large polygon, and far cheaper than orient()
    // (the quadratic simplicity check of a 1000-vertex polygon took 11 s under the fuzzer's sanitizers).
    if (std::max(a.x(), b.x()) < std::min(c.x(), d.x()) || std::max(c.x(), d.x()) < std::min(a.x(), b.x()) ||
        std::max(a.y(), b.y()) < std::min(c.y(), d.y()) || std::max(c.y(), d.y()) < std::min(a.y(), b.y()))
        return false;
    auto orient = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r)
    {
        const double v = (q - p).x() * (r - p).y() - (q - p).y() * (r - p).x();
        return (v > 0.0) - (v < 0.0);
    };
    auto onSegment = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r)
    {
        return std::min(p.x(), q.x()) <= r.x() && r.x() <= std::max(p.x(), q.x()) &&
               std::min(p.y(), q.y()) <= r.y() && r.y() <= std::max(p.y(), q.y());
    };
    const int o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
    if (o1 != o2 && o3 != o4)
        return true;
    return (o1 == 0 && onSegment(a, b, c)) || (o2 == 0 && onSegment(a, b, d)) ||
           (o3 == 0 && onSegment(c, d, a)) || (o4 == 0 && onSegment(c, d, b));
}

/// A simple polygon of at least three vertices, not closed, with non-zero area.
skeleton::Polygon polygon(const Source& source, const Value& v)
{
    const std::vector<Value> items = sequence(source, v);
    if (items.size() < 3)
        source.fail(v.key, v.node.Mark(),
                    "a polygon needs at least 3 vertices, got " + std::to_string(items.size()));
    if (items.size() > limits::maxPolygonVertices)
        source.fail(v.key, v.node.Mark(),
                    "a polygon has at most " + std::to_string(limits::maxPolygonVertices) +
                        " vertices, got " + std::to_string(items.size()) +
                        " (split it into several polygons)");
    skeleton::Polygon poly;
    for (const Value& item : items)
        poly.vertices.push_back(point(source, item, 2).head<2>());
    const std::size_t n = poly.vertices.size();
    double area = 0.0;
    for (std::size_t i = 0; i < n; ++i)
    {
        const Eigen::Vector2d& a = poly.vertices[i];
        const Eigen::Vector2d& b = poly.vertices[(i + 1) % n];
        if (a == b)
            source.fail(
                items[(i + 1) % n].key, items[(i + 1) % n].node.Mark(),
                "repeats the previous vertex (do not close the polygon by repeating the first vertex)");
        const std::string shortEdge = limitProblem((b - a).norm(), limits::obstacleSide);
        if (!shortEdge.empty())
            source.fail(items[(i + 1) % n].key, items[(i + 1) % n].node.Mark(),
                        "the edge from the previous vertex " + shortEdge);
        area += a.x() * b.y() - a.y() * b.x();
    }
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 2; j < n; ++j)
        {
            if (i == 0 && j == n - 1)
                continue;  // neighbouring edges through vertex 0
            if (segmentsCross(poly.vertices[i], poly.vertices[(i + 1) % n], poly.vertices[j],
                              poly.vertices[(j + 1) % n]))
                source.fail(v.key, v.node.Mark(),
                            "the polygon is not simple: edge " + std::to_string(i) + " crosses edge " +
                                std::to_string(j));
        }
    if (std::abs(area) < 1e-12)
        source.fail(v.key, v.node.Mark(), "the polygon has zero area");
    return poly;
}

void obstacles(const Source& source, const Value& v, skeleton::Workspace& ws)
{
    const std::vector<Value> items = sequence(source, v);
    if (items.size() > limits::maxObstacles)
        source.fail(v.key, v.node.Mark(),
                    "at most " + std::to_string(limits::maxObstacles) + " obstacles, got " +
                        std::to_string(items.size()));
    for (const Value& item : items)
    {
        const Mapping m(source, item, {"box", "polygon"});
        if (m.keys().size() != 1)
            source.fail(item.key, item.node.Mark(), "an obstacle is exactly one of 'box' or 'polygon'");
        if (auto b = m.get("box"))
            ws.boxes.push_back(box(source, *b, ws.dimension, limits::obstacleSide));
        else
        {
            const Value p = *m.get("polygon");
            if (ws.dimension != 2)
                source.fail(p.key, m.keyMark("polygon"), "polygons are 2D only; use boxes in 3D");
            ws.polygons.push_back(polygon(source, p));
        }
    }
}

/// "" if the sizes of a URDF robot's shape are within limits::robotSize, else what is wrong.
std::string urdfSizeProblem(const RobotGeometry& g, int dimension)
{
    std::vector<std::pair<std::string, double>> sizes;
    if (g.shape == RobotGeometry::Shape::Box)
        for (int a = 0; a < dimension; ++a)
            sizes.emplace_back(std::string("the collision box size along ") + axisName(a),
                               2.0 * g.halfExtents[a]);
    else
        sizes.emplace_back("the collision radius", g.radius);
    if (g.shape == RobotGeometry::Shape::Cylinder)
        sizes.emplace_back("the collision cylinder length", g.length);
    for (const auto& [what, size] : sizes)
    {
        const std::string problem = limitProblem(size, limits::robotSize);
        if (!problem.empty())
            return what + " " + problem;
    }
    return "";
}

RobotGeometry geometry(const Source& source, const Value& v, int dimension)
{
    const Mapping m(source, v, {"type", "radius", "length", "size", "file"});
    const Value typeValue = m.require("type");
    const std::string type = text(source, typeValue);
    std::vector<std::string> expected;
    if (type == "disc" || type == "sphere")
        expected = {"type", "radius"};
    else if (type == "cylinder")
        expected = {"type", "radius", "length"};
    else if (type == "box")
        expected = {"type", "size"};
    else if (type == "urdf")
        expected = {"type", "file"};
    else
        source.fail(typeValue.key, typeValue.node.Mark(),
                    "unknown geometry type " + describe(typeValue.node) +
                        " (allowed: disc, sphere, cylinder, box, urdf)");
    for (const std::string& k : m.keys())
        if (std::find(expected.begin(), expected.end(), k) == expected.end())
            source.fail(child(v.key, k), m.keyMark(k),
                        "key '" + k + "' does not apply to geometry type '" + type + "'");
    if (type == "disc" && dimension != 2)
        source.fail(typeValue.key, typeValue.node.Mark(),
                    "a disc robot needs dimension 2; use 'sphere' in 3D");
    if (type == "sphere" && dimension != 3)
        source.fail(typeValue.key, typeValue.node.Mark(),
                    "a sphere robot needs dimension 3; use 'disc' in 2D");

    RobotGeometry g;
    if (type == "disc" || type == "sphere")
    {
        g.shape = type == "disc" ? RobotGeometry::Shape::Disc : RobotGeometry::Shape::Sphere;
        g.radius = limitedNumber(source, m.require("radius"), limits::robotSize);
    }
    else if (type == "cylinder")
    {
        g.shape = RobotGeometry::Shape::Cylinder;
        g.radius = limitedNumber(source, m.require("radius"), limits::robotSize);
        g.length = limitedNumber(source, m.require("length"), limits::robotSize);
    }
    else if (type == "box")
    {
        const Value sizeValue = m.require("size");
        const std::vector<double> size =
            numbers(source, sizeValue, dimension == 2 ? "[sx, sy]" : "[sx, sy, sz]", {std::size_t(dimension)},
                    limits::robotSize, 3, limits::robotSize);
        g.shape = RobotGeometry::Shape::Box;
        for (int a = 0; a < dimension; ++a)
            g.halfExtents[a] = 0.5 * size[a];
    }
    else
    {
        const Value fileValue = m.require("file");
        const std::string file = source.resolve(text(source, fileValue));
        try
        {
            g = loadUrdfGeometry(file, dimension);
        }
        catch (const ScenarioError& e)
        {
            source.fail(fileValue.key, fileValue.node.Mark(), e.what());
        }
        const std::string problem = urdfSizeProblem(g, dimension);
        if (!problem.empty())
            source.fail(fileValue.key, fileValue.node.Mark(), file + ": " + problem);
    }
    return g;
}

Pose pose(const Source& source, const Value& v, int dimension)
{
    Pose p;
    if (dimension == 2)
    {
        const std::vector<double> xs =
            numbers(source, v, "a 2D pose [x, y, yaw]", {3}, limits::coordinate, 2, limits::angle);
        p.position = Eigen::Vector3d(xs[0], xs[1], 0.0);
        // OMPL's SE2 keeps yaw in [-pi, pi).
        p.yaw = std::remainder(xs[2], 2.0 * M_PI);
        if (p.yaw >= M_PI)
            p.yaw -= 2.0 * M_PI;
        p.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(p.yaw, Eigen::Vector3d::UnitZ()));
    }
    else
    {
        const std::vector<double> xs =
            numbers(source, v, "a 3D pose [x, y, z] or [x, y, z, roll, pitch, yaw]", {3, 6},
                    limits::coordinate, 3, limits::angle);
        p.position = Eigen::Vector3d(xs[0], xs[1], xs[2]);
        if (xs.size() == 6)
            p.orientation = Eigen::AngleAxisd(xs[5], Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(xs[4], Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(xs[3], Eigen::Vector3d::UnitX());
    }
    return p;
}

/// Everything read from a file, before a family is generated, with the marks errors point at.
struct ParsedFile
{
    Scenario scenario;
    bool isFamily{false};
    FamilySpec family;
    YAML::Mark familyMark;
    YAML::Mark familyRobotsMark;
    YAML::Mark parametersMark;
    std::map<std::string, YAML::Mark> parameterMarks;
    YAML::Mark robotsMark;
    YAML::Mark boundsMark;
    std::vector<YAML::Mark> startMarks;
    std::vector<YAML::Mark> goalMarks;
    std::optional<OccupancyGrid> grid;      ///< the imported map of a `map:` section
    std::optional<ScenAgentsOptions> scen;  ///< robots from a .scen file (the `scen:` section)
    YAML::Mark scenMark;
    std::size_t scenEntries{0};
};

/// The `map:` section: the workspace is an imported map (docs/scenarios.md, "Maps").
void mapSection(const Source& source, const Mapping& top, const Value& v, ParsedFile& parsed)
{
    Scenario& s = parsed.scenario;
    if (top.has("bounds"))
        source.fail("bounds", top.keyMark("bounds"),
                    "not allowed with 'map': the map's rectangle is the bounds");
    if (auto d = top.get("dimension"))
        if (wholeNumber(source, *d) != 2)
            source.fail(d->key, d->node.Mark(), "a map is 2D");
    const Mapping m(source, v, {"file", "format", "cell_size"});
    const Value fileValue = m.require("file");
    MapImportOptions options;
    options.file = source.resolve(text(source, fileValue));
    if (auto f = m.get("format"))
    {
        try
        {
            options.format = mapFormatFromString(text(source, *f));
        }
        catch (const std::invalid_argument& e)
        {
            source.fail(f->key, f->node.Mark(), e.what());
        }
    }
    if (auto c = m.get("cell_size"))
    {
        if (resolvedMapFormat(options) == MapFormat::Ros)
            source.fail(c->key, c->node.Mark(),
                        "applies to MovingAI maps only (a ROS map has its resolution)");
        options.cellSize = limitedNumber(source, *c, limits::cellSize);
    }
    try
    {
        parsed.grid = loadOccupancyGrid(options);
        s.workspace = mapWorkspace(*parsed.grid, options);
    }
    catch (const ScenarioError& e)
    {
        source.fail(fileValue.key, fileValue.node.Mark(), e.what());
    }
    s.dimension = 2;
}

/// The `scen:` section: robots from the first agents of a MovingAI .scen on the map.
void scenSection(const Source& source, const Mapping& top, const Value& v, ParsedFile& parsed)
{
    if (top.has("robots"))
        source.fail("robots", top.keyMark("robots"), "give either 'robots' or 'scen', not both");
    if (!parsed.grid)
        source.fail(v.key, top.keyMark("scen"), "'scen' needs a 'map' section (its cells are the map's)");
    const Mapping m(source, v, {"file", "agents", "geometry", "max_speed"});
    const Value fileValue = m.require("file"), agentsValue = m.require("agents");
    ScenAgentsOptions scen;
    scen.file = source.resolve(text(source, fileValue));
    parsed.scenMark = fileValue.node.Mark();
    try
    {
        parsed.scenEntries = scenAgentCount(scen.file);
    }
    catch (const ScenarioError& e)
    {
        source.fail(fileValue.key, parsed.scenMark, e.what());
    }
    const int agents = wholeNumber(source, agentsValue);
    if (agents < 1 || static_cast<std::size_t>(agents) > parsed.scenEntries)
        source.fail(agentsValue.key, agentsValue.node.Mark(),
                    "must be 1.." + std::to_string(parsed.scenEntries) + " (the agents " + scen.file +
                        " lists), got " + std::to_string(agents));
    if (static_cast<std::size_t>(agents) > limits::maxRobots)
        source.fail(
            agentsValue.key, agentsValue.node.Mark(),
            "at most " + std::to_string(limits::maxRobots) + " robots, got " + std::to_string(agents));
    scen.agents = static_cast<std::size_t>(agents);
    if (auto g = m.get("geometry"))
        scen.geometry = geometry(source, *g, 2);
    if (auto speed = m.get("max_speed"))
        scen.maxSpeed = limitedNumber(source, *speed, limits::speed);
    parsed.scen = scen;
    parsed.robotsMark = top.keyMark("scen");
}

void family(const Source& source, const Value& v, ParsedFile& parsed)
{
    const Mapping m(source, v, {"type", "robots", "robot", "parameters"});
    const Value typeValue = m.require("type");
    const std::string typeName = text(source, typeValue);
    const FamilyType* type = findFamilyType(typeName);
    if (!type)
    {
        std::string names;
        for (const FamilyType& t : familyTypes())
            names += (names.empty() ? "" : ", ") + t.name;
        source.fail(typeValue.key, typeValue.node.Mark(),
                    "unknown family type " + describe(typeValue.node) + " (known: " + names + ")");
    }
    FamilySpec& spec = parsed.family;
    spec.type = typeName;

    // Team sizes.
    const Value robotsValue = m.require("robots");
    parsed.familyRobotsMark = m.keyMark("robots");
    const Mapping r(source, robotsValue, {"min", "max", "step", "default"});
    const Value minValue = r.require("min"), maxValue = r.require("max"), defaultValue = r.require("default");
    TeamSizeRange& range = spec.robots;
    range.min = wholeNumber(source, minValue);
    range.max = wholeNumber(source, maxValue);
    range.step = type->pairs ? 2 : 1;
    if (auto stepValue = r.get("step"))
    {
        range.step = wholeNumber(source, *stepValue);
        if (range.step < 1)
            source.fail(stepValue->key, stepValue->node.Mark(), "must be at least 1");
        if (type->pairs && range.step % 2 != 0)
            source.fail(stepValue->key, stepValue->node.Mark(),
                        "family type '" + typeName + "' needs even team sizes: the step must be even");
    }
    range.defaultSize = wholeNumber(source, defaultValue);
    if (range.min < type->minRobots)
        source.fail(
            minValue.key, minValue.node.Mark(),
            "family type '" + typeName + "' needs at least " + std::to_string(type->minRobots) + " robots");
    if (type->pairs && range.min % 2 != 0)
        source.fail(minValue.key, minValue.node.Mark(),
                    "family type '" + typeName + "' needs even team sizes: min must be even");
    if (range.max > type->maxRobots)
        source.fail(
            maxValue.key, maxValue.node.Mark(),
            "family type '" + typeName + "' supports at most " + std::to_string(type->maxRobots) + " robots");
    if (range.max < range.min)
        source.fail(maxValue.key, maxValue.node.Mark(),
                    "must be at least min (" + std::to_string(range.min) + ")");
    if (!range.contains(range.defaultSize))
        source.fail(defaultValue.key, defaultValue.node.Mark(),
                    "must be one of the team sizes " + std::to_string(range.min) + ".." +
                        std::to_string(range.max) + " step " + std::to_string(range.step));

    // The robot every member copies.
    const Mapping robot(source, m.require("robot"), {"geometry", "max_speed"});
    spec.robot.geometry = geometry(source, robot.require("geometry"), type->dimension);
    if (auto speed = robot.get("max_speed"))
        spec.robot.maxSpeed = limitedNumber(source, *speed, limits::speed);

    // Numeric parameters; names are checked here so the error points at the line.
    if (auto parametersValue = m.get("parameters"))
    {
        parsed.parametersMark = parametersValue->node.Mark();
        std::vector<std::string> names;
        for (const FamilyParameter& p : type->parameters)
            names.push_back(p.name);
        const Mapping params(source, *parametersValue, names);
        for (const std::string& name : params.keys())
        {
            const Value pv = *params.get(name);
            bool integer = false;
            for (const FamilyParameter& p : type->parameters)
                integer = integer || (p.name == name && p.integer);
            spec.parameters[name] =
                limitedNumber(source, pv, integer ? limits::familyCount : limits::familyLength);
            parsed.parameterMarks[name] = pv.node.Mark();
        }
    }
    parsed.scenario.dimension = type->dimension;
}

ParsedFile parseFile(const std::string& path)
{
    const Source source(path);
    YAML::Node root;
    if (!fs::is_regular_file(path))
        source.fail("", YAML::Mark::null_mark(), "scenario file not found");
    try
    {
        const std::string text = detail::readLimitedFile(path, limits::maxFileBytes);
        detail::checkYamlLimits(text, limits::maxYamlDepth, limits::maxScenarioNodes);
        root = YAML::Load(text);
    }
    catch (const detail::YamlLimitError& e)
    {
        YAML::Mark mark = YAML::Mark::null_mark();
        mark.line = e.line();
        mark.column = e.column();
        source.fail(e.key(), mark, e.what());
    }
    catch (const YAML::ParserException& e)
    {
        source.fail("", e.mark, "malformed YAML: " + e.msg);
    }
    catch (const YAML::Exception& e)
    {
        source.fail("", e.mark, std::string("cannot read the file: ") + e.what());
    }
    catch (const std::runtime_error& e)
    {
        source.fail("", YAML::Mark::null_mark(), e.what());
    }
    if (!root.IsMap())
        source.fail("", root.Mark(), "expected a mapping at the top level, got " + describe(root));

    ParsedFile parsed;
    Scenario& s = parsed.scenario;
    s.file = path;
    const Mapping top(source, Value{root, ""},
                      {"name", "description", "dimension", "bounds", "obstacles", "robots", "goal_tolerance",
                       "skeleton", "family", "map", "scen"});
    s.name = top.has("name") ? text(source, *top.get("name")) : fs::path(path).stem().string();
    if (auto d = top.get("description"))
        s.description = text(source, *d);
    if (auto t = top.get("goal_tolerance"))
        s.goalTolerance = limitedNumber(source, *t, limits::goalTolerance);
    if (auto k = top.get("skeleton"))
    {
        const std::string file = source.resolve(text(source, *k));
        if (!fs::is_regular_file(file))
            source.fail(k->key, k->node.Mark(), "skeleton file '" + file + "' not found");
        s.skeletonFile = file;
    }

    if (auto f = top.get("family"))
    {
        parsed.isFamily = true;
        for (const char* generated : {"bounds", "obstacles", "robots", "map", "scen"})
            if (top.has(generated))
                source.fail(
                    generated, top.keyMark(generated),
                    "not allowed in a family file: the family generates the " + std::string(generated));
        parsed.familyMark = top.keyMark("family");
        family(source, *f, parsed);
        if (auto d = top.get("dimension"))
            if (wholeNumber(source, *d) != s.dimension)
                source.fail(
                    d->key, d->node.Mark(),
                    "family type '" + parsed.family.type + "' is " + std::to_string(s.dimension) + "D");
        s.workspace.dimension = s.dimension;
        return parsed;
    }

    if (auto m = top.get("map"))
        mapSection(source, top, *m, parsed);
    else
    {
        const Value dimensionValue = top.require("dimension");
        s.dimension = wholeNumber(source, dimensionValue);
        if (s.dimension != 2 && s.dimension != 3)
            source.fail(dimensionValue.key, dimensionValue.node.Mark(),
                        "must be 2 or 3, got " + describe(dimensionValue.node));
        s.workspace.dimension = s.dimension;
        s.workspace.bounds = box(source, top.require("bounds"), s.dimension, limits::worldSide);
        parsed.boundsMark = top.keyMark("bounds");
    }
    if (auto o = top.get("obstacles"))
        obstacles(source, *o, s.workspace);
    if (auto scen = top.get("scen"))
    {
        scenSection(source, top, *scen, parsed);
        return parsed;
    }

    const Value robotsValue = top.require("robots");
    parsed.robotsMark = top.keyMark("robots");
    const std::vector<Value> robots = sequence(source, robotsValue);
    if (robots.empty())
        source.fail(robotsValue.key, robotsValue.node.Mark(), "a scenario needs at least one robot");
    if (robots.size() > limits::maxRobots)
        source.fail(
            robotsValue.key, robotsValue.node.Mark(),
            "at most " + std::to_string(limits::maxRobots) + " robots, got " + std::to_string(robots.size()));
    std::map<std::string, std::size_t> names;
    for (std::size_t i = 0; i < robots.size(); ++i)
    {
        const Mapping m(source, robots[i], {"name", "geometry", "max_speed", "start", "goal"});
        Robot robot;
        const Value nameValue = m.require("name");
        robot.name = text(source, nameValue);
        if (robot.name.empty())
            source.fail(nameValue.key, nameValue.node.Mark(), "must not be empty");
        if (const auto it = names.find(robot.name); it != names.end())
            source.fail(nameValue.key, nameValue.node.Mark(),
                        "duplicate robot name '" + robot.name + "' (also robots[" +
                            std::to_string(it->second) + "])");
        names[robot.name] = i;
        robot.geometry = geometry(source, m.require("geometry"), s.dimension);
        if (auto speed = m.get("max_speed"))
            robot.maxSpeed = limitedNumber(source, *speed, limits::speed);
        const Value start = m.require("start"), goal = m.require("goal");
        robot.start = pose(source, start, s.dimension);
        robot.goal = pose(source, goal, s.dimension);
        parsed.startMarks.push_back(start.node.Mark());
        parsed.goalMarks.push_back(goal.node.Mark());
        s.robots.push_back(std::move(robot));
    }
    return parsed;
}

std::string rangeText(const TeamSizeRange& r)
{
    return std::to_string(r.min) + ".." + std::to_string(r.max) +
           (r.step != 1 ? " step " + std::to_string(r.step) : "");
}
}  // namespace

Scenario loadScenario(const std::string& path, std::optional<int> robots)
{
    ParsedFile parsed = parseFile(path);
    const Source source(path);
    if (parsed.scen)
    {
        Scenario& s = parsed.scenario;
        ScenAgentsOptions scen = *parsed.scen;
        if (robots)
        {
            if (*robots < 1 || static_cast<std::size_t>(*robots) > parsed.scenEntries)
                source.fail("scen.agents", parsed.robotsMark,
                            "requested " + std::to_string(*robots) + " robots, but " + scen.file + " lists " +
                                std::to_string(parsed.scenEntries) + " agents");
            scen.agents = static_cast<std::size_t>(*robots);
        }
        try
        {
            s.robots = robotsFromScen(scen, *parsed.grid, s.workspace);
        }
        catch (const ScenarioError& e)
        {
            source.fail("scen.file", parsed.scenMark, e.what());
        }
        return std::move(s);
    }
    if (!parsed.isFamily)
    {
        Scenario& s = parsed.scenario;
        if (robots && *robots != static_cast<int>(s.robots.size()))
            source.fail("robots", parsed.robotsMark,
                        "requested " + std::to_string(*robots) +
                            " robots, but this scenario has a fixed team of " +
                            std::to_string(s.robots.size()));
        if (const std::string problem = scenarioLimitProblem(s); !problem.empty())
            source.fail("bounds", parsed.boundsMark, problem);
        if (auto issue = findStartGoalIssue(s))
        {
            const std::size_t i = issue->robot;
            source.fail(element("robots", i) + (issue->goal ? ".goal" : ".start"),
                        issue->goal ? parsed.goalMarks[i] : parsed.startMarks[i], issue->message);
        }
        return std::move(s);
    }

    const TeamSizeRange& range = parsed.family.robots;
    const int n = robots.value_or(range.defaultSize);
    if (!range.contains(n))
        source.fail("family.robots", parsed.familyRobotsMark,
                    "requested " + std::to_string(n) + " robots, but this family offers " + rangeText(range));
    Scenario generated;
    try
    {
        generated = generateFamily(parsed.family, n);
    }
    catch (const FamilyError& e)
    {
        if (e.parameter().empty())
            source.fail("family", parsed.familyMark, e.what());
        const auto mark = parsed.parameterMarks.find(e.parameter());
        if (mark != parsed.parameterMarks.end())
            source.fail("family.parameters." + e.parameter(), mark->second, e.what());
        source.fail("family.parameters." + e.parameter(), parsed.familyMark,
                    std::string(e.what()) + " (the parameter's default value)");
    }
    const Scenario& s = parsed.scenario;
    generated.name = s.name;
    generated.file = s.file;
    generated.description = s.description;
    generated.goalTolerance = s.goalTolerance;
    generated.skeletonFile = s.skeletonFile;
    if (const std::string problem = scenarioLimitProblem(generated); !problem.empty())
        source.fail("family", parsed.familyMark, problem);
    if (auto issue = findStartGoalIssue(generated))
    {
        const Robot& robot = generated.robots[issue->robot];
        source.fail("family", parsed.familyMark,
                    "the generated " + std::to_string(n) +
                        "-robot instance is invalid (check the parameters): robot '" + robot.name + "' " +
                        (issue->goal ? "goal" : "start") + ": " + issue->message);
    }
    return generated;
}

TeamSizeRange scenarioTeamSizes(const std::string& path)
{
    const ParsedFile parsed = parseFile(path);
    if (parsed.isFamily)
        return parsed.family.robots;
    if (parsed.scen)
        return TeamSizeRange{1, static_cast<int>(parsed.scenEntries), 1,
                             static_cast<int>(parsed.scen->agents)};
    const int n = static_cast<int>(parsed.scenario.robots.size());
    return TeamSizeRange{n, n, 1, n};
}
}  // namespace ompl_cdr
