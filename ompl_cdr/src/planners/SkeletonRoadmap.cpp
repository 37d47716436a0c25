#include "ompl_cdr/planners/SkeletonRoadmap.h"

#include "SegmentDistance.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <unordered_map>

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

/// A refined-skeleton edge while short pieces are contracted.
struct Piece
{
    std::size_t u, v;
    std::vector<Eigen::Vector3d> points;
    std::vector<double> clearances;
    bool alive{true};
};

double pieceLength(const Piece& p)
{
    double l = 0.0;
    for (std::size_t i = 1; i < p.points.size(); ++i)
        l += (p.points[i] - p.points[i - 1]).norm();
    return l;
}

/// Points and segments hashed into cubic cells, for the neighbourhood queries of the waiting vertices.
class SpatialHash
{
public:
    explicit SpatialHash(double cell) : cell_(cell) {}

    void addPoint(const Eigen::Vector3d& p, std::size_t id) { points_[key(cellOf(p))].emplace_back(p, id); }
    void addSegment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, std::size_t u, std::size_t v)
    {
        const std::size_t s = segments_.size();
        segments_.push_back({a, b, u, v});
        forCells(a.cwiseMin(b), a.cwiseMax(b), [&](std::int64_t k) { segmentCells_[k].push_back(s); });
    }
    /// Calls f(point, id) for the points stored within the cells overlapping the box around p.
    template <typename F>
    void forPointsNear(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, F f) const
    {
        forCells(lo, hi,
                 [&](std::int64_t k)
                 {
                     const auto it = points_.find(k);
                     if (it != points_.end())
                         for (const auto& [q, id] : it->second)
                             f(q, id);
                 });
    }
    /// Smallest distance from segment [a, b] to a stored segment sharing neither endpoint id.
    double segmentClearance(const Eigen::Vector3d& a, const Eigen::Vector3d& b, std::size_t u, std::size_t v,
                            double reach) const
    {
        double best = std::numeric_limits<double>::infinity();
        const Eigen::Vector3d margin = Eigen::Vector3d::Constant(reach);
        forCells(a.cwiseMin(b) - margin, a.cwiseMax(b) + margin,
                 [&](std::int64_t k)
                 {
                     const auto it = segmentCells_.find(k);
                     if (it == segmentCells_.end())
                         return;
                     for (std::size_t s : it->second)
                     {
                         const Segment& g = segments_[s];
                         if (g.u == u || g.u == v || g.v == u || g.v == v)
                             continue;
                         best = std::min(best, segmentDistance(a, b, g.a, g.b));
                     }
                 });
        return best;
    }

private:
    struct Segment
    {
        Eigen::Vector3d a, b;
        std::size_t u, v;
    };
    Eigen::Vector3i cellOf(const Eigen::Vector3d& p) const
    {
        return (p / cell_).array().floor().cast<int>().matrix();
    }
    static std::int64_t key(const Eigen::Vector3i& c)
    {
        return (static_cast<std::int64_t>(c.x()) * 73856093) ^ (static_cast<std::int64_t>(c.y()) * 19349663) ^
               (static_cast<std::int64_t>(c.z()) * 83492791);
    }
    template <typename F>
    void forCells(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, F f) const
    {
        // Two cells of one box hashing alike only repeat a visit, harmless for these queries.
        const Eigen::Vector3i a = cellOf(lo), b = cellOf(hi);
        for (int x = a.x(); x <= b.x(); ++x)
            for (int y = a.y(); y <= b.y(); ++y)
                for (int z = a.z(); z <= b.z(); ++z)
                    f(key({x, y, z}));
    }

    double cell_;
    std::unordered_map<std::int64_t, std::vector<std::pair<Eigen::Vector3d, std::size_t>>> points_;
    std::unordered_map<std::int64_t, std::vector<std::size_t>> segmentCells_;
    std::vector<Segment> segments_;
};

/// Candidate points of the waiting-vertex lattice are capped (the lattice coarsens beyond this).
constexpr double kMaxWaitingCandidates = 400000.0;
constexpr std::size_t kNoId = static_cast<std::size_t>(-1);
}  // namespace

