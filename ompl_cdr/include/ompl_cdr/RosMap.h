#pragma once

#include <Eigen/Core>
#include <string>

#include "ompl_cdr/OccupancyGrid.h"

namespace ompl_cdr
{
/// \brief The keys of a ROS map_server / nav2 map.yaml.
struct RosMapInfo
{
    std::string image;       ///< the image file, resolved against the yaml's folder
    double resolution{0.0};  ///< metres per pixel
    Eigen::Vector3d origin{
        Eigen::Vector3d::Zero()};  ///< x, y of the lower-left pixel's corner, yaw (must be 0)
    bool negate{false};            ///< true: white is occupied
    double occupiedThresh{0.65};   ///< occupancy above this is occupied
    double freeThresh{0.196};      ///< occupancy below this is free
    std::string mode{"trinary"};   ///< trinary or scale (raw is refused)
};

/// \brief Reads a map.yaml (image, resolution, origin, negate, occupied_thresh, free_thresh, mode). Throws
/// ScenarioError "file:line:column: key: reason" for a missing or unknown key, a bad value, thresholds
/// outside [0, 1] or free_thresh >= occupied_thresh, a rotated origin, or mode raw.
RosMapInfo readRosMapInfo(const std::string& yamlFile);

/// \brief A ROS occupancy map as a grid: a pixel is free when its occupancy, (255 − p)/255 (p/255 with
/// negate), is below free_thresh; occupied and unknown pixels are blocked. In scale mode pixels between
/// the thresholds (partly occupied) and transparent pixels are blocked too. Reads PGM (P5, P2) and PNG.
/// Throws ScenarioError naming the file (and line or field) for any bad input.
OccupancyGrid loadRosMap(const std::string& yamlFile);
}  // namespace ompl_cdr
