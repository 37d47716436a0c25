#pragma once

// Hand-made scenarios for the foundation tests (no YAML loader needed).

#include <Eigen/Geometry>
#include <string>

#include "ompl_cdr/Plan.h"
#include "ompl_cdr/Scenario.h"

namespace ompl_cdr::test
{
/// The file of the shipped scenario \a name (scenarios/NAME.yaml in the source tree).
inline std::string shippedScenario(const std::string& name)
{
    return std::string(OMPL_CDR_SOURCE_DIR) + "/scenarios/" + name + ".yaml";
}

inline RobotGeometry disc(double r)
{
    RobotGeometry g;
    g.shape = RobotGeometry::Shape::Disc;
    g.radius = r;
    return g;
}

inline RobotGeometry sphere(double r)
{
    RobotGeometry g;
    g.shape = RobotGeometry::Shape::Sphere;
    g.radius = r;
    return g;
}

inline RobotGeometry box(double hx, double hy, double hz = 0.1)
{
    RobotGeometry g;
    g.shape = RobotGeometry::Shape::Box;
    g.halfExtents = {hx, hy, hz};
    return g;
}

inline RobotGeometry cylinder(double r, double length)
{
    RobotGeometry g;
    g.shape = RobotGeometry::Shape::Cylinder;
    g.radius = r;
    g.length = length;
    return g;
}

inline Pose pose2(double x, double y, double yaw = 0.0)
{
    Pose p;
    p.position = {x, y, 0.0};
    p.yaw = yaw;
    p.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
    return p;
}

inline Pose pose3(double x, double y, double z, const Eigen::Quaterniond& q = Eigen::Quaterniond::Identity())
{
    Pose p;
    p.position = {x, y, z};
    p.orientation = q;
    return p;
}

inline Robot robot(const std::string& name, const RobotGeometry& g, const Pose& start, const Pose& goal,
                   double speed = 1.0)
{
    Robot r;
    r.name = name;
    r.geometry = g;
    r.maxSpeed = speed;
    r.start = start;
    r.goal = goal;
    return r;
}

inline skeleton::Box aabb(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi)
{
    skeleton::Box b;
    b.min = lo;
    b.max = hi;
    return b;
}

/// A 2D room [0, w] x [0, h] with no obstacles.
inline Scenario room2(double w, double h)
{
    Scenario s;
    s.name = "test_room";
    s.dimension = 2;
    s.workspace.dimension = 2;
    s.workspace.bounds = aabb({0, 0, 0}, {w, h, 0});
    return s;
}

/// A 3D room [0, a]^3 with no obstacles.
inline Scenario room3(double a)
{
    Scenario s;
    s.name = "test_room3";
    s.dimension = 3;
    s.workspace.dimension = 3;
    s.workspace.bounds = aabb({0, 0, 0}, {a, a, a});
    return s;
}

/// A timed straight-line trajectory through \a poses at constant \a speed.
inline RobotPlan trajectory(const std::string& name, const std::vector<Pose>& poses, double speed = 1.0,
                            double startTime = 0.0)
{
    RobotPlan r;
    r.name = name;
    double t = startTime;
    for (std::size_t k = 0; k < poses.size(); ++k)
    {
        if (k > 0)
            t += (poses[k].position - poses[k - 1].position).norm() / speed;
        r.waypoints.push_back({t, poses[k]});
    }
    return r;
}

/// A plan from trajectories; the makespan is the last waypoint time.
inline Plan planOf(const Scenario& s, std::vector<RobotPlan> robots)
{
    Plan p;
    p.scenario = s.name;
    p.dimension = s.dimension;
    p.robots = std::move(robots);
    p.makespan = p.lastWaypointTime();
    return p;
}
}  // namespace ompl_cdr::test
