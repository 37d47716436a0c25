#include "ompl_cdr/mapf/CbsSolver.h"

#include <algorithm>
#include <functional>
#include <map>
#include <queue>
#include <stdexcept>
#include <tuple>

#include "SolverSupport.h"
#include "ompl_cdr/mapf/ConflictDetector.h"
#include "ompl_cdr/mapf/FeasibilityProver.h"
#include "ompl_cdr/mapf/Mdd.h"
#include "ompl_cdr/mapf/SpaceTimeAStar.h"

namespace ompl_cdr::mapf
{
namespace
{
using PathPtr = std::shared_ptr<const Path>;

/// One constraint of the constraint tree: what one agent must not do at one time.
struct CtConstraint
{
    enum class Kind : std::uint8_t
    {
        Consumption,      ///< must not consume vertex a
        Presence,         ///< must not be at vertex a
        Edge,             ///< must not traverse edge
        Step,             ///< must not step from a to b (through edge)
        ConsumptionFrom,  ///< must not consume vertex a at any time >= time
        ArrivalAfter,     ///< final arrival after time
        ArrivalBy         ///< final arrival no later than time
    };
    std::uint32_t agent;
    Kind kind;
    VertexId a;
    VertexId b;
    EdgeId edge;
    Time time;
};

/// One child of a split: the constraints it adds and the agent whose path they invalidate.
struct Branch
{
    std::vector<CtConstraint> constraints;
    std::uint32_t replan;
};

void applyConstraint(const CtConstraint& c, ConstraintTable& table)
{
    switch (c.kind)
    {
        case CtConstraint::Kind::Consumption:
            table.forbidConsumption(c.a, c.time);
            break;
        case CtConstraint::Kind::Presence:
            table.forbidPresence(c.a, c.time);
            break;
        case CtConstraint::Kind::Edge:
            table.forbidEdge(c.edge, c.time);
            break;
        case CtConstraint::Kind::Step:
            table.forbidStep(c.a, c.b, c.edge, c.time);
            break;
        case CtConstraint::Kind::ConsumptionFrom:
            table.forbidConsumptionFrom(c.a, c.time);
            break;
        case CtConstraint::Kind::ArrivalAfter:
            table.forbidArrivalUntil(c.time);
            break;
        case CtConstraint::Kind::ArrivalBy:
            table.requireArrivalBy(c.time);
            break;
    }
}

struct CtNode
{
    std::int64_t parent{-1};
    std::vector<CtConstraint> constraints;
    std::vector<std::pair<std::uint32_t, PathPtr>> updates;
    std::uint64_t g{0};  ///< sum of costs, or the makespan bound
    std::uint64_t f{0};
    std::uint32_t conflicts{0};
    std::uint32_t depth{0};
    bool hComputed{false};
};

struct OpenEntry
{
    std::uint64_t f;
    std::uint32_t conflicts;
    std::uint64_t node;
};

/// Orders the open list: lowest f, then fewest conflicts, then the newest node (depth-first on ties).
struct OpenWorse
{
    bool operator()(const OpenEntry& a, const OpenEntry& b) const
    {
        if (a.f != b.f)
            return a.f > b.f;
        if (a.conflicts != b.conflicts)
            return a.conflicts > b.conflicts;
        return a.node < b.node;
    }
};

enum Cardinality
{
    kNonCardinal = 0,
    kSemiCardinal = 1,
    kCardinal = 2
};

/// The smallest number of agents hitting every set (exact by branch and bound when small, else the size
/// of a greedy packing of disjoint sets, which never exceeds it).
std::uint64_t minHittingSet(std::vector<std::vector<std::uint32_t>> sets)
{
    std::sort(sets.begin(), sets.end());
    sets.erase(std::unique(sets.begin(), sets.end()), sets.end());
    const auto packing = [&](const std::vector<char>& chosen)
    {
        std::vector<char> used(chosen.size(), 0);
        std::uint64_t count = 0;
        for (const auto& s : sets)
        {
            bool hit = false, overlap = false;
            for (std::uint32_t a : s)
            {
                hit = hit || chosen[a];
                overlap = overlap || used[a];
            }
            if (hit || overlap)
                continue;
            ++count;
            for (std::uint32_t a : s)
                used[a] = 1;
        }
        return count;
    };
    std::uint32_t maxAgent = 0;
    for (const auto& s : sets)
        for (std::uint32_t a : s)
            maxAgent = std::max(maxAgent, a);
    std::vector<char> chosen(maxAgent + 1, 0);
    if (sets.empty())
        return 0;
    std::uint64_t best = UINT64_MAX;
    std::uint64_t work = 0;
    bool complete = true;
    const std::function<void(std::uint64_t)> branch = [&](std::uint64_t size)
    {
        if (++work > 20000)
        {
            complete = false;
            return;
        }
        if (size + packing(chosen) >= best)
            return;
        const std::vector<std::uint32_t>* open = nullptr;
        for (const auto& s : sets)
        {
            bool hit = false;
            for (std::uint32_t a : s)
                hit = hit || chosen[a];
            if (!hit)
            {
                open = &s;
                break;
            }
        }
        if (!open)
        {
            best = size;
            return;
        }
        for (std::uint32_t a : *open)
        {
            chosen[a] = 1;
            branch(size + 1);
            chosen[a] = 0;
            if (!complete)
                return;
        }
    };
    branch(0);
    if (complete)
        return best;
    std::fill(chosen.begin(), chosen.end(), 0);
    return packing(chosen);
}

class CbsSearch
{
public:
    CbsSearch(const Problem& problem, const CbsOptions& options, DistanceCache& cache, SearchBudget& budget)
        : problem_(problem),
          options_(options),
          graph_(*problem.graph),
          cache_(cache),
          budget_(budget),
          callers_(problem, true),
          detector_(problem),
          astar_(graph_, cache),
          makespan_(problem.objective == Objective::Makespan),
          nodeTable_(graph_.numVertices(), graph_.numEdges()),
          scratch_(graph_.numVertices(), graph_.numEdges())
    {
    }

