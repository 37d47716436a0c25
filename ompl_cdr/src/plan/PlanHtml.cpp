#include "ompl_cdr/PlanHtml.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "PlanViewerTemplate.h"  // generated from ompl_cdr/viewer/plan_viewer.html
#include "detail/RobotColour.h"

namespace ompl_cdr
{
namespace
{
constexpr double angleQuantum = 1e-4;  // radians (yaw) or quaternion components
constexpr const char* dataMarker = "/*PLAN_DATA*/";

long long quantise(double value, double quantum)
{
    return std::llround(value / quantum);
}

double wrapAngle(double a)
{
    return std::remainder(a, 2.0 * M_PI);
}

std::string jsonString(const std::string& text)
{
    std::ostringstream out;
    out << '"';
    for (unsigned char c : text)
    {
        if (c == '"' || c == '\\')
            out << '\\' << c;
        else if (c < 0x20 || c == '<' || c == '>' || c == '&')  // no "</script>" inside the data block
            out << "\\u" << std::hex << std::setw(4) << std::setfill('0') << static_cast<int>(c) << std::dec;
        else
            out << c;
    }
    out << '"';
    return out.str();
}

/// Integers as a JSON array of differences from the value \a stride places earlier: small numbers, short
/// text.
void writeDeltas(std::ostream& out, const std::vector<long long>& values, std::size_t stride)
{
    out << '[';
    for (std::size_t i = 0; i < values.size(); ++i)
        out << (i ? "," : "") << values[i] - (i >= stride ? values[i - stride] : 0);
    out << ']';
}

/// True if waypoint \a b lies on the plan's motion from \a a to \a c: then dropping it changes nothing.
bool onMotion(const Waypoint& a, const Waypoint& b, const Waypoint& c, int dimension, bool withRotation,
              double positionTolerance)
{
    const double span = c.time - a.time;
    const double s = span > 0.0 ? (b.time - a.time) / span : 0.0;
    if (span <= 0.0 && (a.pose.position - b.pose.position).norm() > positionTolerance)
        return false;
    const Eigen::Vector3d expected = a.pose.position + s * (c.pose.position - a.pose.position);
    if ((expected - b.pose.position).norm() > positionTolerance)
        return false;
    if (!withRotation)
        return true;
    if (dimension == 2)
    {
        const double yaw = a.pose.yaw + s * wrapAngle(c.pose.yaw - a.pose.yaw);
        return std::abs(wrapAngle(yaw - b.pose.yaw)) <= angleQuantum * 0.01;
    }
    const Eigen::Quaterniond q = a.pose.orientation.slerp(s, c.pose.orientation);
    return q.angularDistance(b.pose.orientation) <= angleQuantum * 0.01;
}

/// Indices of the waypoints the viewer needs: the ends and every corner of the motion.
std::vector<std::size_t> keptWaypoints(const RobotPlan& robot, int dimension, bool withRotation,
                                       double positionTolerance)
{
    const auto& w = robot.waypoints;
    std::vector<std::size_t> kept;
    for (std::size_t i = 0; i < w.size(); ++i)
        if (i == 0 || i + 1 == w.size() ||
            !onMotion(w[i - 1], w[i], w[i + 1], dimension, withRotation, positionTolerance))
            kept.push_back(i);
    return kept;
}

void checkPlanMatchesScenario(const Scenario& scenario, const Plan& plan)
{
    if (plan.dimension != scenario.dimension)
        throw std::invalid_argument("the plan is " + std::to_string(plan.dimension) + "D, the scenario " +
                                    std::to_string(scenario.dimension) + "D");
    if (plan.robots.size() != scenario.robots.size())
        throw std::invalid_argument("the plan has " + std::to_string(plan.robots.size()) +
                                    " robots, the scenario " + std::to_string(scenario.robots.size()));
    for (std::size_t i = 0; i < plan.robots.size(); ++i)
        if (plan.robots[i].waypoints.empty())
            throw std::invalid_argument("robot '" + plan.robots[i].name + "' has no waypoints");
        else if (plan.robots[i].name != scenario.robots[i].name)
            throw std::invalid_argument("robot " + std::to_string(i + 1) + " is '" + plan.robots[i].name +
                                        "' in the plan but '" + scenario.robots[i].name +
                                        "' in the scenario");
}

const char* shapeName(RobotGeometry::Shape shape)
{
    switch (shape)
    {
        case RobotGeometry::Shape::Disc:
            return "disc";
        case RobotGeometry::Shape::Sphere:
            return "sphere";
        case RobotGeometry::Shape::Cylinder:
            return "cylinder";
        case RobotGeometry::Shape::Box:
            return "box";
    }
    return "disc";
}

/// Writes the plan data of the page: geometry, shared time table, per-robot waypoints (see writePlanHtml).
class DataWriter
{
public:
    DataWriter(const Scenario& scenario, const Plan& plan, const PlanHtmlOptions& options, std::ostream& out)
        : scenario_(scenario), plan_(plan), options_(options), out_(out), dim_(scenario.dimension)
    {
    }

