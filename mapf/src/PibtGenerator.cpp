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
}  // namespace ompl_cdr::mapf::detail
