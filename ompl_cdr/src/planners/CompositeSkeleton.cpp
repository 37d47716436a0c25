#include "ompl_cdr/planners/CompositeSkeleton.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <stdexcept>
#include <unordered_set>

#include "SegmentDistance.h"
#include "ompl_cdr/mapf/CbsSolver.h"
#include "ompl_cdr/mapf/LacamSolver.h"
#include "ompl_cdr/mapf/PbsSolver.h"

namespace ompl_cdr
{
namespace
{
constexpr std::size_t kNone = static_cast<std::size_t>(-1);
/// NeighborhoodImprover iterations on a LaCAM solution (feasible but full of detours and waits).
constexpr std::uint64_t kLacamImproveIterations = 100;

std::string upper(std::string s)
{
    for (char& c : s)
        c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return s;
}
}  // namespace

std::size_t CompositeSkeleton::TupleHash::operator()(const std::vector<mapf::VertexId>& t) const
{
    std::size_t h = 1469598103934665603ULL;
    for (mapf::VertexId v : t)
        h = (h ^ v) * 1099511628211ULL;
    return h;
}

CompositeSkeleton::CompositeSkeleton(std::shared_ptr<const SkeletonRoadmap> roadmap,
                                     std::vector<double> radii, const std::string& solver)
    : roadmap_(std::move(roadmap)), radii_(std::move(radii))
{
    setSolver(solver);
    goalTuple_.resize(radii_.size());
    for (std::size_t i = 0; i < radii_.size(); ++i)
        goalTuple_[i] = roadmap_->goalVertex(i);
}

void CompositeSkeleton::setSolver(const std::string& solver)
{
    const std::string name = upper(solver);
    if (name != "CBS" && name != "PBS")
        throw std::invalid_argument("CDR-RRT: unknown MAPF solver '" + solver + "' (CBS or PBS)");
    solverName_ = name;
}

std::unique_ptr<mapf::SolverChain> CompositeSkeleton::makeChain() const
{
    // No joint-space feasibility proofs: a failed call is handled like an unsolvable one (forbid the
    // vertex, back up), and the prover's joint search costs far more than it saves on big teams.
    mapf::CbsOptions cbs;
    cbs.proverStates = 0;
    mapf::PbsOptions pbs;
    pbs.proverStates = 0;
    std::unique_ptr<mapf::Solver> cbsSolver = std::make_unique<mapf::CbsSolver>(cbs);
    std::unique_ptr<mapf::Solver> pbsSolver = std::make_unique<mapf::PbsSolver>(pbs);
    // The selected solver on the deterministic budget, the other one (PBS on dense teams, CBS where
    // PBS's greedy priorities dead-end) on 20 times as much, then LaCAM, complete, until the planner's
    // termination condition: MAPF does not give up while the roadmap has a solution.
    mapf::StageLimits first, second;
    first.maxLowLevelExpansions = budget_;
    second.maxLowLevelExpansions = 20 * budget_;
    first.maxSeconds = second.maxSeconds = timeLimit_;
    auto chain = std::make_unique<mapf::SolverChain>();
    chain->add(solverName_ == "CBS" ? std::move(cbsSolver) : std::move(pbsSolver), first)
        .add(solverName_ == "CBS" ? std::move(pbsSolver) : std::move(cbsSolver), second);
    mapf::LacamOptions lacam;
    lacam.improveIterations = kLacamImproveIterations;
    chain->add(std::make_unique<mapf::LacamSolver>(lacam));
    return chain;
}

void CompositeSkeleton::clear()
{
    vertices_.clear();
    index_.clear();
    queue_.clear();
    constraints_ = mapf::CallerConstraints{};
    nextId_ = 0;
    start_ = kNone;
    growthVertex_ = 0;
    mapfCalls_ = 0;
    mapfSeconds_ = 0.0;
    edgesCreated_ = 0;
    failedEdges_ = 0;
    backtracks_ = 0;
    guidanceSolver_.clear();
}

std::size_t CompositeSkeleton::vertexFor(const std::vector<mapf::VertexId>& tuple, std::size_t predecessor)
{
    auto it = index_.find(tuple);
    if (it != index_.end())
        return it->second;
    const std::size_t id = nextId_++;
    vertices_.emplace(id, Vertex{tuple, predecessor, 0});
    index_.emplace(tuple, id);
    return id;
}

std::size_t CompositeSkeleton::startVertex()
{
    if (start_ == kNone)
    {
        std::vector<mapf::VertexId> tuple(radii_.size());
        for (std::size_t i = 0; i < radii_.size(); ++i)
            tuple[i] = roadmap_->startVertex(i);
        start_ = vertexFor(tuple, kNone);
    }
    return start_;
}

mapf::Result CompositeSkeleton::solveMapf(const std::vector<mapf::VertexId>& from,
                                          const std::function<bool()>& terminate)
{
    mapf::Problem problem;
    problem.graph = roadmap_->graph();
    problem.objective = objective_;
    problem.agents.resize(radii_.size());
    for (std::size_t i = 0; i < radii_.size(); ++i)
        problem.agents[i] = mapf::Agent{from[i], goalTuple_[i], 2.0 * radii_[i]};
    problem.constraints = constraints_;
    mapf::Limits limits;
    limits.terminate = terminate;

    const auto t0 = std::chrono::steady_clock::now();
    ++mapfCalls_;
    mapf::Result result = makeChain()->solve(problem, limits);
    if (result.solved())
        guidanceSolver_ = result.solver;
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    mapfSeconds_ += seconds;
    lastMessage_ = result.solver + ": " + mapf::toString(result.status) + " (" +
                   mapf::toString(result.reason) + ", makespan " + std::to_string(result.makespan) + ", " +
                   std::to_string(seconds) + " s) " + result.message;
    return result;
}

void CompositeSkeleton::collectGarbage(std::size_t from)
{
    std::unordered_set<std::size_t> live;
    auto keepChain = [&](std::size_t v)
    {
        while (v != kNone && live.insert(v).second)
            v = vertices_.at(v).predecessor;
    };
    keepChain(from);
    if (start_ != kNone)
        keepChain(start_);
    for (const CompositeEdge& e : queue_)
    {
        keepChain(e.source);
        keepChain(e.target);
    }
    for (auto it = vertices_.begin(); it != vertices_.end();)
    {
        if (live.count(it->first) == 0)
        {
            index_.erase(it->second.tuple);
            it = vertices_.erase(it);
        }
        else
            ++it;
    }
}

CompositeSkeleton::GrowStatus CompositeSkeleton::grow(std::size_t from,
                                                      const std::function<bool()>& terminate)
{
    queue_.clear();
    for (;;)
    {
        growthVertex_ = from;
        if (isGoal(from))
        {
            collectGarbage(from);
            return GrowStatus::AtGoal;
        }
        mapf::Result result = solveMapf(tuple(from), terminate);
        if (result.status == mapf::Status::GaveUp && result.reason == mapf::StopReason::Terminated)
            return GrowStatus::Terminated;
        if (result.solved())
        {
            const mapf::Time makespan = static_cast<mapf::Time>(result.makespan);
            std::size_t previous = from;
            std::vector<mapf::VertexId> at = tuple(from);
            std::vector<mapf::VertexId> next(at.size());
            for (mapf::Time t = 0; t < makespan; ++t)
            {
                CompositeEdge edge;
                edge.edges.resize(at.size());
                edge.polylines.resize(at.size());
                bool moves = false;
                for (std::size_t i = 0; i < at.size(); ++i)
                {
                    next[i] = result.paths[i].at(t + 1);
                    edge.edges[i] = result.paths[i].edgeAt(t);
                    if (edge.edges[i] == mapf::kNoEdge)
                        edge.polylines[i] = {roadmap_->position(at[i])};
                    else
                    {
                        edge.polylines[i] = roadmap_->polyline(edge.edges[i], at[i]);
                        moves = true;
                    }
                }
                if (!moves)
                    continue;
                edge.source = previous;
                edge.target = vertexFor(next, previous);
                previous = edge.target;
                at = next;
                queue_.push_back(std::move(edge));
                ++edgesCreated_;
            }
            collectGarbage(from);
            return GrowStatus::Grown;
        }
        // No solution from here under the constraints: give up on this vertex and go back one. At the
        // start the guidance is used up: the constraints stay (dropping them would let MAPF return failed
        // moves again), and the planner grows without guidance.
        if (from == start_)
            return GrowStatus::NoSolution;
        constraints_.jointPositions.push_back(mapf::ForbiddenJointPosition::allAgents(tuple(from)));
        ++backtracks_;
        from = vertices_.at(from).predecessor;
        ++vertices_.at(from).failures;
    }
}

std::vector<std::size_t> CompositeSkeleton::involvedRobots(const CompositeEdge& edge,
                                                           const std::vector<std::size_t>& stuck) const
{
    const std::size_t n = radii_.size();
    if (stuck.empty())
    {
        std::vector<std::size_t> all(n);
        for (std::size_t i = 0; i < n; ++i)
            all[i] = i;
        return all;
    }
    const double diameter = 2.0 * *std::max_element(radii_.begin(), radii_.end());
    std::vector<char> involved(n, 0);
    for (std::size_t i : stuck)
        involved[i] = 1;
    for (std::size_t j = 0; j < n; ++j)
        for (std::size_t i : stuck)
            if (!involved[j] &&
                polylineDistance(edge.polylines[i], edge.polylines[j]) < radii_[i] + radii_[j] + diameter)
                involved[j] = 1;
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < n; ++i)
        if (involved[i])
            out.push_back(i);
    return out;
}

CompositeSkeleton::GrowStatus CompositeSkeleton::failFront(const std::function<bool()>& terminate,
                                                           const std::vector<std::size_t>& stuck)
{
    const CompositeEdge& edge = queue_.front();
    std::size_t v = edge.source;
    mapf::ForbiddenJointMove move;
    for (std::size_t i : involvedRobots(edge, stuck))
        move.moves.push_back(
            mapf::AgentMove{i, tuple(v)[i], tuple(edge.target)[i],
                            edge.edges[i] == mapf::kNoEdge ? mapf::kAnyEdge : edge.edges[i]});
    constraints_.jointMoves.push_back(std::move(move));
    ++failedEdges_;
    ++vertices_.at(v).failures;
    while (vertices_.at(v).failures > maxEdges_ && v != start_)
    {
        constraints_.jointPositions.push_back(mapf::ForbiddenJointPosition::allAgents(tuple(v)));
        ++backtracks_;
        v = vertices_.at(v).predecessor;
        ++vertices_.at(v).failures;
    }
    return grow(v, terminate);
}
}  // namespace ompl_cdr
