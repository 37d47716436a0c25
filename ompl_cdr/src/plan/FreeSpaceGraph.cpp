#include "ompl_cdr/FreeSpaceGraph.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace ompl_cdr
{
namespace
{
/// Lattice neighbours joined: up to the (2, 1) knight moves in 2D (16 directions), the 26 cube neighbours
/// in 3D, so a lattice path is at most a few percent longer than the straight line in the open.
double linkFactor(int dimension)
{
    return dimension == 2 ? 2.25 : 1.75;
}

/// \a spacing, or coarser so that the lattice over \a bounds has at most \a maxLattice points.
double latticeSpacing(const Eigen::AlignedBox3d& bounds, int dimension, double spacing,
                      std::size_t maxLattice)
{
    const Eigen::Vector3d extent = bounds.sizes();
    auto latticeSize = [&](double h)
    {
        double n = 1.0;
        for (int a = 0; a < dimension; ++a)
            n *= std::floor(extent[a] / h) + 1.0;
        return n;
    };
    while (latticeSize(spacing) > static_cast<double>(maxLattice))
        spacing *= std::pow(latticeSize(spacing) / static_cast<double>(maxLattice), 1.0 / dimension) + 1e-3;
    return spacing;
}

/// Lattice coordinates on one axis: from the first point >= lo on the lattice through \a anchor.
std::vector<double> axisPoints(double lo, double hi, double anchor, double spacing)
{
    std::vector<double> xs;
    for (double x = anchor - spacing * std::floor((anchor - lo) / spacing); x <= hi + 1e-12; x += spacing)
        xs.push_back(x);
    return xs;
}
}  // namespace

FreeSpaceGraph::FreeSpaceGraph(CollisionCheckerPtr checker, std::size_t robot,
                               const Eigen::AlignedBox3d& bounds, int dimension, double spacing,
                               const Eigen::Vector3d& anchor, const std::vector<Eigen::Vector3d>& guides,
                               std::size_t maxLattice, const std::function<bool()>& stop)
    : checker_(std::move(checker)),
      robot_(robot),
      dimension_(dimension),
      spacing_(latticeSpacing(bounds, dimension, spacing, maxLattice)),
      linkRadius_(linkFactor(dimension) * spacing_),
      cells_(linkRadius_, dimension)
{
    const int axes = dimension_;
    const std::vector<double> xs = axisPoints(bounds.min().x(), bounds.max().x(), anchor.x(), spacing_);
    const std::vector<double> ys = axisPoints(bounds.min().y(), bounds.max().y(), anchor.y(), spacing_);
    const std::vector<double> zs = axes == 3
                                       ? axisPoints(bounds.min().z(), bounds.max().z(), anchor.z(), spacing_)
                                       : std::vector<double>{0.0};
    std::vector<Eigen::Vector3d> points;
    for (double z : zs)
        for (double y : ys)
            for (double x : xs)
                points.emplace_back(x, y, z);
    for (std::size_t k = 0; k < points.size(); ++k)
    {
        if (k % 256 == 0 && stop && stop())
            return;
        addVertex(points[k]);
    }
    // Guides where the lattice has no vertex near: dense polylines would multiply the edges for nothing.
    addPoints(guides, 0.5 * spacing_, stop);
    complete_ = !(stop && stop());
}

std::optional<std::size_t> FreeSpaceGraph::addVertex(const Eigen::Vector3d& p)
{
    if (!checker_->sweptFree(robot_, p, p))
        return std::nullopt;
    const std::size_t v = positions_.size();
    positions_.push_back(p);
    edges_.emplace_back();
    link(v);
    cells_.add(p, v);
    return v;
}

std::size_t FreeSpaceGraph::addPoints(const std::vector<Eigen::Vector3d>& points, double minDistance,
                                      const std::function<bool()>& stop)
{
    const double within = std::min(minDistance, linkRadius_);
    std::size_t added = 0;
    for (std::size_t k = 0; k < points.size(); ++k)
    {
        if (k % 256 == 0 && stop && stop())
            break;
        const Eigen::Vector3d& q = points[k];
        bool near = false;
        cells_.forNear(q, [&](std::size_t u) { near = near || (positions_[u] - q).norm() < within; });
        if (!near && addVertex(q))
            ++added;
    }
    return added;
}

void FreeSpaceGraph::link(std::size_t v)
{
    const Eigen::Vector3d p = positions_[v];
    cells_.forNear(p,
                   [&](std::size_t u)
                   {
                       const double length = (positions_[u] - p).norm();
                       if (length > linkRadius_ || length < 1e-12)
                           return;
                       const std::size_t id = status_.size();
                       status_.push_back(0);
                       edges_[v].push_back({u, length, id});
                       edges_[u].push_back({v, length, id});
                   });
}

bool FreeSpaceGraph::free(const Edge& e) const
{
    std::int8_t& status = status_[e.id];
    if (status == 0)
    {
        // The edge's two ends: the vertex whose list holds e is the other end of e.to's twin.
        const auto& back = edges_[e.to];
        const auto twin =
            std::find_if(back.begin(), back.end(), [&e](const Edge& b) { return b.id == e.id; });
        status = checker_->sweptFree(robot_, positions_[e.to], positions_[twin->to]) ? 1 : 2;
    }
    return status == 1;
}

void FreeSpaceGraph::truncate(std::size_t count)
{
    std::size_t firstEdge = status_.size();
    for (std::size_t v = count; v < positions_.size(); ++v)
    {
        for (const Edge& e : edges_[v])
            firstEdge = std::min(firstEdge, e.id);
        cells_.remove(positions_[v], v);
        for (const Edge& e : edges_[v])
            if (e.to < count)
            {
                auto& back = edges_[e.to];
                back.erase(std::remove_if(back.begin(), back.end(),
                                          [count](const Edge& b) { return b.to >= count; }),
                           back.end());
            }
    }
    positions_.resize(std::min(count, positions_.size()));
    edges_.resize(positions_.size());
    status_.resize(firstEdge);
}

std::vector<double> FreeSpaceGraph::distancesTo(std::size_t goal, double horizon) const
{
    const double infinity = std::numeric_limits<double>::infinity();
    std::vector<double> distance(positions_.size(), infinity);
    using Entry = std::pair<double, std::size_t>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
    distance[goal] = 0.0;
    open.push({0.0, goal});
    while (!open.empty())
    {
        const auto [d, v] = open.top();
        if (d > horizon)
        {
            // Dijkstra's order: everything not settled yet is at least this far.
            for (double& x : distance)
                if (x > d)
                    x = d;
            break;
        }
        open.pop();
        if (d > distance[v])
            continue;
        for (const Edge& e : edges_[v])
            if (d + e.length < distance[e.to] && free(e))
            {
                distance[e.to] = d + e.length;
                open.push({distance[e.to], e.to});
            }
    }
    return distance;
}
}  // namespace ompl_cdr
