#include "ompl_cdr/PlanIO.h"

#include "detail/YamlLimits.h"
#include "ompl_cdr/ScenarioLimits.h"

#include <yaml-cpp/yaml.h>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>

namespace ompl_cdr
{
namespace
{
constexpr int formatVersion = 1;

/// "file:line:column: key", the scenario loader's error style.
std::string where(const std::string& source, const YAML::Mark& mark, const std::string& key)
{
    std::ostringstream s;
    s << source;
    if (mark.line >= 0)
        s << ":" << mark.line + 1 << ":" << mark.column + 1;
    if (!key.empty())
        s << ": " << key;
    return s.str();
}

[[noreturn]] void fail(const std::string& source, const YAML::Node& node, const std::string& key,
                       const std::string& what)
{
    throw PlanError(where(source, node.Mark(), key) + ": " + what);
}

double number(const std::string& source, const YAML::Node& node, const std::string& key)
{
    if (!node.IsScalar())
        fail(source, node, key, "expected a number");
    double value;
    try
    {
        value = node.as<double>();
    }
    catch (const YAML::Exception&)
    {
        fail(source, node, key, "expected a number, got '" + node.Scalar() + "'");
    }
    if (!std::isfinite(value))
        fail(source, node, key, "must be finite");
    return value;
}

const YAML::Node required(const std::string& source, const YAML::Node& map, const std::string& key)
{
    const YAML::Node node = map[key];
    if (!node)
        fail(source, map, key, "missing");
    return node;
}

void rejectUnknown(const std::string& source, const YAML::Node& map, const std::set<std::string>& known,
                   const std::string& context)
{
    for (const auto& item : map)
    {
        if (!item.first.IsScalar())
            fail(source, item.first, context, "keys must be plain names");
        const std::string key = item.first.Scalar();
        if (!known.count(key))
            fail(source, item.first, context + key, "unknown key");
    }
}
/// A YAML double-quoted scalar.
std::string quoted(const std::string& text)
{
    std::string out = "\"";
    for (char c : text)
    {
        if (c == '"' || c == '\\')
            out += '\\';
        out += c;
    }
    return out + "\"";
}

std::size_t index(const std::string& source, const YAML::Node& node, const std::string& key,
                  std::size_t limit)
{
    const double v = number(source, node, key);
    if (v < 0.0 || v != std::floor(v) || v >= static_cast<double>(limit))
        fail(source, node, key, "expected a waypoint index below " + std::to_string(limit));
    return static_cast<std::size_t>(v);
}

/// The optional `after` lists, once every robot's waypoints are known.
void readPrecedences(const std::string& source, const YAML::Node& robots, Plan& plan)
{
    std::map<std::string, std::size_t> byName;
    for (std::size_t i = 0; i < plan.robots.size(); ++i)
        byName[plan.robots[i].name] = i;
    for (std::size_t i = 0; i < plan.robots.size(); ++i)
    {
        const YAML::Node after = robots[i]["after"];
        if (!after)
            continue;
        const std::string ctx = "robots[" + std::to_string(i) + "].after";
        if (!after.IsSequence())
            fail(source, after, ctx, "expected a list of [waypoint, robot, reached]");
        for (std::size_t k = 0; k < after.size(); ++k)
        {
            const YAML::Node e = after[k];
            const std::string key = ctx + "[" + std::to_string(k) + "]";
            if (!e.IsSequence() || e.size() != 3 || !e[1].IsScalar())
                fail(source, e, key, "expected [waypoint, robot, reached]");
            Precedence p;
            p.waypoint = index(source, e[0], key, plan.robots[i].waypoints.size());
            const auto other = byName.find(e[1].Scalar());
            if (other == byName.end() || other->second == i)
                fail(source, e[1], key, "'" + e[1].Scalar() + "' is not another robot of the plan");
            p.robot = other->second;
            p.reached = index(source, e[2], key, plan.robots[p.robot].waypoints.size());
            plan.robots[i].precedences.push_back(p);
        }
    }
}
}  // namespace

void writePlan(const Plan& plan, std::ostream& out)
{
    out << std::setprecision(17);
    out << "# ompl_cdr plan: per robot, timed waypoints; linear motion between waypoints.\n";
    out << "format: ompl_cdr_plan\n";
    out << "version: " << formatVersion << "\n";
    out << "scenario: " << quoted(plan.scenario) << "\n";
    out << "dimension: " << plan.dimension << "\n";
    out << "makespan: " << plan.makespan << "\n";
    out << "robots:\n";
    for (const RobotPlan& r : plan.robots)
    {
        out << "  - name: " << quoted(r.name) << "\n";
        out << (plan.dimension == 2 ? "    waypoints:  # [t, x, y, yaw]\n"
                                    : "    waypoints:  # [t, x, y, z, qw, qx, qy, qz]\n");
        for (const Waypoint& w : r.waypoints)
        {
            const Eigen::Vector3d& p = w.pose.position;
            out << "      - [" << w.time << ", " << p.x() << ", " << p.y();
            if (plan.dimension == 2)
                out << ", " << w.pose.yaw;
            else
            {
                const Eigen::Quaterniond& q = w.pose.orientation;
                out << ", " << p.z() << ", " << q.w() << ", " << q.x() << ", " << q.y() << ", " << q.z();
            }
            out << "]\n";
        }
        if (r.precedences.empty())
            continue;
        out << "    after:  # [waypoint, robot, reached]: leaves waypoint once robot has reached its "
               "waypoint reached\n";
        for (const Precedence& p : r.precedences)
            out << "      - [" << p.waypoint << ", " << quoted(plan.robots.at(p.robot).name) << ", "
                << p.reached << "]\n";
    }
}

void writePlan(const Plan& plan, const std::string& path)
{
    std::ofstream out(path);
    if (!out)
        throw PlanError(path + ": cannot open for writing");
    writePlan(plan, out);
    if (!out)
        throw PlanError(path + ": write failed");
}

Plan parsePlan(const std::string& text, const std::string& source)
{
    YAML::Node root;
    try
    {
        detail::checkYamlLimits(text, limits::maxYamlDepth, limits::maxPlanNodes);
        root = YAML::Load(text);
    }
    catch (const detail::YamlLimitError& e)
    {
        YAML::Mark mark = YAML::Mark::null_mark();
        mark.line = e.line();
        mark.column = e.column();
        throw PlanError(where(source, mark, e.key()) + ": " + e.what());
    }
    catch (const YAML::Exception& e)
    {
        throw PlanError(where(source, e.mark, "") + ": malformed YAML: " + e.msg);
    }
    if (!root.IsMap())
        throw PlanError(where(source, root.Mark(), "") + ": a plan must be a YAML mapping");
    rejectUnknown(source, root, {"format", "version", "scenario", "dimension", "makespan", "robots"}, "");
    const YAML::Node format = required(source, root, "format");
    if (!format.IsScalar() || format.Scalar() != "ompl_cdr_plan")
        fail(source, format, "format", "expected 'ompl_cdr_plan'");
    const YAML::Node version = required(source, root, "version");
    if (number(source, version, "version") != formatVersion)
        fail(source, version, "version",
             "unsupported version (expected " + std::to_string(formatVersion) + ")");

    Plan plan;
    const YAML::Node scenario = required(source, root, "scenario");
    if (!scenario.IsScalar())
        fail(source, scenario, "scenario", "expected a string");
    plan.scenario = scenario.Scalar();
    const YAML::Node dimension = required(source, root, "dimension");
    const double dim = number(source, dimension, "dimension");
    if (dim != 2 && dim != 3)
        fail(source, dimension, "dimension", "must be 2 or 3");
    plan.dimension = static_cast<int>(dim);
    const YAML::Node makespan = required(source, root, "makespan");
    plan.makespan = number(source, makespan, "makespan");
    if (plan.makespan < 0.0)
        fail(source, makespan, "makespan", "must not be negative");

    const YAML::Node robots = required(source, root, "robots");
    if (!robots.IsSequence() || robots.size() == 0)
        fail(source, robots, "robots", "expected a non-empty list");
    const std::size_t width = plan.dimension == 2 ? 4 : 8;
    std::set<std::string> names;
    for (std::size_t i = 0; i < robots.size(); ++i)
    {
        const YAML::Node r = robots[i];
        const std::string ctx = "robots[" + std::to_string(i) + "].";
        if (!r.IsMap())
            fail(source, r, "robots[" + std::to_string(i) + "]", "expected a map");
        rejectUnknown(source, r, {"name", "waypoints", "after"}, ctx);
        RobotPlan robot;
        const YAML::Node name = required(source, r, "name");
        if (!name.IsScalar() || name.Scalar().empty())
            fail(source, name, ctx + "name", "expected a non-empty string");
        robot.name = name.Scalar();
        if (!names.insert(robot.name).second)
            fail(source, name, ctx + "name", "duplicate robot name '" + robot.name + "'");
        const YAML::Node wps = required(source, r, "waypoints");
        if (!wps.IsSequence() || wps.size() == 0)
            fail(source, wps, ctx + "waypoints", "expected a non-empty list");
        for (std::size_t k = 0; k < wps.size(); ++k)
        {
            const YAML::Node w = wps[k];
            const std::string key = ctx + "waypoints[" + std::to_string(k) + "]";
            if (!w.IsSequence() || w.size() != width)
                fail(source, w, key, "expected a list of " + std::to_string(width) + " numbers");
            double v[8];
            for (std::size_t c = 0; c < width; ++c)
                v[c] = number(source, w[c], key);
            Waypoint wp;
            wp.time = v[0];
            if (plan.dimension == 2)
            {
                wp.pose.position = {v[1], v[2], 0.0};
                wp.pose.yaw = v[3];
                wp.pose.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(v[3], Eigen::Vector3d::UnitZ()));
            }
            else
            {
                wp.pose.position = {v[1], v[2], v[3]};
                Eigen::Quaterniond q(v[4], v[5], v[6], v[7]);
                if (std::abs(q.norm() - 1.0) > 1e-6)
                    fail(source, w, key, "orientation must be a unit quaternion");
                wp.pose.orientation = q.normalized();
            }
            if (!robot.waypoints.empty() && wp.time < robot.waypoints.back().time)
                fail(source, w, key, "waypoint times must not decrease");
            robot.waypoints.push_back(wp);
        }
        plan.robots.push_back(std::move(robot));
    }
    readPrecedences(source, robots, plan);
    return plan;
}

Plan readPlan(const std::string& path)
{
    if (!std::filesystem::is_regular_file(path))
        throw PlanError(path + ": plan file not found");
    std::string text;
    try
    {
        text = detail::readLimitedFile(path, limits::maxFileBytes);
    }
    catch (const std::runtime_error& e)
    {
        throw PlanError(path + ": " + e.what());
    }
    return parsePlan(text, path);
}
}  // namespace ompl_cdr
