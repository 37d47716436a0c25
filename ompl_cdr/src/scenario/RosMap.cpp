#include "ompl_cdr/RosMap.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include "detail/GrayImage.h"
#include "ompl_cdr/Scenario.h"

namespace ompl_cdr
{
namespace
{
namespace fs = std::filesystem;

/// The map.yaml being read: errors as "file:line:column: key: reason".
class MapYaml
{
public:
    explicit MapYaml(std::string file) : file_(std::move(file)) {}

    [[noreturn]] void fail(const std::string& key, const YAML::Mark& mark, const std::string& reason) const
    {
        std::string where = file_;
        if (!mark.is_null())
            where += ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
        throw ScenarioError(where + ": " + (key.empty() ? "" : key + ": ") + reason);
    }

    double number(const std::string& key, const YAML::Node& node) const
    {
        double v = 0.0;
        try
        {
            if (!node.IsScalar())
                throw YAML::Exception(node.Mark(), "");
            v = node.as<double>();
        }
        catch (const YAML::Exception&)
        {
            fail(key, node.Mark(), "expected a number");
        }
        if (!std::isfinite(v))
            fail(key, node.Mark(), "must be finite");
        return v;
    }

    double fraction(const std::string& key, const YAML::Node& node) const
    {
        const double v = number(key, node);
        if (v < 0.0 || v > 1.0)
            fail(key, node.Mark(), "must be in [0, 1], got " + node.Scalar());
        return v;
    }

    const std::string& file() const { return file_; }

private:
    std::string file_;
};

YAML::Node loadYaml(const MapYaml& yaml)
{
    if (!fs::is_regular_file(yaml.file()))
        yaml.fail("", YAML::Mark::null_mark(), "map file not found");
    try
    {
        return YAML::LoadFile(yaml.file());
    }
    catch (const YAML::ParserException& e)
    {
        yaml.fail("", e.mark, "malformed YAML: " + e.msg);
    }
    catch (const YAML::Exception& e)
    {
        yaml.fail("", e.mark, std::string("cannot read the file: ") + e.what());
    }
}

bool flag(const MapYaml& yaml, const std::string& key, const YAML::Node& node)
{
    if (node.IsScalar())
    {
        const std::string& s = node.Scalar();
        if (s == "0" || s == "false")
            return false;
        if (s == "1" || s == "true")
            return true;
    }
    yaml.fail(key, node.Mark(), "expected 0 or 1");
}
}  // namespace

RosMapInfo readRosMapInfo(const std::string& yamlFile)
{
    const MapYaml yaml(yamlFile);
    const YAML::Node root = loadYaml(yaml);
    if (!root.IsMap())
        yaml.fail("", root.Mark(), "expected a mapping of map_server keys");
    static const char* const kKeys[] = {"image",           "resolution",  "origin", "negate",
                                        "occupied_thresh", "free_thresh", "mode"};
    std::map<std::string, YAML::Node> keys;
    for (auto it = root.begin(); it != root.end(); ++it)
    {
        const std::string key = it->first.IsScalar() ? it->first.Scalar() : "";
        bool known = false;
        for (const char* k : kKeys)
            known = known || key == k;
        if (!known)
            yaml.fail(
                key, it->first.Mark(),
                "unknown key (allowed: image, resolution, origin, negate, occupied_thresh, free_thresh, "
                "mode)");
        if (keys.count(key))
            yaml.fail(key, it->first.Mark(), "duplicate key");
        keys[key] = it->second;
    }
    for (const char* required : {"image", "resolution", "origin"})
        if (!keys.count(required))
            yaml.fail(required, root.Mark(), std::string("missing required key '") + required + "'");

    RosMapInfo info;
    const YAML::Node& image = keys["image"];
    if (!image.IsScalar() || image.Scalar().empty())
        yaml.fail("image", image.Mark(), "expected an image file name");
    const fs::path imagePath(image.Scalar());
    info.image = imagePath.is_absolute()
                     ? imagePath.string()
                     : (fs::path(yamlFile).parent_path() / imagePath).lexically_normal().string();
    info.resolution = yaml.number("resolution", keys["resolution"]);
    if (info.resolution <= 0.0)
        yaml.fail("resolution", keys["resolution"].Mark(), "must be positive");
    const YAML::Node& origin = keys["origin"];
    if (!origin.IsSequence() || origin.size() != 3)
        yaml.fail("origin", origin.Mark(), "expected [x, y, yaw]");
    for (std::size_t i = 0; i < 3; ++i)
        info.origin[i] = yaml.number("origin[" + std::to_string(i) + "]", origin[i]);
    if (info.origin.z() != 0.0)
        yaml.fail("origin[2]", origin[2].Mark(), "a rotated map (yaw != 0) is not supported");
    if (keys.count("negate"))
        info.negate = flag(yaml, "negate", keys["negate"]);
    if (keys.count("occupied_thresh"))
        info.occupiedThresh = yaml.fraction("occupied_thresh", keys["occupied_thresh"]);
    if (keys.count("free_thresh"))
        info.freeThresh = yaml.fraction("free_thresh", keys["free_thresh"]);
    if (!(info.freeThresh < info.occupiedThresh))
        yaml.fail("free_thresh", keys.count("free_thresh") ? keys["free_thresh"].Mark() : root.Mark(),
                  "must be below occupied_thresh");
    if (keys.count("mode"))
    {
        const YAML::Node& mode = keys["mode"];
        info.mode = mode.IsScalar() ? mode.Scalar() : "";
        if (info.mode == "raw")
            yaml.fail(
                "mode", mode.Mark(),
                "mode 'raw' (pixel values are occupancy numbers) is not supported; use trinary or scale");
        if (info.mode != "trinary" && info.mode != "scale")
            yaml.fail("mode", mode.Mark(), "expected trinary or scale");
    }
    return info;
}

OccupancyGrid loadRosMap(const std::string& yamlFile)
{
    const RosMapInfo info = readRosMapInfo(yamlFile);
    detail::GrayImage image;
    try
    {
        image = detail::readGrayImage(info.image);
    }
    catch (const ScenarioError& e)
    {
        throw ScenarioError(yamlFile + ": image: " + e.what());
    }
    OccupancyGrid grid(image.width, image.height, info.resolution, info.origin.head<2>());
    const bool scale = info.mode == "scale";
    for (int row = 0; row < image.height; ++row)
        for (int column = 0; column < image.width; ++column)
        {
            const double p = image.at(column, row);
            const double occupancy = info.negate ? p / 255.0 : (255.0 - p) / 255.0;
            const bool transparent = scale && image.alphaAt(column, row) < 255;
            // Occupied (> occupied_thresh) and unknown (between the thresholds) cells are both blocked.
            grid.setBlocked(column, row, transparent || !(occupancy < info.freeThresh));
        }
    return grid;
}
}  // namespace ompl_cdr
