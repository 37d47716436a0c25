#include "ompl_cdr/planners/CDRRRT.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/tools/config/SelfConfig.h>

#include "ompl_cdr/MakespanImprover.h"
#include "ompl_cdr/PlanShortener.h"
#include "ompl_cdr/ProblemFactory.h"
#include "ompl_cdr/Retimer.h"
#include "ompl_cdr/TeamReplanner.h"
#include "ompl_cdr/WorkspaceSkeleton.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace ompl_cdr
{
namespace
{
/// Region samples per robot rejected against the workspace before falling back to the ball centre.
constexpr int kSampleTries = 30;
/// Shortcut cut points this close (composite metric) to a path state snap to it.
constexpr double kShortcutSnap = 1e-3;

double secondsSince(std::chrono::steady_clock::time_point begin)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
}

const ob::State* component(const ob::State* s, std::size_t i)
{
    return s->as<ob::CompoundState>()->components[i];
}
ob::State* component(ob::State* s, std::size_t i)
{
    return s->as<ob::CompoundState>()->components[i];
}

bool isRigidBody(const ob::StateSpace& space)
{
    return space.getType() == ob::STATE_SPACE_SE2 || space.getType() == ob::STATE_SPACE_SE3;
}
}  // namespace

CDRRRT::CDRRRT(const ob::SpaceInformationPtr& si, std::shared_ptr<const skeleton::Skeleton> skeleton,
               std::vector<double> radii)
    : ob::Planner(si, "CDRRRT"), skeleton_(std::move(skeleton)), radii_(std::move(radii))
{
    checkArguments();
    if (!skeleton_)
        throw ompl::Exception(getName(),
                              "the skeleton is null (pass a skeleton::Skeleton, or use the "
                              "constructor that takes the workspace)");
    if (skeleton_->dimension() != dimension_)
        throw ompl::Exception(getName(), "a " + std::to_string(skeleton_->dimension()) +
                                             "D skeleton for robots in " + std::to_string(dimension_) + "D");
    declareParameters();
}

CDRRRT::CDRRRT(const ob::SpaceInformationPtr& si, const skeleton::Workspace& workspace,
               std::vector<double> radii)
    : ob::Planner(si, "CDRRRT"), radii_(std::move(radii))
{
    checkArguments();
    if (workspace.dimension != dimension_)
        throw ompl::Exception(getName(), "a " + std::to_string(workspace.dimension) +
                                             "D workspace for robots in " + std::to_string(dimension_) + "D");
    const double smallest = *std::min_element(radii_.begin(), radii_.end());
    try
    {
        skeleton_ =
            std::make_shared<const skeleton::Skeleton>(computeWorkspaceSkeleton(workspace, 2.0 * smallest));
        checker_ = CollisionChecker::forDiscs(workspace, radii_);
    }
    catch (const std::exception& e)
    {
        throw ompl::Exception(getName(), std::string("workspace: ") + e.what());
    }
    workspace_ = workspace;
    OMPL_DEBUG("%s: workspace skeleton of %zu vertices and %zu edges (pruned to width %g)", getName().c_str(),
               skeleton_->numVertices(), skeleton_->numEdges(), 2.0 * smallest);
    declareParameters();
}

void CDRRRT::checkArguments()
{
    if (radii_.empty())
        throw ompl::Exception(getName(), "radii: one bounding radius per robot needed, got none");
    for (std::size_t i = 0; i < radii_.size(); ++i)
        if (!std::isfinite(radii_[i]) || radii_[i] <= 0.0)
            throw ompl::Exception(getName(), "radii: the radius of robot " + std::to_string(i) +
                                                 " must be positive and finite, got " +
                                                 std::to_string(radii_[i]));
    const ob::StateSpacePtr& space = si_->getStateSpace();
    if (!space->isCompound() || isRigidBody(*space))
        throw ompl::Exception(getName(), "state space '" + space->getName() +
                                             "': must be a compound of one SE2 or SE3 space per robot (" +
                                             std::to_string(radii_.size()) + " radii given)");
    const auto* compound = space->as<ob::CompoundStateSpace>();
    if (compound->getSubspaceCount() != radii_.size())
        throw ompl::Exception(getName(), "radii: " + std::to_string(radii_.size()) + " radii for " +
                                             std::to_string(compound->getSubspaceCount()) +
                                             " robot subspaces of '" + space->getName() + "'");
    const int type = compound->getSubspace(0)->getType();
    for (unsigned int i = 0; i < compound->getSubspaceCount(); ++i)
        if (!isRigidBody(*compound->getSubspace(i)) || compound->getSubspace(i)->getType() != type)
            throw ompl::Exception(getName(), "state space '" + space->getName() + "': subspace " +
                                                 std::to_string(i) + " ('" +
                                                 compound->getSubspace(i)->getName() +
                                                 "') is not of the same SE2/SE3 type as subspace 0");
    dimension_ = type == ob::STATE_SPACE_SE2 ? 2 : 3;
    rotationMatters_.assign(radii_.size(), true);
}

void CDRRRT::declareParameters()
{
    specs_.approximateSolutions = false;
    specs_.directed = true;
    specs_.multithreaded = false;

    declareParam<double>("range", this, &CDRRRT::setRange, &CDRRRT::getRange, "0.:0.1:100.");
    declareParam<double>("goal_bias", this, &CDRRRT::setGoalBias, &CDRRRT::getGoalBias, "0.:.05:1.");
    declareParam<double>("explore", this, &CDRRRT::setExplore, &CDRRRT::getExplore, "0.:.05:1.");
    declareParam<double>("region_factor", this, &CDRRRT::setRegionFactor, &CDRRRT::getRegionFactor,
                         "1.:.5:10.");
    declareParam<unsigned int>("max_failures", this, &CDRRRT::setMaxFailures, &CDRRRT::getMaxFailures,
                               "1:1:1000");
    declareParam<double>("intermediate_spacing", this, &CDRRRT::setIntermediateSpacing,
                         &CDRRRT::getIntermediateSpacing, "0.:.05:100.");
    declareParam<unsigned int>("max_edges", this, &CDRRRT::setMaxEdges, &CDRRRT::getMaxEdges, "1:1:1000");
    declareParam<double>("roadmap_spacing", this, &CDRRRT::setRoadmapSpacing, &CDRRRT::getRoadmapSpacing,
                         "0.:.05:100.");
    declareParam<std::string>("mapf", this, &CDRRRT::setMapf, &CDRRRT::getMapf);
    declareParam<std::string>("mapf_objective", this, &CDRRRT::setMapfObjective, &CDRRRT::getMapfObjective);
    declareParam<unsigned int>("mapf_budget", this, &CDRRRT::setMapfBudget, &CDRRRT::getMapfBudget,
                               "1:100:1000000");
    declareParam<double>("mapf_time", this, &CDRRRT::setMapfTime, &CDRRRT::getMapfTime, "0.1:1.:600.");
    declareParam<double>("centre_bias", this, &CDRRRT::setCentreBias, &CDRRRT::getCentreBias, "0.:.1:1.");
    declareParam<bool>("share_width", this, &CDRRRT::setShareWidth, &CDRRRT::getShareWidth, "0,1");
    declareParam<bool>("detour", this, &CDRRRT::setDetour, &CDRRRT::getDetour, "0,1");
    declareParam<bool>("shortcut", this, &CDRRRT::setShortcut, &CDRRRT::getShortcut, "0,1");
    declareParam<bool>("retime", this, &CDRRRT::setRetime, &CDRRRT::getRetime, "0,1");
    declareParam<bool>("robot_shortcut", this, &CDRRRT::setRobotShortcut, &CDRRRT::getRobotShortcut, "0,1");
    declareParam<bool>("team_replan", this, &CDRRRT::setTeamReplan, &CDRRRT::getTeamReplan, "0,1");
    declareParam<unsigned int>("anytime_budget", this, &CDRRRT::setAnytimeBudget, &CDRRRT::getAnytimeBudget,
                               "0:10:10000");

    addPlannerProgressProperty("iterations INTEGER", [this] { return std::to_string(iterations_.load()); });
    addPlannerProgressProperty("composite edges INTEGER",
                               [this] { return std::to_string(edgesTraversed_.load()); });
}

