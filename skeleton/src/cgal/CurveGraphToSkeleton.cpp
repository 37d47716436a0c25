// The CGAL-free half of the 3D curvature skeleton: workspace helpers and the conversion of a raw curve
// skeleton into a Skeleton (chains, spur pruning, recentring, dead-end extension, resampling).

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>

#include "CurvatureSkeletonDetail.h"
#include "ompl_cdr/skeleton/CurvatureSkeleton3D.h"

namespace ompl_cdr::skeleton
{
namespace detail
{
namespace
{
/// Distance to a box, negative (minus the depth) inside.
double signedBoxDistance(const Box& box, const Eigen::Vector3d& p)
{
    double outside = 0.0;
    double inside = -std::numeric_limits<double>::infinity();
    for (int i = 0; i < 3; ++i)
    {
        const double d = std::max(box.min[i] - p[i], p[i] - box.max[i]);
        if (d > 0.0)
            outside += d * d;
        inside = std::max(inside, d);
    }
    return outside > 0.0 ? std::sqrt(outside) : inside;
}

/// Extent of the overlap of [a0, a1] and [b0, b1] (negative if apart).
double overlap(double a0, double a1, double b0, double b1)
{
    return std::min(a1, b1) - std::max(a0, b0);
}

std::size_t findRoot(std::vector<std::size_t>& parent, std::size_t i)
{
    while (parent[i] != i)
        i = parent[i] = parent[parent[i]];
    return i;
}
}  // namespace

std::vector<Box> clippedObstacles(const Workspace& workspace, std::vector<std::size_t>* originalIndex)
{
    std::vector<Box> result;
    if (originalIndex)
        originalIndex->clear();
    for (std::size_t i = 0; i < workspace.boxes.size(); ++i)
    {
        Box clipped;
        clipped.min = workspace.boxes[i].min.cwiseMax(workspace.bounds.min);
        clipped.max = workspace.boxes[i].max.cwiseMin(workspace.bounds.max);
        if ((clipped.max - clipped.min).minCoeff() <= 0.0)
            continue;
        result.push_back(clipped);
        if (originalIndex)
            originalIndex->push_back(i);
    }
    return result;
}

double signedClearance(const Workspace& workspace, const Eigen::Vector3d& p)
{
    double best = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 3; ++i)
        best = std::min({best, p[i] - workspace.bounds.min[i], workspace.bounds.max[i] - p[i]});
    for (const Box& box : workspace.boxes)
        best = std::min(best, signedBoxDistance(box, p));
    return best;
}

double freeRayLength(const Workspace& workspace, const Eigen::Vector3d& origin,
                     const Eigen::Vector3d& direction)
{
    const double eps = 1e-9 * std::max(1.0, (workspace.bounds.max - workspace.bounds.min).norm());
    double length = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 3; ++i)
        if (direction[i] != 0.0)
            length = std::min(
                length,
                ((direction[i] > 0.0 ? workspace.bounds.max[i] : workspace.bounds.min[i]) - origin[i]) /
                    direction[i]);
    for (const Box& box : workspace.boxes)
    {
        // Slab test.
        double enter = -std::numeric_limits<double>::infinity();
        double exit = std::numeric_limits<double>::infinity();
        for (int i = 0; i < 3 && enter <= exit; ++i)
        {
            if (direction[i] == 0.0)
            {
                if (origin[i] < box.min[i] || origin[i] > box.max[i])
                    exit = -std::numeric_limits<double>::infinity();
                continue;
            }
            double t0 = (box.min[i] - origin[i]) / direction[i];
            double t1 = (box.max[i] - origin[i]) / direction[i];
            if (t0 > t1)
                std::swap(t0, t1);
            enter = std::max(enter, t0);
            exit = std::min(exit, t1);
        }
        if (enter <= exit && exit > eps)
            length = std::min(length, std::max(enter, 0.0));
    }
    return std::max(length, 0.0);
}

