#include "ompl_cdr/mapf/SpaceTimeAStar.h"

#include <algorithm>

#include "TransitionRules.h"

namespace ompl_cdr::mapf
{
namespace
{
constexpr std::uint32_t kNone = UINT32_MAX;
constexpr std::uint8_t kOrdinary = 0;
constexpr std::uint8_t kUnmoved = 1;
constexpr std::uint8_t kParked = 2;

std::uint64_t mix(std::uint64_t x)
{
    x ^= x >> 33;
    x *= 0xff51afd7ed558ccdULL;
    x ^= x >> 33;
    x *= 0xc4ceb9fe1a85ec53ULL;
    x ^= x >> 33;
    return x;
}
}  // namespace

struct SpaceTimeAStar::Compare
{
    bool deadline;
    /// True when entry a should be expanded after entry b.
    bool operator()(const OpenEntry& x, const OpenEntry& y) const
    {
        if (deadline)
        {
            if (x.conflicts != y.conflicts)
                return x.conflicts > y.conflicts;
            if (x.f != y.f)
                return x.f > y.f;
        }
        else
        {
            if (x.f != y.f)
                return x.f > y.f;
            if (x.conflicts != y.conflicts)
                return x.conflicts > y.conflicts;
        }
        if (x.time != y.time)
            return x.time < y.time;
        if (x.length != y.length)
            return x.length > y.length;
        return x.node > y.node;
    }
};

SpaceTimeAStar::SpaceTimeAStar(const Graph& graph, DistanceCache& distances)
    : graph_(graph), distances_(distances)
{
    slots_.assign(1024, Slot{0, kNone, 0});
}

void SpaceTimeAStar::clearSlots()
{
    ++stamp_;
    used_ = 0;
    if (stamp_ == 0)
    {
        for (Slot& s : slots_)
            s.stamp = 0;
        stamp_ = 1;
    }
}

std::uint32_t* SpaceTimeAStar::findSlot(std::uint64_t key, bool insert)
{
    if (insert && (used_ + 1) * 2 > slots_.size())
    {
        std::vector<Slot> old;
        old.swap(slots_);
        slots_.assign(old.size() * 2, Slot{0, kNone, 0});
        const std::uint32_t oldStamp = stamp_;
        stamp_ = 1;
        for (const Slot& s : old)
            if (s.stamp == oldStamp)
            {
                std::size_t i = mix(s.key) & (slots_.size() - 1);
                while (slots_[i].stamp == stamp_)
                    i = (i + 1) & (slots_.size() - 1);
                slots_[i] = Slot{s.key, s.node, stamp_};
            }
    }
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t i = mix(key) & mask;; i = (i + 1) & mask)
    {
        Slot& s = slots_[i];
        if (s.stamp != stamp_)
        {
            if (!insert)
                return nullptr;
            s = Slot{key, kNone, stamp_};
            ++used_;
            return &s.node;
        }
        if (s.key == key)
            return &s.node;
    }
}