CDRRRT::~CDRRRT()
{
    freeMemory();
}

std::shared_ptr<CDRRRT> CDRRRT::forProblem(const MultiRobotProblem& problem)
{
    const CollisionCheckerPtr& checker = problem.checker();
    std::vector<double> radii(problem.robotCount());
    std::vector<bool> matters(problem.robotCount());
    double smallest = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < radii.size(); ++i)
    {
        radii[i] = checker->boundingRadius(i);
        matters[i] = !checker->isSphere(i);
        smallest = std::min(smallest, radii[i]);
    }
    WorkspaceSkeletonOptions options;
    options.minWidth = 2.0 * smallest;
    options.terminate = problem.options().stopPreparation;
    auto skel = std::make_shared<skeleton::Skeleton>(workspaceSkeleton(problem.scenario(), options));
    auto planner = std::make_shared<CDRRRT>(problem.spaceInformation(), skel, radii);
    planner->setWorkspace(problem.scenario().workspace);
    planner->setCollisionChecker(checker);
    planner->setRotationMatters(matters);
    return planner;
}

void CDRRRT::setWorkspace(const skeleton::Workspace& workspace)
{
    workspace_ = workspace;
}

void CDRRRT::setCollisionChecker(CollisionCheckerPtr checker)
{
    if (checker && checker->robotCount() != radii_.size())
        throw ompl::Exception(getName(), "setCollisionChecker: the checker has " +
                                             std::to_string(checker->robotCount()) + " robots, the planner " +
                                             std::to_string(radii_.size()) + " radii");
    checker_ = std::move(checker);
}

void CDRRRT::setRotationMatters(std::vector<bool> matters)
{
    if (matters.size() != radii_.size())
        throw ompl::Exception(getName(), "setRotationMatters: " + std::to_string(matters.size()) +
                                             " flags for " + std::to_string(radii_.size()) + " robots");
    rotationMatters_ = std::move(matters);
}

void CDRRRT::setMapf(const std::string& mapf)
{
    std::string name = mapf;
    for (char& c : name)
        c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    if (name != "CBS" && name != "PBS")
        throw ompl::Exception(getName(), "mapf must be CBS or PBS, not '" + mapf + "'");
    mapf_ = name;
    if (composite_)
        composite_->setSolver(name);
}

void CDRRRT::setMapfObjective(const std::string& objective)
{
    const std::optional<mapf::Objective> parsed = mapf::parseObjective(objective);
    if (!parsed)
        throw ompl::Exception(getName(), "mapf_objective must be makespan or soc, not '" + objective + "'");
    mapfObjective_ = *parsed;
    if (composite_)
        composite_->setObjective(mapfObjective_);
}

std::string CDRRRT::getMapfObjective() const
{
    return mapf::toString(mapfObjective_);
}

void CDRRRT::setup()
{
    ob::Planner::setup();
    if (!checker_)
        OMPL_WARN(
            "%s: no collision checker: the per-robot motion filter and detour are off (use the "
            "constructor that takes the workspace, or setCollisionChecker())",
            getName().c_str());
    else if (!checker_->allSpheres())
        OMPL_INFORM("%s: not every robot is a disc or sphere: the per-robot motion filter and detour are off",
                    getName().c_str());
    if (!nn_)
        nn_.reset(ompl::tools::SelfConfig::getDefaultNearestNeighbors<Motion*>(this));
    nn_->setDistanceFunction([this](const Motion* a, const Motion* b)
                             { return si_->distance(a->state, b->state); });
    if (!goalTree_)
        goalTree_.reset(ompl::tools::SelfConfig::getDefaultNearestNeighbors<Motion*>(this));
    goalTree_->setDistanceFunction([this](const Motion* a, const Motion* b)
                                   { return si_->distance(a->state, b->state); });
}

void CDRRRT::freeMemory()
{
    for (const auto& tree : {nn_, goalTree_})
    {
        if (!tree)
            continue;
        std::vector<Motion*> motions;
        tree->list(motions);
        for (Motion* m : motions)
        {
            if (m->state)
                si_->freeState(m->state);
            delete m;
        }
        tree->clear();
    }
}

void CDRRRT::clear()
{
    ob::Planner::clear();
    freeMemory();
    roadmap_.reset();
    detourPoints_.clear();
    composite_.reset();
    region_.reset();
    phase_ = Phase::None;
    pendingGrow_ = false;
    lastGoalMotion_ = nullptr;
    lastGoalSide_ = nullptr;
    solutionPath_.reset();
    retimedPlan_.reset();
    retimeSeconds_ = 0.0;
    anytimeSeconds_ = 0.0;
    makespanBeforeAnytime_ = 0.0;
    anytimeReplans_ = anytimeAccepted_ = 0;
    anytimeExpansions_ = 0;
    teamAccepted_ = false;
    startRoot_ = nullptr;
    goalRoot_ = nullptr;
    startTreeTurn_ = true;
    connectionFailures_ = 0;
    iterations_ = 0;
    edgesTraversed_ = 0;
    regionSamples_ = 0;
}

Eigen::Vector3d CDRRRT::position(const ob::State* state, std::size_t robot) const
{
    const ob::State* c = component(state, robot);
    if (dimension_ == 2)
    {
        const auto* s = c->as<ob::SE2StateSpace::StateType>();
        return {s->getX(), s->getY(), 0.0};
    }
    const auto* s = c->as<ob::SE3StateSpace::StateType>();
    return {s->getX(), s->getY(), s->getZ()};
}

void CDRRRT::setPosition(ob::State* state, std::size_t robot, const Eigen::Vector3d& p) const
{
    ob::State* c = component(state, robot);
    if (dimension_ == 2)
    {
        auto* s = c->as<ob::SE2StateSpace::StateType>();
        s->setX(p.x());
        s->setY(p.y());
        return;
    }
    c->as<ob::SE3StateSpace::StateType>()->setXYZ(p.x(), p.y(), p.z());
}

