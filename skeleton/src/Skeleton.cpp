#include "ompl_cdr/skeleton/Skeleton.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <queue>
#include <stdexcept>
#include <string>
#include <tuple>

namespace ompl_cdr::skeleton
{
namespace
{
constexpr double kInfinity = std::numeric_limits<double>::infinity();

/// Index i of the polyline piece [i, i + 1] holding arc length s (s already clamped).
std::size_t pieceAt(const std::vector<double>& arcLengths, double s)
{
    auto it = std::upper_bound(arcLengths.begin(), arcLengths.end(), s);
    std::size_t i = it == arcLengths.begin() ? 0 : static_cast<std::size_t>(it - arcLengths.begin()) - 1;
    return std::min(i, arcLengths.size() - 2);
}

std::vector<double> cumulativeLengths(const std::vector<Eigen::Vector3d>& points)
{
    std::vector<double> lengths(points.size(), 0.0);
    for (std::size_t i = 1; i < points.size(); ++i)
        lengths[i] = lengths[i - 1] + (points[i] - points[i - 1]).norm();
    return lengths;
}

/// A polyline with clearances, the working unit of the graph rewrites below.
struct Chain
{
    std::vector<Eigen::Vector3d> points;
    std::vector<double> clearances;

    void append(const std::vector<Eigen::Vector3d>& p, const std::vector<double>& c, bool reversed)
    {
        const std::size_t n = p.size();
        for (std::size_t k = 0; k < n; ++k)
        {
            const std::size_t i = reversed ? n - 1 - k : k;
            // The junction point is shared by consecutive pieces: keep it once.
            if (!points.empty() && k == 0 && (points.back() - p[i]).norm() <= 1e-12)
                continue;
            points.push_back(p[i]);
            clearances.push_back(c[i]);
        }
    }

    /// Cuts at arc length s into [0, s] (kept here) and [s, end] (returned), reusing a point that is
    /// already (almost) at s so repeated splitting does not pile up near-duplicate points.
    Chain splitAt(double s)
    {
        const std::vector<double> arc = cumulativeLengths(points);
        const double tolerance = 1e-9 * std::max(1.0, arc.back());
        std::size_t i = pieceAt(arc, std::clamp(s, 0.0, arc.back()));
        Chain tail;
        std::size_t cut;  // index of the split point after insertion
        if (std::abs(arc[i] - s) <= tolerance && i > 0)
            cut = i;
        else if (std::abs(arc[i + 1] - s) <= tolerance && i + 1 < points.size() - 1)
            cut = i + 1;
        else
        {
            const double len = arc[i + 1] - arc[i];
            const double t = len > 0.0 ? (s - arc[i]) / len : 0.0;
            points.insert(points.begin() + i + 1, points[i] + t * (points[i + 1] - points[i]));
            clearances.insert(clearances.begin() + i + 1,
                              clearances[i] + t * (clearances[i + 1] - clearances[i]));
            cut = i + 1;
        }
        tail.points.assign(points.begin() + cut, points.end());
        tail.clearances.assign(clearances.begin() + cut, clearances.end());
        points.resize(cut + 1);
        clearances.resize(cut + 1);
        return tail;
    }