    void write()
    {
        selectWaypoints();
        out_ << std::setprecision(10)
             << "{\"title\":" << jsonString(options_.title.empty() ? scenario_.name : options_.title)
             << ",\"scenario\":" << jsonString(scenario_.name) << ",\"dimension\":" << dim_
             << ",\"makespan\":" << plan_.makespan << ",\"q\":" << options_.positionQuantum
             << ",\"qt\":" << options_.timeQuantum << ",\"qa\":" << angleQuantum;
        writeWorkspace();
        writeSkeleton();
        out_ << ",\"times\":";
        writeDeltas(out_, times_, 1);
        out_ << ",\"robots\":[";
        for (std::size_t i = 0; i < plan_.robots.size(); ++i)
            writeRobot(i);
        out_ << "]}";
    }

private:
    long long q(double v) const { return quantise(v, options_.positionQuantum); }

    void box(const skeleton::Box& b)
    {
        out_ << "[" << q(b.min.x()) << "," << q(b.min.y()) << "," << (dim_ == 3 ? q(b.min.z()) : 0) << ","
             << q(b.max.x()) << "," << q(b.max.y()) << "," << (dim_ == 3 ? q(b.max.z()) : 0) << "]";
    }

    void writeWorkspace()
    {
        out_ << ",\"bounds\":";
        box(scenario_.workspace.bounds);
        out_ << ",\"boxes\":[";
        for (std::size_t i = 0; i < scenario_.workspace.boxes.size(); ++i)
        {
            out_ << (i ? "," : "");
            box(scenario_.workspace.boxes[i]);
        }
        out_ << "],\"polygons\":[";
        for (std::size_t i = 0; i < scenario_.workspace.polygons.size(); ++i)
        {
            out_ << (i ? ",[" : "[");
            const auto& v = scenario_.workspace.polygons[i].vertices;
            for (std::size_t k = 0; k < v.size(); ++k)
                out_ << (k ? "," : "") << q(v[k].x()) << "," << q(v[k].y());
            out_ << "]";
        }
        out_ << "]";
    }

    void writeSkeleton()
    {
        out_ << ",\"skeleton\":[";
        if (options_.skeleton)
        {
            const auto& edges = options_.skeleton->edges();
            for (std::size_t e = 0; e < edges.size(); ++e)
            {
                std::vector<long long> flat;
                for (const auto& p : edges[e].points)
                    for (int d = 0; d < dim_; ++d)
                        flat.push_back(q(p[d]));
                out_ << (e ? "," : "");
                writeDeltas(out_, flat, dim_);
            }
        }
        out_ << "]";
    }

    void selectWaypoints()
    {
        kept_.resize(plan_.robots.size());
        for (std::size_t i = 0; i < plan_.robots.size(); ++i)
        {
            kept_[i] = keptWaypoints(plan_.robots[i], dim_, withRotation(i), 0.01 * options_.positionQuantum);
            for (std::size_t k : kept_[i])
                times_.push_back(quantise(plan_.robots[i].waypoints[k].time, options_.timeQuantum));
        }
        std::sort(times_.begin(), times_.end());
        times_.erase(std::unique(times_.begin(), times_.end()), times_.end());
    }