void CDRRRT::copyRobot(ob::State* to, const ob::State* from, std::size_t robot) const
{
    si_->getStateSpace()->as<ob::CompoundStateSpace>()->getSubspace(robot)->copyState(component(to, robot),
                                                                                      component(from, robot));
}

void CDRRRT::copyRotation(ob::State* to, const ob::State* from, std::size_t robot) const
{
    if (dimension_ == 2)
        component(to, robot)->as<ob::SE2StateSpace::StateType>()->setYaw(
            component(from, robot)->as<ob::SE2StateSpace::StateType>()->getYaw());
    else
    {
        const auto& q = component(from, robot)->as<ob::SE3StateSpace::StateType>()->rotation();
        auto& r = component(to, robot)->as<ob::SE3StateSpace::StateType>()->rotation();
        r.x = q.x;
        r.y = q.y;
        r.z = q.z;
        r.w = q.w;
    }
}

double CDRRRT::rotation(const ob::State* a, const ob::State* b, std::size_t robot) const
{
    // SE2 and SE3 are compounds of (position, rotation): the rotation subspace's distance is the angle.
    const auto* space =
        si_->getStateSpace()->as<ob::CompoundStateSpace>()->getSubspace(robot)->as<ob::CompoundStateSpace>();
    return space->getSubspace(1)->distance(component(a, robot)->as<ob::CompoundState>()->components[1],
                                           component(b, robot)->as<ob::CompoundState>()->components[1]);
}

std::vector<Eigen::Vector3d> CDRRRT::positions(const ob::State* state) const
{
    std::vector<Eigen::Vector3d> out(radii_.size());
    for (std::size_t i = 0; i < radii_.size(); ++i)
        out[i] = position(state, i);
    return out;
}

void CDRRRT::sampleUniform(ob::State* state, std::size_t robot)
{
    // Drawn from rng_ alone (not an OMPL sampler with its own generator), so setSeed() fixes the run.
    const ob::StateSpacePtr& space = si_->getStateSpace()->as<ob::CompoundStateSpace>()->getSubspace(robot);
    ob::State* c = component(state, robot);
    if (dimension_ == 2)
    {
        const ob::RealVectorBounds& b = space->as<ob::SE2StateSpace>()->getBounds();
        auto* s = c->as<ob::SE2StateSpace::StateType>();
        s->setXY(rng_.uniformReal(b.low[0], b.high[0]), rng_.uniformReal(b.low[1], b.high[1]));
        s->setYaw(rng_.uniformReal(-M_PI, M_PI));
        return;
    }
    const ob::RealVectorBounds& b = space->as<ob::SE3StateSpace>()->getBounds();
    auto* s = c->as<ob::SE3StateSpace::StateType>();
    s->setXYZ(rng_.uniformReal(b.low[0], b.high[0]), rng_.uniformReal(b.low[1], b.high[1]),
              rng_.uniformReal(b.low[2], b.high[2]));
    double q[4];
    rng_.quaternion(q);
    s->rotation().x = q[0];
    s->rotation().y = q[1];
    s->rotation().z = q[2];
    s->rotation().w = q[3];
}

Eigen::Vector3d CDRRRT::sampleInRegion(std::size_t robot)
{
    if (!workspace_)
        return region_->sample(robot, rng_, dimension_);
    for (int k = 0; k < kSampleTries; ++k)
    {
        const Eigen::Vector3d p = region_->sample(robot, rng_, dimension_);
        if (workspace_->clearance(p) >= radii_[robot])
            return p;
    }
    return region_->center(robot);
}

std::optional<Eigen::Vector3d> CDRRRT::roadmapDetour(std::size_t robot, const Eigen::Vector3d& from,
                                                     const Eigen::Vector3d& to) const
{
    // Candidates within the straight distance of `from` (a window of the x-sorted points), nearest to `to`
    // first; the first one the robot reaches straight wins, so usually only a check or two runs.
    const double direct = (to - from).squaredNorm();
    const double reach = std::sqrt(direct);
    const auto lo = std::lower_bound(detourPoints_.begin(), detourPoints_.end(), from.x() - reach,
                                     [](const Eigen::Vector3d& p, double x) { return p.x() < x; });
    std::vector<std::pair<double, const Eigen::Vector3d*>> candidates;
    for (auto it = lo; it != detourPoints_.end() && it->x() <= from.x() + reach; ++it)
    {
        const double fromHere = (*it - from).squaredNorm();
        const double left = (to - *it).squaredNorm();
        if (left < direct && fromHere <= direct && fromHere > 1e-12)
            candidates.emplace_back(left, &*it);
    }
    std::sort(candidates.begin(), candidates.end(),
              [](const auto& x, const auto& y) { return x.first < y.first; });
    for (const auto& candidate : candidates)
        if (checker_->sweptFree(robot, from, *candidate.second))
            return *candidate.second;
    return std::nullopt;
}

bool CDRRRT::filterMotion(const ob::State* from, ob::State* to, bool detour) const
{
    const std::size_t n = radii_.size();
    std::vector<Eigen::Vector3d> a(n), b(n);
    std::vector<char> moving(n, 0);
    bool any = false;
    for (std::size_t i = 0; i < n; ++i)
    {
        a[i] = position(from, i);
        b[i] = position(to, i);
        moving[i] = (a[i] - b[i]).squaredNorm() > 0.0 || (rotationMatters_[i] && rotation(from, to, i) > 0.0);
        any = any || moving[i];
    }
    if (!checker_ || !checker_->allSpheres())
        return any;
    auto hold = [&](std::size_t i)
    {
        moving[i] = 0;
        b[i] = a[i];
        copyRobot(to, from, i);
    };
    for (std::size_t i = 0; i < n; ++i)
    {
        if (!moving[i] || checker_->sweptFree(i, a[i], b[i]))
            continue;
        const std::optional<Eigen::Vector3d> via =
            detour && roadmap_ ? roadmapDetour(i, a[i], b[i]) : std::nullopt;
        if (via)
        {
            b[i] = *via;
            setPosition(to, i, *via);
        }
        else
            hold(i);
    }

    // Robot pairs: sweep and prune over the swept boxes along x; hold back the robot that moves towards
    // the other (the one behind in a queue), repeat until no moving pair collides.
    std::vector<std::size_t> order(n);
    std::vector<double> lo(n), hi(n);
    for (std::size_t round = 0; round < n; ++round)
    {
        for (std::size_t i = 0; i < n; ++i)
        {
            order[i] = i;
            lo[i] = std::min(a[i].x(), b[i].x()) - radii_[i];
            hi[i] = std::max(a[i].x(), b[i].x()) + radii_[i];
        }
        std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return lo[x] < lo[y]; });
        bool changed = false;
        for (std::size_t p = 0; p < n; ++p)
        {
            const std::size_t i = order[p];
            for (std::size_t q = p + 1; q < n && lo[order[q]] <= hi[i]; ++q)
            {
                const std::size_t j = order[q];
                if (!moving[i] && !moving[j])
                    continue;
                if (checker_->sweptPairFree(i, a[i], b[i], j, a[j], b[j]))
                    continue;
                std::size_t victim;
                if (!moving[i])
                    victim = j;
                else if (!moving[j])
                    victim = i;
                else
                {
                    const double towardsJ = (b[i] - a[i]).dot(a[j] - a[i]);
                    const double towardsI = (b[j] - a[j]).dot(a[i] - a[j]);
                    victim = towardsJ >= towardsI ? i : j;
                }
                hold(victim);
                changed = true;
                if (victim == i)
                    break;
            }
        }
        if (!changed)
            break;
    }
    for (std::size_t i = 0; i < n; ++i)
        if (moving[i])
            return true;
    return false;
}

