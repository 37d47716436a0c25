#include "ompl_cdr/planners/DRRRT.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/tools/config/SelfConfig.h>

#include "ompl_cdr/ProblemFactory.h"
#include "ompl_cdr/WorkspaceSkeleton.h"

namespace ob = ompl::base;

namespace ompl_cdr
{
namespace
{
bool isRigidBodySpace(const ob::StateSpace& space)
{
    return space.getType() == ob::STATE_SPACE_SE2 || space.getType() == ob::STATE_SPACE_SE3;
}

/// How many tries a region sample gets to be a valid state before the last try is used anyway.
constexpr int kRegionSampleAttempts = 10;
}  // namespace

DRRRT::DRRRT(const ob::SpaceInformationPtr& si, std::shared_ptr<const skeleton::Skeleton> skeleton,
             double robotRadius)
    : ob::Planner(si, "DRRRT"), skeleton_(std::move(skeleton)), robotRadius_(robotRadius)
{
    if (!skeleton_)
        throw ompl::Exception(getName(),
                              "the skeleton is null (pass a skeleton::Skeleton, or use the "
                              "constructor that takes the workspace)");
    checkArguments();
    if (skeleton_->dimension() != dimension_)
        throw ompl::Exception(getName(), "a " + std::to_string(skeleton_->dimension()) + "D skeleton for a " +
                                             std::to_string(dimension_) + "D robot");
    declareParameters();
}

DRRRT::DRRRT(const ob::SpaceInformationPtr& si, const skeleton::Workspace& workspace, double robotRadius)
    : ob::Planner(si, "DRRRT"), robotRadius_(robotRadius)
{
    checkArguments();
    if (workspace.dimension != dimension_)
        throw ompl::Exception(getName(), "a " + std::to_string(workspace.dimension) + "D workspace for a " +
                                             std::to_string(dimension_) + "D robot");
    try
    {
        skeleton_ = std::make_shared<const skeleton::Skeleton>(
            computeWorkspaceSkeleton(workspace, 2.0 * robotRadius_));
    }
    catch (const std::exception& e)
    {
        throw ompl::Exception(getName(), std::string("workspace: ") + e.what());
    }
    setSkeletonVisibility([workspace, robotRadius](const Eigen::Vector3d& a, const Eigen::Vector3d& b)
                          { return workspace.segmentFree(a, b, robotRadius); });
    declareParameters();
}

void DRRRT::checkArguments()
{
    if (!std::isfinite(robotRadius_) || robotRadius_ <= 0.0)
        throw ompl::Exception(
            getName(), "robotRadius: must be positive and finite, got " + std::to_string(robotRadius_));
    const ob::StateSpacePtr& space = si_->getStateSpace();
    const ob::StateSpace* body = nullptr;
    if (isRigidBodySpace(*space))
        body = space.get();
    else if (space->isCompound())
    {
        const auto* compound = space->as<ob::CompoundStateSpace>();
        unsigned int bodies = 0;
        for (unsigned int i = 0; i < compound->getSubspaceCount(); ++i)
            if (isRigidBodySpace(*compound->getSubspace(i)))
            {
                ++bodies;
                body = compound->getSubspace(i).get();
                component_ = static_cast<int>(i);
            }
        if (bodies > 1)
            throw ompl::Exception(getName(),
                                  "state space '" + space->getName() + "' has " + std::to_string(bodies) +
                                      " SE2/SE3 subspaces: DR-RRT plans for one robot (use CDRRRT)");
    }
    if (!body)
        throw ompl::Exception(getName(),
                              "state space '" + space->getName() +
                                  "' is neither SE2/SE3 nor a compound space with one SE2/SE3 subspace");
    body_ = body;
    dimension_ = body->getType() == ob::STATE_SPACE_SE2 ? 2 : 3;
}

void DRRRT::declareParameters()
{
    specs_.approximateSolutions = true;
    specs_.directed = true;
    specs_.multithreaded = false;

    declareParam<double>("range", this, &DRRRT::setRange, &DRRRT::getRange, "0.:0.1:10000.");
    declareParam<double>("goal_bias", this, &DRRRT::setGoalBias, &DRRRT::getGoalBias, "0.:.05:1.");
    declareParam<double>("explore", this, &DRRRT::setExplore, &DRRRT::getExplore, "0.:.05:1.");
    declareParam<double>("region_factor", this, &DRRRT::setRegionFactor, &DRRRT::getRegionFactor,
                         "1.25:.25:20.");
    declareParam<unsigned int>("max_failures", this, &DRRRT::setMaxFailures, &DRRRT::getMaxFailures,
                               "0:1:100000");
    declareParam<double>("intermediate_spacing", this, &DRRRT::setIntermediateSpacing,
                         &DRRRT::getIntermediateSpacing, "0.:.05:100.");
    declareParam<bool>("failures_since_advance", this, &DRRRT::setFailuresSinceAdvance,
                       &DRRRT::getFailuresSinceAdvance, "0,1");
    declareParam<double>("vertex_radius", this, &DRRRT::setVertexRadius, &DRRRT::getVertexRadius,
                         "0.:.05:100.");

    addPlannerProgressProperty("iterations INTEGER", [this] { return std::to_string(iterations_.load()); });
    addPlannerProgressProperty("active regions INTEGER",
                               [this] { return std::to_string(activeRegions_.load()); });
}

DRRRT::~DRRRT()
{
    freeMemory();
}

ob::PlannerPtr DRRRT::forProblem(const MultiRobotProblem& problem)
{
    const Scenario& scenario = problem.scenario();
    if (problem.robotCount() != 1)
        throw ompl::Exception("DRRRT", "plans for one robot; scenario '" + scenario.name + "' has " +
                                           std::to_string(problem.robotCount()) +
                                           " (use --robots 1 if its family allows)");
    const double radius = scenario.robots.front().geometry.boundingRadius(scenario.dimension);
    WorkspaceSkeletonOptions options;
    options.minWidth = 2.0 * radius;
    options.terminate = problem.options().stopPreparation;
    auto skeleton =
        std::make_shared<const skeleton::Skeleton>(ompl_cdr::workspaceSkeleton(scenario, options));
    auto planner = std::make_shared<DRRRT>(problem.spaceInformation(), skeleton, radius);
    if (problem.options().range > 0.0)
        planner->setRange(problem.options().range);
    // Attach start and goal only to skeleton points the robot can reach in a straight line.
    planner->setSkeletonVisibility(
        [workspace = scenario.workspace, radius](const Eigen::Vector3d& a, const Eigen::Vector3d& b)
        { return workspace.segmentFree(a, b, radius); });
    return planner;
}

Eigen::Vector3d DRRRT::position(const ob::State* state) const
{
    const ob::State* body = component_ < 0 ? state : state->as<ob::CompoundState>()->components[component_];
    if (dimension_ == 2)
    {
        const auto* se2 = body->as<ob::SE2StateSpace::StateType>();
        return {se2->getX(), se2->getY(), 0.0};
    }
    const auto* se3 = body->as<ob::SE3StateSpace::StateType>();
    return {se3->getX(), se3->getY(), se3->getZ()};
}

void DRRRT::setPosition(ob::State* state, const Eigen::Vector3d& p) const
{
    ob::State* body = component_ < 0 ? state : state->as<ob::CompoundState>()->components[component_];
    if (dimension_ == 2)
        body->as<ob::SE2StateSpace::StateType>()->setXY(p.x(), p.y());
    else
        body->as<ob::SE3StateSpace::StateType>()->setXYZ(p.x(), p.y(), p.z());
}

double DRRRT::travel(const ob::State* a, const ob::State* b) const
{
    // SE2 and SE3 are compounds of (position, rotation): the rotation subspace's distance is the angle.
    const auto* rigid = body_->as<ob::CompoundStateSpace>();
    const auto* ra =
        (component_ < 0 ? a : a->as<ob::CompoundState>()->components[component_])->as<ob::CompoundState>();
    const auto* rb =
        (component_ < 0 ? b : b->as<ob::CompoundState>()->components[component_])->as<ob::CompoundState>();
    return (position(a) - position(b)).norm() +
           robotRadius_ * rigid->getSubspace(1)->distance(ra->components[1], rb->components[1]);
}

void DRRRT::setup()
{
    ob::Planner::setup();
    ompl::tools::SelfConfig sc(si_, getName());
    sc.configurePlannerRange(maxDistance_);
    if (!nn_)
        nn_.reset(ompl::tools::SelfConfig::getDefaultNearestNeighbors<Motion*>(this));
    nn_->setDistanceFunction([this](const Motion* a, const Motion* b) { return distanceFunction(a, b); });
}

void DRRRT::freeMemory()
{
    if (!nn_)
        return;
    std::vector<Motion*> motions;
    nn_->list(motions);
    for (Motion* motion : motions)
    {
        if (motion->state)
            si_->freeState(motion->state);
        delete motion;
    }
}

void DRRRT::clear()
{
    ob::Planner::clear();
    sampler_.reset();
    freeMemory();
    if (nn_)
        nn_->clear();
    lastGoalMotion_ = nullptr;
    queryStarted_ = false;
    regions_.reset();
    iterations_ = 0;
    activeRegions_ = 0;
    regionSamples_ = 0;
}

void DRRRT::startQuery(const ob::State* start)
{
    queryStarted_ = true;
    auto* goal = dynamic_cast<ob::GoalSampleableRegion*>(pdef_->getGoal().get());
    if (!goal || !goal->canSample())
    {
        OMPL_WARN("%s: the goal cannot be sampled, so it has no position to guide towards: planning as RRT",
                  getName().c_str());
        return;
    }
    ob::State* goalState = si_->allocState();
    goal->sampleGoal(goalState);
    const Eigen::Vector3d goalPosition = position(goalState);
    si_->freeState(goalState);

    skeleton::QuerySkeletonOptions options;
    options.minWidth = 2.0 * robotRadius_;
    std::shared_ptr<const skeleton::QuerySkeleton> query;
    try
    {
        query = std::make_shared<const skeleton::QuerySkeleton>(*skeleton_, position(start), goalPosition,
                                                                options, visible_);
    }
    catch (const std::invalid_argument& e)
    {
        OMPL_WARN("%s: no query skeleton (%s): planning as RRT", getName().c_str(), e.what());
        return;
    }
    if (!query->solvable())
    {
        OMPL_WARN(
            "%s: the skeleton does not connect start and goal through passages %.3g wide: planning as RRT",
            getName().c_str(), options.minWidth);
        return;
    }
    DynamicRegions::Options regionOptions;
    regionOptions.robotRadius = robotRadius_;
    regionOptions.regionRadius = regionFactor_ * robotRadius_;
    regionOptions.vertexRadius = vertexRadius_ > 0.0 ? vertexRadius_ : regionOptions.regionRadius;
    const double reach = regionOptions.regionRadius - robotRadius_;
    regionOptions.spacing =
        intermediateSpacing_ > 0.0 ? intermediateSpacing_ : (reach > 0.0 ? reach : robotRadius_);
    regionOptions.maxFailures = maxFailures_;
    regionOptions.failuresSinceAdvance = failuresSinceAdvance_;
    regions_ = std::make_unique<DynamicRegions>(std::move(query), goalPosition, regionOptions);
    activeRegions_ = regions_->regions().size();
}

void DRRRT::sampleInRegion(const Region& region, ob::State* state)
{
    for (int attempt = 0; attempt < kRegionSampleAttempts; ++attempt)
    {
        sampler_->sampleUniform(state);
        setPosition(state, region.sample(rng_, dimension_));
        if (si_->satisfiesBounds(state) && si_->isValid(state))
            return;
    }
    si_->enforceBounds(state);
}

ob::PlannerStatus DRRRT::solve(const ob::PlannerTerminationCondition& ptc)
{
    checkValidity();
    ob::Goal* goal = pdef_->getGoal().get();
    auto* goalSampleable = dynamic_cast<ob::GoalSampleableRegion*>(goal);

    while (const ob::State* st = pis_.nextStart())
    {
        auto* motion = new Motion;
        motion->state = si_->cloneState(st);
        nn_->add(motion);
    }
    if (nn_->size() == 0)
    {
        OMPL_ERROR("%s: there are no valid initial states", getName().c_str());
        return ob::PlannerStatus::INVALID_START;
    }
    if (!sampler_)
        sampler_ = si_->allocStateSampler();
    if (!queryStarted_)
        startQuery(pdef_->getStartState(0));

    OMPL_INFORM("%s: starting with %u states, %lu active regions", getName().c_str(), nn_->size(),
                activeRegions_.load());

    Motion* solution = nullptr;
    Motion* approxSolution = nullptr;
    double approxDifference = std::numeric_limits<double>::infinity();

    Motion query;
    query.state = si_->allocState();
    ob::State* rstate = query.state;
    ob::State* xstate = si_->allocState();

    while (!ptc)
    {
        ++iterations_;
        std::optional<std::size_t> chosen;
        if (goalSampleable && rng_.uniform01() < goalBias_ && goalSampleable->canSample())
            goalSampleable->sampleGoal(rstate);
        else if (!regions_ || regions_->empty() || rng_.uniform01() < explore_)
            sampler_->sampleUniform(rstate);
        else
        {
            chosen = regions_->select(rng_);
            ++regionSamples_;
            sampleInRegion(regions_->regions()[*chosen], rstate);
        }

        Motion* nearest = nn_->nearest(&query);
        ob::State* target = rstate;
        const double d = travel(nearest->state, rstate);
        if (d > maxDistance_)
        {
            si_->getStateSpace()->interpolate(nearest->state, rstate, maxDistance_ / d, xstate);
            target = xstate;
        }

        const bool extended = si_->checkMotion(nearest->state, target);
        if (chosen)
            regions_->recordExtension(*chosen, extended);
        if (!extended)
        {
            activeRegions_ = regions_ ? regions_->regions().size() : 0;
            continue;
        }

        auto* motion = new Motion;
        motion->state = si_->cloneState(target);
        motion->parent = nearest;
        nn_->add(motion);
        if (regions_)
        {
            regions_->addNode(position(motion->state));
            activeRegions_ = regions_->regions().size();
        }

        double distance = 0.0;
        if (goal->isSatisfied(motion->state, &distance))
        {
            approxDifference = distance;
            solution = motion;
            break;
        }
        if (distance < approxDifference)
        {
            approxDifference = distance;
            approxSolution = motion;
        }
    }

    bool solved = false;
    bool approximate = false;
    if (!solution)
    {
        solution = approxSolution;
        approximate = true;
    }
    if (solution)
    {
        lastGoalMotion_ = solution;
        std::vector<const Motion*> chain;
        for (const Motion* m = solution; m; m = m->parent)
            chain.push_back(m);
        auto path = std::make_shared<ompl::geometric::PathGeometric>(si_);
        for (auto it = chain.rbegin(); it != chain.rend(); ++it)
            path->append((*it)->state);
        pdef_->addSolutionPath(path, approximate, approxDifference, getName());
        solved = true;
    }

    si_->freeState(xstate);
    si_->freeState(rstate);
    OMPL_INFORM("%s: created %u states in %lu iterations; %lu active regions", getName().c_str(), nn_->size(),
                iterations_.load(), activeRegions_.load());
    return {solved, approximate};
}

void DRRRT::getPlannerData(ob::PlannerData& data) const
{
    ob::Planner::getPlannerData(data);
    std::vector<Motion*> motions;
    if (nn_)
        nn_->list(motions);
    if (lastGoalMotion_)
        data.addGoalVertex(ob::PlannerDataVertex(lastGoalMotion_->state));
    for (const Motion* motion : motions)
    {
        if (!motion->parent)
            data.addStartVertex(ob::PlannerDataVertex(motion->state));
        else
            data.addEdge(ob::PlannerDataVertex(motion->parent->state), ob::PlannerDataVertex(motion->state));
    }
    data.properties["iterations INTEGER"] = std::to_string(iterations_.load());
    data.properties["region samples INTEGER"] = std::to_string(regionSamples_);
    data.properties["regions created INTEGER"] = std::to_string(regions_ ? regions_->created() : 0);
    data.properties["regions deleted by failure INTEGER"] = std::to_string(regions_ ? regions_->failed() : 0);
    data.properties["regions passed INTEGER"] = std::to_string(regions_ ? regions_->passed() : 0);
}
}  // namespace ompl_cdr
