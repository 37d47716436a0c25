#include "FreeSpaceCells.h"

#include <algorithm>
#include <cmath>
#include <deque>

namespace ompl_cdr::detail
{
namespace
{
// Cut coordinates closer than this are one (they come from the same box faces, so this only merges
// round-off); it is far below the shrink of the inscribed boxes (radius - grownRadius(radius)).
constexpr double kMergeTolerance = 1e-9;
// Beyond this many cells (memory: a few bytes each) the superset is not built: complete() stays false.
constexpr std::size_t kMaxCells = std::size_t{1} << 21;

/// Half-extents of boxes inscribed in a disc (3D: ball) of FreeSpaceCells::grownRadius(\a radius).
std::vector<Eigen::Vector3d> inscribedBoxes(int dimension, double radius)
{
    const double r = FreeSpaceCells::grownRadius(radius);
    std::vector<Eigen::Vector3d> out;
    if (r <= 0.0)
        return {Eigen::Vector3d::Zero()};
    const double c = std::cos(M_PI / 8.0), s = std::sin(M_PI / 8.0), d = M_SQRT1_2;
    if (dimension == 2)
        return {{r, 0, 0}, {0, r, 0}, {d * r, d * r, 0}, {c * r, s * r, 0}, {s * r, c * r, 0}};
    const double t = 1.0 / std::sqrt(3.0);
    return {{r, 0, 0},
            {0, r, 0},
            {0, 0, r},
            {d * r, d * r, 0},
            {d * r, 0, d * r},
            {0, d * r, d * r},
            {t * r, t * r, t * r}};
}

void sortUnique(std::vector<double>& v)
{
    std::sort(v.begin(), v.end());
    std::vector<double> out;
    for (double x : v)
        if (out.empty() || x - out.back() > kMergeTolerance)
            out.push_back(x);
    v = std::move(out);
}
}  // namespace

bool CellBox::intersects(const CellBox& o) const
{
    return (lo.array() <= o.hi.array()).all() && (o.lo.array() <= hi.array()).all();
}

CellBox CellBox::intersection(const CellBox& o) const
{
    return {lo.cwiseMax(o.lo), hi.cwiseMin(o.hi)};
}

double CellBox::distance(const CellBox& o) const
{
    const Eigen::Array3d gap = (lo.array() - o.hi.array()).max(o.lo.array() - hi.array()).max(0.0);
    return std::sqrt(gap.square().sum());
}

FreeSpaceCells::FreeSpaceCells(const skeleton::Workspace& workspace, int dimension, double radius,
                               const std::array<std::vector<double>, 3>& extraCuts,
                               Clock::time_point deadline)
    : dimension_(dimension)
{
    for (int k = 0; k < 3; ++k)
    {
        const bool used = k < dimension;
        extent_.lo[k] = used ? workspace.bounds.min[k] + radius : 0.0;
        extent_.hi[k] = used ? workspace.bounds.max[k] - radius : 0.0;
    }
    if ((extent_.lo.array() > extent_.hi.array()).any())
    {
        // No room for the centre at all: one blocked cell.
        free_.assign(1, 0);
        for (int k = 0; k < 3; ++k)
            cuts_[k] = {extent_.lo[k], extent_.lo[k]};
        complete_ = true;
        return;
    }
    std::vector<CellBox> grown;
    for (const skeleton::Box& b : workspace.boxes)
        for (const Eigen::Vector3d& e : inscribedBoxes(dimension, radius))
        {
            CellBox g{b.min - e, b.max + e};
            for (int k = dimension; k < 3; ++k)
                g.lo[k] = g.hi[k] = 0.0;
            if (g.intersects(extent_))
                grown.push_back(g);
        }
    for (int k = 0; k < 3; ++k)
    {
        std::vector<double>& c = cuts_[k];
        c = {extent_.lo[k], extent_.hi[k]};
        auto add = [&](double x)
        {
            if (x > extent_.lo[k] && x < extent_.hi[k])
                c.push_back(x);
        };
        if (k < dimension)
        {
            for (const CellBox& g : grown)
            {
                add(g.lo[k]);
                add(g.hi[k]);
            }
            for (double x : extraCuts[k])
                add(x);
        }
        sortUnique(c);
        if (c.size() == 1)
            c.push_back(c.front());  // a flat axis (2D z): one cell of zero width
        count_[k] = c.size() - 1;
    }
    if (count_[0] * count_[1] > kMaxCells / count_[2])
        return;
    build(grown, deadline);
}

void FreeSpaceCells::build(const std::vector<CellBox>& grown, Clock::time_point deadline)
{
    // Every grown box is a block of whole cells (its faces are cuts): mark it in a difference array.
    const std::size_t sx = count_[0] + 1, sy = count_[1] + 1, sz = count_[2] + 1;
    std::vector<int> diff(sx * sy * sz, 0);
    std::size_t done = 0;
    for (const CellBox& g : grown)
    {
        if ((++done & 255) == 0 && Clock::now() > deadline)
            return;
        std::array<std::size_t, 3> from{}, to{};
        bool empty = false;
        for (int k = 0; k < 3; ++k)
        {
            const auto& c = cuts_[k];
            from[k] = std::lower_bound(c.begin(), c.end(), g.lo[k] - kMergeTolerance) - c.begin();
            to[k] = std::upper_bound(c.begin(), c.end(), g.hi[k] + kMergeTolerance) - c.begin();
            to[k] = to[k] == 0 ? 0 : to[k] - 1;  // the last cut inside the box
            empty = empty || to[k] <= from[k];
        }
        if (empty)
            continue;
        for (int corner = 0; corner < 8; ++corner)
        {
            const std::size_t x = corner & 1 ? to[0] : from[0], y = corner & 2 ? to[1] : from[1],
                              z = corner & 4 ? to[2] : from[2];
            const int sign = (__builtin_popcount(corner) & 1) ? -1 : 1;
            diff[(z * sy + y) * sx + x] += sign;
        }
    }
    if (Clock::now() > deadline)
        return;
    // Prefix sums along each axis turn the differences into cover counts.
    for (std::size_t z = 0; z < sz; ++z)
        for (std::size_t y = 0; y < sy; ++y)
            for (std::size_t x = 1; x < sx; ++x)
                diff[(z * sy + y) * sx + x] += diff[(z * sy + y) * sx + x - 1];
    for (std::size_t z = 0; z < sz; ++z)
        for (std::size_t y = 1; y < sy; ++y)
            for (std::size_t x = 0; x < sx; ++x)
                diff[(z * sy + y) * sx + x] += diff[(z * sy + y - 1) * sx + x];
    for (std::size_t z = 1; z < sz; ++z)
        for (std::size_t y = 0; y < sy; ++y)
            for (std::size_t x = 0; x < sx; ++x)
                diff[(z * sy + y) * sx + x] += diff[((z - 1) * sy + y) * sx + x];
    free_.assign(count_[0] * count_[1] * count_[2], 0);
    for (std::size_t z = 0; z < count_[2]; ++z)
        for (std::size_t y = 0; y < count_[1]; ++y)
            for (std::size_t x = 0; x < count_[0]; ++x)
                free_[(z * count_[1] + y) * count_[0] + x] = diff[(z * sy + y) * sx + x] == 0;
    complete_ = Clock::now() <= deadline;
}

FreeSpaceCells::Index FreeSpaceCells::index(std::size_t cell) const
{
    const int x = static_cast<int>(cell % count_[0]);
    const int y = static_cast<int>((cell / count_[0]) % count_[1]);
    const int z = static_cast<int>(cell / (count_[0] * count_[1]));
    return {x, y, z};
}

CellBox FreeSpaceCells::box(std::size_t cell) const
{
    const Index i = index(cell);
    CellBox b;
    for (int k = 0; k < 3; ++k)
    {
        b.lo[k] = cuts_[k][i[k]];
        b.hi[k] = cuts_[k][i[k] + 1];
    }
    return b;
}

std::vector<std::size_t> FreeSpaceCells::cellsMeeting(const CellBox& region) const
{
    std::array<int, 3> from{}, to{};
    for (int k = 0; k < 3; ++k)
    {
        const auto& c = cuts_[k];
        // Cells [c[i], c[i + 1]] with c[i] <= hi and c[i + 1] >= lo.
        from[k] = static_cast<int>(std::lower_bound(c.begin(), c.end(), region.lo[k]) - c.begin()) - 1;
        to[k] = static_cast<int>(std::upper_bound(c.begin(), c.end(), region.hi[k]) - c.begin()) - 1;
        from[k] = std::max(from[k], 0);
        to[k] = std::min(to[k], static_cast<int>(count_[k]) - 1);
        if (region.hi[k] < c.front() || region.lo[k] > c.back())
            return {};
    }
    std::vector<std::size_t> out;
    for (int z = from[2]; z <= to[2]; ++z)
        for (int y = from[1]; y <= to[1]; ++y)
            for (int x = from[0]; x <= to[0]; ++x)
            {
                const std::size_t c = cell({x, y, z});
                if (free_[c] && box(c).intersects(region))
                    out.push_back(c);
            }
    return out;
}

std::vector<FreeSpaceCells::Index> FreeSpaceCells::neighbourSteps(bool forward) const
{
    std::vector<Index> out;
    for (int z = -1; z <= 1; ++z)
        for (int y = -1; y <= 1; ++y)
            for (int x = -1; x <= 1; ++x)
            {
                const bool later = z > 0 || (z == 0 && (y > 0 || (y == 0 && x > 0)));
                if ((x || y || z) && (!forward || later) && (dimension_ == 3 || z == 0))
                    out.push_back({x, y, z});
            }
    return out;
}

std::vector<int> FreeSpaceCells::components(const CellBox* removed, Clock::time_point deadline) const
{
    std::vector<int> label(free_.size(), -1);
    auto usable = [&](std::size_t c)
    {
        if (!free_[c])
            return false;
        if (!removed)
            return true;
        const CellBox b = box(c);
        return !((b.lo.array() >= removed->lo.array() - kMergeTolerance).all() &&
                 (b.hi.array() <= removed->hi.array() + kMergeTolerance).all());
    };
    std::vector<char> ok(free_.size());
    for (std::size_t c = 0; c < free_.size(); ++c)
        ok[c] = usable(c);
    const std::vector<Index> steps = neighbourSteps(false);
    int next = 0;
    std::deque<std::size_t> queue;
    std::size_t visited = 0;
    for (std::size_t seed = 0; seed < free_.size(); ++seed)
    {
        if (!ok[seed] || label[seed] >= 0)
            continue;
        label[seed] = next;
        queue.push_back(seed);
        while (!queue.empty())
        {
            if ((++visited & 4095) == 0 && Clock::now() > deadline)
                return {};
            const std::size_t c = queue.front();
            queue.pop_front();
            const Index i = index(c);
            for (const Index& o : steps)
            {
                const Index j{i[0] + o[0], i[1] + o[1], i[2] + o[2]};
                if (!inGrid(j))
                    continue;
                const std::size_t d = cell(j);
                if (ok[d] && label[d] < 0)
                {
                    label[d] = next;
                    queue.push_back(d);
                }
            }
        }
        ++next;
    }
    return label;
}

std::optional<FreeSpaceCells::Merged> FreeSpaceCells::merge(Clock::time_point deadline) const
{
    Merged m;
    m.boxOf.assign(free_.size(), -1);
    const int nx = static_cast<int>(count_[0]), ny = static_cast<int>(count_[1]),
              nz = static_cast<int>(count_[2]);
    auto open = [&](int x, int y, int z)
    {
        const std::size_t c = cell({x, y, z});
        return free_[c] && m.boxOf[c] < 0;
    };
    for (int z = 0; z < nz; ++z)
        for (int y = 0; y < ny; ++y)
        {
            if (Clock::now() > deadline)
                return std::nullopt;
            for (int x = 0; x < nx; ++x)
            {
                if (!open(x, y, z))
                    continue;
                int x1 = x + 1, y1 = y + 1, z1 = z + 1;  // exclusive ends
                while (x1 < nx && open(x1, y, z))
                    ++x1;
                auto rowOpen = [&](int yy, int zz)
                {
                    for (int xx = x; xx < x1; ++xx)
                        if (!open(xx, yy, zz))
                            return false;
                    return true;
                };
                while (y1 < ny && rowOpen(y1, z))
                    ++y1;
                auto sheetOpen = [&](int zz)
                {
                    for (int yy = y; yy < y1; ++yy)
                        if (!rowOpen(yy, zz))
                            return false;
                    return true;
                };
                while (z1 < nz && sheetOpen(z1))
                    ++z1;
                const int id = static_cast<int>(m.boxes.size());
                CellBox b;
                const std::array<int, 3> lo{x, y, z}, hi{x1, y1, z1};
                for (int k = 0; k < 3; ++k)
                {
                    b.lo[k] = cuts_[k][lo[k]];
                    b.hi[k] = cuts_[k][hi[k]];
                }
                m.boxes.push_back(b);
                for (int zz = z; zz < z1; ++zz)
                    for (int yy = y; yy < y1; ++yy)
                        for (int xx = x; xx < x1; ++xx)
                            m.boxOf[cell({xx, yy, zz})] = id;
            }
        }
    return m;
}
}  // namespace ompl_cdr::detail