void CDRRRT::startPhase(Phase phase)
{
    phase_ = phase;
    region_.reset();
    const double spacing = [&]
    {
        if (intermediateSpacing_ > 0.0)
            return intermediateSpacing_;
        double mean = 0.0;
        for (double r : radii_)
            mean += 2.0 * r;
        return mean / static_cast<double>(radii_.size());
    }();
    const std::size_t n = radii_.size();
    std::vector<std::vector<Eigen::Vector3d>> polylines(n);
    switch (phase)
    {
        case Phase::Start:
            for (std::size_t i = 0; i < n; ++i)
                polylines[i] = {startPositions_[i], roadmap_->position(roadmap_->startVertex(i))};
            break;
        case Phase::Edge:
            polylines = composite_->front().polylines;
            break;
        case Phase::Goal:
            for (std::size_t i = 0; i < n; ++i)
                polylines[i] = {roadmap_->position(roadmap_->goalVertex(i)), goalPositions_[i]};
            break;
        case Phase::None:
        case Phase::Done:
            return;
    }
    region_.emplace(polylines, radii_, regionFactor_, spacing);
}

void CDRRRT::applyGrowStatus(CompositeSkeleton::GrowStatus status)
{
    pendingGrow_ = false;
    OMPL_DEBUG("%s: MAPF call %lu: %s", getName().c_str(),
               static_cast<unsigned long>(composite_->mapfCalls()), composite_->lastMapfMessage().c_str());
    switch (status)
    {
        case CompositeSkeleton::GrowStatus::Grown:
            startPhase(Phase::Edge);
            break;
        case CompositeSkeleton::GrowStatus::AtGoal:
            startPhase(Phase::Goal);
            break;
        case CompositeSkeleton::GrowStatus::NoSolution:
            OMPL_WARN("%s: MAPF finds no (further) way on the roadmap; growing without guidance",
                      getName().c_str());
            startPhase(Phase::None);
            break;
        case CompositeSkeleton::GrowStatus::Terminated:
            pendingGrow_ = true;
            startPhase(Phase::None);
            break;
    }
}

bool CDRRRT::initGuidance(const ob::PlannerTerminationCondition& ptc)
{
    const std::size_t n = radii_.size();
    const ob::State* start = pdef_->getStartState(0);
    startPositions_ = positions(start);
    auto* goal = dynamic_cast<ob::GoalSampleableRegion*>(pdef_->getGoal().get());
    if (!goal)
        throw ompl::Exception(getName(), "the goal must be sampleable (e.g. MultiRobotGoal or GoalState)");
    ob::State* g = si_->allocState();
    goal->sampleGoal(g);
    goalPositions_ = positions(g);
    si_->freeState(g);

    SkeletonRoadmapOptions options =
        workspace_ ? SkeletonRoadmapOptions::forWorkspace(*workspace_) : SkeletonRoadmapOptions{};
    options.spacing = roadmapSpacing_;  // <= 0: 1.5 x the largest robot diameter
    options.shareWidth = shareWidth_;
    double roadmapSeconds = 0.0;
    options.terminate = [&ptc] { return ptc.eval(); };
    try
    {
        const auto t0 = std::chrono::steady_clock::now();
        roadmap_ =
            std::make_shared<SkeletonRoadmap>(*skeleton_, startPositions_, goalPositions_, radii_, options);
        roadmapSeconds = secondsSince(t0);
    }
    catch (const std::invalid_argument& e)
    {
        OMPL_WARN("%s: no roadmap (%s); planning as composite RRT", getName().c_str(), e.what());
        phase_ = Phase::None;
        return false;
    }
    catch (const skeleton::SkeletonTerminated& e)
    {
        OMPL_INFORM("%s: %s", getName().c_str(), e.what());
        phase_ = Phase::None;
        return false;
    }
    for (std::size_t i = 0; i < n; ++i)
    {
        const Eigen::Vector3d& s = roadmap_->position(roadmap_->startVertex(i));
        const Eigen::Vector3d& g = roadmap_->position(roadmap_->goalVertex(i));
        OMPL_DEBUG(
            "%s: robot %zu start (%.3f %.3f %.3f) -> vertex %u (%.3f %.3f %.3f); goal vertex %u (%.3f %.3f "
            "%.3f) -> (%.3f %.3f %.3f)",
            getName().c_str(), i, startPositions_[i].x(), startPositions_[i].y(), startPositions_[i].z(),
            roadmap_->startVertex(i), s.x(), s.y(), s.z(), roadmap_->goalVertex(i), g.x(), g.y(), g.z(),
            goalPositions_[i].x(), goalPositions_[i].y(), goalPositions_[i].z());
    }
    checkRoadmapAgainstValidity(ptc);
    detourPoints_.clear();
    for (mapf::EdgeId e = 0; e < roadmap_->numEdges(); ++e)
    {
        const auto polyline = roadmap_->polyline(e, roadmap_->graph()->edgeSource(e));
        detourPoints_.insert(detourPoints_.end(), polyline.begin(), polyline.end());
    }
    std::sort(detourPoints_.begin(), detourPoints_.end(),
              [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return a.x() < b.x(); });
    composite_ = std::make_unique<CompositeSkeleton>(roadmap_, radii_, mapf_);
    composite_->setObjective(mapfObjective_);
    composite_->setMaxEdges(maxEdges_);
    // Per robot: CBS needs more room on bigger teams, and small teams should reach the fallback quickly
    // (CBS on a long single-file corridor wastes its whole budget).
    composite_->setExpansionBudget(static_cast<std::uint64_t>(mapfBudget_) * 1000 * n);
    composite_->setTimeLimit(mapfTime_);
    OMPL_INFORM("%s: roadmap of %zu vertices (%zu waiting) and %zu edges for %zu robots in %.3f s",
                getName().c_str(), roadmap_->numVertices(), roadmap_->numWaitingVertices(),
                roadmap_->numEdges(), n, roadmapSeconds);
    const auto status = composite_->grow(composite_->startVertex(), [&ptc] { return ptc.eval(); });
    applyGrowStatus(status);
    if (status == CompositeSkeleton::GrowStatus::Grown || status == CompositeSkeleton::GrowStatus::AtGoal)
        startPhase(Phase::Start);
    return true;
}

