#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "ompl_cdr/skeleton/Workspace.h"

namespace ompl_cdr
{
/// \brief The collision shape of a robot, in its body frame (centred at the robot's position).
struct RobotGeometry
{
    enum class Shape
    {
        Disc,      ///< 2D disc of \a radius
        Sphere,    ///< 3D sphere of \a radius
        Cylinder,  ///< axis along body z, \a radius and \a length (2D: acts as a disc of \a radius)
        Box        ///< \a halfExtents (2D: a rectangle of halfExtents.x, halfExtents.y)
    };
    Shape shape{Shape::Disc};
    double radius{0.0};
    double length{0.0};
    Eigen::Vector3d halfExtents{Eigen::Vector3d::Zero()};
    std::string urdf;  ///< the URDF file the shape came from, if any

    /// \brief Radius of the smallest ball (2D: disc) around the robot's position containing the robot.
    double boundingRadius(int dimension) const;
    /// \brief True if the robot's rotation cannot change what it occupies (disc, sphere, 2D cylinder).
    bool rotationInvariant(int dimension) const;
};

/// \brief A robot pose. 2D: position.x/y and yaw. 3D: position and orientation.
struct Pose
{
    Eigen::Vector3d position{Eigen::Vector3d::Zero()};
    double yaw{0.0};
    Eigen::Quaterniond orientation{Eigen::Quaterniond::Identity()};
};

/// \brief One robot of the team.
struct Robot
{
    std::string name;
    RobotGeometry geometry;
    double maxSpeed{1.0};  ///< m/s
    Pose start;
    Pose goal;
};

/// \brief A multi-robot planning problem as data: workspace, team, tolerances.
struct Scenario
{
    std::string name;
    std::string file;  ///< the file it was loaded from
    int dimension{2};  ///< 2 (SE2 robots) or 3 (SE3 robots)
    skeleton::Workspace workspace;
    std::vector<Robot> robots;
    double goalTolerance{0.05};               ///< per-robot position tolerance at the goal, metres
    std::optional<std::string> skeletonFile;  ///< a precomputed skeleton shipped with the scenario
    std::string description;                  ///< free text from the file, if any
    std::string family;                       ///< the family type when generated from a family, else empty
};

/// \brief Thrown for bad scenario input. what() names the file, the key and, where known, the line.
class ScenarioError : public std::runtime_error
{
public:
    using std::runtime_error::runtime_error;
};
}  // namespace ompl_cdr
