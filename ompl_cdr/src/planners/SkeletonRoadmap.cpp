#include "ompl_cdr/planners/SkeletonRoadmap.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace ompl_cdr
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
    : refined_(skeleton.simplified())
{
    // Simplified first: vertices only at junctions and dead ends, so that the subdivision below does not
    // leave short pieces next to degree-2 vertices of the input (robots on both ends of a piece shorter
    // than a diameter would touch while MAPF thinks them apart).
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

    // 3. Contract pieces shorter than a diameter (left between a split point and a junction): robots on
    //    both ends would touch while MAPF sees two separate places. The kept end is a start/goal vertex if
    //    either is one, else the one of higher degree; the other end's edges are extended to it.
    const std::size_t nv = refined_.numVertices();
    std::vector<char> fixed(nv, 0);
    for (const Attachment& a : attachments)
        if (a.onSkeleton)
            fixed[a.vertex] = 1;
    struct Piece
    {
        std::size_t u, v;
        std::vector<Eigen::Vector3d> points;
        std::vector<double> clearances;
        bool alive{true};
    };
    std::vector<Piece> pieces;
    for (const auto& e : refined_.edges())
        pieces.push_back(Piece{e.source, e.target, e.points, e.clearances});
    std::vector<std::size_t> degree(nv, 0);
    for (const Piece& p : pieces)
    {
        ++degree[p.u];
        ++degree[p.v];
    }
    std::vector<std::size_t> alias(nv);
    for (std::size_t v = 0; v < nv; ++v)
        alias[v] = v;
    auto pieceLength = [](const Piece& p)
    {
        double l = 0.0;
        for (std::size_t i = 1; i < p.points.size(); ++i)
            l += (p.points[i] - p.points[i - 1]).norm();
        return l;
    };
    for (std::size_t k = 0; k < pieces.size(); ++k)
    {
        Piece& short_ = pieces[k];
        if (!short_.alive || short_.u == short_.v || pieceLength(short_) >= maxDiameter * 1.05)
            continue;
        if (fixed[short_.u] && fixed[short_.v])
            continue;
        // Dead-end pieces stay: a short spur is often the only place where robots can pass each other.
        if (degree[short_.u] == 1 || degree[short_.v] == 1)
            continue;
        const bool keepU = fixed[short_.u] || (!fixed[short_.v] && degree[short_.u] >= degree[short_.v]);
        const std::size_t keep = keepU ? short_.u : short_.v;
        const std::size_t gone = keepU ? short_.v : short_.u;
        // The short piece travelled from gone to keep.
        std::vector<Eigen::Vector3d> bridge = short_.points;
        std::vector<double> bridgeClear = short_.clearances;
        if (keepU)  // stored u -> v is keep -> gone
        {
            std::reverse(bridge.begin(), bridge.end());
            std::reverse(bridgeClear.begin(), bridgeClear.end());
        }
        short_.alive = false;
        for (Piece& p : pieces)
        {
            if (!p.alive)
                continue;
            if (p.u == gone)
            {
                // gone -> ... becomes keep -> gone -> ...
                std::vector<Eigen::Vector3d> pts(bridge.rbegin(), bridge.rend());
                std::vector<double> cl(bridgeClear.rbegin(), bridgeClear.rend());
                pts.insert(pts.end(), p.points.begin() + 1, p.points.end());
                cl.insert(cl.end(), p.clearances.begin() + 1, p.clearances.end());
                p.points = std::move(pts);
                p.clearances = std::move(cl);
                p.u = keep;
            }
            if (p.v == gone)
            {
                // ... -> gone becomes ... -> gone -> keep
                p.points.insert(p.points.end(), bridge.begin() + 1, bridge.end());
                p.clearances.insert(p.clearances.end(), bridgeClear.begin() + 1, bridgeClear.end());
                p.v = keep;
            }
            if (p.u == p.v)
                p.alive = false;  // a parallel twin of the contracted piece: a loop now, drop it
        }
        degree[keep] += degree[gone] - 2;
        alias[gone] = keep;
    }
    for (std::size_t v = 0; v < nv; ++v)
        while (alias[alias[v]] != alias[v])
            alias[v] = alias[alias[v]];
    for (Attachment& a : attachments)
        if (a.onSkeleton)
            a.vertex = alias[a.vertex];

    // 4. The MAPF graph over the surviving vertices.
    auto capacity = [&](double width) { return options.shareWidth ? width : std::min(width, maxDiameter); };
    graphMutable_ = std::make_shared<mapf::Graph>();
    std::vector<mapf::VertexId> id(nv, mapf::kNoVertex);
    for (std::size_t v = 0; v < nv; ++v)
    {
        if (alias[v] != v)
            continue;
        id[v] = graphMutable_->addVertex(capacity(2.0 * refined_.vertex(v).clearance));
        positions_.push_back(refined_.vertex(v).position);
    }
    for (const Piece& p : pieces)
    {
        if (!p.alive || p.u == p.v)
            continue;
        double minClear = std::numeric_limits<double>::infinity();
        for (double c : p.clearances)
            minClear = std::min(minClear, c);
        graphMutable_->addEdge(id[p.u], id[p.v], capacity(2.0 * minClear), pieceLength(p));
        polylines_.push_back(p.points);
    }

    const std::size_t skeletonVertices = positions_.size();
    // 5. Spurs for starts and goals off the skeleton: a private vertex at the point, joined to the nearest
    //    skeleton vertex wide enough for the robot that it sees without passing within a diameter of
    //    another robot's start or goal (a robot parked there would block the spur while MAPF sees it
    //    free); only when there is none, to the nearest it sees. Coincident spur points share one vertex.
    std::vector<Eigen::Vector3d> ends;
    for (const Attachment& a : attachments)
        ends.push_back(a.position);
    auto passesAnotherEnd = [&](const Eigen::Vector3d& from, const Eigen::Vector3d& to, double radius)
    {
        const Eigen::Vector3d d = to - from;
        const double dd = d.squaredNorm();
        for (const Eigen::Vector3d& q : ends)
        {
            if ((q - from).norm() <= 0.5 * radius || (q - to).norm() <= 1e-9)
                continue;
            const double t = dd > 0.0 ? std::clamp((q - from).dot(d) / dd, 0.0, 1.0) : 0.0;
            if ((from + t * d - q).norm() < maxDiameter)
                return true;
        }
        return false;
    };
    std::vector<std::pair<Eigen::Vector3d, mapf::VertexId>> spurs;
    std::vector<mapf::VertexId> attached(2 * n);
    for (std::size_t k = 0; k < 2 * n; ++k)
    {
        const Attachment& a = attachments[k];
        if (a.onSkeleton)
        {
            attached[k] = id[a.vertex];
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
        const auto seen = [&](const Eigen::Vector3d& from, const Eigen::Vector3d& to)
        { return !options.segmentFree || options.segmentFree(from, to, a.radius); };
        const auto seenPastNoEnd = [&](const Eigen::Vector3d& from, const Eigen::Vector3d& to)
        { return seen(from, to) && !passesAnotherEnd(from, to, a.radius); };
        std::size_t target = 0;
        if (!refined_.nearestVertex(a.position, 2.0 * a.radius, seenPastNoEnd, target) &&
            !refined_.nearestVertex(a.position, 2.0 * a.radius, seen, target))
            throw std::invalid_argument("SkeletonRoadmap: robot " + std::to_string(k % n) + "'s " +
                                        (k < n ? "start" : "goal") +
                                        " sees no skeleton vertex wide enough for it");
        target = alias[target];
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
        graphMutable_->addEdge(v, id[target], capacity(2.0 * clearance), (q - a.position).norm());
        polylines_.push_back({a.position, q});
        spurs.emplace_back(a.position, v);
        attached[k] = v;
    }
    // 6. Side pockets where the free space is wide (bays, rooms, wide aisles): a vertex one spacing off
    //    the skeleton along each axis direction, so that MAPF has places where robots can step aside and
    //    let others pass. A skeleton of a single corridor between two rooms is a path, on which two robots
    //    can never swap. Needs the workspace clearance; pockets never come closer than one spacing to
    //    another roadmap vertex, spurs included (made first for that: a pocket next to a start or goal
    //    is a place MAPF thinks two robots can stand that they cannot).
    if (options.clearance && options.pockets)
    {
        const int dims = refined_.dimension();
        for (std::size_t v = 0; v < skeletonVertices; ++v)
        {
            const Eigen::Vector3d centre = positions_[v];
            if (options.clearance(centre) < spacing_ + maxDiameter / 2.0)
                continue;
            for (int axis = 0; axis < dims; ++axis)
                for (double sign : {1.0, -1.0})
                {
                    Eigen::Vector3d p = centre;
                    p[axis] += sign * spacing_;
                    if (options.clearance(p) < maxDiameter / 2.0 * 1.1)
                        continue;
                    bool crowded = false;
                    for (const Eigen::Vector3d& q : positions_)
                        if ((q - p).norm() < spacing_ * 0.999)
                        {
                            crowded = true;
                            break;
                        }
                    if (crowded ||
                        (options.segmentFree && !options.segmentFree(centre, p, maxDiameter / 2.0)))
                        continue;
                    const mapf::VertexId pocket =
                        graphMutable_->addVertex(capacity(2.0 * options.clearance(p)));
                    positions_.push_back(p);
                    graphMutable_->addEdge(
                        static_cast<mapf::VertexId>(v), pocket,
                        capacity(2.0 * std::min(options.clearance(centre), options.clearance(p))), spacing_);
                    polylines_.push_back({centre, p});
                }
        }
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
}  // namespace ompl_cdr
