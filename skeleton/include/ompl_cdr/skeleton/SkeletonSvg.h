#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "ompl_cdr/skeleton/Skeleton.h"
#include "ompl_cdr/skeleton/Workspace.h"

namespace ompl_cdr::skeleton
{
class QuerySkeleton;

/// \brief A circle drawn on top of the picture (e.g. a robot's start or goal).
struct SvgMarker
{
    Eigen::Vector3d position{Eigen::Vector3d::Zero()};
    double radius{0.1};          ///< metres
    std::string color{"black"};  ///< any SVG colour
    bool filled{true};
    std::string label;  ///< drawn next to the circle if not empty
};

/// \brief What SkeletonSvg draws and how.
struct SkeletonSvgOptions
{
    double pixelsPerMetre{0.0};  ///< 0: scale so the picture is about 1000 px wide
    double strokePixels{3.0};    ///< skeleton line width
    bool drawVertices{true};
    /// Edges narrower than this are drawn dashed red (e.g. the robot's diameter); 0 disables.
    double highlightNarrowerThan{0.0};
    /// If set, its edges are drawn as arrows over the skeleton (the query skeleton of DR-RRT).
    const QuerySkeleton* query{nullptr};
    std::vector<SvgMarker> markers;
    std::string title;
};

/// \brief An SVG picture of the workspace (bounds, obstacles; a 3D workspace seen from above) and the
/// skeleton, each edge coloured by its width on a colour scale shown in a legend.
std::string skeletonSvg(const Workspace& workspace, const Skeleton& skeleton,
                        const SkeletonSvgOptions& options = {});

/// \brief Writes skeletonSvg() to \a path. Throws std::runtime_error if the file cannot be written.
void writeSkeletonSvg(const std::string& path, const Workspace& workspace, const Skeleton& skeleton,
                      const SkeletonSvgOptions& options = {});
}  // namespace ompl_cdr::skeleton
