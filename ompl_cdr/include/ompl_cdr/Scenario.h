#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "ompl_cdr/RobotGeometry.h"
#include "ompl_cdr/skeleton/Workspace.h"

namespace ompl_cdr
{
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
