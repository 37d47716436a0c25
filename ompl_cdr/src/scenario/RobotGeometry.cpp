#include "ompl_cdr/RobotGeometry.h"

#include <cmath>

namespace ompl_cdr
{
double RobotGeometry::boundingRadius(int dimension) const
{
    switch (shape)
    {
        case Shape::Disc:
        case Shape::Sphere:
            return radius;
        case Shape::Cylinder:
            // In 2D the cylinder stands on its axis: its footprint is the disc.
            return dimension == 2 ? radius : std::hypot(radius, 0.5 * length);
        case Shape::Box:
            return dimension == 2 ? std::hypot(halfExtents.x(), halfExtents.y()) : halfExtents.norm();
    }
    return radius;
}

bool RobotGeometry::rotationInvariant(int dimension) const
{
    switch (shape)
    {
        case Shape::Disc:
        case Shape::Sphere:
            return true;
        case Shape::Cylinder:
            // 2D robots only yaw about the cylinder axis.
            return dimension == 2;
        case Shape::Box:
            return false;
    }
    return false;
}
}  // namespace ompl_cdr
