#pragma once

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <vector>

#include "ompl_cdr/mapf/ConflictAnnotations.h"
#include "ompl_cdr/mapf/Graph.h"

namespace ompl_cdr
{
/// \brief Conflict annotations of a roadmap from geometry, as in Hönig et al. 2018: robots are discs
/// (2D) or spheres (3D) of one radius per class; a robot at a vertex occupies its disc, a robot on an edge
/// (from t to t + 1) the disc swept along the straight edge. Two elements conflict for classes a and b
/// when those regions overlap: the distance between the points / segments is at most r_a + r_b. The
/// regions do not depend on when within a step a robot is where, so a plan without annotated conflicts is
/// collision-free for any timing of the steps (in particular the lockstep one of a composite path).
class RoadmapAnnotator
{
public:
    /// \brief \a positions[v] is vertex v of \a graph (which must outlive the annotator); \a radii[c] is
    /// the radius of robot class c (grown by whatever margin the checks use).
    RoadmapAnnotator(const mapf::Graph& graph, std::vector<Eigen::Vector3d> positions,
                     std::vector<double> radii);

    /// \brief Every conflicting pair, for every pair of classes; nothing if \a stop returned true first
    /// (it is polled once per vertex and per edge).
    std::optional<mapf::ConflictAnnotations> annotate(const std::function<bool()>& stop = {}) const;

    /// \brief The geometric predicates annotate() applies.
    bool vertexVertex(mapf::VertexId u, mapf::ClassId a, mapf::VertexId v, mapf::ClassId b) const;
    bool vertexEdge(mapf::VertexId u, mapf::ClassId a, mapf::EdgeId e, mapf::ClassId b) const;
    bool edgeEdge(mapf::EdgeId e, mapf::ClassId a, mapf::EdgeId f, mapf::ClassId b) const;

    /// \brief Distance from \a p to the segment \a a - \a b.
    static double pointSegmentDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                       const Eigen::Vector3d& b);
    /// \brief Distance between the segments \a p0 - \a p1 and \a q0 - \a q1.
    static double segmentDistance(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                  const Eigen::Vector3d& q0, const Eigen::Vector3d& q1);

private:
    double reach(mapf::ClassId a, mapf::ClassId b) const { return radii_[a] + radii_[b]; }
    /// Whether the bounding boxes of edge \a e and \a f (or vertex positions) are within \a d.
    bool boxesNear(const Eigen::Vector3d& minA, const Eigen::Vector3d& maxA, const Eigen::Vector3d& minB,
                   const Eigen::Vector3d& maxB, double d) const;

    const mapf::Graph& graph_;
    std::vector<Eigen::Vector3d> positions_;
    std::vector<double> radii_;
    std::vector<Eigen::Vector3d> edgeMin_;
    std::vector<Eigen::Vector3d> edgeMax_;
};
}  // namespace ompl_cdr
