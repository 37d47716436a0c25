#include "ompl_cdr/planners/SkeletonRoadmap.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ompl_cdr::planners
{
namespace
{
struct Attachment
{
    bool onSkeleton{false};
    std::size_t vertex{0};  ///< refined-skeleton vertex when onSkeleton
    Eigen::Vector3d position{Eigen::Vector3d::Zero()};
    double radius{0.0};
};
}  // namespace

SkeletonRoadmap::SkeletonRoadmap(const skeleton::Skeleton& skeleton,
                                 const std::vector<Eigen::Vector3d>& starts,
                                 const std::vector<Eigen::Vector3d>& goals, const std::vector<double>& radii,
                                 const SkeletonRoadmapOptions& options)
    : refined_(skeleton)
{
    const std::size_t n = radii.size();
    if (starts.size() != n || goals.size() != n)
        throw std::invalid_argument("SkeletonRoadmap: starts, goals and radii differ in size");
    if (skeleton.numEdges() == 0)
        throw std::invalid_argument("SkeletonRoadmap: the skeleton has no edges");
    double maxDiameter = 0.0;
    for (double r : radii)
        maxDiameter = std::max(maxDiameter, 2.0 * r);
    spacing_ = options.spacing > 0.0 ? options.spacing : 1.5 * maxDiameter;

    // 1. Put starts and goals near the skeleton onto it (split the nearest edge there), so a robot in a
    //    corridor sits on a roadmap vertex instead of beside the roadmap, where MAPF could not see it.
    std::vector<Attachment> attachments(2 * n);
    for (std::size_t k = 0; k < 2 * n; ++k)
    {
        const std::size_t robot = k % n;
        const Eigen::Vector3d& p = k < n ? starts[robot] : goals[robot];
        const double r = radii[robot];
        Attachment& a = attachments[k];
        a.position = p;
        a.radius = r;
        skeleton::Skeleton::VisibilityFn visible;
        if (options.segmentFree)
            visible = [&](const Eigen::Vector3d& from, const Eigen::Vector3d& to)
            { return options.segmentFree(from, to, r); };
        skeleton::SkeletonPoint point;
        if (!refined_.nearestPoint(p, 2.0 * r, visible, point))
            continue;  // attached by a spur below, or reported there
        const double snap = options.snapDistance > 0.0 ? options.snapDistance : r;
        if (point.distance > snap)
            continue;
        const skeleton::SkeletonEdge& edge = refined_.edge(point.edge);
        const double endSnap = 0.5 * r;
        a.onSkeleton = true;
        if (point.arcLength <= endSnap)
            a.vertex = edge.source;
        else if (point.arcLength >= edge.length() - endSnap)
            a.vertex = edge.target;
        else
            a.vertex = refined_.splitEdge(point.edge, point.arcLength);
    }

    // 2. Subdivide: n = floor(L / spacing) equal pieces (at least one), loops into at least three.
    for (std::size_t e = 0; e < refined_.numEdges(); ++e)
    {
        const skeleton::SkeletonEdge& edge = refined_.edge(e);
        const double length = edge.length();
        std::size_t pieces = static_cast<std::size_t>(std::floor(length / spacing_ + 1e-9));
        if (edge.source == edge.target)
            pieces = std::max<std::size_t>(pieces, 3);
        if (pieces >= 2 && length > 0.0)
            refined_.splitEdge(e, length / static_cast<double>(pieces));
    }

    // 3. The MAPF graph.
    auto capacity = [&](double width) { return options.shareWidth ? width : std::min(width, maxDiameter); };
    graphMutable_ = std::make_shared<mapf::Graph>();
    for (std::size_t v = 0; v < refined_.numVertices(); ++v)
    {
        graphMutable_->addVertex(capacity(2.0 * refined_.vertex(v).clearance));
        positions_.push_back(refined_.vertex(v).position);
    }
    for (std::size_t e = 0; e < refined_.numEdges(); ++e)
    {
        const skeleton::SkeletonEdge& edge = refined_.edge(e);
        if (edge.source == edge.target)
            continue;  // a zero-length loop left over: waiting is implicit
        graphMutable_->addEdge(static_cast<mapf::VertexId>(edge.source),
                               static_cast<mapf::VertexId>(edge.target), capacity(edge.width()),
                               edge.length());
        polylines_.push_back(edge.points);
    }

    // 4. Spurs for starts and goals off the skeleton: a private vertex at the point, joined to the nearest
    //    visible roadmap vertex wide enough for the robot. Coincident spur points share one vertex.
    std::vector<std::pair<Eigen::Vector3d, mapf::VertexId>> spurs;
    std::vector<mapf::VertexId> attached(2 * n);
    for (std::size_t k = 0; k < 2 * n; ++k)
    {
        const Attachment& a = attachments[k];
        if (a.onSkeleton)
        {
            attached[k] = static_cast<mapf::VertexId>(a.vertex);
            continue;
        }
        auto same =
            std::find_if(spurs.begin(), spurs.end(),
                         [&](const auto& s) { return (s.first - a.position).norm() <= 0.5 * a.radius; });
        if (same != spurs.end())
        {
            attached[k] = same->second;
            continue;
        }
        skeleton::Skeleton::VisibilityFn visible;
        if (options.segmentFree)
            visible = [&](const Eigen::Vector3d& from, const Eigen::Vector3d& to)
            { return options.segmentFree(from, to, a.radius); };
        std::size_t target = 0;
        if (!refined_.nearestVertex(a.position, 2.0 * a.radius, visible, target))
            throw std::invalid_argument("SkeletonRoadmap: robot " + std::to_string(k % n) + "'s " +
                                        (k < n ? "start" : "goal") +
                                        " sees no skeleton vertex wide enough for it");
        const Eigen::Vector3d& q = refined_.vertex(target).position;
        double clearance = refined_.vertex(target).clearance;
        if (options.clearance)
        {
            // The spur's narrowest point, sampled at a tenth of the robot radius.
            const double len = (q - a.position).norm();
            const int samples = std::max(1, static_cast<int>(std::ceil(len / (0.1 * a.radius))));
            for (int i = 0; i <= samples; ++i)
                clearance = std::min(
                    clearance, options.clearance(a.position + (q - a.position) * (double(i) / samples)));
        }
        const double pointClearance = options.clearance ? options.clearance(a.position) : clearance;
        const mapf::VertexId v = graphMutable_->addVertex(capacity(2.0 * pointClearance));
        positions_.push_back(a.position);
        graphMutable_->addEdge(v, static_cast<mapf::VertexId>(target), capacity(2.0 * clearance),
                               (q - a.position).norm());
        polylines_.push_back({a.position, q});
        spurs.emplace_back(a.position, v);
        attached[k] = v;
    }
    startVertex_.assign(attached.begin(), attached.begin() + n);
    goalVertex_.assign(attached.begin() + n, attached.end());
    graph_ = graphMutable_;
}

std::vector<Eigen::Vector3d> SkeletonRoadmap::polyline(mapf::EdgeId e, mapf::VertexId from) const
{
    std::vector<Eigen::Vector3d> points = polylines_[e];
    if (graph_->edgeSource(e) != from)
        std::reverse(points.begin(), points.end());
    return points;
}
}  // namespace ompl_cdr::planners