std::vector<std::size_t> floatingObstacles(const Workspace& workspace, const std::vector<Box>& obstacles)
{
    const std::size_t n = obstacles.size();
    std::vector<std::size_t> parent(n + 1);  // n stands for the bounds
    std::iota(parent.begin(), parent.end(), 0);
    auto unite = [&](std::size_t i, std::size_t j) { parent[findRoot(parent, i)] = findRoot(parent, j); };
    for (std::size_t i = 0; i < n; ++i)
    {
        const Box& x = obstacles[i];
        for (int a = 0; a < 3; ++a)
            if (x.min[a] <= workspace.bounds.min[a] || x.max[a] >= workspace.bounds.max[a])
                unite(i, n);
        for (std::size_t j = i + 1; j < n; ++j)
        {
            // Touching means sharing a patch of positive area: at most one axis with zero overlap.
            const Box& y = obstacles[j];
            int zero = 0;
            bool apart = false;
            for (int a = 0; a < 3; ++a)
            {
                const double o = overlap(x.min[a], x.max[a], y.min[a], y.max[a]);
                apart = apart || o < 0.0;
                zero += o == 0.0;
            }
            if (!apart && zero <= 1)
                unite(i, j);
        }
    }
    std::vector<std::size_t> floating;
    for (std::size_t i = 0; i < n; ++i)
        if (findRoot(parent, i) != findRoot(parent, n))
            floating.push_back(i);
    return floating;
}
}  // namespace detail

namespace
{
constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

struct Chain
{
    std::size_t a{0}, b{0};
    std::vector<Eigen::Vector3d> points;  ///< points.front() at node a, points.back() at node b
    bool alive{true};
};

double polylineLength(const std::vector<Eigen::Vector3d>& points)
{
    double length = 0.0;
    for (std::size_t i = 1; i < points.size(); ++i)
        length += (points[i] - points[i - 1]).norm();
    return length;
}

/// The curve graph as nodes (junctions and dead ends) joined by chains.
class ChainGraph
{
public:
    ChainGraph(const Workspace& workspace, const CurveGraph& graph, const CurvatureSkeletonOptions& options)
        : workspace_(workspace), options_(options)
    {
        build(graph);
    }

