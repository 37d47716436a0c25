#pragma once

// Lower bounds on free path lengths over a FreeSpaceCells superset of the free space: its cells merged into
// boxes; a path from box to box passes through their common boundary (a "portal"), so its length is at
// least the sum of the distances between the consecutive portals it passes, each pair taken within one
// box. A Dijkstra search over portals gives the least such sum: never more than any free path.

#include <chrono>
#include <optional>
#include <vector>

#include "FreeSpaceCells.h"

namespace ompl_cdr::detail
{
class BoxDistances
{
public:
    using Clock = std::chrono::steady_clock;

    /// \brief Merges the free cells of \a cells (kept by reference) and finds the portals; stops at
    /// \a deadline (then complete() is false).
    BoxDistances(const FreeSpaceCells& cells, Clock::time_point deadline);

    bool complete() const { return complete_; }
    std::size_t boxCount() const { return boxes_.size(); }

    /// \brief Lower bounds on the path length from any point of a source region to every portal.
    struct Field
    {
        CellBox source;
        std::vector<int> sourceBoxes;
        std::vector<double> portal;
    };
    /// \brief The field of \a source, or nothing if \a deadline passed first.
    std::optional<Field> from(const CellBox& source, Clock::time_point deadline) const;
    /// \brief A lower bound on the length of any free path from the field's source to \a target
    /// (infinity if none can exist).
    double to(const Field& field, const CellBox& target) const;

private:
    struct Portal
    {
        CellBox region;
        int a, b;  ///< the two boxes
    };
    std::vector<int> boxesMeeting(const CellBox& region) const;

    const FreeSpaceCells& cells_;
    std::vector<CellBox> boxes_;
    std::vector<int> boxOf_;
    std::vector<Portal> portals_;
    std::vector<std::vector<int>> boxPortals_;
    bool complete_{false};
};
}  // namespace ompl_cdr::detail