void CDRRRT::checkRoadmapAgainstValidity(const ob::PlannerTerminationCondition& ptc) const
{
    // The skeleton is pruned to the smallest diameter, so the smallest robot fits on every roadmap vertex
    // unless the skeleton's world and the validity checker's differ. It is put on each vertex with the
    // others at their starts (vertices next to another robot's start are skipped). A diagnostic only, it
    // stops with the planner: each check is a whole team's (warehouse-10-20-10-2-1 k = 80 at 0.5 m cells:
    // 11112 vertices, 0.34 s alone, 1.4 s past --time 2 under load).
    const std::size_t n = radii_.size();
    const std::size_t k =
        static_cast<std::size_t>(std::min_element(radii_.begin(), radii_.end()) - radii_.begin());
    ob::State* probe = si_->cloneState(pdef_->getStartState(0));
    std::size_t tested = 0, invalid = 0;
    for (mapf::VertexId v = 0; v < roadmap_->numVertices(); ++v)
    {
        if (v % 64 == 0 && ptc.eval())
            break;
        const Eigen::Vector3d& p = roadmap_->position(v);
        bool nearOther = false;
        for (std::size_t j = 0; j < n && !nearOther; ++j)
            nearOther = j != k && (startPositions_[j] - p).norm() < radii_[j] + radii_[k];
        if (nearOther)
            continue;
        setPosition(probe, k, p);
        ++tested;
        if (!si_->satisfiesBounds(probe) || !si_->isValid(probe))
            ++invalid;
    }
    si_->freeState(probe);
    OMPL_DEBUG("%s: %zu of %zu roadmap vertices invalid for robot %zu", getName().c_str(), invalid, tested,
               k);
    if (invalid > 0 && 20 * invalid >= tested)
        OMPL_WARN(
            "%s: %zu of %zu roadmap vertices are invalid for robot %zu (radius %g) under the space "
            "information's validity checker: the skeleton's workspace and the checker's world differ "
            "(obstacles, bounds or radii), so guided growth fails there and MAPF re-plans around it",
            getName().c_str(), invalid, tested, k, radii_[k]);
}

void CDRRRT::nextRegion()
{
    ++edgesTraversed_;
    switch (phase_)
    {
        case Phase::Start:
            startPhase(composite_->hasEdge() ? Phase::Edge : Phase::Goal);
            break;
        case Phase::Edge:
            composite_->pop();
            startPhase(composite_->hasEdge() ? Phase::Edge : Phase::Goal);
            break;
        case Phase::Goal:
            startPhase(Phase::Done);
            break;
        case Phase::None:
        case Phase::Done:
            break;
    }
}

void CDRRRT::advanceRegion(const std::vector<Eigen::Vector3d>& p)
{
    while (region_ && region_->containsAll(p))
    {
        if (region_->atEnd())
            nextRegion();
        else
            region_->advance();
    }
}

void CDRRRT::regionFailed(const ob::PlannerTerminationCondition& ptc)
{
    OMPL_DEBUG("%s: region failed in phase %d at intermediate %zu/%zu (%u successes, %u failures)",
               getName().c_str(), static_cast<int>(phase_), region_->index(), region_->steps(),
               region_->successes(), region_->failures());
    if (phase_ == Phase::Edge)
        applyGrowStatus(composite_->failFront([&ptc] { return ptc.eval(); }, robotsShortOfRegion()));
    else if (++connectionFailures_ > maxEdges_)
    {
        // The moves between the poses and the roadmap have no alternative on the roadmap.
        OMPL_DEBUG("%s: connection to the roadmap failed %u times; growing without guidance",
                   getName().c_str(), connectionFailures_);
        startPhase(Phase::None);
    }
    else
        startPhase(phase_);  // start the connection moves over
}

std::vector<std::size_t> CDRRRT::robotsShortOfRegion()
{
    auto* centre = new Motion;
    centre->state = si_->allocState();
    si_->copyState(centre->state, pdef_->getStartState(0));
    for (std::size_t i = 0; i < radii_.size(); ++i)
        setPosition(centre->state, i, region_->center(i));
    const Motion* nearest = nn_->nearest(centre);
    si_->freeState(centre->state);
    delete centre;
    std::vector<std::size_t> stuck;
    for (std::size_t i = 0; i < radii_.size(); ++i)
        if (!region_->contains(i, position(nearest->state, i)))
            stuck.push_back(i);
    return stuck;
}

double CDRRRT::longestTravel(const ob::State* a, const ob::State* b) const
{
    double longest = 0.0;
    for (std::size_t i = 0; i < radii_.size(); ++i)
    {
        double travel = (position(a, i) - position(b, i)).norm();
        if (rotationMatters_[i])
            travel += rotation(a, b, i) * radii_[i];
        longest = std::max(longest, travel);
    }
    return longest;
}

CDRRRT::Extension CDRRRT::extendTree(ompl::NearestNeighbors<Motion*>& tree, const ob::State* target,
                                     ob::State* scratch, Motion*& added)
{
    Motion query;
    query.state = const_cast<ob::State*>(target);  // only read by the distance function
    Motion* near = tree.nearest(&query);
    // In the space's own (composite) metric, as RRTConnect: the same range then means the same steps.
    const double distance = si_->distance(near->state, target);
    const ob::State* to = target;
    if (distance > range_)
    {
        si_->getStateSpace()->interpolate(near->state, target, range_ / distance, scratch);
        to = scratch;
    }
    if (si_->equalStates(near->state, to))
    {
        added = near;
        return to == target ? Extension::Reached : Extension::Trapped;
    }
    if (!si_->checkMotion(near->state, to))
        return Extension::Trapped;
    added = new Motion;
    added->state = si_->cloneState(to);
    added->parent = near;
    tree.add(added);
    return to == target ? Extension::Reached : Extension::Advanced;
}

bool CDRRRT::growBidirectional(ob::State* sample, ob::State* scratch, ob::GoalSampleableRegion& goal,
                               Motion*& startSide, Motion*& goalSide)
{
    if (goalTree_->size() == 0)
    {
        // Rooted at a valid goal sample (a few tries: a goal region may sample invalid states).
        for (int k = 0; k < 10 && goalTree_->size() == 0; ++k)
        {
            goal.sampleGoal(sample);
            if (si_->isValid(sample))
            {
                goalRoot_ = new Motion;
                goalRoot_->state = si_->cloneState(sample);
                goalTree_->add(goalRoot_);
            }
        }
        if (goalTree_->size() == 0)
            return false;
    }
    const bool fromStart = startTreeTurn_;
    startTreeTurn_ = !startTreeTurn_;
    ompl::NearestNeighbors<Motion*>& grown = fromStart ? *nn_ : *goalTree_;
    ompl::NearestNeighbors<Motion*>& other = fromStart ? *goalTree_ : *nn_;
    // Beyond RRTConnect: sometimes the other tree's root is the target (goal bias; once the guidance
    // brought the team next to the goal, half the time).
    const double rootBias = phase_ == Phase::Done ? 0.5 : goalBias_;
    if (rng_.uniform01() < rootBias)
        si_->copyState(sample, fromStart ? goalRoot_->state : startRoot_->state);
    else
        for (std::size_t i = 0; i < radii_.size(); ++i)
            sampleUniform(sample, i);
    Motion* added = nullptr;
    if (extendTree(grown, sample, scratch, added) == Extension::Trapped)
        return false;
    if (fromStart && goal.isSatisfied(added->state))
    {
        startSide = added;
        goalSide = nullptr;
        return true;
    }
    Motion* reached = nullptr;
    Extension e;
    do
        e = extendTree(other, added->state, scratch, reached);
    while (e == Extension::Advanced);
    if (e != Extension::Reached)
        return false;
    startSide = fromStart ? added : reached;
    goalSide = fromStart ? reached : added;
    return true;
}

