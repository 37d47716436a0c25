#include "Corridors.h"

#include <algorithm>
#include <array>
#include <utility>

namespace ompl_cdr::detail
{
namespace
{
using Interval = std::pair<double, double>;
constexpr double kTolerance = 1e-9;

/// Merges closed intervals that overlap or touch.
std::vector<Interval> unite(std::vector<Interval> v)
{
    std::sort(v.begin(), v.end());
    std::vector<Interval> out;
    for (const Interval& i : v)
        if (!out.empty() && i.first <= out.back().second + kTolerance)
            out.back().second = std::max(out.back().second, i.second);
        else
            out.push_back(i);
    return out;
}

std::vector<Interval> intersect(const std::vector<Interval>& a, const std::vector<Interval>& b)
{
    std::vector<Interval> out;
    for (std::size_t i = 0, j = 0; i < a.size() && j < b.size();)
    {
        const double lo = std::max(a[i].first, b[j].first), hi = std::min(a[i].second, b[j].second);
        if (hi > lo + kTolerance)
            out.push_back({lo, hi});
        (a[i].second < b[j].second ? i : j)++;
    }
    return out;
}

/// The stretches along \a axis where the face {x[side] = level} x [lo, hi] of the other axis (3D) is covered
/// by obstacle boxes (or is the workspace boundary).
class FaceCover
{
public:
    explicit FaceCover(const skeleton::Workspace& w) : w_(w) {}

    std::vector<Interval> covered(int axis, int side, double level, int other, double lo, double hi) const
    {
        const double span0 = w_.bounds.min[axis], span1 = w_.bounds.max[axis];
        if (level <= w_.bounds.min[side] + kTolerance || level >= w_.bounds.max[side] - kTolerance)
            return {{span0, span1}};
        std::vector<const skeleton::Box*> walls;
        for (const skeleton::Box& b : w_.boxes)
            if (b.min[side] <= level + kTolerance && b.max[side] >= level - kTolerance &&
                (other < 0 || (b.min[other] < hi && b.max[other] > lo)))
                walls.push_back(&b);
        if (other < 0)
        {
            std::vector<Interval> v;
            for (const skeleton::Box* b : walls)
                v.push_back({b->min[axis], b->max[axis]});
            return unite(v);
        }
        // 3D: the face is covered on an elementary stretch if the boxes spanning it cover [lo, hi].
        std::vector<double> breaks;
        for (const skeleton::Box* b : walls)
        {
            breaks.push_back(b->min[axis]);
            breaks.push_back(b->max[axis]);
        }
        std::sort(breaks.begin(), breaks.end());
        breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());
        std::vector<Interval> good;
        for (std::size_t k = 0; k + 1 < breaks.size(); ++k)
        {
            std::vector<Interval> across;
            for (const skeleton::Box* b : walls)
                if (b->min[axis] <= breaks[k] + kTolerance && b->max[axis] >= breaks[k + 1] - kTolerance)
                    across.push_back({b->min[other], b->max[other]});
            const std::vector<Interval> u = unite(across);
            if (std::any_of(u.begin(), u.end(),
                            [&](const Interval& i)
                            { return i.first <= lo + kTolerance && i.second >= hi - kTolerance; }))
                good.push_back({breaks[k], breaks[k + 1]});
        }
        return unite(good);
    }

private:
    const skeleton::Workspace& w_;
};

/// \a along less the stretches where an obstacle box reaches into the open section \a section (only empty
/// corridors are of use; one with an obstacle inside is found as the empty parts around it).
std::vector<Interval> withoutObstacles(const skeleton::Workspace& w, int dimension, int axis,
                                       const CellBox& section, std::vector<Interval> along)
{
    for (const skeleton::Box& b : w.boxes)
    {
        bool inside = true;
        for (int k = 0; k < dimension; ++k)
            if (k != axis)
                inside =
                    inside && b.min[k] < section.hi[k] - kTolerance && b.max[k] > section.lo[k] + kTolerance;
        if (!inside)
            continue;
        std::vector<Interval> rest;
        for (const Interval& i : along)
        {
            if (b.min[axis] > i.first + kTolerance)
                rest.push_back({i.first, std::min(i.second, b.min[axis])});
            if (b.max[axis] < i.second - kTolerance)
                rest.push_back({std::max(i.first, b.max[axis]), i.second});
        }
        along.clear();
        for (const Interval& i : rest)
            if (i.second > i.first + kTolerance)
                along.push_back(i);
    }
    return along;
}

/// Candidate wall levels across \a side: faces of boxes looking into free space, and the bounds.
std::pair<std::vector<double>, std::vector<double>> wallLevels(const skeleton::Workspace& w, int side)
{
    std::vector<double> lower{w.bounds.min[side]}, upper{w.bounds.max[side]};
    for (const skeleton::Box& b : w.boxes)
    {
        lower.push_back(b.max[side]);
        upper.push_back(b.min[side]);
    }
    for (auto* v : {&lower, &upper})
    {
        std::sort(v->begin(), v->end());
        v->erase(std::unique(v->begin(), v->end()), v->end());
    }
    return {lower, upper};
}

std::vector<Interval> narrowPairs(const skeleton::Workspace& w, int side, double maxWidth)
{
    const auto [lower, upper] = wallLevels(w, side);
    std::vector<Interval> out;
    for (double a : lower)
        for (auto it = std::upper_bound(upper.begin(), upper.end(), a + kTolerance);
             it != upper.end() && *it < a + maxWidth; ++it)
            out.push_back({a, *it});
    return out;
}
}  // namespace

std::vector<Corridor> findCorridors(const skeleton::Workspace& workspace, int dimension, double maxWidth,
                                    std::size_t maxCount, std::chrono::steady_clock::time_point deadline)
{
    const FaceCover cover(workspace);
    std::vector<Corridor> found;
    for (int axis = 0; axis < dimension; ++axis)
    {
        const int b = (axis + 1) % dimension, c = dimension == 3 ? (axis + 2) % 3 : -1;
        const std::vector<Interval> bs = narrowPairs(workspace, b, maxWidth);
        const std::vector<Interval> cs =
            c < 0 ? std::vector<Interval>{{0.0, 0.0}} : narrowPairs(workspace, c, maxWidth);
        for (const Interval& yb : bs)
            for (const Interval& zc : cs)
            {
                if (std::chrono::steady_clock::now() > deadline)
                    return found;
                std::vector<Interval> along =
                    intersect(cover.covered(axis, b, yb.first, c, zc.first, zc.second),
                              cover.covered(axis, b, yb.second, c, zc.first, zc.second));
                if (c >= 0)
                {
                    along = intersect(along, cover.covered(axis, c, zc.first, b, yb.first, yb.second));
                    along = intersect(along, cover.covered(axis, c, zc.second, b, yb.first, yb.second));
                }
                CellBox section;
                section.lo[b] = yb.first;
                section.hi[b] = yb.second;
                if (c >= 0)
                {
                    section.lo[c] = zc.first;
                    section.hi[c] = zc.second;
                }
                for (const Interval& i : withoutObstacles(workspace, dimension, axis, section, along))
                {
                    Corridor k{axis, section};
                    k.box.lo[axis] = i.first;
                    k.box.hi[axis] = i.second;
                    found.push_back(k);
                }
            }
    }
    std::stable_sort(found.begin(), found.end(),
                     [](const Corridor& x, const Corridor& y) { return x.length() > y.length(); });
    if (found.size() > maxCount)
        found.resize(maxCount);
    return found;
}
}  // namespace ompl_cdr::detail