    Result run();

private:
    void collect(std::uint64_t node);
    void buildTable(std::uint64_t node, std::uint32_t agent, ConstraintTable& table) const;
    LowLevelQuery queryFor(std::uint32_t agent, const ConstraintTable& table) const;
    /// Plans \a agent under \a table; in makespan mode within \a bound when possible. Sets \a cost.
    LowLevelResult plan(std::uint32_t agent, const ConstraintTable& table, std::uint64_t bound);
    const Mdd* mddFor(std::uint32_t agent, std::uint64_t nodeG);
    bool cardinalFor(std::uint32_t agent, const Conflict& c, std::uint64_t nodeG);
    int classify(const Conflict& c, std::uint64_t nodeG);
    std::uint64_t costOf(const std::vector<PathPtr>& paths) const;
    std::vector<Conflict> detect(const std::vector<PathPtr>& paths, OccupancyTable& table) const;
    CtConstraint constraintFor(const Conflict& c, std::uint32_t agent) const;
    /// For a vertex conflict of two agents on the goal of one that is already parked there (b), the
    /// parked agent; otherwise -1. Target reasoning splits it into "b arrives after t" and "b arrives by
    /// t and the other never consumes that vertex from t on", which partition the solutions.
    std::int64_t parkedTarget(const Conflict& c) const;
    std::vector<Branch> branchesFor(const Conflict& c) const;

    const Problem& problem_;
    const CbsOptions& options_;
    const Graph& graph_;
    DistanceCache& cache_;
    SearchBudget& budget_;
    detail::CallerIndex callers_;
    ConflictDetector detector_;
    SpaceTimeAStar astar_;
    bool makespan_;
    std::uint64_t lowLevelCalls_{0};

