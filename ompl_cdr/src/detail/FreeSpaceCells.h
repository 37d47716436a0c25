#pragma once

// A superset of the free configuration space of a disc (3D: ball) centre, as a union of axis-aligned cells,
// for lower bounds: every obstacle box is grown only by boxes inscribed in the robot's disc (so the grown
// boxes lie inside the true configuration-space obstacles), and the cells are those of the grid of all
// their faces that lie outside every grown box. Every collision-free centre lies in a free cell, so a
// path that the robot can follow is a path through free cells (cells that share a point are neighbours).
// Polygon obstacles are left out (a superset stays a superset).

#include <Eigen/Core>
#include <array>
#include <chrono>
#include <optional>
#include <vector>

#include "ompl_cdr/skeleton/Workspace.h"

namespace ompl_cdr::detail
{
/// \brief An axis-aligned box of the configuration space (may be flat: a face, an edge or a point).
struct CellBox
{
    Eigen::Vector3d lo{Eigen::Vector3d::Zero()}, hi{Eigen::Vector3d::Zero()};

    bool intersects(const CellBox& o) const;
    CellBox intersection(const CellBox& o) const;
    /// \brief Euclidean distance between the two boxes (0 if they meet).
    double distance(const CellBox& o) const;
    static CellBox point(const Eigen::Vector3d& p) { return {p, p}; }
};

class FreeSpaceCells
{
public:
    /// \brief The radius by which obstacles are grown: a hair less than \a radius, so that the grown
    /// obstacles lie strictly inside the configuration-space obstacles (touching counts as free).
    static double grownRadius(double radius) { return radius * (1.0 - 1e-6); }

    using Clock = std::chrono::steady_clock;
    using Index = std::array<int, 3>;

    /// \brief The cells for a centre at least \a radius inside the bounds of \a workspace; stops at
    /// \a deadline (then complete() is false). \a extraCuts: more coordinates per axis at which cells are
    /// split (so a region given by them is a union of cells).
    FreeSpaceCells(const skeleton::Workspace& workspace, int dimension, double radius,
                   const std::array<std::vector<double>, 3>& extraCuts, Clock::time_point deadline);

    bool complete() const { return complete_; }
    std::size_t cellCount() const { return free_.size(); }
    CellBox box(std::size_t cell) const;
    Index index(std::size_t cell) const;
    std::size_t cell(const Index& i) const
    {
        return (static_cast<std::size_t>(i[2]) * count_[1] + i[1]) * count_[0] + i[0];
    }
    /// \brief The free cells that meet \a region.
    std::vector<std::size_t> cellsMeeting(const CellBox& region) const;

    /// \brief Connected components of the free cells not inside \a removed (a union of cells); -1 for the
    /// others. Stops at \a deadline (then the result is empty).
    std::vector<int> components(const CellBox* removed, Clock::time_point deadline) const;

    /// \brief The free cells merged greedily into boxes: the boxes, and per cell its box (-1 if blocked);
    /// nothing if \a deadline passed first.
    struct Merged
    {
        std::vector<CellBox> boxes;
        std::vector<int> boxOf;
    };
    std::optional<Merged> merge(Clock::time_point deadline) const;
    /// \brief Calls \a visit(a, b) for every pair of distinct cells that share a point (each pair once);
    /// false if \a deadline passed first.
    template <class Visit>
    bool forNeighbourPairs(Visit&& visit, Clock::time_point deadline) const;

private:
    /// Index steps to the cells that share a point with a cell; \a forward: only half of them (one of each
    /// opposite pair).
    std::vector<Index> neighbourSteps(bool forward) const;
    bool inGrid(const Index& i) const
    {
        for (int k = 0; k < 3; ++k)
            if (i[k] < 0 || i[k] >= static_cast<int>(count_[k]))
                return false;
        return true;
    }
    void build(const std::vector<CellBox>& grown, Clock::time_point deadline);

    int dimension_;
    CellBox extent_;
    std::array<std::vector<double>, 3> cuts_;  ///< per axis, sorted cell boundaries
    std::array<std::size_t, 3> count_{1, 1, 1};
    std::vector<unsigned char> free_;
    bool complete_{false};
};
template <class Visit>
bool FreeSpaceCells::forNeighbourPairs(Visit&& visit, Clock::time_point deadline) const
{
    const std::vector<Index> steps = neighbourSteps(true);
    for (std::size_t c = 0; c < free_.size(); ++c)
    {
        if ((c & 65535) == 0 && Clock::now() > deadline)
            return false;
        const Index i = index(c);
        for (const Index& o : steps)
        {
            const Index j{i[0] + o[0], i[1] + o[1], i[2] + o[2]};
            if (inGrid(j))
                visit(c, cell(j));
        }
    }
    return true;
}
}  // namespace ompl_cdr::detail