LowLevelResult SpaceTimeAStar::search(const LowLevelQuery& query, SearchBudget& budget)
{
    LowLevelResult result;
    const auto& distances = distances_.distancesTo(query.goal, query.size);
    const detail::TransitionRules rules(graph_, query, distances);
    const bool deadlineMode = query.deadline != kForever;
    const Time stationary = rules.stationaryTime();

    nodes_.clear();
    open_.clear();
    clearSlots();
    const Compare worse{deadlineMode};
    const auto entryOf = [&](std::uint32_t index)
    {
        const Node& n = nodes_[index];
        return OpenEntry{n.f, n.conflicts, n.time, index, n.length};
    };

    if (rules.lastParkBlock() == detail::TransitionRules::kInfinite)
        return result;

    const auto generate = [&](VertexId v, Time t, std::uint8_t flag, std::uint32_t parent, EdgeId edge,
                              std::uint32_t conflicts, double length)
    {
        const Time h = flag == kParked ? 0 : rules.heuristic(v, t, flag == kUnmoved);
        if (h == detail::TransitionRules::kInfinite)
            return;
        const Time f = t + h;
        if ((deadlineMode && f > query.deadline) || f > query.costLimit)
            return;
        const Time keyTime = std::min(t, stationary);
        const std::uint64_t key =
            (static_cast<std::uint64_t>(keyTime) << 34) | (static_cast<std::uint64_t>(v) << 2) | flag;
        std::uint32_t* slot = findSlot(key, true);
        const auto index = static_cast<std::uint32_t>(nodes_.size());
        const OpenEntry entry{f, conflicts, t, index, length};
        if (*slot != kNone)
        {
            Node& old = nodes_[*slot];
            // A closed node is final: the expansion order makes every later duplicate no better.
            if (old.stale || !worse(entryOf(*slot), entry))
                return;
            old.stale = true;
        }
        nodes_.push_back(Node{v, t, flag, false, conflicts, parent, edge, f, length});
        *slot = index;
        open_.push_back(entry);
        std::push_heap(open_.begin(), open_.end(), worse);
    };

    const bool startExempt = query.exempt;
    std::uint32_t startConflicts = 0;
    if (!rules.enterVertex(query.start, 0, startExempt, startConflicts))
        return result;
    generate(query.start, 0, startExempt ? kUnmoved : kOrdinary, kNone, kNoEdge, startConflicts, 0.0);
    if (query.start == query.goal && rules.canPark(0))
    {
        std::uint32_t c = 0;
        if (!query.exempt)
            rules.enterVertex(query.start, 0, false, c);
        generate(query.start, 0, kParked, kNone, kNoEdge, query.exempt ? 0 : c + rules.parkConflicts(0), 0.0);
    }

    while (!open_.empty())
    {
        std::pop_heap(open_.begin(), open_.end(), worse);
        const std::uint32_t index = open_.back().node;
        open_.pop_back();
        if (nodes_[index].stale)
            continue;
        nodes_[index].stale = true;  // closed
        if (!budget.chargeLowLevel())
        {
            result.outcome = LowLevelResult::Outcome::Aborted;
            return result;
        }
        ++result.expanded;
        const Node node = nodes_[index];
        if (node.flag == kParked)
        {
            result.outcome = LowLevelResult::Outcome::Found;
            result.conflicts = node.conflicts;
            std::vector<std::uint32_t> chain;
            for (std::uint32_t i = index; i != kNone; i = nodes_[i].parent)
                chain.push_back(i);
            std::reverse(chain.begin(), chain.end());
            for (std::size_t k = 0; k < chain.size(); ++k)
            {
                const Node& n = nodes_[chain[k]];
                if (k > 0)
                    result.path.edges.push_back(n.edge);
                result.path.vertices.push_back(n.vertex);
            }
            return result;
        }

        const Time next = node.time + 1;
        const VertexId v = node.vertex;
        const bool parkNext = rules.canPark(next);
        // Wait.
        if (rules.stepAllowed(v, v, kNoEdge, node.time))
        {
            const bool exemptHere = node.flag == kUnmoved;
            std::uint32_t c = node.conflicts;
            const bool enter = rules.enterVertex(v, next, exemptHere, c);
            if (enter)
                generate(v, next, node.flag, index, kNoEdge, c, node.length);
            if (v == query.goal && parkNext)
            {
                // Parking without the exemption consumes the goal, so it was checked by enterVertex.
                if (query.exempt)
                    generate(v, next, kParked, index, kNoEdge, node.conflicts, node.length);
                else if (enter || exemptHere)
                {
                    std::uint32_t p = node.conflicts;
                    if (exemptHere)
                        rules.enterVertex(v, next, false, p);
                    generate(v, next, kParked, index, kNoEdge, p + rules.parkConflicts(next), node.length);
                }
            }
        }
        // Moves.
        for (const Adjacent& a : graph_.neighbors(v))
        {
            std::uint32_t base = node.conflicts;
            if (!rules.traverse(v, a.vertex, a.edge, node.time, base))
                continue;
            const double length = node.length + graph_.edgeLength(a.edge);
            std::uint32_t c = base;
            const bool enter = rules.enterVertex(a.vertex, next, false, c);
            if (enter)
                generate(a.vertex, next, kOrdinary, index, a.edge, c, length);
            if (a.vertex == query.goal && parkNext && (query.exempt || enter))
                generate(a.vertex, next, kParked, index, a.edge,
                         query.exempt ? base : c + rules.parkConflicts(next), length);
        }
    }
    return result;
}

bool SpaceTimeAStar::satisfies(const LowLevelQuery& query, const Path& path)
{
    if (path.vertices.empty() || path.edges.size() + 1 != path.vertices.size() ||
        path.vertices.front() != query.start || path.vertices.back() != query.goal)
        return false;
    const auto& distances = distances_.distancesTo(query.goal, query.size);
    const detail::TransitionRules rules(graph_, query, distances);
    const Time cost = path.cost();
    if (!rules.canPark(cost))
        return false;
    bool unmoved = query.exempt;
    if (cost > 0 && !rules.vertexAllowed(query.start, 0, unmoved))
        return false;
    for (Time t = 0; t < cost; ++t)
    {
        const VertexId from = path.vertices[t];
        const VertexId to = path.vertices[t + 1];
        const EdgeId edge = path.edges[t];
        if (edge == kNoEdge ? from != to : !graph_.joins(edge, from, to))
            return false;
        if (!rules.stepAllowed(from, to, edge, t))
            return false;
        unmoved = unmoved && edge == kNoEdge;
        if (t + 1 < cost && !rules.vertexAllowed(to, t + 1, unmoved))
            return false;
    }
    return true;
}
}  // namespace ompl_cdr::mapf
