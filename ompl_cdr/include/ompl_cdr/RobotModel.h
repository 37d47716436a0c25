#pragma once

#include <string>

#include "ompl_cdr/Scenario.h"

namespace ompl_cdr
{
/// \brief Reads a robot's collision shape from a URDF file with urdfdom.
///
/// The robot frame is the URDF root link; its single <collision> element must be a cylinder, box or
/// sphere whose origin has no rotation and no offset (in 2D a z offset is allowed: it does not change
/// the footprint). A sphere becomes a Disc in 2D and a Sphere in 3D. Throws ScenarioError whose message
/// starts with the URDF path and says what is wrong.
RobotGeometry loadUrdfGeometry(const std::string& path, int dimension);
}  // namespace ompl_cdr
