#include "ompl_cdr/skeleton/QuerySkeleton.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>
#include <limits>
#include <list>
#include <numeric>
#include <stdexcept>
#include <tuple>

#include <Eigen/Sparse>

namespace ompl_cdr::skeleton
{
namespace
{
constexpr std::size_t npos = std::numeric_limits<std::size_t>::max();

/// Blocks (biconnected components) of the usable edges reachable from \a root, by Tarjan's edge-stack
/// algorithm (iterative). blockOf[e] is the block of edge e, npos if unreached or unusable. Self-loops
/// lie on no simple path and are left out.
std::size_t findBlocks(const Skeleton& skeleton, const std::vector<bool>& usable, std::size_t root,
                       std::vector<std::size_t>& blockOf, std::vector<bool>& reached)
{
    const std::size_t n = skeleton.numVertices();
    std::vector<std::size_t> disc(n, npos), low(n, npos);
    blockOf.assign(skeleton.numEdges(), npos);
    struct Frame
    {
        std::size_t v, parentEdge, next;
    };
    std::vector<Frame> frames;
    std::vector<std::size_t> edgeStack;
    std::size_t time = 0, blocks = 0;
    disc[root] = low[root] = time++;
    frames.push_back({root, npos, 0});
    while (!frames.empty())
    {
        Frame& f = frames.back();
        const auto& incident = skeleton.incidentEdges(f.v);
        if (f.next < incident.size())
        {
            const std::size_t e = incident[f.next++];
            const std::size_t v = f.v;
            if (!usable[e] || e == f.parentEdge)
                continue;
            const std::size_t w = skeleton.opposite(e, v);
            if (w == v)
                continue;
            if (disc[w] == npos)
            {
                edgeStack.push_back(e);
                disc[w] = low[w] = time++;
                frames.push_back({w, e, 0});  // invalidates f
            }
            else if (disc[w] < disc[v])
            {
                edgeStack.push_back(e);
                low[v] = std::min(low[v], disc[w]);
            }
            continue;
        }
        const Frame done = f;
        frames.pop_back();
        if (frames.empty())
            break;
        const std::size_t p = frames.back().v;
        low[p] = std::min(low[p], low[done.v]);
        if (low[done.v] >= disc[p])
        {
            // p separates done.v's subtree: the edges pushed since the tree edge p-done.v form a block.
            for (;;)
            {
                const std::size_t e = edgeStack.back();
                edgeStack.pop_back();
                blockOf[e] = blocks;
                if (e == done.parentEdge)
                    break;
            }
            ++blocks;
        }
    }
    reached.assign(n, false);
    for (std::size_t v = 0; v < n; ++v)
        reached[v] = disc[v] != npos;
    return blocks;
}

/// An st-numbering of a biconnected multigraph plus the edge {s, t} (Tarjan's simplification of
/// Even-Tarjan): every vertex but s and t has a neighbour numbered lower and one numbered higher.
/// \a adjacency lists (neighbour, edge id) for local vertices 0..n-1.
std::vector<std::size_t> stNumbering(
    const std::vector<std::vector<std::pair<std::size_t, std::size_t>>>& adjacency, std::size_t s,
    std::size_t t)
{
    const std::size_t n = adjacency.size();
    const std::size_t virtualEdge = npos - 1;
    std::vector<std::size_t> pre(n, npos), parent(n, npos), low(n, npos), order;
    struct Frame
    {
        std::size_t v, parentEdge, next;
    };
    // DFS from s whose first step is the edge {s, t}.
    pre[s] = 0;
    low[s] = s;
    order.push_back(s);
    pre[t] = 1;
    low[t] = t;
    parent[t] = s;
    order.push_back(t);
    // s's other edges are back edges from below t: the block minus s is connected, so everything is
    // found from t.
    std::vector<Frame> frames{{t, virtualEdge, 0}};
    std::size_t time = 2;
    while (!frames.empty())
    {
        Frame& f = frames.back();
        if (f.next < adjacency[f.v].size())
        {
            const auto [w, e] = adjacency[f.v][f.next++];
            const std::size_t v = f.v;
            if (e == f.parentEdge || w == v)
                continue;
            if (pre[w] == npos)
            {
                pre[w] = time++;
                low[w] = w;
                parent[w] = v;
                order.push_back(w);
                frames.push_back({w, e, 0});  // invalidates f
            }
            else if (pre[w] < pre[low[v]])
                low[v] = w;
            continue;
        }
        const std::size_t child = f.v;
        frames.pop_back();
        if (!frames.empty())
        {
            const std::size_t p = frames.back().v;
            if (pre[low[child]] < pre[low[p]])
                low[p] = low[child];
        }
    }
    enum Sign : std::int8_t
    {
        Minus,
        Plus
    };
    std::vector<Sign> sign(n, Minus);
    std::list<std::size_t> list{s, t};
    std::vector<std::list<std::size_t>::iterator> where(n);
    where[s] = list.begin();
    where[t] = std::next(list.begin());
    for (std::size_t v : order)
    {
        if (v == s || v == t)
            continue;
        const std::size_t p = parent[v];
        if (sign[low[v]] == Minus)
        {
            where[v] = list.insert(where[p], v);
            sign[p] = Plus;
        }
        else
        {
            where[v] = list.insert(std::next(where[p]), v);
            sign[p] = Minus;
        }
    }
    std::vector<std::size_t> number(n, npos);
    std::size_t k = 0;
    for (std::size_t v : list)
        number[v] = k++;
    return number;
}
}  // namespace

QuerySkeleton::QuerySkeleton(const Skeleton& skeleton, const Eigen::Vector3d& start,
                             const Eigen::Vector3d& goal, const QuerySkeletonOptions& options,
                             const Skeleton::VisibilityFn& visible)
    : skeleton_(skeleton)
{
    originalEdge_.resize(skeleton_.numEdges());
    std::iota(originalEdge_.begin(), originalEdge_.end(), 0);
    start_ = locate(start, options, visible);
    goal_ = locate(goal, options, visible);
    build(options.minWidth);
}

QuerySkeleton::QuerySkeleton(const Skeleton& skeleton, std::size_t startVertex, std::size_t goalVertex,
                             double minWidth)
    : skeleton_(skeleton), start_(startVertex), goal_(goalVertex)
{
    if (startVertex >= skeleton.numVertices() || goalVertex >= skeleton.numVertices())
        throw std::out_of_range("QuerySkeleton: start or goal vertex index out of range");
    originalEdge_.resize(skeleton_.numEdges());
    std::iota(originalEdge_.begin(), originalEdge_.end(), 0);
    build(minWidth);
}

std::size_t QuerySkeleton::locate(const Eigen::Vector3d& p, const QuerySkeletonOptions& options,
                                  const Skeleton::VisibilityFn& visible)
{
    if (!options.splitEdges)
    {
        std::size_t v = 0;
        if (!skeleton_.nearestVertex(p, options.minWidth, visible, v))
            throw std::invalid_argument("QuerySkeleton: no usable skeleton vertex near the query position");
        return v;
    }
    SkeletonPoint point;
    if (!skeleton_.nearestPoint(p, options.minWidth, visible, point))
    {
        // A skeleton of isolated vertices (e.g. an open convex room) still has vertices to start from.
        std::size_t v = 0;
        if (skeleton_.numEdges() == 0 && skeleton_.nearestVertex(p, 0.0, visible, v))
            return v;
        throw std::invalid_argument("QuerySkeleton: no usable skeleton point near the query position");
    }
    const SkeletonEdge& edge = skeleton_.edge(point.edge);
    if (point.arcLength <= options.snapDistance)
        return edge.source;
    if (point.arcLength >= edge.length() - options.snapDistance)
        return edge.target;
    const std::size_t v = skeleton_.splitEdge(point.edge, point.arcLength);
    originalEdge_.push_back(originalEdge_[point.edge]);
    return v;
}

void QuerySkeleton::build(double minWidth)
{
    const std::size_t n = skeleton_.numVertices();
    member_.assign(n, false);
    out_.assign(n, {});
    in_.assign(n, {});
    vertices_.clear();
    edges_.clear();
    solvable_ = false;

    if (start_ == goal_)
    {
        solvable_ = true;
        vertices_ = {start_};
        member_[start_] = true;
        return;
    }
    std::vector<bool> usable(skeleton_.numEdges(), true);
    if (minWidth > 0.0)
        for (std::size_t e = 0; e < skeleton_.numEdges(); ++e)
            usable[e] = skeleton_.edge(e).width() >= minWidth;

    std::vector<std::size_t> blockOf;
    std::vector<bool> reached;
    const std::size_t numBlocks = findBlocks(skeleton_, usable, start_, blockOf, reached);
    if (!reached[goal_])
        return;
    solvable_ = true;

    // ---- the path start -> goal in the block-cut tree (nodes: vertices 0..n-1, blocks n..) ----
    std::vector<std::vector<std::size_t>> blockEdges(numBlocks), blockVertices(numBlocks);
    for (std::size_t e = 0; e < skeleton_.numEdges(); ++e)
    {
        if (blockOf[e] == npos)
            continue;
        blockEdges[blockOf[e]].push_back(e);
        blockVertices[blockOf[e]].push_back(skeleton_.edge(e).source);
        blockVertices[blockOf[e]].push_back(skeleton_.edge(e).target);
    }
    std::vector<std::vector<std::size_t>> vertexBlocks(n);
    for (std::size_t b = 0; b < numBlocks; ++b)
    {
        auto& vs = blockVertices[b];
        std::sort(vs.begin(), vs.end());
        vs.erase(std::unique(vs.begin(), vs.end()), vs.end());
        for (std::size_t v : vs)
            vertexBlocks[v].push_back(b);
    }
    std::vector<std::size_t> parentNode(n + numBlocks, npos);
    std::deque<std::size_t> queue{start_};
    parentNode[start_] = start_;
    while (!queue.empty() && parentNode[goal_] == npos)
    {
        const std::size_t node = queue.front();
        queue.pop_front();
        const auto& next = node < n ? vertexBlocks[node] : blockVertices[node - n];
        for (std::size_t m : next)
        {
            const std::size_t id = node < n ? m + n : m;
            if (parentNode[id] == npos)
            {
                parentNode[id] = node;
                queue.push_back(id);
            }
        }
    }
    std::vector<std::size_t> path;  // goal, block, cut vertex, block, ..., start
    for (std::size_t node = goal_; node != start_; node = parentNode[node])
        path.push_back(node);
    path.push_back(start_);
    std::reverse(path.begin(), path.end());

    // ---- orient each block on the path from its entry to its exit ----
    vertices_.push_back(start_);
    for (std::size_t k = 1; k + 1 < path.size(); k += 2)
    {
        const std::size_t entry = path[k - 1], exit = path[k + 1];
        const std::vector<std::size_t>& vs = blockVertices[path[k] - n];
        const std::vector<std::size_t>& es = blockEdges[path[k] - n];
        const std::size_t m = vs.size();
        auto local = [&](std::size_t v)
        { return static_cast<std::size_t>(std::lower_bound(vs.begin(), vs.end(), v) - vs.begin()); };
        const std::size_t a = local(entry), b = local(exit);

        // Electrical potential: 0 at the entry, 1 at the exit, harmonic elsewhere.
        std::vector<double> potential(m, 0.0);
        potential[b] = 1.0;
        std::vector<std::size_t> unknown(m, npos);
        std::size_t numUnknown = 0;
        for (std::size_t i = 0; i < m; ++i)
            if (i != a && i != b)
                unknown[i] = numUnknown++;
        if (numUnknown > 0)
        {
            std::vector<Eigen::Triplet<double>> triplets;
            Eigen::VectorXd rhs = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(numUnknown));
            for (std::size_t e : es)
            {
                const std::size_t u = local(skeleton_.edge(e).source), w = local(skeleton_.edge(e).target);
                const double g = 1.0 / std::max(skeleton_.edge(e).length(), 1e-9);
                for (auto [x, y] : {std::pair{u, w}, std::pair{w, u}})
                {
                    if (unknown[x] == npos)
                        continue;
                    const auto ix = static_cast<Eigen::Index>(unknown[x]);
                    triplets.emplace_back(ix, ix, g);
                    if (unknown[y] != npos)
                        triplets.emplace_back(ix, static_cast<Eigen::Index>(unknown[y]), -g);
                    else
                        rhs[ix] += g * potential[y];
                }
            }
            Eigen::SparseMatrix<double> laplacian(static_cast<Eigen::Index>(numUnknown),
                                                  static_cast<Eigen::Index>(numUnknown));
            laplacian.setFromTriplets(triplets.begin(), triplets.end());
            Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(laplacian);
            const Eigen::VectorXd x = solver.solve(rhs);
            if (solver.info() == Eigen::Success)
                for (std::size_t i = 0; i < m; ++i)
                    if (unknown[i] != npos)
                        potential[i] = x[static_cast<Eigen::Index>(unknown[i])];
        }

        std::vector<std::vector<std::pair<std::size_t, std::size_t>>> adjacency(m);
        for (std::size_t e : es)
        {
            const std::size_t u = local(skeleton_.edge(e).source), w = local(skeleton_.edge(e).target);
            adjacency[u].push_back({w, e});
            adjacency[w].push_back({u, e});
        }
        const std::vector<std::size_t> st = stNumbering(adjacency, a, b);

        // Orient by (potential, st-number); fall back to the st-number alone should rounding of the
        // potential leave a vertex without a way in or out.
        auto orient = [&](bool usePotential, std::vector<std::tuple<std::int64_t, std::size_t>>& key)
        {
            key.resize(m);
            for (std::size_t i = 0; i < m; ++i)
                key[i] = {usePotential ? std::llround(std::clamp(potential[i], 0.0, 1.0) * 1e12) : 0, st[i]};
            std::vector<int> ins(m, 0), outs(m, 0);
            for (std::size_t e : es)
            {
                std::size_t u = local(skeleton_.edge(e).source), w = local(skeleton_.edge(e).target);
                if (key[w] < key[u])
                    std::swap(u, w);
                ++outs[u];
                ++ins[w];
            }
            for (std::size_t i = 0; i < m; ++i)
                if ((i != a && ins[i] == 0) || (i != b && outs[i] == 0) || (i == a && ins[i] > 0) ||
                    (i == b && outs[i] > 0))
                    return false;
            return true;
        };
        std::vector<std::tuple<std::int64_t, std::size_t>> key;
        if (!orient(true, key) && !orient(false, key))
            throw std::logic_error("QuerySkeleton: no bipolar orientation found for a block");

        for (std::size_t e : es)
        {
            const std::size_t u = local(skeleton_.edge(e).source), w = local(skeleton_.edge(e).target);
            const std::size_t from = key[u] < key[w] ? vs[u] : vs[w];
            const DirectedEdge d = skeleton_.directed(e, from);
            edges_.push_back(d);
            out_[from].push_back(d);
            in_[skeleton_.targetOf(d)].push_back(d);
        }
        std::vector<std::size_t> order(m);
        std::iota(order.begin(), order.end(), 0);
        std::sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return key[i] < key[j]; });
        for (std::size_t i : order)
            if (i != a)
                vertices_.push_back(vs[i]);
    }
    for (std::size_t v : vertices_)
        member_[v] = true;
}
}  // namespace ompl_cdr::skeleton