ob::PlannerStatus CDRRRT::solve(const ob::PlannerTerminationCondition& ptc)
{
    checkValidity();
    auto* goal = dynamic_cast<ob::GoalSampleableRegion*>(pdef_->getGoal().get());
    if (!goal)
    {
        OMPL_ERROR("%s: the goal must be sampleable (e.g. GoalState or MultiRobotGoal)", getName().c_str());
        return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
    }
    while (const ob::State* st = pis_.nextStart())
    {
        auto* motion = new Motion;
        motion->state = si_->cloneState(st);
        nn_->add(motion);
        if (!startRoot_)
            startRoot_ = motion;
    }
    if (nn_->size() == 0)
    {
        OMPL_ERROR("%s: no valid start state", getName().c_str());
        return ob::PlannerStatus::INVALID_START;
    }
    if (lastGoalMotion_)
    {
        OMPL_INFORM("%s: already solved (call clear() to plan anew): returning the same solution",
                    getName().c_str());
        return reportSolution(lastGoalMotion_, lastGoalSide_, ptc);
    }
    if (!composite_ && phase_ == Phase::None && !roadmap_)
        initGuidance(ptc);

    Motion* solution = nullptr;
    Motion* goalSide = nullptr;
    Motion query;
    query.state = si_->allocState();
    // Region samples leave the orientations of rotation-invariant robots as they are.
    si_->copyState(query.state, pdef_->getStartState(0));
    ob::State* scratch = si_->allocState();
    const std::function<bool()> terminate = [&ptc] { return ptc.eval(); };
    while (!ptc && !solution)
    {
        ++iterations_;
        if (pendingGrow_)
        {
            applyGrowStatus(composite_->grow(composite_->growthVertex(), terminate));
            if (pendingGrow_)
                break;
        }
        if (!guided())
        {
            // No guidance (none found, used up or abandoned): grow at least as RRTConnect would.
            growBidirectional(query.state, scratch, *goal, solution, goalSide);
            continue;
        }
        const Mode mode = chooseMode();
        sampleTarget(mode, *goal, query.state);
        Motion* nearest = nn_->nearest(&query);
        if (mode == Mode::Region && region_->containsAll(positions(nearest->state)))
        {
            // The tree already reaches this region (a new region, or one reset after a failure): move it on.
            advanceRegion(positions(nearest->state));
            continue;
        }
        keepSettledRobots(mode, nearest->state, query.state);
        Motion* added = extend(nearest, limitToRange(nearest->state, query.state, scratch), mode);
        updateRegion(mode, added, ptc);
        if (added && goal->isSatisfied(added->state))
            solution = added;
    }
    si_->freeState(scratch);
    si_->freeState(query.state);
    if (!solution)
    {
        OMPL_INFORM("%s: no solution after %lu iterations, %u + %u states (phase %d)", getName().c_str(),
                    static_cast<unsigned long>(iterations_.load()), nn_->size(), goalTree_->size(),
                    static_cast<int>(phase_));
        return ob::PlannerStatus::TIMEOUT;
    }
    return reportSolution(solution, goalSide, ptc);
}

CDRRRT::Mode CDRRRT::chooseMode()
{
    const double u = rng_.uniform01();
    if (u < explore_)
        return Mode::Explore;
    return u < explore_ + goalBias_ ? Mode::Goal : Mode::Region;
}

void CDRRRT::sampleTarget(Mode mode, const ob::GoalSampleableRegion& goal, ob::State* target)
{
    const std::size_t n = radii_.size();
    if (mode == Mode::Explore)
        for (std::size_t i = 0; i < n; ++i)
            sampleUniform(target, i);
    else if (mode == Mode::Goal)
        goal.sampleGoal(target);
    else
    {
        ++regionSamples_;
        for (std::size_t i = 0; i < n; ++i)
        {
            if (rotationMatters_[i])
                sampleUniform(target, i);  // for the orientation
            setPosition(target, i, sampleInRegion(i));
        }
    }
}

void CDRRRT::keepSettledRobots(Mode mode, const ob::State* nearest, ob::State* target)
{
    const std::size_t n = radii_.size();
    settled_.assign(n, 0);
    outside_.clear();
    if (mode == Mode::Region)
        for (std::size_t i = 0; i < n; ++i)
        {
            settled_[i] = region_->contains(i, position(nearest, i)) ? 1 : 0;
            if (!settled_[i])
                outside_.push_back(i);
        }
    for (std::size_t i = 0; i < n; ++i)
    {
        if (settled_[i] && !crowdsOutsideRobot(i, position(nearest, i), outside_))
        {
            // Usually kept; sometimes pulled to its ball centre, where the MAPF plan keeps it clear of the
            // others (a robot kept at the rim of its ball can block a follower for good).
            copyRobot(target, nearest, i);
            if (rng_.uniform01() < centreBias_)
                setPosition(target, i, region_->center(i));
        }
        else if (!rotationMatters_[i])
            copyRotation(target, nearest, i);
    }
}

bool CDRRRT::crowdsOutsideRobot(std::size_t robot, const Eigen::Vector3d& p,
                                const std::vector<std::size_t>& outside) const
{
    // A robot inside its ball that stands where another robot, at the centre of its own ball, would touch
    // it, takes its fresh sample in its ball instead of being kept: kept, it can make the other's ball
    // unreachable for good (the other's accepted centres lie within its ball radius - robot radius).
    for (std::size_t j : outside)
    {
        const double touch = radii_[robot] + radii_[j];
        if ((p - region_->center(j)).squaredNorm() < touch * touch)
            return true;
    }
    return false;
}

ob::State* CDRRRT::limitToRange(const ob::State* from, ob::State* target, ob::State* scratch) const
{
    const double longest = longestTravel(from, target);
    if (longest <= range_)
        return target;
    si_->getStateSpace()->interpolate(from, target, range_ / longest, scratch);
    return scratch;
}

CDRRRT::Motion* CDRRRT::extend(Motion* nearest, ob::State* target, Mode mode)
{
    if (!filterMotion(nearest->state, target, detour_ && mode == Mode::Region) ||
        !si_->checkMotion(nearest->state, target))
        return nullptr;
    auto* added = new Motion;
    added->state = si_->cloneState(target);
    added->parent = nearest;
    nn_->add(added);
    return added;
}

