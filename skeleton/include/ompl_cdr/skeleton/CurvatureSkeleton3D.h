#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <stdexcept>
#include <utility>
#include <vector>

#include "ompl_cdr/skeleton/Skeleton.h"
#include "ompl_cdr/skeleton/Termination.h"
#include "ompl_cdr/skeleton/Workspace.h"

// The 3D workspace skeleton by CGAL's mean-curvature-flow skeletonization. Part of the target
// ompl_cdr::skeleton_cgal, which links GPL-3 CGAL packages (Nef_3, Surface_mesh_skeletonization,
// Polygon_mesh_processing): whatever links it is GPL-3.

namespace ompl_cdr::skeleton
{
/// \brief Parameters of computeCurvatureSkeleton3D().
struct CurvatureSkeletonOptions
{
    // ---- free-space surface ----
    /// Edge length of the isotropic remeshing; 0 derives it from \a targetVertices.
    double targetEdgeLength{0.0};
    /// With targetEdgeLength = 0: the number of surface vertices to aim for before narrow passages are
    /// refined (MCF time grows with the vertex count).
    std::size_t targetVertices{3000};
    /// Narrow passages are remeshed finer, at this fraction of their width (measured from each face
    /// straight across the free space), so that MCF has enough vertices around their cross-section;
    /// at most four times finer than targetEdgeLength. <= 0 keeps the mesh uniform.
    double narrowEdgeToWidth{0.2};
    unsigned remeshIterations{3};
    /// Dihedral angle (degrees) above which a surface edge is a sharp feature kept by the remeshing.
    double sharpEdgeAngle{60.0};

    // ---- mean curvature flow (CGAL's defaults) ----
    double qualitySpeedTradeoff{0.1};           ///< w_H
    bool mediallyCentered{true};                ///< attract to Voronoi poles (needed for clearance)
    double mediallyCenteredSpeedTradeoff{0.2};  ///< w_M
    std::size_t maxIterations{500};
    double areaVariationFactor{1e-4};
    /// MCF's local remeshing collapses edges shorter than this; 0 = CGAL's 0.002 x bbox diagonal.
    double minEdgeLength{0.0};
    double maxTriangleAngle{110.0};  ///< degrees

    // ---- turning the curve skeleton into a Skeleton ----
    /// Dead-end branches shorter than this x the clearance at their junction are MCF artefacts
    /// (ridges into corners) and are removed.
    double spurLengthFactor{1.0};
    /// Move every polyline point across the curve's direction to the locally widest place, and each
    /// junction to where its branches' centre lines meet (the mean-curvature skeleton is only
    /// approximately medial, and its junctions lean towards the thinner branch).
    bool recenter{true};
    /// Dead ends end where the clearance falls below this fraction of the passage's half width (the
    /// largest clearance near the dead end): MCF tips that run on towards an end wall are cut back
    /// there (so the edge keeps the passage's width), tips that stop short are extended along the
    /// ridge of the clearance up to there (a tunnel's skeleton reaches about half its width from
    /// the end). <= 0 or >= 1 leaves the tips as MCF made them.
    double deadEndClearanceRatio{0.98};
    /// Largest spacing between polyline points; 0 = half the remeshing edge length.
    double sampleSpacing{0.0};

    /// When the result would leave free space or miss a component (a mesh too coarse for some passage),
    /// try again with the edge lengths times retryEdgeFactor, up to maxAttempts runs in all.
    std::size_t maxAttempts{3};
    double retryEdgeFactor{0.7};

    // ---- inputs MCF cannot take ----
    /// A free space in several components: false throws, true skeletonizes each one.
    bool allowDisconnected{false};

    /// Asked between the steps and after every flow iteration; true stops the computation
    /// (SkeletonTerminated).
    TerminationCheck terminate;
};

/// \brief Numbers describing one run of computeCurvatureSkeleton3D().
struct CurvatureSkeletonStats
{
    std::size_t freeComponents{0};
    std::size_t attempts{0};         ///< remesh-and-flow runs (more than one when a coarser mesh failed)
    std::size_t surfaceVertices{0};  ///< after remeshing, all components
    std::size_t surfaceFaces{0};
    double edgeLength{0.0};        ///< the remeshing target used
    double narrowEdgeLength{0.0};  ///< the finer target of the narrow passages (0: none refined)
    std::size_t narrowFaces{0};    ///< faces in narrow passages, remeshed finer
    std::size_t mcfIterations{0};  ///< the largest over components
    std::size_t curvePoints{0};    ///< points of the raw MCF curve skeleton
    double booleanSeconds{0.0};
    double remeshSeconds{0.0};
    double mcfSeconds{0.0};
    double graphSeconds{0.0};
};

/// \brief The free space is one MCF cannot take (a floating obstacle, several components, empty),
/// or the flow produced something that is not a skeleton of it. what() says which.
class CurvatureSkeletonError : public std::runtime_error
{
public:
    using std::runtime_error::runtime_error;
};

/// \brief The mean-curvature-flow skeleton of a 3D workspace's free space (bounds minus the union of
/// the box obstacles): Nef booleans, isotropic remeshing, CGAL's Mean_curvature_flow_skeletonization,
/// then a Skeleton with vertices at junctions and dead ends and the clearance at every point.
/// Throws CurvatureSkeletonError for a free space with an inner void (an obstacle touching neither
/// the bounds nor an obstacle that does), in several components (unless allowDisconnected), or
/// empty; std::invalid_argument if \a workspace is not 3D. Deterministic.
Skeleton computeCurvatureSkeleton3D(const Workspace& workspace, const CurvatureSkeletonOptions& options = {},
                                    CurvatureSkeletonStats* stats = nullptr);

/// \brief A raw curve skeleton: points and the undirected segments between them.
struct CurveGraph
{
    std::vector<Eigen::Vector3d> points;
    std::vector<std::pair<std::size_t, std::size_t>> segments;
};

/// \brief Turns a raw curve skeleton of \a workspace's free space into a Skeleton: degree-2 chains
/// merged into polyline edges, short spurs pruned, points recentred, dead ends extended, polylines
/// resampled so that consecutive points' clearance balls overlap, clearance from Workspace::clearance.
/// Throws CurvatureSkeletonError if a point cannot be placed in free space. Does not use CGAL.
Skeleton curveGraphToSkeleton(const Workspace& workspace, const CurveGraph& graph,
                              const CurvatureSkeletonOptions& options = {});
}  // namespace ompl_cdr::skeleton
