#include "ompl_cdr/planners/MAPFC.h"

#include <algorithm>
#include <limits>
#include <string>

#include <ompl/base/goals/GoalSampleableRegion.h>

#include "ompl_cdr/ProblemFactory.h"
#include "ompl_cdr/mapf/AnnotatedCbsSolver.h"
#include "ompl_cdr/mapf/AnnotatedConflict.h"
#include "ompl_cdr/mapf/AnnotatedPrioritizedSolver.h"
#include "ompl_cdr/planners/RoadmapAnnotator.h"
#include "ompl_cdr/planners/RoadmapQuery.h"
#include "ompl_cdr/planners/SpaceTimeSearch.h"

namespace ob = ompl::base;

namespace ompl_cdr
{
namespace
{
/// Priority orders tried before the roadmap counts as holding no plan (two robots have only two orders).
constexpr std::size_t kPriorityRestarts = 100;

const ob::State* component(const ob::State* state, unsigned int robot)
{
    return state->as<ob::CompoundState>()->components[robot];
}

ob::State* component(ob::State* state, unsigned int robot)
{
    return state->as<ob::CompoundState>()->components[robot];
}
}  // namespace

MAPFC::MAPFC(const MultiRobotProblem& problem)
    : ob::Planner(problem.spaceInformation(), "MAPFC"), problem_(problem)
{
    specs_.approximateSolutions = false;
    specs_.multithreaded = false;
    declareParam<double>("sparse_delta", this, &MAPFC::setSparseDelta, &MAPFC::getSparseDelta, "0.:0.1:100.");
    declareParam<double>("dense_delta", this, &MAPFC::setDenseDelta, &MAPFC::getDenseDelta, "0.:0.01:10.");
    declareParam<double>("stretch_factor", this, &MAPFC::setStretchFactor, &MAPFC::getStretchFactor,
                         "1.1:0.1:10.");
    declareParam<unsigned int>("roadmap_failures", this, &MAPFC::setRoadmapFailures,
                               &MAPFC::getRoadmapFailures, "1:1:10000000");
    declareParam<unsigned int>("mapf_budget", this, &MAPFC::setMapfBudget, &MAPFC::getMapfBudget,
                               "1:1:1000000");
    declareParam<double>("suboptimality", this, &MAPFC::setSuboptimality, &MAPFC::getSuboptimality,
                         "1.:0.1:10.");
    addPlannerProgressProperty("mapf calls INTEGER", [this] { return std::to_string(mapfCalls_); });
}

MAPFC::~MAPFC() = default;

ob::PlannerPtr MAPFC::forProblem(const MultiRobotProblem& problem)
{
    return std::make_shared<MAPFC>(problem);
}

void MAPFC::clear()
{
    ob::Planner::clear();
    roadmap_.reset();
    annotations_.reset();
    mapfProblem_ = {};
    discretePlan_.clear();
    solution_.reset();
    mapfCalls_ = 0;
    repairs_ = 0;
    mapfNodes_ = 0;
    mapfSeconds_ = 0.0;
    mapfSolver_.clear();
    roadmapOptions_.deltaScale = 1.0;
    refinements_ = 0;
}

mapf::Result MAPFC::solveDiscrete(const ob::PlannerTerminationCondition& ptc)
{
    mapf::Limits limits;
    limits.terminate = [&] { return ptc(); };
    limits.maxLowLevelExpansions = std::uint64_t{mapfBudget_} * 1000 * problem_.robotCount();
    const mapf::AnnotatedCbsSolver cbs(mapf::AnnotatedCbsOptions{suboptimality_});
    mapf::Result result = cbs.solve(mapfProblem_, limits);
    result.solver = cbs.name();
    if (result.status == mapf::Status::GaveUp && !ptc)
    {
        limits.maxLowLevelExpansions = std::numeric_limits<std::uint64_t>::max();
        const mapf::AnnotatedPrioritizedSolver pp(mapf::AnnotatedPrioritizedOptions{
            kPriorityRestarts, static_cast<std::uint64_t>(rng_.uniformInt(0, 1 << 30))});
        const std::string first = result.message;
        const double seconds = result.runtimeSeconds;
        const std::uint64_t nodes = result.highLevelGenerated;
        result = pp.solve(mapfProblem_, limits);
        result.solver = pp.name();
        result.message = cbs.name() + ": " + first + "; pp: " + result.message;
        result.runtimeSeconds += seconds;
        result.highLevelGenerated += nodes;
    }
    return result;
}

bool MAPFC::refineRoadmap(const ob::State* start, const ob::State* goal,
                          const ob::PlannerTerminationCondition& ptc)
{
    roadmapOptions_.deltaScale *= 0.5;
    roadmap_.reset();
    ++refinements_;
    OMPL_INFORM("%s: rebuilding the roadmap with half the sparse delta", getName().c_str());
    return prepare(start, goal, ptc);
}

std::vector<double> MAPFC::classRadii()
{
    std::vector<double> radii;
    mapfProblem_.classes.clear();
    for (unsigned int r = 0; r < problem_.robotCount(); ++r)
    {
        const double radius = problem_.checker()->boundingRadius(r);
        auto it =
            std::find_if(radii.begin(), radii.end(), [&](double x) { return std::abs(x - radius) < 1e-12; });
        mapfProblem_.classes.push_back(static_cast<mapf::ClassId>(it - radii.begin()));
        if (it == radii.end())
            radii.push_back(radius);
    }
    return radii;
}

bool MAPFC::prepare(const ob::State* start, const ob::State* goal, const ob::PlannerTerminationCondition& ptc)
{
    if (!roadmap_)
        roadmap_ = std::make_unique<SparseRoadmap>(problem_);
    // SPARStwo stops at its failure limit; while a robot's start and goal are not connected yet, grow on.
    while (!roadmap_->build(start, goal, roadmapOptions_, ptc))
    {
        OMPL_DEBUG("%s: %zu roadmap vertices, %s", getName().c_str(), roadmap_->spannerVertices(),
                   roadmap_->failure().c_str());
        if (ptc || roadmap_->failedForGood())
        {
            OMPL_WARN("%s: %s", getName().c_str(), roadmap_->failure().c_str());
            return false;
        }
    }
    const RoadmapAnnotator annotator(*roadmap_->graph(), roadmap_->positions(), classRadii());
    auto notes = annotator.annotate([&] { return ptc(); });
    if (!notes)
        return false;
    annotations_ = std::make_shared<mapf::ConflictAnnotations>(std::move(*notes));
    mapfProblem_.graph = roadmap_->graph();
    mapfProblem_.annotations = annotations_;
    mapfProblem_.agents.clear();
    for (unsigned int r = 0; r < problem_.robotCount(); ++r)
        mapfProblem_.agents.push_back({roadmap_->startVertex(r), roadmap_->goalVertex(r), 1.0});
    OMPL_INFORM(
        "%s: roadmap of %zu vertices (%zu from SPARStwo, delta %.3f m) and %zu edges, %zu annotations",
        getName().c_str(), roadmap_->graph()->numVertices(), roadmap_->spannerVertices(),
        roadmap_->sparseDelta(), roadmap_->graph()->numEdges(), annotations_->size());
    return true;
}

std::shared_ptr<ompl::geometric::PathGeometric> MAPFC::compose(const std::vector<mapf::Path>& paths,
                                                               const ob::State* start,
                                                               const ob::State* goal) const
{
    mapf::Time horizon = 0;
    for (const mapf::Path& p : paths)
        horizon = std::max(horizon, p.cost());
    auto path = std::make_shared<ompl::geometric::PathGeometric>(si_);
    ob::State* state = si_->allocState();
    for (mapf::Time t = 0; t <= horizon; ++t)
    {
        for (unsigned int r = 0; r < problem_.robotCount(); ++r)
        {
            // A robot's own start and goal vertices carry its exact start and goal poses.
            const mapf::VertexId v = paths[r].at(t);
            const ob::State* pose = roadmap_->state(v);
            if (t == 0 || (v == roadmap_->startVertex(r) && v != roadmap_->goalVertex(r)))
                pose = component(start, r);
            else if (v == roadmap_->goalVertex(r))
                pose = component(goal, r);
            problem_.space()->robotSpace(r)->copyState(component(state, r), pose);
        }
        path->append(state);
    }
    si_->freeState(state);
    return path;
}

bool MAPFC::annotateMissedContact(const ompl::geometric::PathGeometric& path,
                                  const std::vector<mapf::Path>& paths)
{
    const MultiRobotSpace& space = *problem_.space();
    const CollisionChecker& checker = *problem_.checker();
    for (std::size_t k = 1; k < path.getStateCount(); ++k)
    {
        const ob::State* before = path.getState(k - 1);
        const ob::State* after = path.getState(k);
        if (si_->isValid(after) && si_->checkMotion(before, after))
            continue;
        bool found = false;
        const auto step = static_cast<mapf::Time>(k - 1);
        for (unsigned int a = 0; a < problem_.robotCount(); ++a)
            for (unsigned int b = a + 1; b < problem_.robotCount(); ++b)
            {
                const Eigen::Vector3d a0 = space.position(before, a), a1 = space.position(after, a);
                const Eigen::Vector3d b0 = space.position(before, b), b1 = space.position(after, b);
                // Round robots: their exact closest approach; others: their bounding discs' swept
                // regions (what the annotations model).
                const bool contact = checker.isSphere(a) && checker.isSphere(b)
                                         ? !checker.sweptPairFree(a, a0, a1, b, b0, b1)
                                         : RoadmapAnnotator::segmentDistance(a0, a1, b0, b1) <=
                                               checker.boundingRadius(a) + checker.boundingRadius(b);
                if (!contact)
                    continue;
                const mapf::AgentStep sa = mapf::AnnotatedConflictFinder::stepOf(paths[a], step);
                const mapf::AgentStep sb = mapf::AnnotatedConflictFinder::stepOf(paths[b], step);
                const mapf::ClassId ca = mapfProblem_.agentClass(a), cb = mapfProblem_.agentClass(b);
                if (sa.edge != mapf::kNoEdge && sb.edge != mapf::kNoEdge)
                    annotations_->addEdgeEdge(sa.edge, ca, sb.edge, cb);
                else if (sb.edge != mapf::kNoEdge)
                    annotations_->addVertexEdge(sa.from, ca, sb.edge, cb);
                else if (sa.edge != mapf::kNoEdge)
                    annotations_->addVertexEdge(sb.from, cb, sa.edge, ca);
                annotations_->addVertexVertex(sa.to, ca, sb.to, cb);
                found = true;
            }
        return found;
    }
    return false;
}

ob::PlannerStatus MAPFC::solve(const ob::PlannerTerminationCondition& ptc)
{
    checkValidity();
    const RoadmapQuery query = RoadmapQuery::of(*this, solution_);
    if (query.status)
        return *query.status;
    auto* goal = query.goal;
    const ob::State* start = query.start;
    ob::State* goalState = si_->allocState();
    goal->sampleGoal(goalState);
    ob::PlannerStatus status = ob::PlannerStatus::TIMEOUT;
    if (prepare(start, goalState, ptc))
    {
        while (!ptc)
        {
            ++mapfCalls_;
            const mapf::Result result = solveDiscrete(ptc);
            mapfSolver_ = result.solver;
            mapfNodes_ += result.highLevelGenerated;
            mapfSeconds_ += result.runtimeSeconds;
            if (!result.solved())
            {
                OMPL_INFORM("%s: %s on the roadmap: %s", getName().c_str(),
                            mapf::toString(result.status).c_str(), result.message.c_str());
                // No plan on this roadmap (or none found): a denser one may have the places to wait.
                if (ptc || !refineRoadmap(start, goalState, ptc))
                    break;
                continue;
            }
            auto path = compose(result.paths, start, goalState);
            if (compositePathValid(si_, *path) &&
                goal->isSatisfied(path->getState(path->getStateCount() - 1)))
            {
                discretePlan_ = result.paths;
                solution_ = path;
                pdef_->addSolutionPath(path, false, 0.0, getName());
                OMPL_INFORM("%s: solved, %s: %llu steps summed, %s, %u repairs", getName().c_str(),
                            result.solver.c_str(), static_cast<unsigned long long>(result.sumOfCosts),
                            result.message.c_str(), repairs_);
                status = ob::PlannerStatus::EXACT_SOLUTION;
                break;
            }
            // The annotations missed a contact the validator sees: annotate it and search again.
            if (!annotateMissedContact(*path, result.paths))
            {
                OMPL_ERROR("%s: the discrete plan's path fails the validator without a robot-robot contact",
                           getName().c_str());
                break;
            }
            ++repairs_;
        }
    }
    si_->freeState(goalState);
    return status;
}

void MAPFC::getPlannerData(ob::PlannerData& data) const
{
    ob::Planner::getPlannerData(data);
    if (solution_)
        addPathToPlannerData(data, *solution_);
    const auto* graph = roadmap_ ? roadmap_->graph().get() : nullptr;
    data.properties["roadmap vertices INTEGER"] = std::to_string(graph ? graph->numVertices() : 0);
    data.properties["roadmap edges INTEGER"] = std::to_string(graph ? graph->numEdges() : 0);
    data.properties["annotations INTEGER"] = std::to_string(annotations_ ? annotations_->size() : 0);
    data.properties["mapf calls INTEGER"] = std::to_string(mapfCalls_);
    data.properties["mapf nodes INTEGER"] = std::to_string(mapfNodes_);
    data.properties["mapf time REAL"] = std::to_string(mapfSeconds_);
    data.properties["repairs INTEGER"] = std::to_string(repairs_);
    data.properties["roadmap refinements INTEGER"] = std::to_string(refinements_);
    data.properties["mapf solver STRING"] = mapfSolver_;
}
}  // namespace ompl_cdr
