#pragma once

#include <Eigen/Core>
#include <string>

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
}  // namespace ompl_cdr