void CDRRRT::updateRegion(Mode mode, const Motion* added, const ob::PlannerTerminationCondition& ptc)
{
    if (mode == Mode::Region && region_)
    {
        if (added)
            region_->recordSuccess();
        else
            region_->recordFailure();
    }
    if (added && guided())
        advanceRegion(positions(added->state));
    if (region_ && mode == Mode::Region &&
        (region_->failures() > maxFailures_ || region_->attempts() > 5 * maxFailures_))
        regionFailed(ptc);
}

ob::PlannerStatus CDRRRT::reportSolution(Motion* solution, Motion* goalSide,
                                         const ob::PlannerTerminationCondition& ptc)
{
    if (solution != lastGoalMotion_ || !solutionPath_)
    {
        lastGoalMotion_ = solution;
        lastGoalSide_ = goalSide;
        solutionPath_ = treePath(solution, goalSide);
        if (shortcut_)
            shortenPath(*solutionPath_, ptc);
        retimedPlan_.reset();
        if (retime_)
            retimeSolution(ptc);
        OMPL_INFORM(
            "%s: solved after %lu iterations, %u states, %lu composite edges, %lu MAPF calls (%.3f s)",
            getName().c_str(), static_cast<unsigned long>(iterations_.load()), nn_->size(),
            static_cast<unsigned long>(edgesTraversed_.load()), static_cast<unsigned long>(mapfCalls()),
            mapfSeconds());
    }
    // The planner keeps its own path, the one retimedPlan() describes and a repeated solve() reports again:
    // the problem definition gets a copy for its user to change (e.g. simplify). A copy is cheap next to
    // the planning: under a millisecond for the 894 composite states of warehouse_1m N = 100's path.
    pdef_->addSolutionPath(std::make_shared<og::PathGeometric>(*solutionPath_), false, 0.0, getName());
    return ob::PlannerStatus::EXACT_SOLUTION;
}

std::shared_ptr<og::PathGeometric> CDRRRT::treePath(const Motion* solution, const Motion* goalSide) const
{
    std::vector<const Motion*> chain;
    for (const Motion* m = solution; m; m = m->parent)
        chain.push_back(m);
    auto path = std::make_shared<og::PathGeometric>(si_);
    for (auto it = chain.rbegin(); it != chain.rend(); ++it)
        path->append((*it)->state);
    // The goal-tree node equals the start-tree one; its parents lead to the goal.
    for (const Motion* m = goalSide ? goalSide->parent : nullptr; m; m = m->parent)
        path->append(m->state);
    return path;
}

void CDRRRT::shortenPath(og::PathGeometric& path, const ob::PlannerTerminationCondition& ptc)
{
    // The tree path zig-zags inside the balls and moves the team in lockstep steps. Random shortcuts
    // between points of two segments cut both. The tries are a fixed number drawn from the planner's RNG
    // (OMPL's PathSimplifier seeds its own generator), so a seed still fixes the result, and every new
    // segment passes si_->checkMotion like a tree edge. The pieces kept are parts of checked segments.
    std::vector<ob::State*>& states = path.getStates();
    if (states.size() < 3)
        return;
    const std::size_t tries = 4 * states.size();
    ob::State* a = si_->allocState();
    ob::State* b = si_->allocState();
    // Stops with the planner: each try is a whole team's motion check (a maze-32-32-2 k = 50 run reached
    // the goal just before --time 60 and returned 1.8 s late, a path of 1658 states after its tries).
    for (std::size_t k = 0; k < tries && states.size() > 2 && !ptc.eval(); ++k)
    {
        const double last = static_cast<double>(states.size() - 1);
        double ta = rng_.uniformReal(0.0, last), tb = rng_.uniformReal(0.0, last);
        if (ta > tb)
            std::swap(ta, tb);
        const std::size_t i = std::min(static_cast<std::size_t>(ta), states.size() - 2);
        const std::size_t j = std::min(static_cast<std::size_t>(tb), states.size() - 2);
        if (j <= i)
            continue;  // one segment: already straight
        si_->getStateSpace()->interpolate(states[i], states[i + 1], ta - static_cast<double>(i), a);
        si_->getStateSpace()->interpolate(states[j], states[j + 1], tb - static_cast<double>(j), b);
        // A cut point next to a path state is that state: no segments of almost zero duration, whose
        // timestamps round-off would turn into speeding.
        const bool keepA = si_->distance(states[i], a) > kShortcutSnap;
        const bool keepB = si_->distance(b, states[j + 1]) > kShortcutSnap;
        const ob::State* from = keepA ? a : states[i];
        const ob::State* to = keepB ? b : states[j + 1];
        double along = si_->distance(from, states[i + 1]) + si_->distance(states[j], to);
        for (std::size_t m = i + 1; m < j; ++m)
            along += si_->distance(states[m], states[m + 1]);
        if (si_->distance(from, to) >= along - 1e-9 || !si_->checkMotion(from, to))
            continue;
        std::vector<ob::State*> cut;
        if (keepA)
            cut.push_back(si_->cloneState(a));
        if (keepB)
            cut.push_back(si_->cloneState(b));
        for (std::size_t m = i + 1; m <= j; ++m)
            si_->freeState(states[m]);
        states.erase(states.begin() + static_cast<std::ptrdiff_t>(i + 1),
                     states.begin() + static_cast<std::ptrdiff_t>(j + 1));
        states.insert(states.begin() + static_cast<std::ptrdiff_t>(i + 1), cut.begin(), cut.end());
    }
    si_->freeState(a);
    si_->freeState(b);
}

std::optional<Retimer> CDRRRT::makeRetimer(const ob::PlannerTerminationCondition& ptc) const
{
    // The speeds come from the makespan objective; without it there is no timing to improve.
    auto space = std::dynamic_pointer_cast<MultiRobotSpace>(si_->getStateSpace());
    const auto* objective = dynamic_cast<const MakespanObjective*>(pdef_->getOptimizationObjective().get());
    if (!space || !objective)
        return std::nullopt;
    Retimer retimer(space, objective->metric(), radii_);
    retimer.setStopCondition([&ptc] { return ptc.eval(); });
    return retimer;
}

void CDRRRT::retimeSolution(const ob::PlannerTerminationCondition& ptc)
{
    const std::optional<Retimer> retimer = makeRetimer(ptc);
    if (!retimer)
        return;
    auto begin = std::chrono::steady_clock::now();
    retimePath(*retimer, *solutionPath_, ptc);
    retimeSeconds_ = secondsSince(begin);
    if (!retimedPlan_)
        return;
    if (anytimeBudget_ > 0)
    {
        begin = std::chrono::steady_clock::now();
        // The critical-robot re-plans first: they converge within a small part of the budget on most
        // problems. Half the budget at most when the team re-plan follows, which gets the rest: it can
        // change who waits where (one robot at a time cannot), and a shorter plan prunes its search.
        const std::uint64_t budget = 1000ull * anytimeBudget_;
        anytimeExpansions_ = 0;
        improveMakespan(*retimer, ptc, teamReplan_ ? budget / 2 : budget);
        if (teamReplan_)
            replanTeam(*retimer, ptc);
        anytimeSeconds_ = secondsSince(begin);
    }
    // Once, for the final plan (the anytime steps work on plans, not paths); retiming's work, counted there.
    begin = std::chrono::steady_clock::now();
    retimer->toPath(*retimedPlan_, *solutionPath_);
    retimeSeconds_ += secondsSince(begin);
}

