#pragma once
// Exhaustive joint-space Dijkstra used as an optimality oracle in tests. It shares nothing with the
// solvers but the Problem type: a state is (time capped past the last constraint, every agent's vertex,
// which agents are still unmoved, which have arrived for good), and it follows the semantics documented
// in Problem.h and Constraints.h directly.

#include <algorithm>
#include <cstdint>
#include <map>
#include <optional>
#include <queue>
#include <tuple>
#include <unordered_map>
#include <vector>

#include "ompl_cdr/mapf/Problem.h"

namespace ompl_cdr::mapf::test
{
class BruteForce
{
public:
    /// The optimal objective value, or nullopt when no solution exists.
    static std::optional<std::uint64_t> optimum(const Problem& problem)
    {
        BruteForce b(problem);
        return b.run();
    }

private:
    struct State
    {
        Time t;
        std::vector<VertexId> pos;
        std::uint32_t unmoved;
        std::uint32_t done;
        bool operator<(const State& o) const
        {
            return std::tie(t, pos, unmoved, done) < std::tie(o.t, o.pos, o.unmoved, o.done);
        }
    };

    explicit BruteForce(const Problem& p) : p_(p), g_(*p.graph), n_(p.agents.size())
    {
        tcap_ = p.constraints.lastTime() + 1;
    }

    bool exemptAt(std::size_t i, const State& s) const
    {
        if (!p_.exemptStartAndGoalOccupancy)
            return false;
        return ((s.unmoved >> i) & 1U) || ((s.done >> i) & 1U);
    }

    /// Positions and occupancy valid at time t (the actual, uncapped time).
    bool stateValid(const State& s, Time t) const
    {
        std::map<VertexId, double> load;
        for (std::size_t i = 0; i < n_; ++i)
            if (!exemptAt(i, s))
                load[s.pos[i]] += p_.agents[i].size;
        for (const auto& [v, l] : load)
            if (exceedsCapacity(l, g_.vertexCapacity(v)))
                return false;
        for (const auto& c : p_.constraints.vertices)
        {
            const bool doneHere = (s.done >> c.agent) & 1U;
            // A finished agent stays: constraints at any later time apply now.
            if (s.pos[c.agent] == c.vertex && (c.time == kAnyTime || c.time == t || (doneHere && c.time > t)))
                return false;
        }
        for (const auto& c : p_.constraints.jointPositions)
        {
            bool all = true, allDone = true;
            for (const auto& q : c.positions)
            {
                all = all && s.pos[q.agent] == q.vertex;
                allDone = allDone && ((s.done >> q.agent) & 1U);
            }
            if (all && (c.time == kAnyTime || c.time == t || (allDone && c.time > t)))
                return false;
        }
        return true;
    }

    /// When everyone is done nothing changes any more: check the rest of time at once.
    bool finalValid(const State& s, Time t) const
    {
        for (const auto& c : p_.constraints.jointPositions)
        {
            bool all = true;
            for (const auto& q : c.positions)
                all = all && s.pos[q.agent] == q.vertex;
            if (all && (c.time == kAnyTime || c.time >= t))
                return false;
        }
        return true;
    }

    std::optional<std::uint64_t> run()
    {
        const std::uint32_t all = n_ == 32 ? 0xffffffffU : ((1U << n_) - 1);
        std::map<State, std::uint64_t> best;
        using Item = std::pair<std::uint64_t, State>;
        auto cmp = [](const Item& a, const Item& b)
        { return a.first > b.first || (a.first == b.first && b.second < a.second); };
        std::priority_queue<Item, std::vector<Item>, decltype(cmp)> open(cmp);
        State start{0, {}, all, 0};
        for (const Agent& a : p_.agents)
            start.pos.push_back(a.start);
        // Agents already at their goal may be done from time 0.
        forEachDoneChoice(start, 0,
                          [&](const State& s)
                          {
                              if (stateValid(s, 0))
                                  push(open, best, s, 0);
                          });
        while (!open.empty())
        {
            auto [cost, s] = open.top();
            open.pop();
            if (best[s] < cost)
                continue;
            if (s.done == all)
                return cost;
            const std::uint64_t step =
                p_.objective == Objective::Makespan ? 1 : static_cast<std::uint64_t>(n_ - popcount(s.done));
            std::vector<EdgeId> edges(n_, kNoEdge);
            State next = s;
            next.t = s.t + 1;
            enumerateMoves(s, next, edges, 0,
                           [&](State& moved)
                           {
                               if (!stepValid(s, moved, edges, s.t))
                                   return;
                               const Time tnext = s.t + 1;
                               forEachDoneChoice(moved, tnext,
                                                 [&](const State& d)
                                                 {
                                                     if (!stateValid(d, tnext))
                                                         return;
                                                     if (d.done == all && !finalValid(d, tnext))
                                                         return;
                                                     State key = d;
                                                     key.t = std::min<Time>(d.t, std::max<Time>(tcap_, 0));
                                                     push(open, best, key, cost + step);
                                                 });
                           });
        }
        return std::nullopt;
    }

