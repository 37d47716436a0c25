#include "ompl_cdr/mapf/OccupancyTable.h"

#include <algorithm>

namespace ompl_cdr::mapf
{
namespace
{
struct EntryLess
{
    bool operator()(const OccupancyTable::Entry& a, const OccupancyTable::Entry& b) const
    {
        return a.time != b.time ? a.time < b.time : a.agent < b.agent;
    }
};

/// The first entry at or after time t of a list sorted by time.
std::vector<OccupancyTable::Entry>::const_iterator firstAt(const std::vector<OccupancyTable::Entry>& list,
                                                           Time t)
{
    auto it = list.begin();
    if (list.size() > 8)
        it = std::lower_bound(list.begin(), list.end(), t,
                              [](const OccupancyTable::Entry& e, Time x) { return e.time < x; });
    while (it != list.end() && it->time < t)
        ++it;
    return it;
}

void eraseAgent(std::vector<OccupancyTable::Entry>& list, std::uint32_t agent)
{
    list.erase(std::remove_if(list.begin(), list.end(),
                              [agent](const OccupancyTable::Entry& e) { return e.agent == agent; }),
               list.end());
}

/// The last time the agent is still at its start without having moved (the exemption window).
Time unmovedUntil(const Path& path)
{
    Time t = 0;
    while (t + 1 < static_cast<Time>(path.vertices.size()) && path.vertices[t + 1] == path.vertices[0])
        ++t;
    return t + 1 == static_cast<Time>(path.vertices.size()) ? kForever : t;
}
}  // namespace

void OccupancyTable::sortEntries(std::vector<Entry>& list, char& dirty)
{
    std::sort(list.begin(), list.end(), EntryLess{});
    dirty = 0;
}

void OccupancyTable::reset(std::size_t numVertices, std::size_t numEdges)
{
    vertexDirty_.assign(numVertices, 0);
    edgeDirty_.assign(numEdges, 0);
    vertexTransient_.assign(numVertices, {});
    vertexParked_.assign(numVertices, {});
    edgeTransient_.assign(numEdges, {});
    vertexTouched_.assign(numVertices, 0);
    edgeTouched_.assign(numEdges, 0);
    touchedVertices_.clear();
    touchedEdges_.clear();
    lastTime_ = -1;
}

void OccupancyTable::clear()
{
    for (VertexId v : touchedVertices_)
    {
        vertexTransient_[v].clear();
        vertexParked_[v].clear();
        vertexTouched_[v] = 0;
        vertexDirty_[v] = 0;
    }
    for (EdgeId e : touchedEdges_)
    {
        edgeTransient_[e].clear();
        edgeTouched_[e] = 0;
        edgeDirty_[e] = 0;
    }
    touchedVertices_.clear();
    touchedEdges_.clear();
    lastTime_ = -1;
}

void OccupancyTable::touchVertex(VertexId v)
{
    if (!vertexTouched_[v])
    {
        vertexTouched_[v] = 1;
        touchedVertices_.push_back(v);
    }
}

void OccupancyTable::touchEdge(EdgeId e)
{
    if (!edgeTouched_[e])
    {
        edgeTouched_[e] = 1;
        touchedEdges_.push_back(e);
    }
}

void OccupancyTable::addPath(std::size_t agent, const Path& path, double size, bool exempt)
{
    if (path.vertices.empty())
        return;
    const auto id = static_cast<std::uint32_t>(agent);
    const Time cost = path.cost();
    const Time startExemptUntil = exempt ? unmovedUntil(path) : -1;
    for (Time t = 0; t < cost; ++t)
    {
        if (t > startExemptUntil)
        {
            const VertexId v = path.vertices[t];
            touchVertex(v);
            vertexTransient_[v].push_back({t, id, size});
            vertexDirty_[v] = 1;
        }
        if (path.edges[t] != kNoEdge)
        {
            const EdgeId e = path.edges[t];
            touchEdge(e);
            edgeTransient_[e].push_back({t, id, size});
            edgeDirty_[e] = 1;
        }
    }
    if (!exempt)
    {
        touchVertex(path.vertices.back());
        vertexParked_[path.vertices.back()].push_back({cost, id, size});
    }
    lastTime_ = std::max(lastTime_, cost);
}

void OccupancyTable::removePath(std::size_t agent, const Path& path)
{
    const auto id = static_cast<std::uint32_t>(agent);
    for (std::size_t t = 0; t < path.vertices.size(); ++t)
    {
        eraseAgent(vertexTransient_[path.vertices[t]], id);
        if (t < path.edges.size() && path.edges[t] != kNoEdge)
            eraseAgent(edgeTransient_[path.edges[t]], id);
    }
    if (!path.vertices.empty())
        eraseAgent(vertexParked_[path.vertices.back()], id);
}

OccupancyTable::Load OccupancyTable::vertexLoad(VertexId v, Time t, std::size_t self,
                                                const AgentSet* hard) const
{
    Load load;
    const auto& list = vertexEntries(v);
    if (!list.empty())
    {
        auto it = firstAt(list, t);
        for (; it != list.end() && it->time == t; ++it)
        {
            if (it->agent == self)
                continue;
            (hard && hard->contains(it->agent) ? load.hard : load.soft) += it->size;
        }
    }
    for (const Entry& e : vertexParked_[v])
    {
        if (e.time > t || e.agent == self)
            continue;
        (hard && hard->contains(e.agent) ? load.hard : load.soft) += e.size;
    }
    return load;
}

OccupancyTable::Load OccupancyTable::edgeLoad(EdgeId e, Time t, std::size_t self, const AgentSet* hard) const
{
    Load load;
    const auto& list = edgeEntries(e);
    if (list.empty())
        return load;
    auto it = firstAt(list, t);
    for (; it != list.end() && it->time == t; ++it)
    {
        if (it->agent == self)
            continue;
        (hard && hard->contains(it->agent) ? load.hard : load.soft) += it->size;
    }
    return load;
}
}  // namespace ompl_cdr::mapf
