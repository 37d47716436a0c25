#include "ompl_cdr/PlanSvg.h"

#include "detail/RobotColour.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>
#include <stdexcept>

namespace ompl_cdr
{
namespace
{
std::string escape(const std::string& text)
{
    std::string out;
    for (char c : text)
    {
        if (c == '<')
            out += "&lt;";
        else if (c == '>')
            out += "&gt;";
        else if (c == '&')
            out += "&amp;";
        else if (c == '"')
            out += "&quot;";
        else
            out += c;
    }
    return out;
}

/// Outline of a robot's footprint seen from the top.
void footprint(std::ostream& out, const RobotGeometry& g, int dimension, const Pose& pose,
               const std::string& colour, bool dashed, double stroke)
{
    const std::string dash = dashed ? " stroke-dasharray=\"" + std::to_string(3 * stroke) + "\"" : "";
    const double x = pose.position.x(), y = pose.position.y();
    const bool round = g.shape == RobotGeometry::Shape::Disc || g.shape == RobotGeometry::Shape::Sphere ||
                       (g.shape == RobotGeometry::Shape::Cylinder && dimension == 2);
    out << "<g fill=\"" << colour << "\" fill-opacity=\"" << (dashed ? 0.08 : 0.35) << "\" stroke=\""
        << colour << "\" stroke-width=\"" << stroke << "\"" << dash << ">";
    if (round)
        out << "<circle cx=\"" << x << "\" cy=\"" << y << "\" r=\"" << g.radius << "\"/>";
    else
    {
        // Project the body's outline: a box's or cylinder's 3D corners seen from above, or the 2D rectangle.
        const Eigen::Matrix3d r = dimension == 2
                                      ? Eigen::Matrix3d(Eigen::AngleAxisd(pose.yaw, Eigen::Vector3d::UnitZ()))
                                      : pose.orientation.normalized().toRotationMatrix();
        std::vector<Eigen::Vector2d> pts;
        const Eigen::Vector3d h = g.shape == RobotGeometry::Shape::Box
                                      ? g.halfExtents
                                      : Eigen::Vector3d(g.radius, g.radius, 0.5 * g.length);
        for (int sx : {-1, 1})
            for (int sy : {-1, 1})
                for (int sz : {-1, 1})
                    pts.push_back((r * Eigen::Vector3d(sx * h.x(), sy * h.y(), sz * h.z())).head<2>());
        // Convex hull (monotone chain) of the projected corners.
        std::sort(pts.begin(), pts.end(),
                  [](const auto& a, const auto& b)
                  { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
        std::vector<Eigen::Vector2d> hull(2 * pts.size());
        std::size_t k = 0;
        auto cross = [](const auto& o, const auto& a, const auto& b)
        { return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x()); };
        for (std::size_t i = 0; i < pts.size(); ++i)
        {
            while (k >= 2 && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0)
                --k;
            hull[k++] = pts[i];
        }
        for (std::size_t i = pts.size() - 1, t = k + 1; i > 0; --i)
        {
            while (k >= t && cross(hull[k - 2], hull[k - 1], pts[i - 1]) <= 0)
                --k;
            hull[k++] = pts[i - 1];
        }
        hull.resize(k > 1 ? k - 1 : k);
        out << "<polygon points=\"";
        for (const auto& p : hull)
            out << x + p.x() << "," << y + p.y() << " ";
        out << "\"/>";
    }
    out << "</g>\n";
}
}  // namespace

void writePlanSvg(const Scenario& scenario, const Plan& plan, std::ostream& out,
                  const PlanSvgOptions& options)
{
    const skeleton::Box& b = scenario.workspace.bounds;
    const double w = b.max.x() - b.min.x(), h = b.max.y() - b.min.y();
    const double scale = options.pixelsPerMetre > 0.0 ? options.pixelsPerMetre : 1000.0 / std::max(w, h);
    const double margin = 0.02 * std::max(w, h);
    const double stroke = std::max(w, h) / 800.0;
    const double caption = options.title.empty() ? 0.0 : 0.05 * std::max(w, h);
    const double vw = w + 2 * margin, vh = h + 2 * margin + caption;
    out << std::setprecision(6);
    out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << vw * scale << "\" height=\"" << vh * scale
        << "\" viewBox=\"0 0 " << vw << " " << vh << "\">\n";
    if (!options.title.empty())
        out << "<text x=\"" << margin << "\" y=\"" << 0.8 * caption << "\" font-size=\"" << 0.55 * caption
            << "\" font-family=\"sans-serif\">" << escape(options.title) << "</text>\n";
    // World coordinates inside: y up.
    out << "<g transform=\"translate(" << margin - b.min.x() << "," << caption + margin + b.max.y()
        << ") scale(1,-1)\">\n";
    out << "<rect x=\"" << b.min.x() << "\" y=\"" << b.min.y() << "\" width=\"" << w << "\" height=\"" << h
        << "\" fill=\"white\" stroke=\"black\" stroke-width=\"" << 2 * stroke << "\"/>\n";
    // Obstacles; 3D boxes darker the taller they are, lower ones drawn first.
    std::vector<skeleton::Box> boxes = scenario.workspace.boxes;
    std::sort(boxes.begin(), boxes.end(), [](const auto& a, const auto& c) { return a.max.z() < c.max.z(); });
    const double zSpan = std::max(1e-9, b.max.z() - b.min.z());
    for (const skeleton::Box& o : boxes)
    {
        double shade = 0.45;
        if (scenario.dimension == 3)
            shade = 0.75 - 0.5 * std::clamp((o.max.z() - b.min.z()) / zSpan, 0.0, 1.0);
        const int grey = static_cast<int>(std::lround(255 * shade));
        out << "<rect x=\"" << o.min.x() << "\" y=\"" << o.min.y() << "\" width=\"" << o.max.x() - o.min.x()
            << "\" height=\"" << o.max.y() - o.min.y() << "\" fill=\"rgb(" << grey << "," << grey << ","
            << grey << ")\" fill-opacity=\"" << (scenario.dimension == 3 ? 0.6 : 1.0) << "\"/>\n";
    }
    for (const skeleton::Polygon& p : scenario.workspace.polygons)
    {
        out << "<polygon fill=\"rgb(115,115,115)\" points=\"";
        for (const auto& v : p.vertices)
            out << v.x() << "," << v.y() << " ";
        out << "\"/>\n";
    }
    std::map<std::string, const RobotPlan*> byName;
    for (const RobotPlan& r : plan.robots)
        byName[r.name] = &r;
    for (std::size_t i = 0; i < scenario.robots.size(); ++i)
    {
        const Robot& robot = scenario.robots[i];
        const std::string colour = detail::robotColour(i);
        out << "<g id=\"" << escape(robot.name) << "\">\n";
        auto it = byName.find(robot.name);
        if (it != byName.end() && it->second->waypoints.size() > 1)
        {
            out << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"" << 1.5 * stroke
                << "\" stroke-linejoin=\"round\" points=\"";
            for (const Waypoint& wp : it->second->waypoints)
                out << wp.pose.position.x() << "," << wp.pose.position.y() << " ";
            out << "\"/>\n";
        }
        if (options.showFootprints)
        {
            footprint(out, robot.geometry, scenario.dimension, robot.start, colour, false, stroke);
            footprint(out, robot.geometry, scenario.dimension, robot.goal, colour, true, stroke);
        }
        out << "</g>\n";
    }
    out << "</g>\n</svg>\n";
}

void writePlanSvg(const Scenario& scenario, const Plan& plan, const std::string& path,
                  const PlanSvgOptions& options)
{
    std::ofstream out(path);
    if (!out)
        throw std::runtime_error(path + ": cannot open for writing");
    writePlanSvg(scenario, plan, out, options);
    if (!out)
        throw std::runtime_error(path + ": write failed");
}
}  // namespace ompl_cdr
