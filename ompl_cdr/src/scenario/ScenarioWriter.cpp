#include "ompl_cdr/ScenarioWriter.h"

#include <cmath>
#include <filesystem>
#include <fstream>

#include <yaml-cpp/yaml.h>

namespace ompl_cdr
{
namespace
{
void point(YAML::Emitter& out, const Eigen::Vector3d& p, int dimension)
{
    out << YAML::Flow << YAML::BeginSeq;
    for (int a = 0; a < dimension; ++a)
        out << p[a];
    out << YAML::EndSeq;
}

void box(YAML::Emitter& out, const skeleton::Box& b, int dimension)
{
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "min" << YAML::Value;
    point(out, b.min, dimension);
    out << YAML::Key << "max" << YAML::Value;
    point(out, b.max, dimension);
    out << YAML::EndMap;
}

void geometry(YAML::Emitter& out, const RobotGeometry& g, int dimension)
{
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "type";
    switch (g.shape)
    {
        case RobotGeometry::Shape::Disc:
        case RobotGeometry::Shape::Sphere:
            out << YAML::Value << (g.shape == RobotGeometry::Shape::Disc ? "disc" : "sphere");
            out << YAML::Key << "radius" << YAML::Value << g.radius;
            break;
        case RobotGeometry::Shape::Cylinder:
            out << YAML::Value << "cylinder" << YAML::Key << "radius" << YAML::Value << g.radius;
            out << YAML::Key << "length" << YAML::Value << g.length;
            break;
        case RobotGeometry::Shape::Box:
            out << YAML::Value << "box" << YAML::Key << "size" << YAML::Value;
            point(out, 2.0 * g.halfExtents, dimension);
            break;
    }
    out << YAML::EndMap;
}

void pose(YAML::Emitter& out, const Pose& p, int dimension)
{
    out << YAML::Flow << YAML::BeginSeq << p.position.x() << p.position.y();
    if (dimension == 2)
        out << p.yaw;
    else
    {
        out << p.position.z();
        if (!p.orientation.isApprox(Eigen::Quaterniond::Identity(), 0.0))
        {
            // The loader composes yaw (z) * pitch (y) * roll (x).
            const Eigen::Vector3d ypr = p.orientation.toRotationMatrix().eulerAngles(2, 1, 0);
            out << ypr[2] << ypr[1] << ypr[0];
        }
    }
    out << YAML::EndSeq;
}
}  // namespace

std::string scenarioYaml(const Scenario& scenario)
{
    const int d = scenario.dimension;
    YAML::Emitter out;
    out.SetDoublePrecision(17);
    out << YAML::BeginMap;
    out << YAML::Key << "name" << YAML::Value << scenario.name;
    std::string description = scenario.description;
    if (!scenario.family.empty())
        description += (description.empty() ? "" : " ") + std::string("(expanded from family ") +
                       scenario.family + ", " + std::to_string(scenario.robots.size()) + " robots)";
    if (!description.empty())
        out << YAML::Key << "description" << YAML::Value << description;
    out << YAML::Key << "dimension" << YAML::Value << d;
    out << YAML::Key << "bounds" << YAML::Value;
    box(out, scenario.workspace.bounds, d);
    if (!scenario.workspace.boxes.empty() || !scenario.workspace.polygons.empty())
    {
        out << YAML::Key << "obstacles" << YAML::Value << YAML::BeginSeq;
        for (const skeleton::Box& b : scenario.workspace.boxes)
        {
            out << YAML::BeginMap << YAML::Key << "box" << YAML::Value;
            box(out, b, d);
            out << YAML::EndMap;
        }
        for (const skeleton::Polygon& polygon : scenario.workspace.polygons)
        {
            out << YAML::BeginMap << YAML::Key << "polygon" << YAML::Value << YAML::Flow << YAML::BeginSeq;
            for (const Eigen::Vector2d& v : polygon.vertices)
                out << YAML::Flow << YAML::BeginSeq << v.x() << v.y() << YAML::EndSeq;
            out << YAML::EndSeq << YAML::EndMap;
        }
        out << YAML::EndSeq;
    }
    out << YAML::Key << "goal_tolerance" << YAML::Value << scenario.goalTolerance;
    if (scenario.skeletonFile)
    {
        std::filesystem::path file(*scenario.skeletonFile);
        if (file.is_relative() && !scenario.file.empty() && !std::filesystem::exists(file))
            file = std::filesystem::path(scenario.file).parent_path() / file;
        out << YAML::Key << "skeleton" << YAML::Value
            << std::filesystem::absolute(file).lexically_normal().string();
    }
    out << YAML::Key << "robots" << YAML::Value << YAML::BeginSeq;
    for (const Robot& r : scenario.robots)
    {
        out << YAML::BeginMap;
        out << YAML::Key << "name" << YAML::Value << r.name;
        out << YAML::Key << "geometry" << YAML::Value;
        geometry(out, r.geometry, d);
        out << YAML::Key << "max_speed" << YAML::Value << r.maxSpeed;
        out << YAML::Key << "start" << YAML::Value;
        pose(out, r.start, d);
        out << YAML::Key << "goal" << YAML::Value;
        pose(out, r.goal, d);
        out << YAML::EndMap;
    }
    out << YAML::EndSeq << YAML::EndMap;
    return std::string(out.c_str()) + "\n";
}

void writeScenario(const Scenario& scenario, const std::string& path)
{
    std::ofstream file(path);
    if (!file)
        throw ScenarioError(path + ": cannot open for writing");
    file << "# " << scenario.name << ": the fully expanded scenario (cdr_plan --dump-scenario)\n"
         << scenarioYaml(scenario);
    if (!file.flush())
        throw ScenarioError(path + ": write failed");
}
}  // namespace ompl_cdr