SkeletonRoadmapOptions SkeletonRoadmapOptions::forWorkspace(const skeleton::Workspace& workspace)
{
    SkeletonRoadmapOptions options;
    const skeleton::Workspace* ws = &workspace;
    options.segmentFree = [ws](const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r)
    { return ws->segmentFree(a, b, r); };
    options.clearance = [ws](const Eigen::Vector3d& p) { return ws->clearance(p); };
    options.boundsMin = workspace.bounds.min;
    options.boundsMax = workspace.bounds.max;
    // 2D only by default: in 3D the lattice fills every tube of a maze (maze_cross_3d N = 2: 281 instead
    // of 77 vertices, median 0.58 s instead of 0.12 s, seeds 1-10), and the side pockets cover the bays.
    options.waitingVertices = workspace.dimension == 2;
    return options;
}

struct SkeletonRoadmap::Build
{
    explicit Build(const SkeletonRoadmapOptions& o) : options(o) {}

    const SkeletonRoadmapOptions& options;
    std::size_t robots{0};
    double maxDiameter{0.0};
    std::vector<Attachment> attachments;
    std::vector<Piece> pieces;
    std::vector<std::size_t> alias;    ///< refined vertex -> the vertex it was contracted into
    std::vector<mapf::VertexId> id;    ///< refined vertex -> graph vertex
    std::vector<mapf::VertexId> ends;  ///< starts then goals -> graph vertex
    std::size_t skeletonVertices{0};   ///< graph vertices of the skeleton (before spurs and pockets)
    std::size_t pocketsFirst{0};       ///< the first side pocket (pockets and waiting vertices follow)
    /// The skeleton has no edges (open free space: an empty room's medial axis loses its corner branches
    /// and is one point): starts and goals are plain vertices joined like waiting vertices, and the
    /// lattice is the roadmap.
    bool open{false};
    /// Per graph vertex: a start or goal joined to the lattice as the waiting vertices are instead of by a
    /// spur (every one when open; else one whose spur would be longer than the lattice's edges).
    std::vector<char> freeEnd;
    /// The spurs of the free ends off an edged skeleton, added for those the lattice misses.
    struct Spur
    {
        mapf::VertexId end, target;
        double capacity;
        std::vector<Eigen::Vector3d> points;
    };
    std::vector<Spur> spursOfFreeEnds;

    /// Whether addWaitingVertices() will lay the lattice.
    bool latticeFollows(int dims) const
    {
        return (options.waitingVertices || open) && options.clearance &&
               ((options.boundsMax - options.boundsMin).head(dims).array() > 0.0).all();
    }
    void markFreeEnd(mapf::VertexId v)
    {
        freeEnd.resize(std::max<std::size_t>(freeEnd.size(), v + 1), 0);
        freeEnd[v] = 1;
    }
    bool isFreeEnd(std::size_t v) const { return v < freeEnd.size() && freeEnd[v]; }
};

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
    Build b{options};
    b.robots = n;
    b.open = skeleton.numEdges() == 0;
    if (b.open && !b.latticeFollows(skeleton.dimension()))
        throw std::invalid_argument(
            "SkeletonRoadmap: the skeleton has no edges (and no clearance function and bounds for a lattice "
            "over the free space)");
    for (double r : radii)
        b.maxDiameter = std::max(b.maxDiameter, 2.0 * r);
    spacing_ = options.spacing > 0.0 ? options.spacing : 1.5 * b.maxDiameter;
    b.attachments.resize(2 * n);
    for (std::size_t k = 0; k < 2 * n; ++k)
        b.attachments[k] = Attachment{false, 0, k < n ? starts[k % n] : goals[k % n], radii[k % n]};

    graphMutable_ = std::make_shared<mapf::Graph>();
    // Each step is bounded by the roadmap's size; the caller's time limit is asked between them.
    const auto step = [&options](const char* name) { skeleton::checkTermination(options.terminate, name); };
    snapEndsToSkeleton(b);
    step("the roadmap subdivision");
    subdivideEdges();
    contractShortPieces(b);
    step("the roadmap graph");
    addSkeletonGraph(b);
    attachSpurs(b);
    step("the roadmap's side pockets");
    addSidePockets(b);
    step("the roadmap's waiting vertices");
    addWaitingVertices(b);
    addMissedSpurs(b);
    startVertex_.assign(b.ends.begin(), b.ends.begin() + static_cast<std::ptrdiff_t>(n));
    goalVertex_.assign(b.ends.begin() + static_cast<std::ptrdiff_t>(n), b.ends.end());
    if (b.open)
        for (std::size_t i = 0; i < n; ++i)
            for (mapf::VertexId v : {startVertex_[i], goalVertex_[i]})
                if (startVertex_[i] != goalVertex_[i] && graphMutable_->neighbors(v).empty())
                    // MAPF would only spend its budget proving it; CDR-RRT grows without guidance instead.
                    throw std::invalid_argument(
                        "SkeletonRoadmap: robot " + std::to_string(i) + "'s " +
                        (v == startVertex_[i] ? "start" : "goal") +
                        " has no edge: the lattice over the free space does not reach it");
    graph_ = graphMutable_;
}

