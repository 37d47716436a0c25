#include "ompl_cdr/mapf/ConstraintTable.h"

#include <algorithm>

namespace ompl_cdr::mapf
{
void ConstraintTable::clear()
{
    if (empty_)
        return;
    empty_ = true;
    lastTime_ = -1;
    arrivalUntil_ = -1;
    arrivalBy_ = kForever;
    consumptionFrom_.clear();
    presence_.clear();
    consumption_.clear();
    presenceFrom_.clear();
    edges_.clear();
    edgesAlways_.clear();
    steps_.clear();
    presenceList_.clear();
    consumptionList_.clear();
}

void ConstraintTable::touch(Time t)
{
    empty_ = false;
    lastTime_ = std::max(lastTime_, t);
}

void ConstraintTable::forbidPresence(VertexId v, Time t)
{
    if (t == kAnyTime)
    {
        forbidPresenceFrom(v, 0);
        return;
    }
    touch(t);
    presence_.insert(key(v, static_cast<std::uint32_t>(t)));
    presenceList_.emplace_back(v, t);
}

void ConstraintTable::forbidPresenceFrom(VertexId v, Time from)
{
    touch(from);
    auto [it, inserted] = presenceFrom_.emplace(v, from);
    if (!inserted)
        it->second = std::min(it->second, from);
}

void ConstraintTable::forbidConsumption(VertexId v, Time t)
{
    touch(t);
    consumption_.insert(key(v, static_cast<std::uint32_t>(t)));
    consumptionList_.emplace_back(v, t);
}

void ConstraintTable::forbidConsumptionFrom(VertexId v, Time from)
{
    touch(from);
    auto [it, inserted] = consumptionFrom_.emplace(v, from);
    if (!inserted)
        it->second = std::min(it->second, from);
}

void ConstraintTable::forbidArrivalUntil(Time t)
{
    touch(t);
    arrivalUntil_ = std::max(arrivalUntil_, t);
}

void ConstraintTable::requireArrivalBy(Time t)
{
    empty_ = false;
    arrivalBy_ = std::min(arrivalBy_, t);
}

void ConstraintTable::forbidEdge(EdgeId e, Time t)
{
    if (t == kAnyTime)
    {
        empty_ = false;
        edgesAlways_.insert(e);
        return;
    }
    touch(t);
    edges_.insert(key(e, static_cast<std::uint32_t>(t)));
}

void ConstraintTable::forbidStep(VertexId from, VertexId to, EdgeId edge, Time t)
{
    if (t == kAnyTime)
    {
        forbidStepFrom(from, to, edge, 0);
        return;
    }
    touch(t);
    steps_[key(from, to)].push_back({edge, t, false});
}

void ConstraintTable::forbidStepFrom(VertexId from, VertexId to, EdgeId edge, Time fromTime)
{
    touch(fromTime);
    steps_[key(from, to)].push_back({edge, fromTime, true});
}

bool ConstraintTable::presenceLookup(VertexId v, Time t) const
{
    if (!presence_.empty() && presence_.count(key(v, static_cast<std::uint32_t>(t))))
        return true;
    if (!presenceFrom_.empty())
    {
        const auto it = presenceFrom_.find(v);
        if (it != presenceFrom_.end() && t >= it->second)
            return true;
    }
    return false;
}

bool ConstraintTable::consumptionLookup(VertexId v, Time t) const
{
    if (!consumption_.empty() && consumption_.count(key(v, static_cast<std::uint32_t>(t))))
        return true;
    if (!consumptionFrom_.empty())
    {
        const auto it = consumptionFrom_.find(v);
        if (it != consumptionFrom_.end() && t >= it->second)
            return true;
    }
    return false;
}

bool ConstraintTable::stepLookup(VertexId from, VertexId to, EdgeId edge, Time t) const
{
    if (edge != kNoEdge)
    {
        if (!edgesAlways_.empty() && edgesAlways_.count(edge))
            return true;
        if (!edges_.empty() && edges_.count(key(edge, static_cast<std::uint32_t>(t))))
            return true;
    }
    if (steps_.empty())
        return false;
    const auto it = steps_.find(key(from, to));
    if (it == steps_.end())
        return false;
    for (const StepRule& r : it->second)
    {
        const bool timeMatches = r.from ? t >= r.time : t == r.time;
        const bool edgeMatches = r.edge == kAnyEdge || r.edge == edge || from == to;
        if (timeMatches && edgeMatches)
            return true;
    }
    return false;
}

Time ConstraintTable::lastParkBlock(VertexId goal, bool exempt) const
{
    Time last = arrivalUntil_;
    if (empty_)
        return last;
    if (presenceFrom_.count(goal) || (!exempt && consumptionFrom_.count(goal)))
        return kForever;
    for (const auto& [v, t] : presenceList_)
        if (v == goal)
            last = std::max(last, t);
    if (!exempt)
        for (const auto& [v, t] : consumptionList_)
            if (v == goal)
                last = std::max(last, t);
    // Staying parked means waiting at the goal at every later step.
    const auto it = steps_.find(key(goal, goal));
    if (it != steps_.end())
        for (const StepRule& r : it->second)
        {
            if (r.from)
                return kForever;
            last = std::max(last, r.time);
        }
    return last;
}
}  // namespace ompl_cdr::mapf