    std::vector<CtNode> nodes_;
    // The node being expanded: its paths and, per agent, the deepest node constraining that agent.
    std::vector<PathPtr> paths_;
    std::vector<std::int64_t> version_;
    OccupancyTable nodeTable_;
    OccupancyTable scratch_;
    std::map<std::tuple<std::uint32_t, std::int64_t, std::uint64_t>, std::unique_ptr<Mdd>> mdds_;
    ConstraintTable table_;
};

std::uint64_t CbsSearch::costOf(const std::vector<PathPtr>& paths) const
{
    std::uint64_t soc = 0, makespan = 0;
    for (const auto& p : paths)
    {
        soc += static_cast<std::uint64_t>(p->cost());
        makespan = std::max(makespan, static_cast<std::uint64_t>(p->cost()));
    }
    return makespan_ ? makespan : soc;
}

std::vector<Conflict> CbsSearch::detect(const std::vector<PathPtr>& paths, OccupancyTable& table) const
{
    std::vector<const Path*> raw(paths.size());
    for (std::size_t i = 0; i < paths.size(); ++i)
        raw[i] = paths[i].get();
    return detector_.detect(raw, table);
}

void CbsSearch::collect(std::uint64_t node)
{
    const std::size_t n = problem_.agents.size();
    paths_.assign(n, nullptr);
    version_.assign(n, -2);
    for (std::int64_t i = static_cast<std::int64_t>(node); i >= 0; i = nodes_[i].parent)
    {
        const CtNode& x = nodes_[i];
        for (auto it = x.updates.rbegin(); it != x.updates.rend(); ++it)
            if (!paths_[it->first])
                paths_[it->first] = it->second;
        for (const CtConstraint& c : x.constraints)
            if (version_[c.agent] == -2)
                version_[c.agent] = i;
    }
}

void CbsSearch::buildTable(std::uint64_t node, std::uint32_t agent, ConstraintTable& table) const
{
    table.clear();
    callers_.addTo(agent, table);
    for (std::int64_t i = static_cast<std::int64_t>(node); i >= 0; i = nodes_[i].parent)
        for (const CtConstraint& c : nodes_[i].constraints)
        {
            if (c.agent == agent)
                applyConstraint(c, table);
        }
}

LowLevelQuery CbsSearch::queryFor(std::uint32_t agent, const ConstraintTable& table) const
{
    LowLevelQuery q;
    q.agent = agent;
    q.start = problem_.agents[agent].start;
    q.goal = problem_.agents[agent].goal;
    q.size = problem_.agents[agent].size;
    q.exempt = problem_.exemptStartAndGoalOccupancy;
    q.constraints = &table;
    return q;
}

LowLevelResult CbsSearch::plan(std::uint32_t agent, const ConstraintTable& table, std::uint64_t bound)
{
    LowLevelQuery q = queryFor(agent, table);
    q.occupancy = &nodeTable_;
    ++lowLevelCalls_;
    if (makespan_ && bound < static_cast<std::uint64_t>(kForever))
    {
        q.deadline = static_cast<Time>(bound);
        LowLevelResult r = astar_.search(q, budget_);
        if (r.outcome != LowLevelResult::Outcome::NoPath)
            return r;
        q.deadline = kForever;
        ++lowLevelCalls_;
    }
    return astar_.search(q, budget_);
}

const Mdd* CbsSearch::mddFor(std::uint32_t agent, std::uint64_t nodeG)
{
    const std::uint64_t depth = makespan_ ? nodeG : static_cast<std::uint64_t>(paths_[agent]->cost());
    auto& slot = mdds_[{agent, version_[agent], depth}];
    if (!slot)
    {
        if (mdds_.size() > 50000)
        {
            mdds_.clear();
            return mddFor(agent, nodeG);
        }
        ConstraintTable table;
        const std::int64_t where = version_[agent];
        if (where >= 0)
            buildTable(static_cast<std::uint64_t>(where), agent, table);
        else
            callers_.addTo(agent, table);
        const LowLevelQuery q = queryFor(agent, table);
        slot = std::make_unique<Mdd>(graph_, cache_, q, static_cast<Time>(depth), budget_);
    }
    return slot.get();
}

bool CbsSearch::cardinalFor(std::uint32_t agent, const Conflict& c, std::uint64_t nodeG)
{
    const Mdd* mdd = mddFor(agent, nodeG);
    if (mdd->empty())
        return false;
    const Time t = c.time;
    const Agent& a = problem_.agents[agent];
    switch (c.type)
    {
        case Conflict::Type::Vertex:
            if (problem_.exemptStartAndGoalOccupancy && (c.resource == a.start || c.resource == a.goal))
                return false;  // an exempt stay there might dodge it at no cost
            return mdd->onlyVertex(t, c.resource);
        case Conflict::Type::Edge:
        {
            const VertexId u = paths_[agent]->at(t);
            const VertexId w = paths_[agent]->at(t + 1);
            return mdd->onlyVertex(t, u) && mdd->onlyVertex(t + 1, w) && graph_.countEdges(u, w) == 1;
        }
        case Conflict::Type::JointMove:
            for (const AgentMove& m : problem_.constraints.jointMoves[c.resource].moves)
                if (m.agent == agent)
                    return mdd->onlyVertex(t, m.from) && mdd->onlyVertex(t + 1, m.to) &&
                           (m.from == m.to || graph_.countEdges(m.from, m.to) == 1);
            return false;
        case Conflict::Type::JointPosition:
            for (const AgentPosition& q : problem_.constraints.jointPositions[c.resource].positions)
                if (q.agent == agent)
                    return mdd->onlyVertex(t, q.vertex);
            return false;
    }
    return false;
}

std::int64_t CbsSearch::parkedTarget(const Conflict& c) const
{
    if (!options_.targetReasoning || problem_.exemptStartAndGoalOccupancy ||
        c.type != Conflict::Type::Vertex || c.agents.size() != 2)
        return -1;
    for (int k = 0; k < 2; ++k)
    {
        const std::uint32_t b = c.agents[k];
        const std::uint32_t a = c.agents[1 - k];
        if (problem_.agents[b].goal == c.resource && paths_[b]->cost() <= c.time &&
            !(problem_.agents[a].goal == c.resource && paths_[a]->cost() <= c.time))
            return b;
    }
    return -1;
}

std::vector<Branch> CbsSearch::branchesFor(const Conflict& c) const
{
    std::vector<Branch> branches;
    const std::int64_t parked = parkedTarget(c);
    if (parked >= 0)
    {
        const auto b = static_cast<std::uint32_t>(parked);
        const std::uint32_t a = c.agents[0] == b ? c.agents[1] : c.agents[0];
        const VertexId g = c.resource;
        branches.push_back({{CtConstraint{b, CtConstraint::Kind::ArrivalAfter, g, 0, kNoEdge, c.time}}, b});
        branches.push_back({{CtConstraint{b, CtConstraint::Kind::ArrivalBy, g, 0, kNoEdge, c.time},
                             CtConstraint{a, CtConstraint::Kind::ConsumptionFrom, g, 0, kNoEdge, c.time}},
                            a});
        return branches;
    }
    for (std::uint32_t agent : c.agents)
        branches.push_back({{constraintFor(c, agent)}, agent});
    return branches;
}

int CbsSearch::classify(const Conflict& c, std::uint64_t nodeG)
{
    const std::int64_t parked = parkedTarget(c);
    if (parked >= 0)
    {
        // Arriving after t costs the parked agent (for makespan only if that passes the bound); the
        // other pays when every path within its bound is there at t.
        const std::uint32_t a = c.agents[0] == parked ? c.agents[1] : c.agents[0];
        const bool parkedPays = !makespan_ || static_cast<std::uint64_t>(c.time) + 1 > nodeG;
        const Mdd* mdd = mddFor(a, nodeG);
        const bool otherPays = !mdd->empty() && mdd->onlyVertex(c.time, c.resource);
        if (parkedPays && otherPays)
            return kCardinal;
        return parkedPays || otherPays ? kSemiCardinal : kNonCardinal;
    }
    std::size_t cardinal = 0;
    for (std::uint32_t a : c.agents)
        cardinal += cardinalFor(a, c, nodeG) ? 1 : 0;
    if (cardinal == c.agents.size())
        return kCardinal;
    return cardinal > 0 ? kSemiCardinal : kNonCardinal;
}

CtConstraint CbsSearch::constraintFor(const Conflict& c, std::uint32_t agent) const
{
    CtConstraint k{agent, CtConstraint::Kind::Consumption, 0, 0, kNoEdge, c.time};
    switch (c.type)
    {
        case Conflict::Type::Vertex:
            k.a = c.resource;
            break;
        case Conflict::Type::Edge:
            k.kind = CtConstraint::Kind::Edge;
            k.edge = c.resource;
            break;
        case Conflict::Type::JointMove:
            k.kind = CtConstraint::Kind::Step;
            for (const AgentMove& m : problem_.constraints.jointMoves[c.resource].moves)
                if (m.agent == agent)
                {
                    k.a = m.from;
                    k.b = m.to;
                    k.edge = m.from == m.to ? kAnyEdge : m.edge;
                }
            break;
        case Conflict::Type::JointPosition:
            k.kind = CtConstraint::Kind::Presence;
            for (const AgentPosition& q : problem_.constraints.jointPositions[c.resource].positions)
                if (q.agent == agent)
                    k.a = q.vertex;
            break;
    }
    return k;
}

Result CbsSearch::run()
{
    Result result;
    const std::size_t n = problem_.agents.size();
    const auto finish = [&](Result& r) -> Result
    {
        r.lowLevelCalls = lowLevelCalls_;
        r.highLevelGenerated = nodes_.size();
        detail::recordBudget(r, budget_);
        return r;
    };

    const auto verdict = FeasibilityProver::prove(problem_, cache_, options_.proverStates, budget_);
    if (verdict.infeasible)
    {
        result.status = Status::NoSolution;
        result.message = verdict.reason;
        return finish(result);
    }
    if (budget_.exhausted())
    {
        detail::gaveUp(result, budget_);
        return finish(result);
    }

    // Root: independent shortest paths, each avoiding the ones already planned when that costs nothing.
    CtNode root;
    nodeTable_.clear();
    paths_.assign(n, nullptr);
    for (std::uint32_t i = 0; i < n; ++i)
    {
        table_.clear();
        callers_.addTo(i, table_);
        LowLevelResult r = plan(i, table_, UINT64_MAX);
        if (r.outcome == LowLevelResult::Outcome::Aborted)
        {
            detail::gaveUp(result, budget_);
            return finish(result);
        }
        if (!r.found())
        {
            result.status = Status::NoSolution;
            result.message = "agent " + std::to_string(i) + " has no path under the caller's constraints";
            return finish(result);
        }
        auto path = std::make_shared<const Path>(std::move(r.path));
        nodeTable_.addPath(i, *path, problem_.agents[i].size, problem_.exemptStartAndGoalOccupancy);
        paths_[i] = path;
    }
    if (makespan_)
    {
        // Within the makespan bound, re-plan each agent for fewer conflicts with all the others.
        const std::uint64_t bound = costOf(paths_);
        for (std::uint32_t i = 0; i < n; ++i)
        {
            table_.clear();
            callers_.addTo(i, table_);
            LowLevelResult r = plan(i, table_, bound);
            if (r.outcome == LowLevelResult::Outcome::Aborted)
            {
                detail::gaveUp(result, budget_);
                return finish(result);
            }
            if (r.found() && static_cast<std::uint64_t>(r.path.cost()) <= bound)
            {
                nodeTable_.removePath(i, *paths_[i]);
                paths_[i] = std::make_shared<const Path>(std::move(r.path));
                nodeTable_.addPath(i, *paths_[i], problem_.agents[i].size,
                                   problem_.exemptStartAndGoalOccupancy);
            }
        }
    }
    for (std::uint32_t i = 0; i < n; ++i)
        root.updates.emplace_back(i, paths_[i]);
    root.g = costOf(paths_);
    root.f = root.g;
    root.conflicts = static_cast<std::uint32_t>(detect(paths_, nodeTable_).size());
    nodes_.push_back(std::move(root));

    std::priority_queue<OpenEntry, std::vector<OpenEntry>, OpenWorse> open;
    open.push({nodes_[0].f, nodes_[0].conflicts, 0});
    const bool classifyConflicts = options_.prioritizeConflicts || options_.heuristic || options_.bypass;
    std::uint64_t bestF = nodes_[0].f;

    while (!open.empty())
    {
        const OpenEntry top = open.top();
        open.pop();
        const std::uint64_t id = top.node;
        bestF = std::max(bestF, top.f);
        if (!budget_.check())
        {
            detail::gaveUp(result, budget_);
            result.lowerBound = static_cast<double>(bestF);
            return finish(result);
        }
        collect(id);
        std::vector<Conflict> conflicts = detect(paths_, nodeTable_);
        if (conflicts.empty())
        {
            result.status = Status::Solved;
            result.optimal = true;
            for (const auto& p : paths_)
                result.paths.push_back(*p);
            detail::computeCosts(result);
            result.lowerBound = static_cast<double>(makespan_ ? result.makespan : result.sumOfCosts);
            return finish(result);
        }

        std::vector<int> classes(conflicts.size(), kNonCardinal);
        const auto classifyAll = [&]
        {
            if (!classifyConflicts)
                return;
            for (std::size_t k = 0; k < conflicts.size(); ++k)
                classes[k] = classify(conflicts[k], nodes_[id].g);
        };
        classifyAll();
        if (budget_.exhausted())
        {
            detail::gaveUp(result, budget_);
            result.lowerBound = static_cast<double>(bestF);
            return finish(result);
        }

        if (options_.heuristic && !nodes_[id].hComputed)
        {
            nodes_[id].hComputed = true;
            std::vector<std::vector<std::uint32_t>> cardinalSets;
            for (std::size_t k = 0; k < conflicts.size(); ++k)
                if (classes[k] == kCardinal)
                    cardinalSets.push_back(conflicts[k].agents);
            std::uint64_t h = 0;
            if (!cardinalSets.empty())
                h = makespan_ ? 1 : minHittingSet(cardinalSets);
            const std::uint64_t f = std::max(nodes_[id].f, nodes_[id].g + h);
            if (f > nodes_[id].f)
            {
                nodes_[id].f = f;
                if (!open.empty() && OpenWorse{}(OpenEntry{f, nodes_[id].conflicts, id}, open.top()))
                {
                    open.push({f, nodes_[id].conflicts, id});
                    continue;
                }
            }
        }

        if (!budget_.chargeHighLevel())
        {
            detail::gaveUp(result, budget_);
            result.lowerBound = static_cast<double>(bestF);
            return finish(result);
        }
        // Choose, branch, and bypass while a child keeps the cost with fewer conflicts.
        bool expanded = false;
        while (!expanded)
        {
            std::size_t chosen = 0;
            if (options_.prioritizeConflicts)
                for (std::size_t k = 1; k < conflicts.size(); ++k)
                    if (classes[k] > classes[chosen])
                        chosen = k;
            const Conflict conflict = conflicts[chosen];
            const CtNode& parent = nodes_[id];
            std::vector<CtNode> children;
            bool bypassed = false;
            for (const Branch& branch : branchesFor(conflict))
            {
                const std::uint32_t agent = branch.replan;
                buildTable(id, agent, table_);
                for (const CtConstraint& c : branch.constraints)
                    if (c.agent == agent)
                        applyConstraint(c, table_);
                LowLevelResult r = plan(agent, table_, parent.g);
                if (r.outcome == LowLevelResult::Outcome::Aborted)
                {
                    detail::gaveUp(result, budget_);
                    result.lowerBound = static_cast<double>(bestF);
                    return finish(result);
                }
                if (!r.found())
                    continue;
                auto path = std::make_shared<const Path>(std::move(r.path));
                const PathPtr old = paths_[agent];
                paths_[agent] = path;
                CtNode child;
                child.parent = static_cast<std::int64_t>(id);
                child.constraints = branch.constraints;
                child.updates.emplace_back(agent, path);
                child.g =
                    makespan_ ? std::max(parent.g, static_cast<std::uint64_t>(path->cost())) : costOf(paths_);
                child.f = std::max(child.g, parent.f);
                child.depth = parent.depth + 1;
                child.conflicts = static_cast<std::uint32_t>(detect(paths_, scratch_).size());
                paths_[agent] = old;
                if (options_.bypass && classes[chosen] != kCardinal && child.g == parent.g &&
                    child.conflicts < parent.conflicts)
                {
                    // Bypass: the parent keeps its constraints and takes this better path.
                    CtNode& self = nodes_[id];
                    self.updates.emplace_back(agent, path);
                    self.conflicts = child.conflicts;
                    paths_[agent] = path;
                    conflicts = detect(paths_, nodeTable_);
                    classes.assign(conflicts.size(), kNonCardinal);
                    classifyAll();
                    bypassed = true;
                    break;
                }
                children.push_back(std::move(child));
            }
            if (bypassed && conflicts.empty())
            {
                // The bypass solved the node; it is still the best in the open list.
                open.push({nodes_[id].f, 0, id});
                expanded = true;
                continue;
            }
            if (bypassed)
            {
                if (budget_.exhausted())
                {
                    detail::gaveUp(result, budget_);
                    result.lowerBound = static_cast<double>(bestF);
                    return finish(result);
                }
                continue;
            }
            for (CtNode& child : children)
            {
                open.push({child.f, child.conflicts, nodes_.size()});
                nodes_.push_back(std::move(child));
            }
            expanded = true;
        }
    }
    result.status = Status::NoSolution;
    result.message = "the constraint tree is exhausted";
    return finish(result);
}
}  // namespace

Result CbsSolver::solve(const Problem& problem, const Limits& limits)
{
    const std::string error = problem.validationError();
    if (!error.empty())
        throw std::invalid_argument("mapf::CbsSolver: " + error);
    SearchBudget budget(limits);
    CbsSearch search(problem, options_, distanceCache(problem), budget);
    return search.run();
}
}  // namespace ompl_cdr::mapf
