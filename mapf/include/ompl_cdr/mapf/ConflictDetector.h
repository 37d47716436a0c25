#pragma once

#include <vector>

#include "ompl_cdr/mapf/Conflict.h"
#include "ompl_cdr/mapf/OccupancyTable.h"
#include "ompl_cdr/mapf/Problem.h"

namespace ompl_cdr::mapf
{
/// \brief Finds every conflict in a set of paths (one per agent): capacity conflicts on vertices and
/// edges and violations of the caller's joint constraints.
class ConflictDetector
{
public:
    explicit ConflictDetector(const Problem& problem);

    /// \brief Fills \a table with the paths and returns their conflicts sorted by (time, type, resource).
    /// A capacity overload lasting several steps yields one conflict per step (per parked-load change);
    /// a joint constraint yields one conflict at its first violation.
    std::vector<Conflict> detect(const std::vector<const Path*>& paths, OccupancyTable& table) const;
    /// \brief Conflicts given an already filled \a table.
    std::vector<Conflict> detectFilled(const std::vector<const Path*>& paths,
                                       const OccupancyTable& table) const;

private:
    const Problem& problem_;
};
}  // namespace ompl_cdr::mapf