void CDRRRT::retimePath(const Retimer& retimer, const og::PathGeometric& path,
                        const ob::PlannerTerminationCondition& ptc)
{
    // Past the time limit or the retimer's work budget the lockstep path stands without precedences. A
    // schedule longer than the lockstep timing is taken (2 of the 45 paper-table plans at N = 6: +0.1-0.2%):
    // without its precedences the plan collides when robots run late, and the anytime step starts from it.
    const std::uint64_t before = retimer.pairTestsLeft();
    auto plan = retimer.retime(path, true);
    if (!plan)
        return;
    const double lockstep = retimer.metric().pathMakespan(*retimer.space(), path);
    if (plan->makespan > lockstep)
        OMPL_INFORM(
            "%s: the retimed plan (%.3f s) is longer than the lockstep path (%.3f s): pairs that moved "
            "together take turns, which keeps it safe with delays",
            getName().c_str(), plan->makespan, lockstep);
    PlanShortener::Options options;
    options.stop = [&ptc] { return ptc.eval(); };
    options.inputGraphPairTests = before - retimer.pairTestsLeft();
    retimedPlan_ =
        robotShortcut_ ? PlanShortener(retimer, si_, checker_, options).shorten(*plan, rng_) : *plan;
}

void CDRRRT::improveMakespan(const Retimer& retimer, const ob::PlannerTerminationCondition& ptc,
                             std::uint64_t expansions)
{
    makespanBeforeAnytime_ = retimedPlan_->makespan;
    if (!checker_)
        return;
    MakespanImprover::Options options;
    options.expansions = expansions;
    options.stop = [&ptc] { return ptc.eval(); };
    const MakespanImprover improver(retimer, checker_, detourPoints_, options);
    MakespanImprover::Report report;
    retimedPlan_ = improver.improve(*retimedPlan_, report);
    anytimeReplans_ = report.replans;
    anytimeAccepted_ = report.accepted;
    anytimeExpansions_ = report.expansions;
    OMPL_INFORM(
        "%s: anytime makespan %.3f -> %.3f s (%u of %u re-planned critical robots arrive earlier, %lu "
        "expansions)",
        getName().c_str(), report.makespanBefore, report.makespanAfter, report.accepted, report.replans,
        static_cast<unsigned long>(report.expansions));
}

void CDRRRT::replanTeam(const Retimer& retimer, const ob::PlannerTerminationCondition& ptc)
{
    const std::uint64_t budget = 1000ull * anytimeBudget_;
    teamAccepted_ = false;
    if (!checker_ || anytimeExpansions_ >= budget || ptc.eval())
        return;
    const auto stop = [&ptc] { return ptc.eval(); };
    TeamReplanner::Options options;
    options.expansions = budget - anytimeExpansions_;
    options.stop = stop;
    TeamReplanner::Report report;
    auto team = TeamReplanner(retimer, checker_, detourPoints_, options).replan(*retimedPlan_, report);
    teamAccepted_ = team.has_value();
    anytimeExpansions_ += report.expansions;
    OMPL_INFORM(
        "%s: team re-plan %.3f -> %.3f s (%u of %u orders complete, best team %.3f s before "
        "retiming, order %d taken, %zu wall vertices, %lu expansions)",
        getName().c_str(), report.makespanBefore, report.makespanAfter, report.complete, report.orders,
        report.teamMakespan, report.accepted, report.wallVertices,
        static_cast<unsigned long>(report.expansions));
    if (!team)
        return;
    // The new plan's critical robots re-planned alone as before, with what is left of the budget.
    MakespanImprover::Options polish;
    polish.expansions = budget > anytimeExpansions_ ? budget - anytimeExpansions_ : 0;
    polish.stop = stop;
    MakespanImprover::Report polished;
    if (polish.expansions > 0)
        *team = MakespanImprover(retimer, checker_, detourPoints_, polish).improve(*team, polished);
    anytimeExpansions_ += polished.expansions;
    OMPL_INFORM("%s: team plan polished to %.3f s (%lu expansions)", getName().c_str(), team->makespan,
                static_cast<unsigned long>(polished.expansions));
    if (team->makespan < retimedPlan_->makespan)
        retimedPlan_ = std::move(*team);
}

void CDRRRT::getPlannerData(ob::PlannerData& data) const
{
    ob::Planner::getPlannerData(data);
    std::vector<Motion*> motions;
    if (nn_)
        nn_->list(motions);
    if (lastGoalMotion_ && !lastGoalSide_)
        data.addGoalVertex(ob::PlannerDataVertex(lastGoalMotion_->state));
    for (const Motion* m : motions)
    {
        if (m->parent == nullptr)
            data.addStartVertex(ob::PlannerDataVertex(m->state));
        else
            data.addEdge(ob::PlannerDataVertex(m->parent->state), ob::PlannerDataVertex(m->state));
    }
    std::vector<Motion*> goalMotions;
    if (goalTree_)
        goalTree_->list(goalMotions);
    for (const Motion* m : goalMotions)
    {
        if (m->parent == nullptr)
            data.addGoalVertex(ob::PlannerDataVertex(m->state));
        else  // as RRTConnect: goal-tree edges point towards the goal
            data.addEdge(ob::PlannerDataVertex(m->state), ob::PlannerDataVertex(m->parent->state));
    }
    data.properties["iterations INTEGER"] = std::to_string(iterations_.load());
    data.properties["composite edges traversed INTEGER"] = std::to_string(edgesTraversed_.load());
    data.properties["composite edges created INTEGER"] = std::to_string(compositeEdgesCreated());
    data.properties["failed edges INTEGER"] = std::to_string(failedEdges());
    data.properties["backtracks INTEGER"] = std::to_string(backtracks());
    data.properties["mapf calls INTEGER"] = std::to_string(mapfCalls());
    data.properties["mapf time REAL"] = std::to_string(mapfSeconds());
    data.properties["retime time REAL"] = std::to_string(retimeSeconds_);
    data.properties["anytime time REAL"] = std::to_string(anytimeSeconds_);
    data.properties["anytime makespan before REAL"] = std::to_string(makespanBeforeAnytime_);
    data.properties["anytime makespan after REAL"] =
        std::to_string(retimedPlan_ ? retimedPlan_->makespan : makespanBeforeAnytime_);
    data.properties["anytime replans INTEGER"] = std::to_string(anytimeReplans_);
    data.properties["anytime accepted INTEGER"] = std::to_string(anytimeAccepted_);
    data.properties["anytime expansions INTEGER"] = std::to_string(anytimeExpansions_);
    data.properties["team replan accepted INTEGER"] = std::to_string(teamAccepted_ ? 1 : 0);
    data.properties["goal tree states INTEGER"] = std::to_string(goalTree_ ? goalTree_->size() : 0);
    data.properties["mapf solver STRING"] =
        composite_ && !composite_->guidanceSolver().empty() ? composite_->guidanceSolver() : "none";
}
}  // namespace ompl_cdr
