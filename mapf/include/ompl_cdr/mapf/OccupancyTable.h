#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "ompl_cdr/mapf/AgentSet.h"
#include "ompl_cdr/mapf/Path.h"

namespace ompl_cdr::mapf
{
/// \brief The capacity that a set of agents' paths takes on each vertex and edge over time, with the
/// occupancy rules of Problem (including the start/goal exemption). The low level reads it as
/// reservations (PBS: higher-priority agents) and as a conflict-avoidance table (tie-breaking).
class OccupancyTable
{
public:
    /// \brief One agent's use of a resource: at exactly \a time, or from \a time on when \a parked.
    struct Entry
    {
        Time time;
        std::uint32_t agent;
        double size;
    };
    /// \brief Loads split into agents of a "hard" set and all others.
    struct Load
    {
        double hard{0.0};
        double soft{0.0};
    };

    OccupancyTable() = default;
    OccupancyTable(std::size_t numVertices, std::size_t numEdges) { reset(numVertices, numEdges); }

    /// \brief Empties the table and sizes it for a graph.
    void reset(std::size_t numVertices, std::size_t numEdges);
    /// \brief Empties the table (cost proportional to what was added).
    void clear();

    /// \brief Adds an agent's path; \a exempt is Problem::exemptStartAndGoalOccupancy.
    void addPath(std::size_t agent, const Path& path, double size, bool exempt);
    /// \brief Removes what addPath(agent, path, ...) added.
    void removePath(std::size_t agent, const Path& path);

    /// \brief Load on \a v at \a t by agents other than \a self; agents in \a hard (may be null) count as
    /// hard, the others as soft.
    Load vertexLoad(VertexId v, Time t, std::size_t self, const AgentSet* hard) const;
    Load edgeLoad(EdgeId e, Time t, std::size_t self, const AgentSet* hard) const;

    /// \brief Transient entries of \a v sorted by (time, agent); an agent at v at exactly that time.
    const std::vector<Entry>& vertexEntries(VertexId v) const
    {
        if (vertexDirty_[v])
            sortEntries(vertexTransient_[v], vertexDirty_[v]);
        return vertexTransient_[v];
    }
    /// \brief Parked entries of \a v: an agent at v from that time on forever.
    const std::vector<Entry>& parkedEntries(VertexId v) const { return vertexParked_[v]; }
    /// \brief Entries of \a e sorted by (time, agent): a traversal between time and time + 1.
    const std::vector<Entry>& edgeEntries(EdgeId e) const
    {
        if (edgeDirty_[e])
            sortEntries(edgeTransient_[e], edgeDirty_[e]);
        return edgeTransient_[e];
    }
    /// \brief Vertices and edges holding entries, each once, in first-touch order.
    const std::vector<VertexId>& touchedVertices() const { return touchedVertices_; }
    const std::vector<EdgeId>& touchedEdges() const { return touchedEdges_; }

    /// \brief An upper bound on the last time at which any load changes (-1 when empty).
    Time lastTime() const { return lastTime_; }
    bool empty() const { return touchedVertices_.empty() && touchedEdges_.empty(); }

private:
    void touchVertex(VertexId v);
    void touchEdge(EdgeId e);
    /// Entries are appended unsorted and sorted on first use: adding paths stays O(1) per step.
    static void sortEntries(std::vector<Entry>& list, char& dirty);

    mutable std::vector<std::vector<Entry>> vertexTransient_;
    std::vector<std::vector<Entry>> vertexParked_;
    mutable std::vector<std::vector<Entry>> edgeTransient_;
    mutable std::vector<char> vertexDirty_;
    mutable std::vector<char> edgeDirty_;
    std::vector<char> vertexTouched_;
    std::vector<char> edgeTouched_;
    std::vector<VertexId> touchedVertices_;
    std::vector<EdgeId> touchedEdges_;
    Time lastTime_{-1};
};
}  // namespace ompl_cdr::mapf
