#pragma once

#include <string>

#include "ompl_cdr/Scenario.h"
#include "ompl_cdr/skeleton/MedialAxis2D.h"
#include "ompl_cdr/skeleton/Skeleton.h"

namespace ompl_cdr
{
/// \brief How workspaceSkeleton() gets a scenario's skeleton.
struct WorkspaceSkeletonOptions
{
    /// Load the scenario's precomputed skeletonFile when it has one (false: always compute).
    bool usePrecomputed{true};
    /// Remove the parts of edges narrower than this (e.g. the robots' largest diameter) from the
    /// skeleton, loaded or computed; 0 keeps everything.
    double minWidth{0.0};
    /// Parameters of the 2D medial axis (its own minWidth is ignored: \a minWidth above applies).
    skeleton::MedialAxis2DOptions medialAxis;
    /// Asked during a computation (2D and 3D); true stops it with skeleton::SkeletonTerminated. Empty:
    /// never stops.
    skeleton::TerminationCheck terminate;
};

/// \brief Where a skeleton came from.
enum class SkeletonSource
{
    File,                ///< the scenario's precomputed skeletonFile
    MedialAxis2D,        ///< computed: 2D medial axis (Boost.Polygon Voronoi)
    CurvatureSkeleton3D  ///< computed: 3D mean-curvature-flow skeleton (CGAL)
};

/// \brief What workspaceSkeleton() did.
struct WorkspaceSkeletonInfo
{
    SkeletonSource source{SkeletonSource::MedialAxis2D};
    std::string file;     ///< the skeleton file, for SkeletonSource::File
    double seconds{0.0};  ///< wall time to load or compute (including minWidth pruning)
};

/// \brief The workspace skeleton of \a scenario: its precomputed skeletonFile if it has one (and
/// options.usePrecomputed), else computed from its workspace: the 2D medial axis for a 2D scenario,
/// the 3D mean-curvature skeleton for a 3D one (needs a build with OMPL_CDR_WITH_CGAL).
///
/// Throws ScenarioError (naming the scenario file) if the skeleton file cannot be read or its
/// dimension differs from the scenario's, if the workspace is invalid, or if a 3D skeleton is needed
/// in a build without CGAL or CGAL's method cannot take the free space.
skeleton::Skeleton workspaceSkeleton(const Scenario& scenario, const WorkspaceSkeletonOptions& options = {},
                                     WorkspaceSkeletonInfo* info = nullptr);

/// \brief The skeleton a planner computes from a bare workspace (no scenario): the 2D medial axis or the
/// 3D mean-curvature skeleton (needs CGAL), with the parts narrower than \a minWidth removed. Throws
/// std::invalid_argument for an invalid workspace or a 3D one in a build without CGAL, and
/// std::runtime_error when CGAL's method cannot take the free space.
skeleton::Skeleton computeWorkspaceSkeleton(const skeleton::Workspace& workspace, double minWidth);

/// \brief "file", "medial_axis_2d" or "curvature_skeleton_3d".
std::string toString(SkeletonSource source);
}  // namespace ompl_cdr