    template <typename Q>
    void push(Q& open, std::map<State, std::uint64_t>& best, const State& s, std::uint64_t cost)
    {
        auto it = best.find(s);
        if (it != best.end() && it->second <= cost)
            return;
        best[s] = cost;
        open.push({cost, s});
    }

    static int popcount(std::uint32_t x) { return __builtin_popcount(x); }

    /// Undone agents at their goal may become done now (a choice).
    template <typename F>
    void forEachDoneChoice(const State& s, Time t, F&& f)
    {
        std::vector<std::size_t> candidates;
        for (std::size_t i = 0; i < n_; ++i)
            if (!((s.done >> i) & 1U) && s.pos[i] == p_.agents[i].goal && canStayForever(i, t))
                candidates.push_back(i);
        for (std::uint32_t mask = 0; mask < (1U << candidates.size()); ++mask)
        {
            State d = s;
            for (std::size_t k = 0; k < candidates.size(); ++k)
                if ((mask >> k) & 1U)
                    d.done |= 1U << candidates[k];
            f(d);
        }
    }

    /// No single-agent rule forbids staying at the goal from t on (joint rules are checked per state).
    bool canStayForever(std::size_t i, Time t) const
    {
        for (const auto& c : p_.constraints.vertices)
            if (c.agent == i && c.vertex == p_.agents[i].goal && (c.time == kAnyTime || c.time >= t))
                return false;
        return true;
    }

    template <typename F>
    void enumerateMoves(const State& s, State& next, std::vector<EdgeId>& edges, std::size_t i, F&& f)
    {
        if (i == n_)
        {
            f(next);
            return;
        }
        const VertexId v = s.pos[i];
        next.pos[i] = v;
        edges[i] = kNoEdge;
        const bool wasUnmoved = (s.unmoved >> i) & 1U;
        enumerateMoves(s, next, edges, i + 1, f);
        if ((s.done >> i) & 1U)
            return;
        for (const Adjacent& a : g_.neighbors(v))
        {
            next.pos[i] = a.vertex;
            edges[i] = a.edge;
            next.unmoved &= ~(1U << i);
            enumerateMoves(s, next, edges, i + 1, f);
            if (wasUnmoved)
                next.unmoved |= 1U << i;
        }
        next.pos[i] = v;
        edges[i] = kNoEdge;
    }

    bool stepValid(const State& s, const State& n, const std::vector<EdgeId>& edges, Time t) const
    {
        std::map<EdgeId, double> load;
        for (std::size_t i = 0; i < n_; ++i)
            if (edges[i] != kNoEdge)
                load[edges[i]] += p_.agents[i].size;
        for (const auto& [e, l] : load)
            if (exceedsCapacity(l, g_.edgeCapacity(e)))
                return false;
        for (const auto& c : p_.constraints.edges)
            if (edges[c.agent] == c.edge && (c.time == kAnyTime || c.time == t))
                return false;
        for (const auto& c : p_.constraints.jointMoves)
        {
            if (c.time != kAnyTime && c.time != t)
                continue;
            bool all = true;
            for (const auto& m : c.moves)
                all = all && s.pos[m.agent] == m.from && n.pos[m.agent] == m.to &&
                      (m.from == m.to || m.edge == kAnyEdge || edges[m.agent] == m.edge);
            if (all)
                return false;
        }
        return true;
    }

    const Problem& p_;
    const Graph& g_;
    std::size_t n_;
    Time tcap_;
};
}  // namespace ompl_cdr::mapf::test
