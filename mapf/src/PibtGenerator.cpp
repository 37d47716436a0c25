#include "PibtGenerator.h"

#include <algorithm>

#include "ompl_cdr/mapf/DistanceCache.h"

namespace ompl_cdr::mapf::detail
{
namespace
{
constexpr std::uint32_t kNoAgent = UINT32_MAX;
}

PibtGenerator::PibtGenerator(JointStepRules& rules, std::vector<const std::vector<std::uint32_t>*> distances)
    : rules_(rules),
      problem_(rules.problem()),
      graph_(*rules.problem().graph),
      distances_(std::move(distances)),
      assigned_(problem_.numAgents(), 0),
      vertexLoad_(graph_.numVertices(), 0.0),
      pendingLoad_(graph_.numVertices(), 0.0),
      edgeLoad_(graph_.numEdges(), 0.0),
      firstAt_(graph_.numVertices(), kNoAgent),
      nextAt_(problem_.numAgents(), kNoAgent),
      candidates_(problem_.numAgents() + 2)
{
}

AgentStep PibtGenerator::defaultStay(std::uint32_t agent) const
{
    const VertexId v = from_->at[agent];
    const bool park = rules_.exempt() && v == problem_.agents[agent].goal &&
                      rules_.flagsOf(*from_, agent) == 0 && rules_.canParkFrom(agent, t_ + 1);
    return AgentStep{v, kNoEdge, park};
}

double PibtGenerator::stayCost(std::uint32_t agent) const
{
    return rules_.consumption(agent, rules_.flagsAfter(agent, *from_, defaultStay(agent)));
}

bool PibtGenerator::fits(std::uint32_t agent, const AgentStep& step) const
{
    const double used = rules_.consumption(agent, rules_.flagsAfter(agent, *from_, step));
    if (used > 0.0 && exceedsCapacity(vertexLoad_[step.to] + used, graph_.vertexCapacity(step.to)))
        return false;
    return step.edge == kNoEdge || !exceedsCapacity(edgeLoad_[step.edge] + problem_.agents[agent].size,
                                                    graph_.edgeCapacity(step.edge));
}

void PibtGenerator::assign(std::uint32_t agent, const AgentStep& step)
{
    assigned_[agent] = 1;
    (*steps_)[agent] = step;
    pendingLoad_[from_->at[agent]] -= stayCost(agent);
    const double used = rules_.consumption(agent, rules_.flagsAfter(agent, *from_, step));
    if (used > 0.0)
    {
        touchedVertices_.push_back(step.to);
        vertexLoad_[step.to] += used;
    }
    if (step.edge != kNoEdge)
    {
        touchedEdges_.push_back(step.edge);
        edgeLoad_[step.edge] += problem_.agents[agent].size;
    }
}

void PibtGenerator::unassign(std::uint32_t agent)
{
    const AgentStep& step = (*steps_)[agent];
    assigned_[agent] = 0;
    pendingLoad_[from_->at[agent]] += stayCost(agent);
    vertexLoad_[step.to] -= rules_.consumption(agent, rules_.flagsAfter(agent, *from_, step));
    if (step.edge != kNoEdge)
        edgeLoad_[step.edge] -= problem_.agents[agent].size;
}

void PibtGenerator::reset()
{
    for (VertexId v : touchedVertices_)
    {
        vertexLoad_[v] = 0.0;
        pendingLoad_[v] = 0.0;
        firstAt_[v] = kNoAgent;
    }
    for (EdgeId e : touchedEdges_)
        edgeLoad_[e] = 0.0;
    touchedVertices_.clear();
    touchedEdges_.clear();
}

bool PibtGenerator::propose(const Configuration& from, Time t, const std::vector<std::uint32_t>& order,
                            const std::vector<AgentStep>& fixed, const std::vector<char>& isFixed,
                            std::mt19937_64& rng, std::vector<AgentStep>& steps)
{
    from_ = &from;
    t_ = t;
    rng_ = &rng;
    steps_ = &steps;
    steps.assign(problem_.numAgents(), AgentStep{});
    std::fill(assigned_.begin(), assigned_.end(), 0);
    for (std::uint32_t i = 0; i < problem_.numAgents(); ++i)
    {
        const VertexId v = from.at[i];
        touchedVertices_.push_back(v);
        nextAt_[i] = firstAt_[v];
        firstAt_[v] = i;
        pendingLoad_[v] += stayCost(i);
    }
    bool ok = true;
    broken_ = false;
    for (std::uint32_t i = 0; i < problem_.numAgents() && ok; ++i)
        if (isFixed[i])
        {
            ok = fits(i, fixed[i]);
            assign(i, fixed[i]);
        }
    for (std::size_t k = 0; k < order.size() && ok; ++k)
        if (!assigned_[order[k]])
            plan(order[k], false);
    reset();
    return ok && !broken_;
}

bool PibtGenerator::plan(std::uint32_t agent, bool mustLeave)
{
    auto& candidates = candidates_[depth_++];
    candidates.clear();
    const std::vector<std::uint32_t>& distance = *distances_[agent];
    rules_.forEachStep(agent, *from_, t_,
                       [&](const AgentStep& s)
                       {
                           if (mustLeave && s.edge == kNoEdge)
                               return;
                           // Nearer first; a parking variant before its plain twin; ties at random.
                           const std::uint64_t d = distance[s.to] == DistanceCache::kUnreachable
                                                       ? 0xffffffULL
                                                       : std::min<std::uint64_t>(distance[s.to], 0xfffffeULL);
                           const std::uint64_t key =
                               (d << 40) | (static_cast<std::uint64_t>(!s.park) << 39) | ((*rng_)() >> 25);
                           candidates.emplace_back(key, s);
                       });
    std::sort(candidates.begin(), candidates.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    // Head-on in a corridor: back up and lead the other agent to where they can pass.
    const std::uint32_t partner =
        candidates.empty() ? kNoAgent : corridorPartner(agent, candidates.front().second);
    const EdgeId partnerEdge = partner == kNoAgent ? kNoEdge : candidates.front().second.edge;
    if (partner != kNoAgent)
        std::reverse(candidates.begin(), candidates.end());
    for (const auto& [key, step] : candidates)
    {
        ++considered_;
        if (!fits(agent, step))
            continue;
        assign(agent, step);
        const VertexId v = step.to;
        const double capacity = graph_.vertexCapacity(v);
        bool ok = true;
        while (ok && exceedsCapacity(vertexLoad_[v] + pendingLoad_[v], capacity))
        {
            std::uint32_t occupant = firstAt_[v];
            while (occupant != kNoAgent && (assigned_[occupant] || stayCost(occupant) == 0.0))
                occupant = nextAt_[occupant];
            if (occupant == kNoAgent || !plan(occupant, true))
                ok = !exceedsCapacity(vertexLoad_[v] + pendingLoad_[v], capacity) && occupant != kNoAgent;
        }
        if (ok)
        {
            if (partner != kNoAgent && step.edge != kNoEdge && !assigned_[partner])
                pull(partner, from_->at[agent], partnerEdge);
            --depth_;
            return true;
        }
        unassign(agent);
    }
    assign(agent, defaultStay(agent));
    broken_ = broken_ || rules_.presenceBanned(agent, from_->at[agent], t_ + 1);
    --depth_;
    return false;
}
std::size_t PibtGenerator::exitsFrom(VertexId v, VertexId cameFrom, VertexId& exit) const
{
    std::size_t exits = 0;
    for (const Adjacent& a : graph_.neighbors(v))
    {
        if (a.vertex == cameFrom)
            continue;
        // A dead end held by an agent resting at its goal is no way out.
        const std::uint32_t resting = firstAt_[a.vertex];
        if (graph_.neighbors(a.vertex).size() == 1 && resting != kNoAgent &&
            problem_.agents[resting].goal == a.vertex)
            continue;
        ++exits;
        exit = a.vertex;
    }
    return exits;
}

bool PibtGenerator::mustPassInCorridor(std::uint32_t pusher, std::uint32_t puller) const
{
    const std::vector<std::uint32_t>& toPusherGoal = *distances_[pusher];
    const std::vector<std::uint32_t>& toPullerGoal = *distances_[puller];
    VertexId back = from_->at[pusher], front = from_->at[puller];
    // Pushing the other agent ahead: does it find a side exit before the corridor ends?
    for (std::size_t steps = 0; toPusherGoal[front] < toPusherGoal[back] && steps < graph_.numVertices();
         ++steps)
    {
        VertexId next = front;
        const std::size_t exits = exitsFrom(front, back, next);
        if (exits >= 2)
            return false;
        if (exits == 0)
            break;
        back = front;
        front = next;
    }
    // Pushed to the end, it would have to come back past the pusher anyway.
    return toPullerGoal[back] < toPullerGoal[front] &&
           (toPusherGoal[back] == 0 || toPusherGoal[front] < toPusherGoal[back]);
}

bool PibtGenerator::canBackUp(std::uint32_t leader, std::uint32_t follower) const
{
    const VertexId origin = from_->at[follower];
    VertexId back = origin, front = from_->at[leader];
    for (std::size_t steps = 0; front != origin && steps < graph_.numVertices(); ++steps)
    {
        VertexId next = front;
        const std::size_t exits = exitsFrom(front, back, next);
        if (exits >= 2)
            return true;
        if (exits == 0)
            return false;
        back = front;
        front = next;
    }
    return false;
}

std::uint32_t PibtGenerator::corridorPartner(std::uint32_t agent, const AgentStep& preferred) const
{
    if (preferred.edge == kNoEdge)
        return kNoAgent;
    const std::uint32_t other = firstAt_[preferred.to];
    if (other == kNoAgent || nextAt_[other] != kNoAgent || assigned_[other] || stayCost(other) == 0.0)
        return kNoAgent;
    const double both = problem_.agents[agent].size + problem_.agents[other].size;
    if (!exceedsCapacity(both, graph_.vertexCapacity(preferred.to)) ||
        !exceedsCapacity(both, graph_.vertexCapacity(from_->at[agent])) ||
        !exceedsCapacity(both, graph_.edgeCapacity(preferred.edge)))
        return kNoAgent;  // they can pass each other right here
    return mustPassInCorridor(agent, other) && canBackUp(agent, other) ? other : kNoAgent;
}

void PibtGenerator::pull(std::uint32_t follower, VertexId to, EdgeId edge)
{
    bool allowed = false;
    rules_.forEachStep(follower, *from_, t_,
                       [&](const AgentStep& s)
                       { allowed = allowed || (s.to == to && s.edge == edge && !s.park); });
    const AgentStep step{to, edge, false};
    if (allowed && fits(follower, step))
        assign(follower, step);
}
}  // namespace ompl_cdr::mapf::detail