    double length() const { return cumulativeLengths(points).back(); }
};

bool lexLess(const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
    return std::tie(a.x(), a.y(), a.z()) < std::tie(b.x(), b.y(), b.z());
}
}  // namespace

// ---- SkeletonEdge ---------------------------------------------------------------------------------

double SkeletonEdge::width() const
{
    if (clearances.empty())
        return 0.0;
    return 2.0 * *std::min_element(clearances.begin(), clearances.end());
}

Eigen::Vector3d SkeletonEdge::pointAt(double s) const
{
    if (points.size() < 2)
        return points.empty() ? Eigen::Vector3d::Zero() : points.front();
    s = std::clamp(s, 0.0, length());
    const std::size_t i = pieceAt(arcLengths, s);
    const double len = arcLengths[i + 1] - arcLengths[i];
    const double t = len > 0.0 ? (s - arcLengths[i]) / len : 0.0;
    return points[i] + t * (points[i + 1] - points[i]);
}

double SkeletonEdge::clearanceAt(double s) const
{
    if (clearances.size() < 2)
        return clearances.empty() ? 0.0 : clearances.front();
    s = std::clamp(s, 0.0, length());
    const std::size_t i = pieceAt(arcLengths, s);
    const double len = arcLengths[i + 1] - arcLengths[i];
    const double t = len > 0.0 ? (s - arcLengths[i]) / len : 0.0;
    return clearances[i] + t * (clearances[i + 1] - clearances[i]);
}

// ---- construction ---------------------------------------------------------------------------------

std::size_t Skeleton::addVertex(const Eigen::Vector3d& position, double clearance)
{
    vertices_.push_back({position, clearance});
    incident_.emplace_back();
    return vertices_.size() - 1;
}

std::size_t Skeleton::addEdge(std::size_t source, std::size_t target, std::vector<Eigen::Vector3d> points,
                              std::vector<double> clearances)
{
    if (source >= vertices_.size() || target >= vertices_.size())
        throw std::out_of_range("Skeleton::addEdge: vertex index out of range");
    if (points.size() < 2 || points.size() != clearances.size())
        throw std::invalid_argument(
            "Skeleton::addEdge: need at least two points and one clearance per point");
    SkeletonEdge edge;
    edge.source = source;
    edge.target = target;
    edge.arcLengths = cumulativeLengths(points);
    edge.points = std::move(points);
    edge.clearances = std::move(clearances);
    edges_.push_back(std::move(edge));
    const std::size_t e = edges_.size() - 1;
    incident_[source].push_back(e);
    if (target != source)
        incident_[target].push_back(e);
    return e;
}

std::size_t Skeleton::splitEdge(std::size_t e, double s)
{
    SkeletonEdge& edge = edges_.at(e);
    if (!(s > 0.0 && s < edge.length()))
        throw std::invalid_argument("Skeleton::splitEdge: arc length must lie strictly inside the edge");
    Chain head{edge.points, edge.clearances};
    Chain tail = head.splitAt(s);
    const std::size_t oldTarget = edge.target;
    const std::size_t v = addVertex(tail.points.front(), tail.clearances.front());
    SkeletonEdge& first = edges_[e];  // addVertex does not touch edges_, but keep the reference fresh
    first.target = v;
    first.points = std::move(head.points);
    first.clearances = std::move(head.clearances);
    first.arcLengths = cumulativeLengths(first.points);
    if (oldTarget != first.source)
    {
        auto& inc = incident_[oldTarget];
        inc.erase(std::find(inc.begin(), inc.end(), e));
    }
    incident_[v].push_back(e);
    addEdge(v, oldTarget, std::move(tail.points), std::move(tail.clearances));
    return v;
}

// ---- directions -----------------------------------------------------------------------------------

std::size_t Skeleton::opposite(std::size_t e, std::size_t v) const
{
    const SkeletonEdge& edge = edges_[e];
    return edge.source == v ? edge.target : edge.source;
}

DirectedEdge Skeleton::directed(std::size_t e, std::size_t from) const
{
    return {e, edges_[e].source != from};
}

std::size_t Skeleton::sourceOf(const DirectedEdge& d) const
{
    return d.reversed ? edges_[d.edge].target : edges_[d.edge].source;
}

std::size_t Skeleton::targetOf(const DirectedEdge& d) const
{
    return d.reversed ? edges_[d.edge].source : edges_[d.edge].target;
}

Eigen::Vector3d Skeleton::pointAt(const DirectedEdge& d, double s) const
{
    const SkeletonEdge& edge = edges_[d.edge];
    return edge.pointAt(d.reversed ? edge.length() - s : s);
}

std::vector<Eigen::Vector3d> Skeleton::polyline(const DirectedEdge& d) const
{
    std::vector<Eigen::Vector3d> points = edges_[d.edge].points;
    if (d.reversed)
        std::reverse(points.begin(), points.end());
    return points;
}

std::size_t Skeleton::degree(std::size_t v) const
{
    std::size_t d = 0;
    for (std::size_t e : incident_[v])
        d += edges_[e].source == edges_[e].target ? 2 : 1;
    return d;
}

std::vector<DirectedEdge> Skeleton::outEdges(std::size_t v) const
{
    std::vector<DirectedEdge> out;
    out.reserve(incident_[v].size());
    for (std::size_t e : incident_[v])
    {
        if (edges_[e].source == edges_[e].target)
        {
            out.push_back({e, false});
            out.push_back({e, true});
        }
        else
            out.push_back(directed(e, v));
    }
    return out;
}

// ---- nearest queries ------------------------------------------------------------------------------

std::size_t Skeleton::nearestVertex(const Eigen::Vector3d& p) const
{
    std::size_t v = 0;
    if (!nearestVertex(p, 0.0, {}, v))
        throw std::logic_error("Skeleton::nearestVertex: empty skeleton");
    return v;
}

bool Skeleton::nearestVertex(const Eigen::Vector3d& p, double minWidth, const VisibilityFn& visible,
                             std::size_t& result) const
{
    std::vector<std::pair<double, std::size_t>> candidates;
    for (std::size_t v = 0; v < vertices_.size(); ++v)
    {
        if (minWidth > 0.0 && std::none_of(incident_[v].begin(), incident_[v].end(),
                                           [&](std::size_t e) { return edges_[e].width() >= minWidth; }))
            continue;
        candidates.emplace_back((vertices_[v].position - p).squaredNorm(), v);
    }
    std::sort(candidates.begin(), candidates.end());
    for (const auto& [d2, v] : candidates)
    {
        if (!visible || visible(p, vertices_[v].position))
        {
            result = v;
            return true;
        }
    }
    return false;
}

SkeletonPoint Skeleton::nearestPoint(const Eigen::Vector3d& p) const
{
    SkeletonPoint result;
    if (!nearestPoint(p, 0.0, {}, result))
        throw std::logic_error("Skeleton::nearestPoint: skeleton has no edges");
    return result;
}

bool Skeleton::nearestPoint(const Eigen::Vector3d& p, double minWidth, const VisibilityFn& visible,
                            SkeletonPoint& result) const
{
    // One candidate per polyline piece: the piece's point nearest to p.
    std::vector<SkeletonPoint> candidates;
    for (std::size_t e = 0; e < edges_.size(); ++e)
    {
        const SkeletonEdge& edge = edges_[e];
        if (minWidth > 0.0 && edge.width() < minWidth)
            continue;
        for (std::size_t i = 0; i + 1 < edge.points.size(); ++i)
        {
            const Eigen::Vector3d a = edge.points[i];
            const Eigen::Vector3d ab = edge.points[i + 1] - a;
            const double len2 = ab.squaredNorm();
            const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
            SkeletonPoint candidate;
            candidate.edge = e;
            candidate.position = a + t * ab;
            candidate.arcLength = edge.arcLengths[i] + t * std::sqrt(len2);
            candidate.distance = (candidate.position - p).norm();
            candidates.push_back(candidate);
        }
    }
    if (!visible)
    {
        if (candidates.empty())
            return false;
        result = *std::min_element(candidates.begin(), candidates.end(),
                                   [](const SkeletonPoint& a, const SkeletonPoint& b)
                                   { return a.distance < b.distance; });
        return true;
    }
    std::stable_sort(candidates.begin(), candidates.end(),
                     [](const SkeletonPoint& a, const SkeletonPoint& b) { return a.distance < b.distance; });
    for (const SkeletonPoint& candidate : candidates)
    {
        if (visible(p, candidate.position))
        {
            result = candidate;
            return true;
        }
    }
    return false;
}

// ---- paths ----------------------------------------------------------------------------------------

namespace
{
/// Dijkstra from \a root over edges at least \a minWidth wide; fills distances and the directed edge
/// by which each vertex is reached.
void dijkstra(const Skeleton& skeleton, std::size_t root, double minWidth, std::vector<double>& distance,
              std::vector<DirectedEdge>& via, std::vector<bool>& reached)
{
    const std::size_t n = skeleton.numVertices();
    distance.assign(n, kInfinity);
    via.assign(n, DirectedEdge{});
    reached.assign(n, false);
    std::vector<bool> usable(skeleton.numEdges(), true);
    if (minWidth > 0.0)
        for (std::size_t e = 0; e < skeleton.numEdges(); ++e)
            usable[e] = skeleton.edge(e).width() >= minWidth;
    using Item = std::pair<double, std::size_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
    distance[root] = 0.0;
    queue.push({0.0, root});
    while (!queue.empty())
    {
        const auto [d, v] = queue.top();
        queue.pop();
        if (reached[v])
            continue;
        reached[v] = true;
        for (const DirectedEdge& out : skeleton.outEdges(v))
        {
            if (!usable[out.edge])
                continue;
            const std::size_t w = skeleton.targetOf(out);
            const double nd = d + skeleton.edge(out.edge).length();
            if (nd < distance[w])
            {
                distance[w] = nd;
                via[w] = out;
                queue.push({nd, w});
            }
        }
    }
}
}  // namespace

std::vector<DirectedEdge> Skeleton::shortestPathEdges(std::size_t from, std::size_t to, double minWidth) const
{
    if (from >= numVertices() || to >= numVertices())
        throw std::out_of_range("Skeleton::shortestPath: vertex index out of range");
    std::vector<double> distance;
    std::vector<DirectedEdge> via;
    std::vector<bool> reached;
    dijkstra(*this, from, minWidth, distance, via, reached);
    std::vector<DirectedEdge> path;
    if (!reached[to])
        return path;
    for (std::size_t v = to; v != from; v = sourceOf(via[v]))
        path.push_back(via[v]);
    std::reverse(path.begin(), path.end());
    return path;
}

std::vector<std::size_t> Skeleton::shortestPath(std::size_t from, std::size_t to, double minWidth) const
{
    if (from >= numVertices() || to >= numVertices())
        throw std::out_of_range("Skeleton::shortestPath: vertex index out of range");
    if (from == to)
        return {from};
    const std::vector<DirectedEdge> edges = shortestPathEdges(from, to, minWidth);
    std::vector<std::size_t> path;
    if (edges.empty())
        return path;
    path.push_back(from);
    for (const DirectedEdge& d : edges)
        path.push_back(targetOf(d));
    return path;
}

std::vector<double> Skeleton::distancesTo(std::size_t to, double minWidth) const
{
    if (to >= numVertices())
        throw std::out_of_range("Skeleton::distancesTo: vertex index out of range");
    std::vector<double> distance;
    std::vector<DirectedEdge> via;
    std::vector<bool> reached;
    dijkstra(*this, to, minWidth, distance, via, reached);  // undirected: distances are symmetric
    return distance;
}

// ---- global properties ----------------------------------------------------------------------------

std::vector<std::size_t> Skeleton::componentLabels() const
{
    constexpr std::size_t unlabelled = std::numeric_limits<std::size_t>::max();
    std::vector<std::size_t> label(numVertices(), unlabelled);
    std::size_t next = 0;
    std::vector<std::size_t> stack;
    for (std::size_t root = 0; root < numVertices(); ++root)
    {
        if (label[root] != unlabelled)
            continue;
        label[root] = next;
        stack.push_back(root);
        while (!stack.empty())
        {
            const std::size_t v = stack.back();
            stack.pop_back();
            for (std::size_t e : incident_[v])
            {
                const std::size_t w = opposite(e, v);
                if (label[w] == unlabelled)
                {
                    label[w] = next;
                    stack.push_back(w);
                }
            }
        }
        ++next;
    }
    return label;
}

std::size_t Skeleton::numComponents() const
{
    const std::vector<std::size_t> labels = componentLabels();
    return labels.empty() ? 0 : *std::max_element(labels.begin(), labels.end()) + 1;
}

long Skeleton::cycleRank() const
{
    return static_cast<long>(numEdges()) - static_cast<long>(numVertices()) +
           static_cast<long>(numComponents());
}

double Skeleton::minWidth() const
{
    double w = kInfinity;
    for (const SkeletonEdge& edge : edges_)
        w = std::min(w, edge.width());
    return edges_.empty() ? 0.0 : w;
}

double Skeleton::maxWidth() const
{
    double w = 0.0;
    for (const SkeletonEdge& edge : edges_)
        w = std::max(w, edge.width());
    return w;
}

double Skeleton::totalLength() const
{
    double total = 0.0;
    for (const SkeletonEdge& edge : edges_)
        total += edge.length();
    return total;
}

// ---- rewrites -------------------------------------------------------------------------------------

namespace
{
/// The sub-skeleton of \a skeleton keeping the vertices and edges flagged true, in the original order.
Skeleton subgraph(const Skeleton& skeleton, const std::vector<bool>& keepVertex,
                  const std::vector<bool>& keepEdge)
{
    Skeleton result(skeleton.dimension());
    std::vector<std::size_t> index(skeleton.numVertices(), 0);
    for (std::size_t v = 0; v < skeleton.numVertices(); ++v)
        if (keepVertex[v])
            index[v] = result.addVertex(skeleton.vertex(v).position, skeleton.vertex(v).clearance);
    for (std::size_t e = 0; e < skeleton.numEdges(); ++e)
    {
        if (!keepEdge[e])
            continue;
        const SkeletonEdge& edge = skeleton.edge(e);
        result.addEdge(index[edge.source], index[edge.target], edge.points, edge.clearances);
    }
    return result;
}
}  // namespace

Skeleton Skeleton::simplified() const
{
    Skeleton result(dimension_);
    std::vector<std::size_t> index(numVertices(), std::numeric_limits<std::size_t>::max());
    std::vector<bool> junction(numVertices(), false);
    for (std::size_t v = 0; v < numVertices(); ++v)
    {
        junction[v] = degree(v) != 2;
        if (junction[v])
            index[v] = result.addVertex(vertices_[v].position, vertices_[v].clearance);
    }

    std::vector<bool> used(numEdges(), false);
    // Walks from vertex v along edge e through degree-2 vertices until a junction; returns it.
    auto walk = [&](std::size_t v, std::size_t e, Chain& chain)
    {
        for (;;)
        {
            used[e] = true;
            const SkeletonEdge& edge = edges_[e];
            chain.append(edge.points, edge.clearances, edge.source != v);
            const std::size_t w = opposite(e, v);
            if (junction[w])
                return w;
            // Degree 2: continue along the other edge (a self-loop at a degree-2 vertex is a whole cycle).
            const auto& inc = incident_[w];
            std::size_t next = inc.front() == e ? (inc.size() > 1 ? inc[1] : e) : inc.front();
            if (used[next])
                return w;  // back where a pure cycle started
            v = w;
            e = next;
        }
    };

    // A closed chain becomes three edges (no self-loops, no parallel pair): through \a at if it hangs
    // off a junction, otherwise through its lexicographically smallest point, so the split does not
    // depend on where the walk began.
    auto addLoop = [&](Chain chain, std::size_t at)
    {
        if (at == std::numeric_limits<std::size_t>::max())
        {
            if (chain.points.size() > 1 && (chain.points.front() - chain.points.back()).norm() <= 1e-12)
            {
                chain.points.pop_back();
                chain.clearances.pop_back();
            }
            std::size_t k = 0;
            for (std::size_t i = 1; i < chain.points.size(); ++i)
                if (lexLess(chain.points[i], chain.points[k]))
                    k = i;
            std::rotate(chain.points.begin(), chain.points.begin() + k, chain.points.end());
            std::rotate(chain.clearances.begin(), chain.clearances.begin() + k, chain.clearances.end());
            chain.points.push_back(chain.points.front());
            chain.clearances.push_back(chain.clearances.front());
            at = result.addVertex(chain.points.front(), chain.clearances.front());
        }
        const double third = chain.length() / 3.0;
        Chain second = chain.splitAt(third);
        Chain last = second.splitAt(third);
        const std::size_t b = result.addVertex(second.points.front(), second.clearances.front());
        const std::size_t c = result.addVertex(last.points.front(), last.clearances.front());
        result.addEdge(at, b, std::move(chain.points), std::move(chain.clearances));
        result.addEdge(b, c, std::move(second.points), std::move(second.clearances));
        result.addEdge(c, at, std::move(last.points), std::move(last.clearances));
    };

    for (std::size_t v = 0; v < numVertices(); ++v)
    {
        if (!junction[v])
            continue;
        for (std::size_t e : incident_[v])
        {
            if (used[e])
                continue;
            Chain chain;
            const std::size_t w = walk(v, e, chain);
            if (w == v)
                addLoop(std::move(chain), index[v]);
            else
                result.addEdge(index[v], index[w], std::move(chain.points), std::move(chain.clearances));
        }
    }

    // What is left are cycles through degree-2 vertices only.
    for (std::size_t e0 = 0; e0 < numEdges(); ++e0)
    {
        if (used[e0])
            continue;
        Chain chain;
        walk(edges_[e0].source, e0, chain);
        addLoop(std::move(chain), std::numeric_limits<std::size_t>::max());
    }
    return result.canonical();
}

Skeleton Skeleton::withoutSpurs(double maxClearance) const
{
    Skeleton current = simplified();
    for (;;)
    {
        std::vector<bool> keepVertex(current.numVertices(), true);
        std::vector<bool> keepEdge(current.numEdges(), true);
        bool changed = false;
        auto isTip = [&](std::size_t v)
        { return current.degree(v) == 1 && current.vertex(v).clearance <= maxClearance; };
        for (std::size_t e = 0; e < current.numEdges(); ++e)
        {
            const SkeletonEdge& edge = current.edge(e);
            const bool sourceTip = isTip(edge.source);
            const bool targetTip = isTip(edge.target);
            if (sourceTip == targetTip)
                continue;  // not a spur, or a lone edge between two corners
            keepEdge[e] = false;
            keepVertex[sourceTip ? edge.source : edge.target] = false;
            changed = true;
        }
        if (!changed)
            return current;
        current = subgraph(current, keepVertex, keepEdge).simplified();
    }
}

Skeleton Skeleton::pruned(double width) const
{
    const double half = width / 2.0;
    Skeleton result(dimension_);
    std::vector<std::size_t> index(numVertices(), std::numeric_limits<std::size_t>::max());
    auto vertexFor = [&](std::size_t v)
    {
        if (index[v] == std::numeric_limits<std::size_t>::max())
            index[v] = result.addVertex(vertices_[v].position, vertices_[v].clearance);
        return index[v];
    };
    for (std::size_t v = 0; v < numVertices(); ++v)
        if (incident_[v].empty())
            vertexFor(v);  // isolated already: not left isolated by the pruning
    for (const SkeletonEdge& edge : edges_)
    {
        if (edge.width() >= width)
        {
            result.addEdge(vertexFor(edge.source), vertexFor(edge.target), edge.points, edge.clearances);
            continue;
        }
        // Keep the stretches where the passage is wide enough; each cut becomes a dead end.
        const std::size_t n = edge.points.size();
        Chain piece;
        bool fromSource = false;
        auto finish = [&](bool atTarget)
        {
            if (piece.points.size() >= 2 && piece.length() > 1e-9)
            {
                const std::size_t a = fromSource
                                          ? vertexFor(edge.source)
                                          : result.addVertex(piece.points.front(), piece.clearances.front());
                const std::size_t b = atTarget
                                          ? vertexFor(edge.target)
                                          : result.addVertex(piece.points.back(), piece.clearances.back());
                result.addEdge(a, b, std::move(piece.points), std::move(piece.clearances));
            }
            piece = Chain{};
        };
        for (std::size_t i = 0; i < n; ++i)
        {
            const bool wide = edge.clearances[i] >= half;
            if (i == 0)
                fromSource = wide;
            else if (wide != (edge.clearances[i - 1] >= half))
            {
                // The clearance crosses width / 2 between points i - 1 and i.
                const double c0 = edge.clearances[i - 1], c1 = edge.clearances[i];
                const double t = std::clamp((half - c0) / (c1 - c0), 0.0, 1.0);
                const Eigen::Vector3d cut = edge.points[i - 1] + t * (edge.points[i] - edge.points[i - 1]);
                if (wide)
                    fromSource = false;
                piece.points.push_back(cut);
                piece.clearances.push_back(half);
                if (!wide)
                    finish(false);
            }
            if (wide)
            {
                piece.points.push_back(edge.points[i]);
                piece.clearances.push_back(edge.clearances[i]);
            }
        }
        if (!piece.points.empty())
            finish(edge.clearances[n - 1] >= half);
    }
    return result.simplified();
}

Skeleton Skeleton::canonical() const
{
    std::vector<std::size_t> order(numVertices());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b)
                     {
                         const SkeletonVertex& va = vertices_[a];
                         const SkeletonVertex& vb = vertices_[b];
                         if (lexLess(va.position, vb.position))
                             return true;
                         if (lexLess(vb.position, va.position))
                             return false;
                         return va.clearance < vb.clearance;
                     });
    std::vector<std::size_t> index(numVertices());
    Skeleton result(dimension_);
    for (std::size_t v : order)
        index[v] = result.addVertex(vertices_[v].position, vertices_[v].clearance);

    struct Item
    {
        std::size_t source, target, old;
        bool reversed;
    };
    std::vector<Item> items;
    for (std::size_t e = 0; e < numEdges(); ++e)
    {
        const std::size_t s = index[edges_[e].source];
        const std::size_t t = index[edges_[e].target];
        bool reversed = s > t;
        if (s == t)  // a self-loop: run it so that its second point is the smaller one
            reversed = lexLess(edges_[e].points[edges_[e].points.size() - 2], edges_[e].points[1]);
        items.push_back({std::min(s, t), std::max(s, t), e, reversed});
    }
    auto secondPoint = [&](const Item& item)
    {
        const auto& p = edges_[item.old].points;
        return item.reversed ? p[p.size() - 2] : p[1];
    };
    std::stable_sort(items.begin(), items.end(),
                     [&](const Item& a, const Item& b)
                     {
                         if (a.source != b.source)
                             return a.source < b.source;
                         if (a.target != b.target)
                             return a.target < b.target;
                         const Eigen::Vector3d pa = secondPoint(a), pb = secondPoint(b);
                         if (lexLess(pa, pb))
                             return true;
                         if (lexLess(pb, pa))
                             return false;
                         return edges_[a.old].length() < edges_[b.old].length();
                     });
    for (const Item& item : items)
    {
        std::vector<Eigen::Vector3d> points = edges_[item.old].points;
        std::vector<double> clearances = edges_[item.old].clearances;
        if (item.reversed)
        {
            std::reverse(points.begin(), points.end());
            std::reverse(clearances.begin(), clearances.end());
        }
        result.addEdge(item.source, item.target, std::move(points), std::move(clearances));
    }
    return result;
}

