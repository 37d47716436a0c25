#include "ompl_cdr/planners/CBSMP.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include <ompl/util/Time.h>

#include "ompl_cdr/ProblemFactory.h"
#include "ompl_cdr/WorkspaceSkeleton.h"
#include "ompl_cdr/planners/RoadmapQuery.h"
#include "ompl_cdr/skeleton/QuerySkeleton.h"

namespace ob = ompl::base;

namespace ompl_cdr
{
namespace
{
const ob::State* component(const ob::State* state, unsigned int robot)
{
    return state->as<ob::CompoundState>()->components[robot];
}
}  // namespace

CBSMP::CBSMP(const MultiRobotProblem& problem, std::shared_ptr<const skeleton::Skeleton> skeleton)
    : ob::Planner(problem.spaceInformation(), "CBSMP"), problem_(problem), skeleton_(std::move(skeleton))
{
    specs_.approximateSolutions = false;
    specs_.multithreaded = false;
    declareParam<unsigned int>("roadmap_vertices", this, &CBSMP::setRoadmapVertices,
                               &CBSMP::getRoadmapVertices, "2:1:100000");
    declareParam<unsigned int>("roadmap_growth", this, &CBSMP::setRoadmapGrowth, &CBSMP::getRoadmapGrowth,
                               "1:1:100000");
    declareParam<double>("range", this, &CBSMP::setRange, &CBSMP::getRange, "0.:0.1:10000.");
    declareParam<double>("wait_time", this, &CBSMP::setWaitTime, &CBSMP::getWaitTime, "0.01:0.05:10.");
    declareParam<unsigned int>("max_expansions", this, &CBSMP::setMaxExpansions, &CBSMP::getMaxExpansions,
                               "1:1:100000000");
    declareParam<unsigned int>("ct_budget", this, &CBSMP::setCtBudget, &CBSMP::getCtBudget, "1:1:10000000");
    declareParam<double>("conflict_penalty", this, &CBSMP::setConflictPenalty, &CBSMP::getConflictPenalty,
                         "0.:1.:1000.");
    declareParam<std::string>("mapf_objective", this, &CBSMP::setMapfObjective, &CBSMP::getMapfObjective);
    declareParam<double>("explore", this, &CBSMP::setExplore, &CBSMP::getExplore, "0.:.05:1.");
    declareParam<double>("region_factor", this, &CBSMP::setRegionFactor, &CBSMP::getRegionFactor,
                         "1.25:.25:20.");
    declareParam<unsigned int>("max_failures", this, &CBSMP::setMaxFailures, &CBSMP::getMaxFailures,
                               "0:1:100000");
    addPlannerProgressProperty("constraint tree nodes INTEGER",
                               [this] { return std::to_string(cbs_ ? cbs_->expandedNodes() : 0); });
}

CBSMP::~CBSMP() = default;

ob::PlannerPtr CBSMP::forProblem(const MultiRobotProblem& problem)
{
    double smallest = std::numeric_limits<double>::infinity();
    for (unsigned int r = 0; r < problem.robotCount(); ++r)
        smallest = std::min(smallest, problem.checker()->boundingRadius(r));
    WorkspaceSkeletonOptions options;
    options.minWidth = 2.0 * smallest;
    options.terminate = problem.options().stopPreparation;
    std::shared_ptr<const skeleton::Skeleton> skeleton;
    try
    {
        skeleton = std::make_shared<const skeleton::Skeleton>(workspaceSkeleton(problem.scenario(), options));
    }
    catch (const std::exception& e)
    {
        OMPL_WARN("CBSMP: no workspace skeleton (%s): unguided roadmaps", e.what());
    }
    return std::make_shared<CBSMP>(problem, std::move(skeleton));
}

void CBSMP::setMapfObjective(const std::string& objective)
{
    const std::optional<mapf::Objective> parsed = mapf::parseObjective(objective);
    if (!parsed)
        throw ompl::Exception(getName(), "mapf_objective must be makespan or soc, not '" + objective + "'");
    objective_ = *parsed;
}

std::string CBSMP::getMapfObjective() const
{
    return mapf::toString(objective_);
}

unsigned long CBSMP::regionSamples() const
{
    unsigned long samples = 0;
    for (const auto& guide : guides_)
        if (guide)
            samples += guide->regionSamples();
    return samples;
}

void CBSMP::setup()
{
    ob::Planner::setup();
}

void CBSMP::clear()
{
    ob::Planner::clear();
    cbs_.reset();
    guides_.clear();
    roadmaps_.clear();
    solution_.reset();
    searches_ = 0;
    growths_ = 0;
}

std::unique_ptr<RegionGuide> CBSMP::makeGuide(unsigned int robot, const ob::State* start,
                                              const ob::State* goal) const
{
    if (!skeleton_)
        return nullptr;
    const RobotRoadmap& roadmap = *roadmaps_[robot];
    const double radius = problem_.checker()->boundingRadius(robot);
    const Eigen::Vector3d from = roadmap.transform(start).translation();
    const Eigen::Vector3d to = roadmap.transform(goal).translation();
    skeleton::QuerySkeletonOptions queryOptions;
    queryOptions.minWidth = 2.0 * radius;
    const skeleton::Workspace& workspace = problem_.scenario().workspace;
    std::shared_ptr<const skeleton::QuerySkeleton> query;
    try
    {
        query = std::make_shared<const skeleton::QuerySkeleton>(
            *skeleton_, from, to, queryOptions,
            [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b)
            { return workspace.segmentFree(a, b, radius); });
    }
    catch (const std::invalid_argument& e)
    {
        OMPL_WARN("%s: robot %u has no query skeleton (%s): unguided roadmap", getName().c_str(), robot,
                  e.what());
        return nullptr;
    }
    if (!query->solvable())
    {
        OMPL_WARN("%s: robot %u's query skeleton does not connect start and goal: unguided roadmap",
                  getName().c_str(), robot);
        return nullptr;
    }
    // DR-RRT's region settings (DRRRT::startQuery): containment reach as the spacing of the stops.
    DynamicRegions::Options options;
    options.robotRadius = radius;
    options.regionRadius = regionFactor_ * radius;
    options.vertexRadius = options.regionRadius;
    options.spacing = options.regionRadius - radius > 0.0 ? options.regionRadius - radius : radius;
    options.maxFailures = maxFailures_;
    return std::make_unique<RegionGuide>(
        roadmap, std::make_unique<DynamicRegions>(std::move(query), to, options), explore_);
}

bool CBSMP::buildRoadmaps(const ob::State* start, const ob::State* goal,
                          const ob::PlannerTerminationCondition& ptc)
{
    roadmaps_.resize(problem_.robotCount());
    guides_.resize(problem_.robotCount());
    for (unsigned int r = 0; r < problem_.robotCount(); ++r)
    {
        if (roadmaps_[r])
            continue;
        roadmaps_[r] = std::make_unique<RobotRoadmap>(problem_, r);
        roadmaps_[r]->setMaxEdgeLength(range_);
        guides_[r] = makeGuide(r, component(start, r), component(goal, r));
        const bool connected =
            guides_[r] ? roadmaps_[r]->build(component(start, r), component(goal, r), roadmapVertices_, ptc,
                                             *guides_[r])
                       : roadmaps_[r]->build(component(start, r), component(goal, r), roadmapVertices_, ptc);
        if (!connected)
        {
            if (!ptc())
                OMPL_WARN("%s: robot %u's roadmap does not connect its start and goal", getName().c_str(), r);
            roadmaps_[r].reset();
            guides_[r].reset();
            return false;
        }
    }
    RoadmapCbs::Options options;
    options.objective = objective_;
    options.waitTime = waitTime_;
    options.maxExpansions = maxExpansions_;
    options.maxNodes = ctBudget_;
    options.conflictPenalty = conflictPenalty_;
    cbs_ = std::make_unique<RoadmapCbs>(roadmaps_, problem_.checker(),
                                        problem_.motionValidator()->inflatedChecker(),
                                        problem_.options().resolution, options);
    return true;
}

void CBSMP::growRoadmaps(std::vector<bool> which, const ob::PlannerTerminationCondition& ptc)
{
    if (std::find(which.begin(), which.end(), true) == which.end())
        which.assign(which.size(), true);
    for (unsigned int r = 0; r < roadmaps_.size() && !ptc(); ++r)
        if (which[r])
            roadmaps_[r]->grow(roadmapGrowth_, ptc, guides_[r].get());
    ++growths_;
}

std::shared_ptr<ompl::geometric::PathGeometric> CBSMP::compose(const std::vector<TimedPath>& paths) const
{
    auto path = cbs_->lowLevel().compose(si_, paths);
    if (!compositePathValid(si_, *path) ||
        !pdef_->getGoal()->isSatisfied(path->getState(path->getStateCount() - 1)))
    {
        // Only conceivable for robots checked by discrete poses: the node is dropped, CBS goes on.
        OMPL_WARN("%s: a conflict-free node failed the composite validator; dropped", getName().c_str());
        return nullptr;
    }
    return path;
}

ob::PlannerStatus CBSMP::solve(const ob::PlannerTerminationCondition& ptc)
{
    checkValidity();
    const RoadmapQuery query = RoadmapQuery::of(*this, solution_);
    if (query.status)
        return *query.status;
    const ob::State* start = query.start;
    ob::State* goalState = si_->allocState();
    query.goal->sampleGoal(goalState);
    const ompl::time::point began = ompl::time::now();
    const bool roadmapsReady = buildRoadmaps(start, goalState, ptc);
    si_->freeState(goalState);
    if (!roadmapsReady)
        return ob::PlannerStatus::TIMEOUT;
    std::size_t vertices = 0;
    for (const auto& roadmap : roadmaps_)
        vertices += roadmap->size();
    OMPL_INFORM("%s: roadmaps with %zu vertices (%lu region samples) in %.3f s", getName().c_str(), vertices,
                regionSamples(), ompl::time::seconds(ompl::time::now() - began));

    std::size_t budget = ctBudget_;
    auto accept = [this](const std::vector<TimedPath>& paths)
    { return (solution_ = compose(paths)) != nullptr; };
    while (!ptc())
    {
        ++searches_;
        const RoadmapCbs::Outcome outcome = cbs_->solve(ptc, accept);
        if (outcome == RoadmapCbs::Outcome::Solved)
        {
            pdef_->addSolutionPath(solution_, false, 0.0, getName());
            OMPL_INFORM("%s: solved after %u searches, %zu constraint-tree nodes, %u roadmap growths",
                        getName().c_str(), searches_, cbs_->expandedNodes(), growths_);
            return ob::PlannerStatus::EXACT_SOLUTION;
        }
        if (outcome == RoadmapCbs::Outcome::Stopped)
            break;
        growRoadmaps(cbs_->troubled(), ptc);
        budget = std::min<std::size_t>(2 * budget, std::size_t(1) << 30);
        cbs_->setMaxNodes(budget);
    }
    OMPL_INFORM("%s: no solution after %u searches, %zu constraint-tree nodes, %u roadmap growths",
                getName().c_str(), searches_, cbs_->expandedNodes(), growths_);
    return ob::PlannerStatus::TIMEOUT;
}

void CBSMP::getPlannerData(ob::PlannerData& data) const
{
    ob::Planner::getPlannerData(data);
    if (solution_)
        addPathToPlannerData(data, *solution_);
    addRoadmapSizes(data, roadmaps_);
    data.properties["roadmap growths INTEGER"] = std::to_string(growths_);
    data.properties["region samples INTEGER"] = std::to_string(regionSamples());
    data.properties["cbs searches INTEGER"] = std::to_string(searches_);
    data.properties["constraint tree nodes INTEGER"] = std::to_string(cbs_ ? cbs_->expandedNodes() : 0);
    data.properties["low level searches INTEGER"] = std::to_string(cbs_ ? cbs_->lowLevelSearches() : 0);
}
}  // namespace ompl_cdr
