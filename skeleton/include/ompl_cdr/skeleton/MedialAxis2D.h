#pragma once

#include <cstddef>
#include <stdexcept>

#include "ompl_cdr/skeleton/Skeleton.h"
#include "ompl_cdr/skeleton/Termination.h"
#include "ompl_cdr/skeleton/Workspace.h"

namespace ompl_cdr::skeleton
{
/// \brief Parameters of MedialAxis2D.
struct MedialAxis2DOptions
{
    /// Grid the geometry is snapped to (Boost.Polygon works on integers), metres. Coarsened
    /// automatically when the workspace is too large for 2^28 grid steps.
    double resolution{1e-4};
    /// Largest distance between a sampled parabolic arc and the true arc, and largest error of the
    /// linearly interpolated clearance between polyline points, metres.
    double arcTolerance{1e-3};
    /// Dead ends with clearance at most this are spurs into corners and are pruned, metres.
    double spurClearance{1e-3};
    /// Edges narrower than this (2 x minimum clearance) are removed after spur pruning, metres;
    /// e.g. a robot's diameter. 0 keeps all.
    double minWidth{0.0};
    /// Asked between the steps and every 1024 Voronoi edges; true stops compute() (SkeletonTerminated).
    TerminationCheck terminate;
};

/// \brief Numbers describing one MedialAxis2D::compute() run.
struct MedialAxis2DStats
{
    std::size_t freeRegions{0};    ///< connected regions of free space
    std::size_t holes{0};          ///< obstacle holes inside them (the cycle rank to expect)
    std::size_t inputSegments{0};  ///< free-space boundary segments after the obstacle union
    std::size_t voronoiEdges{0};   ///< Voronoi edges (each twin pair once)
    std::size_t keptEdges{0};      ///< primary, finite Voronoi edges inside free space
    double resolution{0.0};        ///< snapping grid used
    double unionSeconds{0.0};      ///< obstacle union and boundary extraction
    double voronoiSeconds{0.0};    ///< Boost.Polygon Voronoi construction
    double graphSeconds{0.0};      ///< filtering, sampling, merging, pruning
};

/// \brief The medial axis (generalized Voronoi diagram) of a 2D workspace's free space, as a Skeleton.
///
/// Free space = bounds minus the union of the box and polygon obstacles (obstacles may overlap each
/// other and the bounds). Its boundary is snapped to a grid and handed to Boost.Polygon's segment
/// Voronoi diagram; secondary and infinite edges and edges outside free space are dropped, parabolic
/// arcs are sampled, degree-2 chains merged, spurs into corners pruned, and optionally narrow edges
/// removed. Every polyline point and vertex carries its clearance (distance to the nearest boundary).
/// The result is in canonical order, so the same geometry gives the same skeleton.
class MedialAxis2D
{
public:
    explicit MedialAxis2D(const MedialAxis2DOptions& options = {}) : options_(options) {}

    /// \brief Computes the skeleton. Throws std::invalid_argument for a workspace that is not 2D, has
    /// empty bounds, a polygon with fewer than 3 vertices, or non-finite coordinates.
    Skeleton compute(const Workspace& workspace, MedialAxis2DStats* stats = nullptr) const;

    const MedialAxis2DOptions& options() const { return options_; }

private:
    MedialAxis2DOptions options_;
};

/// \brief Shorthand for MedialAxis2D(options).compute(workspace).
Skeleton computeMedialAxis2D(const Workspace& workspace, const MedialAxis2DOptions& options = {});
}  // namespace ompl_cdr::skeleton