Skeleton Skeleton::subdivided(double maxLength) const
{
    if (!(maxLength > 0.0))
        throw std::invalid_argument("Skeleton::subdivided: maxLength must be positive");
    Skeleton result = *this;
    for (std::size_t e = 0; e < numEdges(); ++e)
    {
        const double length = edges_[e].length();
        const auto pieces = static_cast<std::size_t>(std::ceil(length / maxLength));
        // Split off equal pieces from the far end so the remaining part stays edge e.
        for (std::size_t k = pieces; k > 1; --k)
            result.splitEdge(e, length * static_cast<double>(k - 1) / static_cast<double>(pieces));
    }
    return result;
}

bool Skeleton::operator==(const Skeleton& other) const
{
    if (dimension_ != other.dimension_ || numVertices() != other.numVertices() ||
        numEdges() != other.numEdges())
        return false;
    for (std::size_t v = 0; v < numVertices(); ++v)
        if (vertices_[v].position != other.vertices_[v].position ||
            vertices_[v].clearance != other.vertices_[v].clearance)
            return false;
    for (std::size_t e = 0; e < numEdges(); ++e)
    {
        const SkeletonEdge& a = edges_[e];
        const SkeletonEdge& b = other.edges_[e];
        if (a.source != b.source || a.target != b.target || a.points != b.points ||
            a.clearances != b.clearances)
            return false;
    }
    return true;
}
}  // namespace ompl_cdr::skeleton