double SkeletonRoadmap::capacity(const Build& b, double width) const
{
    return b.options.shareWidth ? width : std::min(width, b.maxDiameter);
}

mapf::VertexId SkeletonRoadmap::addVertex(const Eigen::Vector3d& p, double capacity)
{
    positions_.push_back(p);
    return graphMutable_->addVertex(capacity);
}

void SkeletonRoadmap::addEdge(mapf::VertexId u, mapf::VertexId v, double capacity,
                              std::vector<Eigen::Vector3d> points)
{
    double length = 0.0;
    for (std::size_t i = 1; i < points.size(); ++i)
        length += (points[i] - points[i - 1]).norm();
    graphMutable_->addEdge(u, v, capacity, length);
    polylines_.push_back(std::move(points));
}

// Puts starts and goals near the skeleton onto it (splits the nearest edge there), so a robot in a
// corridor sits on a roadmap vertex instead of beside the roadmap, where MAPF could not see it.
void SkeletonRoadmap::snapEndsToSkeleton(Build& b)
{
    for (Attachment& a : b.attachments)
    {
        skeleton::checkTermination(b.options.terminate, "the roadmap's start and goal attachment");
        const double r = a.radius;
        skeleton::Skeleton::VisibilityFn visible;
        if (b.options.segmentFree)
            visible = [&](const Eigen::Vector3d& from, const Eigen::Vector3d& to)
            { return b.options.segmentFree(from, to, r); };
        skeleton::SkeletonPoint point;
        if (!refined_.nearestPoint(a.position, 2.0 * r, visible, point))
            continue;  // attached by a spur, or reported there
        const double snap = b.options.snapDistance > 0.0 ? b.options.snapDistance : r;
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
}

// n = floor(L / spacing) equal pieces per edge (at least one), loops into at least three.
void SkeletonRoadmap::subdivideEdges()
{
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
}

// Contracts pieces shorter than a diameter (left between a split point and a junction): robots on both
// ends would touch while MAPF sees two separate places. The kept end is a start/goal vertex if either is
// one, else the one of higher degree; the other end's edges are extended to it.
void SkeletonRoadmap::contractShortPieces(Build& b)
{
    const std::size_t nv = refined_.numVertices();
    std::vector<char> fixed(nv, 0);
    for (const Attachment& a : b.attachments)
        if (a.onSkeleton)
            fixed[a.vertex] = 1;
    std::vector<Piece>& pieces = b.pieces;
    for (const auto& e : refined_.edges())
        pieces.push_back(Piece{e.source, e.target, e.points, e.clearances});
    std::vector<std::size_t> degree(nv, 0);
    for (const Piece& p : pieces)
    {
        ++degree[p.u];
        ++degree[p.v];
    }
    std::vector<std::size_t>& alias = b.alias;
    alias.resize(nv);
    for (std::size_t v = 0; v < nv; ++v)
        alias[v] = v;
    for (std::size_t k = 0; k < pieces.size(); ++k)
    {
        Piece& short_ = pieces[k];
        if (!short_.alive || short_.u == short_.v || pieceLength(short_) >= b.maxDiameter * 1.05)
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
    for (Attachment& a : b.attachments)
        if (a.onSkeleton)
            a.vertex = alias[a.vertex];
}

// The MAPF graph over the surviving refined-skeleton vertices and pieces.
void SkeletonRoadmap::addSkeletonGraph(Build& b)
{
    const std::size_t nv = refined_.numVertices();
    b.id.assign(nv, mapf::kNoVertex);
    for (std::size_t v = 0; v < nv; ++v)
        if (b.alias[v] == v)
            b.id[v] = addVertex(refined_.vertex(v).position, capacity(b, 2.0 * refined_.vertex(v).clearance));
    for (const Piece& p : b.pieces)
    {
        if (!p.alive || p.u == p.v)
            continue;
        const double minClear = *std::min_element(p.clearances.begin(), p.clearances.end());
        addEdge(b.id[p.u], b.id[p.v], capacity(b, 2.0 * minClear), p.points);
    }
    b.skeletonVertices = positions_.size();
}

// Spurs for starts and goals off the skeleton: a private vertex at the point, joined to the nearest
// skeleton vertex wide enough for the robot that it sees without passing within a diameter of another
// robot's start or goal (a robot parked there would block the spur while MAPF sees it free); only when
// there is none, to the nearest it sees. Coincident spur points share one vertex.
void SkeletonRoadmap::attachSpurs(Build& b)
{
    const SkeletonRoadmapOptions& options = b.options;
    const std::size_t n = b.robots;
    auto passesAnotherEnd = [&](const Eigen::Vector3d& from, const Eigen::Vector3d& to, double radius)
    {
        for (const Attachment& other : b.attachments)
        {
            const Eigen::Vector3d& q = other.position;
            if ((q - from).norm() <= 0.5 * radius || (q - to).norm() <= 1e-9)
                continue;
            if (pointSegmentDistance(q, from, to) < b.maxDiameter)
                return true;
        }
        return false;
    };
    std::vector<std::pair<Eigen::Vector3d, mapf::VertexId>> spurs;
    b.ends.resize(2 * n);
    for (std::size_t k = 0; k < 2 * n; ++k)
    {
        const Attachment& a = b.attachments[k];
        if (a.onSkeleton)
        {
            b.ends[k] = b.id[a.vertex];
            continue;
        }
        auto same =
            std::find_if(spurs.begin(), spurs.end(),
                         [&](const auto& s) { return (s.first - a.position).norm() <= 0.5 * a.radius; });
        if (same != spurs.end())
        {
            b.ends[k] = same->second;
            continue;
        }
        if (b.open)
        {
            // No skeleton to join: the waiting vertices' edges join it to the lattice and its neighbours.
            const mapf::VertexId v = addVertex(a.position, capacity(b, 2.0 * options.clearance(a.position)));
            b.markFreeEnd(v);
            spurs.emplace_back(a.position, v);
            b.ends[k] = v;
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
        target = b.alias[target];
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
        const mapf::VertexId v = addVertex(a.position, capacity(b, 2.0 * pointClearance));
        if (b.latticeFollows(refined_.dimension()) && (q - a.position).norm() > 2.0 * spacing_)
        {
            // A spur longer than the lattice's edges crosses open space that the lattice covers better: a
            // long straight move that MAPF takes as one step, and that other spurs may cross (a hall with a
            // few posts: 182 MAPF calls, 15 s). The lattice joins it instead (addMissedSpurs: its spur if
            // not).
            b.markFreeEnd(v);
            b.spursOfFreeEnds.push_back({v, b.id[target], capacity(b, 2.0 * clearance), {a.position, q}});
        }
        else
            addEdge(v, b.id[target], capacity(b, 2.0 * clearance), {a.position, q});
        spurs.emplace_back(a.position, v);
        b.ends[k] = v;
    }
}

// A start or goal joined to the lattice instead of its spur may still be cut off from the skeleton (a
// lattice island); then it gets the spur after all.
void SkeletonRoadmap::addMissedSpurs(Build& b)
{
    if (b.spursOfFreeEnds.empty())
        return;
    std::vector<std::size_t> root(positions_.size());
    for (std::size_t v = 0; v < root.size(); ++v)
        root[v] = v;
    const auto find = [&](std::size_t v)
    {
        while (root[v] != v)
            v = root[v] = root[root[v]];
        return v;
    };
    for (mapf::EdgeId e = 0; e < polylines_.size(); ++e)
        root[find(graphMutable_->edgeSource(e))] = find(graphMutable_->edgeTarget(e));
    for (const Build::Spur& spur : b.spursOfFreeEnds)
        if (find(spur.end) != find(spur.target))
        {
            addEdge(spur.end, spur.target, spur.capacity, spur.points);
            root[find(spur.end)] = find(spur.target);
        }
}

// Side pockets where the free space is wide (bays, rooms, wide aisles): a vertex one spacing off the
// skeleton along each axis direction, so that MAPF has places where robots can step aside and let others
// pass. A skeleton of a single corridor between two rooms is a path, on which two robots can never swap.
// Pockets never come closer than one spacing to another roadmap vertex, spurs included (made first for
// that: a pocket next to a start or goal is a place MAPF thinks two robots can stand that they cannot).
void SkeletonRoadmap::addSidePockets(Build& b)
{
    const SkeletonRoadmapOptions& options = b.options;
    b.pocketsFirst = positions_.size();
    if (!options.clearance || !options.pockets)
        return;
    const double r = b.maxDiameter / 2.0;
    for (std::size_t v = 0; v < b.skeletonVertices; ++v)
    {
        // Quadratic in the vertices (a 2 km hall: seconds), so the time limit is asked per vertex.
        skeleton::checkTermination(options.terminate, "the roadmap's side pockets");
        const Eigen::Vector3d centre = positions_[v];
        if (options.clearance(centre) < spacing_ + r)
            continue;
        for (int axis = 0; axis < refined_.dimension(); ++axis)
            for (double sign : {1.0, -1.0})
            {
                Eigen::Vector3d p = centre;
                p[axis] += sign * spacing_;
                if (options.clearance(p) < r * 1.1)
                    continue;
                const bool crowded =
                    std::any_of(positions_.begin(), positions_.end(),
                                [&](const Eigen::Vector3d& q) { return (q - p).norm() < spacing_ * 0.999; });
                if (crowded || (options.segmentFree && !options.segmentFree(centre, p, r)))
                    continue;
                const mapf::VertexId pocket = addVertex(p, capacity(b, 2.0 * options.clearance(p)));
                addEdge(static_cast<mapf::VertexId>(v), pocket,
                        capacity(b, 2.0 * std::min(options.clearance(centre), options.clearance(p))),
                        {centre, p});
            }
    }
}

// Waiting vertices: the medial axis of a room or a junction is a tree whose vertices hold one robot each,
// so MAPF sees no way for robots to pass each other there although the room has space for it. Points of
// a lattice (half a spacing in 2D, one in 3D) over the free space are taken greedily where a robot fits
// (clearance 1.1 r), at least one spacing from every vertex and a diameter from every edge, so that a robot
// waiting there is out of the way of the robots MAPF moves along the roadmap. Each of them and each side
// pocket is joined to the vertices within two spacings it reaches straight, by edges that pass no other
// vertex within 1.1 diameters and no other edge within a diameter (crossing or grazing edges would be motions
// MAPF thinks independent that collide). Rooms and wide areas so become loops MAPF can pass robots on.
void SkeletonRoadmap::addWaitingVertices(Build& b)
{
    const SkeletonRoadmapOptions& options = b.options;
    const int dims = refined_.dimension();
    // Open: the lattice is the whole roadmap, so it is made whatever the option and the dimension.
    if (!b.latticeFollows(dims))
        return;
    const double d = b.maxDiameter, r = d / 2.0;
    Eigen::Vector3d lo = options.boundsMin + Eigen::Vector3d::Constant(r);
    Eigen::Vector3d hi = options.boundsMax - Eigen::Vector3d::Constant(r);
    if (dims == 2)
        lo.z() = hi.z() = 0.0;
    if (((hi - lo).head(dims).array() < 0.0).any())
        return;
    // Half a spacing in 2D; in 3D a whole one (eight times fewer clearance queries, ~0.2 s otherwise).
    double step = dims == 2 ? spacing_ / 2.0 : spacing_;
    auto cells = [&](int axis) { return axis < dims ? std::floor((hi[axis] - lo[axis]) / step) + 1.0 : 1.0; };
    while (cells(0) * cells(1) * cells(2) > kMaxWaitingCandidates)
        step *= 1.25;

    SpatialHash hash(spacing_);
    for (std::size_t v = 0; v < positions_.size(); ++v)
        hash.addPoint(positions_[v], v);
    for (mapf::EdgeId e = 0; e < polylines_.size(); ++e)
        for (std::size_t i = 1; i < polylines_[e].size(); ++i)
            hash.addSegment(polylines_[e][i - 1], polylines_[e][i], graphMutable_->edgeSource(e),
                            graphMutable_->edgeTarget(e));

    const Eigen::Vector3d reach = Eigen::Vector3d::Constant(spacing_);
    std::vector<Eigen::Vector3d> waiting;
    const std::size_t first = positions_.size();
    // The hash checks first: clearance costs a pass over every obstacle (warehouse_1m N = 256: 3.8 s
    // for the lattice with clearance first, most points lie next to the roadmap anyway).
    const Eigen::Vector3i count(static_cast<int>(cells(0)), static_cast<int>(cells(1)),
                                static_cast<int>(cells(2)));
    for (int ix = 0; ix < count.x(); ++ix)
    {
        skeleton::checkTermination(options.terminate, "the roadmap's waiting vertices");
        for (int iy = 0; iy < count.y(); ++iy)
            for (int iz = 0; iz < count.z(); ++iz)
            {
                const Eigen::Vector3d p = lo + step * Eigen::Vector3d(ix, iy, iz);
                bool near = false;
                hash.forPointsNear(p - reach, p + reach,
                                   [&](const Eigen::Vector3d& q, std::size_t)
                                   { near = near || (q - p).norm() < spacing_ * 0.999; });
                if (near || hash.segmentClearance(p, p, kNoId, kNoId, d) < d ||
                    options.clearance(p) < 1.1 * r)
                    continue;
                hash.addPoint(p, first + waiting.size());
                waiting.push_back(p);
            }
    }

    // Edges first (ids: existing vertices, then first + k); waiting vertices without one are dropped.
    const auto position = [&](std::size_t v) -> const Eigen::Vector3d&
    { return v < first ? positions_[v] : waiting[v - first]; };
    std::vector<std::pair<std::size_t, std::size_t>> edges;
    // Joined here: the free starts and goals, the pockets and the waiting vertices (pairs of them once,
    // from the later one); the others (skeleton, spur ends) are only joined to.
    const auto joined = [&](std::size_t v) { return v >= b.pocketsFirst || b.isFreeEnd(v); };
    std::vector<std::size_t> order;
    for (std::size_t v = 0; v < b.pocketsFirst; ++v)
        if (b.isFreeEnd(v))
            order.push_back(v);
    for (std::size_t v = b.pocketsFirst; v < first + waiting.size(); ++v)
        order.push_back(v);
    for (const std::size_t w : order)
    {
        skeleton::checkTermination(options.terminate, "the roadmap's waiting vertices");
        const Eigen::Vector3d& p = position(w);
        std::vector<std::pair<double, std::size_t>> near;
        hash.forPointsNear(p - 2.0 * reach, p + 2.0 * reach,
                           [&](const Eigen::Vector3d& q, std::size_t u)
                           {
                               const double dist = (q - p).norm();
                               if (dist <= 2.0 * spacing_ && (!joined(u) || u < w))
                                   near.emplace_back(dist, u);
                           });
        std::sort(near.begin(), near.end());
        near.erase(std::unique(near.begin(), near.end()), near.end());
        for (const auto& candidate : near)
        {
            const std::size_t u = candidate.second;  // a named copy: lambdas cannot capture bindings in C++17
            const Eigen::Vector3d& q = position(u);
            if (w < first && graphMutable_->findEdge(static_cast<mapf::VertexId>(u),
                                                     static_cast<mapf::VertexId>(w)) != mapf::kNoEdge)
                continue;
            // A vertex nearer than 1.1 diameters to the edge blocks it, unless it lies behind an endpoint
            // (the motion only moves away from it) where one of the two is a free start or goal: those keep
            // no spacing from each other (a start 0.5 m from another robot's goal), and would cut each other
            // off the lattice entirely (an empty ROS floor, 50 robots: MAPF found no way).
            bool passesVertex = false;
            hash.forPointsNear(p.cwiseMin(q) - reach, p.cwiseMax(q) + reach,
                               [&](const Eigen::Vector3d& x, std::size_t id)
                               {
                                   if (passesVertex || id == u || id == w)
                                       return;
                                   const double gap = pointSegmentDistance(x, p, q);
                                   if (gap >= 1.1 * d)
                                       return;
                                   const bool behindP = gap >= (x - p).norm() - 1e-9;
                                   const bool behindQ = gap >= (x - q).norm() - 1e-9;
                                   passesVertex = !((behindP && (b.isFreeEnd(w) || b.isFreeEnd(id))) ||
                                                    (behindQ && (b.isFreeEnd(u) || b.isFreeEnd(id))));
                               });
            if (passesVertex || hash.segmentClearance(p, q, u, w, d) < d ||
                (options.segmentFree && !options.segmentFree(p, q, r)))
                continue;
            hash.addSegment(p, q, u, w);
            edges.emplace_back(u, w);
        }
    }
    std::vector<mapf::VertexId> id(waiting.size(), mapf::kNoVertex);
    for (const auto& [u, w] : edges)
        for (std::size_t v : {u, w})
            if (v >= first && id[v - first] == mapf::kNoVertex)
                id[v - first] =
                    addVertex(waiting[v - first], capacity(b, 2.0 * options.clearance(waiting[v - first])));
    const auto graphId = [&](std::size_t v)
    { return v < first ? static_cast<mapf::VertexId>(v) : id[v - first]; };
    for (const auto& [u, w] : edges)
        addEdge(graphId(u), graphId(w),
                capacity(b, 2.0 * std::min(options.clearance(position(u)), options.clearance(position(w)))),
                {position(u), position(w)});
    waitingVertices_ = positions_.size() - first;
}

skeleton::Skeleton SkeletonRoadmap::asSkeleton() const
{
    skeleton::Skeleton out(refined_.dimension());
    for (mapf::VertexId v = 0; v < positions_.size(); ++v)
        out.addVertex(positions_[v], 0.5 * graph_->vertexCapacity(v));
    for (mapf::EdgeId e = 0; e < polylines_.size(); ++e)
        out.addEdge(graph_->edgeSource(e), graph_->edgeTarget(e), polylines_[e],
                    std::vector<double>(polylines_[e].size(), 0.5 * graph_->edgeCapacity(e)));
    return out;
}

std::vector<Eigen::Vector3d> SkeletonRoadmap::polyline(mapf::EdgeId e, mapf::VertexId from) const
{
    std::vector<Eigen::Vector3d> points = polylines_[e];
    if (graph_->edgeSource(e) != from)
        std::reverse(points.begin(), points.end());
    return points;
}
}  // namespace ompl_cdr