    void pruneSpurs();
    void recenter();
    void relocateJunctions();
    /// Cuts back dead-end tips where the clearance falls below \a ratio x the passage's half width, and
    /// (with \a extend) extends the others along the clearance ridge up to there.
    void fixDeadEnds(double ratio, bool extend);
    Skeleton toSkeleton();

private:
    double clearance(const Eigen::Vector3d& p) const { return detail::signedClearance(workspace_, p); }
    std::size_t degree(std::size_t node) const;
    void build(const CurveGraph& graph);
    void removeChain(std::size_t c);
    void mergeAt(std::size_t node);
    Eigen::Vector3d recenterAcross(const Eigen::Vector3d& p, const Eigen::Vector3d& direction,
                                   double maxShift) const;
    std::vector<Eigen::Vector3d> resample(const std::vector<Eigen::Vector3d>& points) const;
    double passageRadius(const std::vector<Eigen::Vector3d>& outward) const;
    std::vector<Eigen::Vector3d> outwardFrom(std::size_t chain, bool fromA) const;
    void computeJunctionRadii();
    bool segmentFree(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const;
    void addEdge(Skeleton& skeleton, std::size_t from, std::size_t to,
                 std::vector<Eigen::Vector3d> points) const;
    static std::vector<std::vector<Eigen::Vector3d>> splitInThree(const std::vector<Eigen::Vector3d>& points);

    const Workspace& workspace_;
    const CurvatureSkeletonOptions& options_;
    std::vector<Eigen::Vector3d> nodes_;
    std::vector<bool> nodeAlive_;
    std::vector<std::vector<std::size_t>> nodeChains_;  ///< a self-loop appears twice
    std::vector<Chain> chains_;
    std::vector<double> junctionRadius_;  ///< see computeJunctionRadii()
};

std::size_t ChainGraph::degree(std::size_t node) const
{
    return nodeChains_[node].size();
}

void ChainGraph::build(const CurveGraph& graph)
{
    const std::size_t n = graph.points.size();
    std::vector<std::vector<std::size_t>> adjacent(n);
    for (const auto& [i, j] : graph.segments)
    {
        if (i >= n || j >= n)
            throw CurvatureSkeletonError(
                "curveGraphToSkeleton: a segment refers to a point that does not exist");
        if (i != j)
        {
            adjacent[i].push_back(j);
            adjacent[j].push_back(i);
        }
    }
    for (auto& list : adjacent)
    {
        std::sort(list.begin(), list.end());
        list.erase(std::unique(list.begin(), list.end()), list.end());
    }

    std::vector<std::size_t> nodeOf(n, kNone);
    auto makeNode = [&](std::size_t p)
    {
        nodeOf[p] = nodes_.size();
        nodes_.push_back(graph.points[p]);
        nodeAlive_.push_back(true);
        nodeChains_.emplace_back();
    };
    for (std::size_t p = 0; p < n; ++p)
        if (adjacent[p].size() != 2)
            makeNode(p);

    // used[p][k]: the segment from p to adjacent[p][k] belongs to a chain already.
    std::vector<std::vector<bool>> used(n);
    for (std::size_t p = 0; p < n; ++p)
        used[p].assign(adjacent[p].size(), false);
    auto markUsed = [&](std::size_t p, std::size_t q)
    {
        used[p][std::lower_bound(adjacent[p].begin(), adjacent[p].end(), q) - adjacent[p].begin()] = true;
        used[q][std::lower_bound(adjacent[q].begin(), adjacent[q].end(), p) - adjacent[q].begin()] = true;
    };
    auto trace = [&](std::size_t start, std::size_t k)
    {
        Chain chain;
        chain.a = nodeOf[start];
        chain.points.push_back(graph.points[start]);
        std::size_t previous = start, current = adjacent[start][k];
        markUsed(previous, current);
        while (nodeOf[current] == kNone)
        {
            chain.points.push_back(graph.points[current]);
            const std::size_t next =
                adjacent[current][0] == previous ? adjacent[current][1] : adjacent[current][0];
            markUsed(current, next);
            previous = current;
            current = next;
        }
        chain.points.push_back(graph.points[current]);
        chain.b = nodeOf[current];
        nodeChains_[chain.a].push_back(chains_.size());
        nodeChains_[chain.b].push_back(chains_.size());
        chains_.push_back(std::move(chain));
    };

    for (std::size_t p = 0; p < n; ++p)
        if (nodeOf[p] != kNone)
            for (std::size_t k = 0; k < adjacent[p].size(); ++k)
                if (!used[p][k])
                    trace(p, k);
    // What is left are closed loops of degree-2 points: each gets a node at its first point.
    for (std::size_t p = 0; p < n; ++p)
        if (!adjacent[p].empty() && !used[p][0])
        {
            makeNode(p);
            trace(p, 0);
        }
}

void ChainGraph::removeChain(std::size_t c)
{
    chains_[c].alive = false;
    for (std::size_t node : {chains_[c].a, chains_[c].b})
    {
        auto& list = nodeChains_[node];
        const auto it = std::find(list.begin(), list.end(), c);
        if (it != list.end())
            list.erase(it);
    }
}

/// Joins the two chains meeting at a degree-2 node into one.
void ChainGraph::mergeAt(std::size_t node)
{
    const std::size_t c1 = nodeChains_[node][0], c2 = nodeChains_[node][1];
    if (c1 == c2)
        return;  // a closed loop through this node only: keep the node
    Chain first = chains_[c1], second = chains_[c2];
    if (first.b != node)
    {
        std::reverse(first.points.begin(), first.points.end());
        std::swap(first.a, first.b);
    }
    if (second.a != node)
    {
        std::reverse(second.points.begin(), second.points.end());
        std::swap(second.a, second.b);
    }
    removeChain(c1);
    removeChain(c2);
    Chain merged;
    merged.a = first.a;
    merged.b = second.b;
    merged.points = std::move(first.points);
    merged.points.insert(merged.points.end(), second.points.begin() + 1, second.points.end());
    nodeChains_[merged.a].push_back(chains_.size());
    nodeChains_[merged.b].push_back(chains_.size());
    chains_.push_back(std::move(merged));
    nodeAlive_[node] = false;
}

void ChainGraph::pruneSpurs()
{
    while (true)
    {
        // The shortest spur first: removing it can turn its junction into a plain chain point.
        std::size_t best = kNone;
        double bestLength = std::numeric_limits<double>::infinity();
        for (std::size_t c = 0; c < chains_.size(); ++c)
        {
            const Chain& chain = chains_[c];
            if (!chain.alive || chain.a == chain.b)
                continue;
            const std::size_t da = degree(chain.a), db = degree(chain.b);
            std::size_t junction = kNone;
            if (da == 1 && db >= 3)
                junction = chain.b;
            else if (db == 1 && da >= 3)
                junction = chain.a;
            if (junction == kNone)
                continue;
            const double length = polylineLength(chain.points);
            if (length < options_.spurLengthFactor * clearance(nodes_[junction]) && length < bestLength)
            {
                best = c;
                bestLength = length;
            }
        }
        if (best == kNone)
            return;
        const std::size_t deadEnd = degree(chains_[best].a) == 1 ? chains_[best].a : chains_[best].b;
        const std::size_t junction = chains_[best].a == deadEnd ? chains_[best].b : chains_[best].a;
        removeChain(best);
        nodeAlive_[deadEnd] = false;
        if (degree(junction) == 2)
            mergeAt(junction);
    }
}

Eigen::Vector3d ChainGraph::recenterAcross(const Eigen::Vector3d& p, const Eigen::Vector3d& direction,
                                           double maxShift) const
{
    // Pattern search in the plane across the curve for the largest clearance. Deterministic, and the
    // clearance (a distance field) is 1-Lipschitz, so steps of a quarter of it are safe.
    const Eigen::Vector3d t = direction.normalized();
    const Eigen::Vector3d helper =
        std::abs(t.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    const Eigen::Vector3d u = t.cross(helper).normalized();
    const Eigen::Vector3d v = t.cross(u);
    const double s = std::sqrt(0.5);
    const Eigen::Vector3d moves[8] = {u, -u, v, -v, s * (u + v), s * (u - v), s * (-u + v), s * (-u - v)};

    Eigen::Vector3d best = p;
    double bestValue = clearance(p);
    // Steps grow with the clearance (a point on a wall must still be able to leave it quickly).
    const double floorStep = 0.02 * std::max(maxShift, options_.sampleSpacing);
    auto safeStep = [&](double value) { return 0.25 * std::max(std::abs(value), floorStep); };
    double step = safeStep(bestValue);
    const double tolerance = 1e-4 * std::max(std::abs(bestValue), floorStep);
    for (int iteration = 0; iteration < 200 && step > tolerance; ++iteration)
    {
        Eigen::Vector3d candidate = best;
        double candidateValue = bestValue;
        for (const Eigen::Vector3d& move : moves)
        {
            const Eigen::Vector3d q = best + step * move;
            if ((q - p).norm() > maxShift)
                continue;
            // A real gain, not a creep along a plateau: where the clearance is set by a wall the plane
            // is nearly parallel to, tiny gains would drag the point sideways.
            const double value = clearance(q);
            if (value > candidateValue + 0.1 * step)
            {
                candidate = q;
                candidateValue = value;
            }
        }
        if (candidateValue > bestValue)
        {
            best = candidate;
            bestValue = candidateValue;
            step = std::min(2.0 * step, safeStep(bestValue));
        }
        else
            step *= 0.5;
    }
    return best;
}

double ChainGraph::passageRadius(const std::vector<Eigen::Vector3d>& outward) const
{
    // The largest clearance within about two of them along the chain.
    double radius = 0.0, walked = 0.0;
    for (std::size_t i = 0; i < outward.size(); ++i)
    {
        if (i > 0)
            walked += (outward[i] - outward[i - 1]).norm();
        radius = std::max(radius, clearance(outward[i]));
        if (walked > 2.0 * radius)
            break;
    }
    return radius;
}

std::vector<Eigen::Vector3d> ChainGraph::outwardFrom(std::size_t chain, bool fromA) const
{
    std::vector<Eigen::Vector3d> points = chains_[chain].points;
    if (!fromA)
        std::reverse(points.begin(), points.end());
    return points;
}

void ChainGraph::computeJunctionRadii()
{
    // A junction's radius: at least its clearance, and the half width of its widest branch, since MCF
    // may have put the junction itself against a wall.
    junctionRadius_.assign(nodes_.size(), 0.0);
    for (std::size_t node = 0; node < nodes_.size(); ++node)
    {
        if (!nodeAlive_[node] || degree(node) < 3)
            continue;
        double radius = clearance(nodes_[node]);
        for (std::size_t c : nodeChains_[node])
        {
            if (chains_[c].a == node)
                radius = std::max(radius, passageRadius(outwardFrom(c, true)));
            if (chains_[c].b == node)
                radius = std::max(radius, passageRadius(outwardFrom(c, false)));
        }
        junctionRadius_[node] = radius;
    }
}

void ChainGraph::recenter()
{
    if (!options_.recenter)
        return;
    computeJunctionRadii();
    for (Chain& chain : chains_)
    {
        if (!chain.alive || chain.points.size() < 2)
            continue;
        // MCF's curve can have long straight segments (where the flow collapsed a region to a few
        // points): put points along them first, so that the middle of the segment is recentred too.
        std::vector<Eigen::Vector3d> dense{chain.points.front()};
        for (std::size_t i = 1; i < chain.points.size(); ++i)
        {
            const Eigen::Vector3d& p = chain.points[i - 1];
            const Eigen::Vector3d& q = chain.points[i];
            const auto pieces =
                static_cast<std::size_t>(std::max(1.0, std::ceil((q - p).norm() / options_.sampleSpacing)));
            for (std::size_t k = 1; k <= pieces; ++k)
                dense.push_back(p + (q - p) * (static_cast<double>(k) / static_cast<double>(pieces)));
        }
        chain.points = std::move(dense);
        const std::size_t n = chain.points.size();
        const std::vector<Eigen::Vector3d> original = chain.points;
        std::vector<double> originalClearance(n);
        for (std::size_t i = 0; i < n; ++i)
            originalClearance[i] = clearance(original[i]);
        // How far a point may move: the passage's half width around it, so that a curve that MCF
        // pulled across a bend or against a wall can be brought back to the middle (the search only
        // climbs the clearance, so it cannot leave the passage).
        // MCF's points may all hug the same inner corner, or even cut through an obstacle: allow a
        // point to move as far as the chain's widest place (the climb keeps it in its passage).
        const double chainMax = *std::max_element(originalClearance.begin(), originalClearance.end());
        auto maxShift = [&](std::size_t i) {
            return std::max({std::abs(originalClearance[i]), options_.sampleSpacing, chainMax});
        };

        // Dead-end tips too: what is done with them next depends on their clearance.
        for (bool atB : {false, true})
        {
            const std::size_t node = atB ? chain.b : chain.a;
            const std::size_t i = atB ? n - 1 : 0;
            const std::size_t next = atB ? n - 2 : 1;
            if (degree(node) != 1 || (original[i] - original[next]).norm() <= 0.0)
                continue;
            chain.points[i] = recenterAcross(original[i], original[i] - original[next], maxShift(i));
            nodes_[node] = chain.points[i];
        }

        // Points inside a junction's free ball are left alone: there the plane across the curve meets
        // the other branches and its widest place is no centre line. relocateJunctions() replaces them.
        auto nearJunction = [&](std::size_t node, const Eigen::Vector3d& p)
        {
            return degree(node) >= 3 &&
                   (p - nodes_[node]).norm() < std::min(junctionRadius_[node], clearance(nodes_[node]));
        };
        for (std::size_t i = 1; i + 1 < n; ++i)
        {
            const Eigen::Vector3d& p = original[i];
            if (nearJunction(chain.a, p) || nearJunction(chain.b, p))
                continue;
            const Eigen::Vector3d tangent = original[i + 1] - original[i - 1];
            if (tangent.norm() <= 0.0)
                continue;
            chain.points[i] = recenterAcross(p, tangent, maxShift(i));
        }
    }
}

bool ChainGraph::segmentFree(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const
{
    // Sphere tracing: the free ball around each point can be stepped across.
    const double length = (b - a).norm();
    for (double t = 0.0;;)
    {
        const double c = clearance(a + (length > 0.0 ? t / length : 0.0) * (b - a));
        if (c <= 1e-9)
            return false;
        if (t >= length)
            return true;
        t = std::min(length, t + c);
    }
}

void ChainGraph::relocateJunctions()
{
    if (!options_.recenter)
        return;
    for (std::size_t node = 0; node < nodes_.size(); ++node)
    {
        if (!nodeAlive_[node] || degree(node) < 3)
            continue;
        const std::vector<std::size_t>& incident = nodeChains_[node];
        bool selfLoop = false;
        for (std::size_t c : incident)
            selfLoop = selfLoop || chains_[c].a == chains_[c].b;
        const Eigen::Vector3d old = nodes_[node];
        const double radius = junctionRadius_.empty() ? 0.0 : junctionRadius_[node];
        if (selfLoop || radius <= 0.0)
            continue;

        // MCF pulls junctions towards the thinner branch. Put the junction where the branches' centre
        // lines (fitted just outside the junction's free ball, where the points were recentred) meet,
        // in the least-squares sense.
        Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
        Eigen::Vector3d b = Eigen::Vector3d::Zero();
        std::vector<Eigen::Matrix3d> acrossLines;
        std::vector<Eigen::Vector3d> lineMeans;
        int lines = 0;
        for (std::size_t c : incident)
        {
            std::vector<Eigen::Vector3d> outward = chains_[c].points;
            if (chains_[c].a != node)
                std::reverse(outward.begin(), outward.end());
            std::vector<Eigen::Vector3d> window;
            for (std::size_t i = 1; i < outward.size(); ++i)
            {
                const double d = (outward[i] - old).norm();
                if (d > 3.0 * radius)
                    break;
                if (d > radius)
                    window.push_back(outward[i]);
            }
            if (window.size() < 2 || (window.back() - window.front()).norm() < 0.25 * radius)
                continue;
            const Eigen::Vector3d direction = (window.back() - window.front()).normalized();
            Eigen::Vector3d mean = Eigen::Vector3d::Zero();
            for (const Eigen::Vector3d& p : window)
                mean += p;
            mean /= static_cast<double>(window.size());
            const Eigen::Matrix3d across = Eigen::Matrix3d::Identity() - direction * direction.transpose();
            a += across;
            b += across * mean;
            acrossLines.push_back(across);
            lineMeans.push_back(mean);
            ++lines;
        }
        if (lines < 2)
            continue;
        // Parallel lines leave a direction free: a little pull towards the old place fixes it.
        const double pull = 1e-3 * a.trace();
        const Eigen::Vector3d moved =
            (a + pull * Eigen::Matrix3d::Identity()).ldlt().solve(b + pull * old).eval();
        // A junction MCF put against a wall may move across the passage; one in the open stays near.
        const double reach = clearance(old) < 0.5 * radius ? 2.0 * radius : radius;
        if (!moved.allFinite() || (moved - old).norm() > reach ||
            clearance(moved) < std::max(0.9 * clearance(old), 0.5 * radius))
            continue;
        // Only where the branches are straight passages whose centre lines really meet (tunnels); the
        // curved branches of a room around pillars have no common point worth moving to.
        double miss = 0.0;
        for (std::size_t k = 0; k < acrossLines.size(); ++k)
            miss = std::max(miss, (acrossLines[k] * (moved - lineMeans[k])).norm());
        if (miss > 0.25 * radius)
            continue;

        // Each branch now starts with a straight segment from the new junction to its first point
        // outside the old junction ball (the far end at the latest); all of them must be free.
        std::vector<std::vector<Eigen::Vector3d>> rebuilt;
        bool free = true;
        for (std::size_t c : incident)
        {
            std::vector<Eigen::Vector3d> outward = outwardFrom(c, chains_[c].a == node);
            std::size_t keepFrom = 1;
            while (keepFrom + 1 < outward.size() && (outward[keepFrom] - old).norm() < radius)
                ++keepFrom;
            outward.erase(outward.begin() + 1, outward.begin() + static_cast<long>(keepFrom));
            outward.front() = moved;
            free = free && segmentFree(outward[0], outward[1]);
            rebuilt.push_back(std::move(outward));
        }
        if (!free)
            continue;
        for (std::size_t k = 0; k < incident.size(); ++k)
        {
            Chain& chain = chains_[incident[k]];
            if (chain.a != node)
                std::reverse(rebuilt[k].begin(), rebuilt[k].end());
            chain.points = std::move(rebuilt[k]);
        }
        nodes_[node] = moved;
    }
}

void ChainGraph::fixDeadEnds(double ratio, bool extend)
{
    if (!(ratio > 0.0 && ratio < 1.0))
        return;
    for (std::size_t node = 0; node < nodes_.size(); ++node)
    {
        if (!nodeAlive_[node] || degree(node) != 1)
            continue;
        Chain& chain = chains_[nodeChains_[node][0]];
        const bool atEnd = chain.b == node;
        std::vector<Eigen::Vector3d> points = chain.points;
        if (!atEnd)
            std::reverse(points.begin(), points.end());

        // The passage's half width near the tip.
        const double reference = passageRadius(std::vector<Eigen::Vector3d>(points.rbegin(), points.rend()));
        const double threshold = ratio * reference;
        if (reference <= 0.0)
            continue;

        auto crossing = [&](const Eigen::Vector3d& inside, const Eigen::Vector3d& outside)
        {
            // The point between the two where the clearance falls to the threshold.
            double lo = 0.0, hi = 1.0;
            for (int k = 0; k < 40; ++k)
            {
                const double mid = 0.5 * (lo + hi);
                (clearance(inside + mid * (outside - inside)) >= threshold ? lo : hi) = mid;
            }
            return Eigen::Vector3d(inside + lo * (outside - inside));
        };

        // MCF tips run on towards the end wall, where the passage gets narrower than it is: cut them
        // back to where the clearance is still the threshold, so the edge keeps the passage's width.
        std::size_t last = points.size() - 1;
        while (last > 0 && clearance(points[last]) < threshold)
            --last;
        if (last + 1 < points.size())
        {
            const Eigen::Vector3d cut = crossing(points[last], points[last + 1]);
            points.resize(last + 1);
            if ((cut - points.back()).norm() > 1e-9)
                points.push_back(cut);
        }
        else if (extend)
        {
            // Otherwise the tip stops short of the end: extend it along the ridge of the clearance.
            const double back = std::max(reference, 2.0 * options_.sampleSpacing);
            double along = 0.0;
            Eigen::Vector3d from = points.front();
            for (std::size_t i = points.size() - 1; i > 0; --i)
            {
                along += (points[i] - points[i - 1]).norm();
                if (along >= back)
                {
                    from = points[i - 1];
                    break;
                }
            }
            Eigen::Vector3d direction = points.back() - from;
            if (direction.norm() > 0.0)
            {
                direction.normalize();
                if (options_.recenter && points.size() > 1)
                {
                    const Eigen::Vector3d centred = recenterAcross(points.back(), direction, reference);
                    if (clearance(centred) >= threshold)
                        points.back() = centred;
                }
                // The rest of the skeleton, so that the extension never runs into another branch.
                std::vector<Eigen::Vector3d> others;
                for (std::size_t c = 0; c < chains_.size(); ++c)
                    if (chains_[c].alive && &chains_[c] != &chain)
                        others.insert(others.end(), chains_[c].points.begin(), chains_[c].points.end());

                const double step = std::min(options_.sampleSpacing, 0.25 * reference);
                const double maxLength = 3.0 * reference + options_.sampleSpacing;
                Eigen::Vector3d p = points.back();
                double length = 0.0;
                while (length < maxLength)
                {
                    Eigen::Vector3d q = p + step * direction;
                    if (options_.recenter)
                        q = recenterAcross(q, direction, step);
                    if (clearance(q) < threshold)
                    {
                        const Eigen::Vector3d end = crossing(p, q);
                        if ((end - p).norm() > 1e-9)
                            points.push_back(end);
                        break;
                    }
                    bool blocked = false;
                    for (const Eigen::Vector3d& o : others)
                        blocked = blocked || (o - q).norm() < threshold;
                    if (blocked)
                        break;
                    direction = (q - p).normalized();
                    length += (q - p).norm();
                    points.push_back(q);
                    p = q;
                }
            }
        }
        if (!atEnd)
            std::reverse(points.begin(), points.end());
        chain.points = std::move(points);
        nodes_[node] = atEnd ? chain.points.back() : chain.points.front();
    }
}

std::vector<Eigen::Vector3d> ChainGraph::resample(const std::vector<Eigen::Vector3d>& points) const
{
    std::vector<Eigen::Vector3d> out{points.front()};
    const double spacing = options_.sampleSpacing;
    for (std::size_t i = 1; i < points.size(); ++i)
    {
        const Eigen::Vector3d& p = points[i - 1];
        const Eigen::Vector3d& q = points[i];
        const double length = (q - p).norm();
        if (length <= 1e-12 && i + 1 < points.size())
            continue;
        const auto pieces = static_cast<std::size_t>(std::max(1.0, std::ceil(length / spacing)));
        for (std::size_t k = 1; k <= pieces; ++k)
            out.push_back(p + (q - p) * (static_cast<double>(k) / static_cast<double>(pieces)));
    }
    // Halve any segment not covered by its endpoints' free balls until it is, so that the whole
    // polyline (not just its points) lies in free space. A halving point too close to an obstacle
    // (a polyline cutting a corner) is first pushed back to the middle of the passage.
    std::vector<Eigen::Vector3d> covered{out.front()};
    std::size_t budget = 256 * out.size() + 1000;
    for (std::size_t i = 1; i < out.size(); ++i)
    {
        std::vector<Eigen::Vector3d> stack{out[i]};
        while (!stack.empty())
        {
            const Eigen::Vector3d p = covered.back(), q = stack.back();
            const double cp = clearance(p), cq = clearance(q);
            const double length = (q - p).norm();
            if (cp > 0.0 && cq > 0.0 && length < cp + cq)
            {
                covered.push_back(q);
                stack.pop_back();
                continue;
            }
            if (cp <= 0.0 || cq <= 0.0 || budget-- == 0 || length < 1e-9)
            {
                std::ostringstream message;
                const Eigen::Vector3d& bad = cp <= 0.0 ? p : q;
                message << "computeCurvatureSkeleton3D: the skeleton leaves free space near (" << bad.x()
                        << ", " << bad.y() << ", " << bad.z() << "); refusing a wrong skeleton";
                throw CurvatureSkeletonError(message.str());
            }
            Eigen::Vector3d middle = 0.5 * (p + q);
            if (clearance(middle) < std::min(cp, cq))
                middle = recenterAcross(middle, q - p, std::max({cp, cq, options_.sampleSpacing}));
            stack.push_back(middle);
        }
    }
    return covered;
}

Skeleton ChainGraph::toSkeleton()
{
    Skeleton skeleton(3);
    std::vector<std::size_t> index(nodes_.size(), kNone);
    for (std::size_t node = 0; node < nodes_.size(); ++node)
    {
        if (!nodeAlive_[node])
            continue;
        const double c = workspace_.clearance(nodes_[node]);
        if (c <= 0.0)
        {
            std::ostringstream message;
            message << "computeCurvatureSkeleton3D: a skeleton vertex lies outside free space at ("
                    << nodes_[node].x() << ", " << nodes_[node].y() << ", " << nodes_[node].z() << ")";
            throw CurvatureSkeletonError(message.str());
        }
        index[node] = skeleton.addVertex(nodes_[node], c);
    }
    for (const Chain& chain : chains_)
    {
        if (!chain.alive)
            continue;
        std::vector<Eigen::Vector3d> points = resample(chain.points);
        // The ends are the vertices exactly.
        points.front() = nodes_[chain.a];
        points.back() = nodes_[chain.b];
        if (chain.a != chain.b)
        {
            addEdge(skeleton, index[chain.a], index[chain.b], std::move(points));
            continue;
        }
        // No self-loops (planners read a self-loop as waiting): a closed loop becomes three edges.
        std::vector<std::vector<Eigen::Vector3d>> pieces = splitInThree(points);
        const std::size_t v1 = skeleton.addVertex(pieces[0].back(), workspace_.clearance(pieces[0].back()));
        const std::size_t v2 = skeleton.addVertex(pieces[1].back(), workspace_.clearance(pieces[1].back()));
        addEdge(skeleton, index[chain.a], v1, std::move(pieces[0]));
        addEdge(skeleton, v1, v2, std::move(pieces[1]));
        addEdge(skeleton, v2, index[chain.a], std::move(pieces[2]));
    }
    return skeleton;
}

void ChainGraph::addEdge(Skeleton& skeleton, std::size_t from, std::size_t to,
                         std::vector<Eigen::Vector3d> points) const
{
    std::vector<double> clearances;
    clearances.reserve(points.size());
    for (const Eigen::Vector3d& p : points)
        clearances.push_back(workspace_.clearance(p));
    skeleton.addEdge(from, to, std::move(points), std::move(clearances));
}

std::vector<std::vector<Eigen::Vector3d>> ChainGraph::splitInThree(const std::vector<Eigen::Vector3d>& points)
{
    const double total = polylineLength(points);
    std::vector<std::vector<Eigen::Vector3d>> pieces(1, std::vector<Eigen::Vector3d>{points.front()});
    double walked = 0.0;
    for (std::size_t i = 1; i < points.size(); ++i)
    {
        const Eigen::Vector3d& p = points[i - 1];
        const Eigen::Vector3d& q = points[i];
        const double length = (q - p).norm();
        // Cut wherever this segment crosses one or two thirds of the total length.
        while (pieces.size() < 3 && walked + length >= total * static_cast<double>(pieces.size()) / 3.0)
        {
            const double t =
                length > 0.0 ? (total * static_cast<double>(pieces.size()) / 3.0 - walked) / length : 0.0;
            const Eigen::Vector3d cut = p + std::clamp(t, 0.0, 1.0) * (q - p);
            if ((cut - pieces.back().back()).norm() > 0.0)
                pieces.back().push_back(cut);
            pieces.push_back(std::vector<Eigen::Vector3d>{cut});
        }
        if ((q - pieces.back().back()).norm() > 0.0 || i + 1 == points.size())
            pieces.back().push_back(q);
        walked += length;
    }
    if (pieces.size() != 3 || pieces[0].size() < 2 || pieces[1].size() < 2 || pieces[2].size() < 2)
        throw CurvatureSkeletonError("curveGraphToSkeleton: cannot split a closed loop into three edges");
    return pieces;
}
}  // namespace

Skeleton curveGraphToSkeleton(const Workspace& workspace, const CurveGraph& graph,
                              const CurvatureSkeletonOptions& options)
{
    CurvatureSkeletonOptions resolved = options;
    if (resolved.sampleSpacing <= 0.0)
    {
        // Without a remeshing length to go by: a fiftieth of the workspace diagonal.
        resolved.sampleSpacing = 0.02 * (workspace.bounds.max - workspace.bounds.min).norm();
    }
    ChainGraph chains(workspace, graph, resolved);
    chains.pruneSpurs();
    // A ridge into a corner can be longer than its junction's clearance until its tip is cut back;
    // roughly first (MCF's points are not centred yet), so that such spurs go before recentring.
    chains.fixDeadEnds(std::min(0.8, resolved.deadEndClearanceRatio), false);
    chains.pruneSpurs();
    chains.recenter();
    chains.relocateJunctions();
    chains.fixDeadEnds(resolved.deadEndClearanceRatio, true);
    chains.pruneSpurs();
    return chains.toSkeleton();
}
}  // namespace ompl_cdr::skeleton