    bool withRotation(std::size_t i) const { return !scenario_.robots[i].geometry.rotationInvariant(dim_); }

    void writeRobot(std::size_t i)
    {
        const Robot& robot = scenario_.robots[i];
        const RobotGeometry& g = robot.geometry;
        out_ << (i ? "," : "") << "{\"name\":" << jsonString(robot.name) << ",\"colour\":\""
             << detail::robotColour(i) << "\",\"shape\":\"" << shapeName(g.shape)
             << "\",\"radius\":" << q(g.radius) << ",\"length\":" << q(g.length) << ",\"half\":["
             << q(g.halfExtents.x()) << "," << q(g.halfExtents.y()) << "," << q(g.halfExtents.z()) << "]";
        std::vector<long long> timeIndex, position, rotation;
        Eigen::Quaterniond previous = Eigen::Quaterniond::Identity();
        double previousYaw = 0.0;
        for (std::size_t k : kept_[i])
        {
            const Waypoint& w = plan_.robots[i].waypoints[k];
            const long long t = quantise(w.time, options_.timeQuantum);
            timeIndex.push_back(std::lower_bound(times_.begin(), times_.end(), t) - times_.begin());
            for (int d = 0; d < dim_; ++d)
                position.push_back(q(w.pose.position[d]));
            if (!withRotation(i))
                continue;
            if (dim_ == 2)
            {
                // Unwrapped: consecutive yaws differ by the shortest turn, so the page interpolates linearly.
                previousYaw =
                    rotation.empty() ? w.pose.yaw : previousYaw + wrapAngle(w.pose.yaw - previousYaw);
                rotation.push_back(quantise(previousYaw, angleQuantum));
                continue;
            }
            // The same hemisphere as the previous one: small differences, and slerp takes the short way.
            Eigen::Quaterniond o = w.pose.orientation.normalized();
            if (!rotation.empty() && o.dot(previous) < 0.0)
                o.coeffs() = -o.coeffs();
            previous = o;
            for (double c : {o.w(), o.x(), o.y(), o.z()})
                rotation.push_back(quantise(c, angleQuantum));
        }
        out_ << ",\"ti\":";
        writeDeltas(out_, timeIndex, 1);
        out_ << ",\"p\":";
        writeDeltas(out_, position, dim_);
        if (withRotation(i))
        {
            out_ << ",\"a\":";
            writeDeltas(out_, rotation, dim_ == 2 ? 1 : 4);
        }
        out_ << "}";
    }

    const Scenario& scenario_;
    const Plan& plan_;
    const PlanHtmlOptions& options_;
    std::ostream& out_;
    const int dim_;
    std::vector<std::vector<std::size_t>> kept_;
    std::vector<long long> times_;
};
}  // namespace

void writePlanHtml(const Scenario& scenario, const Plan& plan, std::ostream& out,
                   const PlanHtmlOptions& options)
{
    checkPlanMatchesScenario(scenario, plan);
    if (!(options.positionQuantum > 0.0) || !(options.timeQuantum > 0.0))
        throw std::invalid_argument("PlanHtmlOptions: the quanta must be positive");
    const std::string page = detail::planViewerTemplate;
    const auto marker = page.find(dataMarker);
    if (marker == std::string::npos)
        throw std::logic_error("the viewer template has no data marker");
    out << page.substr(0, marker);
    DataWriter(scenario, plan, options, out).write();
    out << page.substr(marker + std::string(dataMarker).size());
}

void writePlanHtml(const Scenario& scenario, const Plan& plan, const std::string& path,
                   const PlanHtmlOptions& options)
{
    std::ofstream out(path);
    if (!out)
        throw std::runtime_error(path + ": cannot open for writing");
    writePlanHtml(scenario, plan, out, options);
    if (!out)
        throw std::runtime_error(path + ": write failed");
}
}  // namespace ompl_cdr
