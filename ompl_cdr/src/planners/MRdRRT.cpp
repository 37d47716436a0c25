#include "ompl_cdr/planners/MRdRRT.h"

#include <cmath>
#include <numeric>
#include <string>

#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/tools/config/SelfConfig.h>

#include "ompl_cdr/ProblemFactory.h"
#include "ompl_cdr/planners/RoadmapQuery.h"
#include "ompl_cdr/planners/SpaceTimeSearch.h"

namespace ob = ompl::base;

namespace ompl_cdr
{
MRdRRT::MRdRRT(const MultiRobotProblem& problem)
    : ob::Planner(problem.spaceInformation(), "MRdRRT"), problem_(problem)
{
    specs_.approximateSolutions = false;
    specs_.directed = true;
    specs_.multithreaded = false;
    declareParam<unsigned int>("roadmap_vertices", this, &MRdRRT::setRoadmapVertices,
                               &MRdRRT::getRoadmapVertices, "2:1:100000");
    declareParam<double>("goal_bias", this, &MRdRRT::setGoalBias, &MRdRRT::getGoalBias, "0.:.05:1.");
    declareParam<unsigned int>("connect_interval", this, &MRdRRT::setConnectInterval,
                               &MRdRRT::getConnectInterval, "1:1:100000");
    addPlannerProgressProperty("iterations INTEGER", [this] { return std::to_string(iterations_); });
}

MRdRRT::~MRdRRT()
{
    freeMemory();
}

ob::PlannerPtr MRdRRT::forProblem(const MultiRobotProblem& problem)
{
    return std::make_shared<MRdRRT>(problem);
}

std::size_t MRdRRT::directionNeighbour(const RobotRoadmap& roadmap, std::size_t vertex,
                                       const Eigen::Vector3d& target)
{
    const Eigen::Vector3d towards = target - roadmap.position(vertex);
    if (towards.norm() < 1e-12)
        return vertex;
    std::size_t best = vertex;
    double bestCosine = 0.0;  // a neighbour must lie within 90 degrees of the target's direction
    for (const RobotRoadmap::Edge& edge : roadmap.edges(vertex))
    {
        const Eigen::Vector3d step = roadmap.position(edge.to) - roadmap.position(vertex);
        const double length = step.norm();
        if (length < 1e-12)
            continue;
        const double cosine = step.dot(towards) / (length * towards.norm());
        if (cosine > bestCosine)
        {
            bestCosine = cosine;
            best = edge.to;
        }
    }
    return best;
}

void MRdRRT::setup()
{
    ob::Planner::setup();
    if (!nn_)
        nn_.reset(ompl::tools::SelfConfig::getDefaultNearestNeighbors<Motion*>(this));
    nn_->setDistanceFunction([this](const Motion* a, const Motion* b)
                             { return si_->distance(a->state, b->state); });
}

void MRdRRT::freeMemory()
{
    if (!nn_)
        return;
    std::vector<Motion*> motions;
    nn_->list(motions);
    for (Motion* motion : motions)
    {
        si_->freeState(motion->state);
        delete motion;
    }
}

void MRdRRT::clear()
{
    ob::Planner::clear();
    freeMemory();
    if (nn_)
        nn_->clear();
    sampler_.reset();
    roadmaps_.clear();
    goalTuple_.clear();
    visited_.clear();
    solution_.reset();
    solutionMotion_ = nullptr;
    iterations_ = 0;
    connectAttempts_ = 0;
}

bool MRdRRT::buildRoadmaps(const ob::State* start, const ob::State* goal,
                           const ob::PlannerTerminationCondition& ptc)
{
    for (unsigned int r = 0; r < problem_.robotCount(); ++r)
    {
        auto roadmap = std::make_unique<RobotRoadmap>(problem_, r);
        if (!roadmap->build(start->as<ob::CompoundState>()->components[r],
                            goal->as<ob::CompoundState>()->components[r], roadmapVertices_, ptc))
        {
            if (!ptc())
                OMPL_WARN("%s: robot %u's roadmap does not connect its start and goal", getName().c_str(), r);
            roadmaps_.clear();
            return false;
        }
        roadmaps_.push_back(std::move(roadmap));
    }
    std::vector<std::size_t> startTuple;
    for (const auto& roadmap : roadmaps_)
    {
        startTuple.push_back(roadmap->start());
        goalTuple_.push_back(roadmap->goal());
    }
    addMotion(startTuple, nullptr);
    return true;
}

void MRdRRT::setTuple(ob::State* state, const std::vector<std::size_t>& vertices) const
{
    const auto* space = si_->getStateSpace()->as<ob::CompoundStateSpace>();
    for (unsigned int r = 0; r < vertices.size(); ++r)
        space->getSubspace(r)->copyState(state->as<ob::CompoundState>()->components[r],
                                         roadmaps_[r]->state(vertices[r]));
}

MRdRRT::Motion* MRdRRT::addMotion(const std::vector<std::size_t>& vertices, Motion* parent)
{
    auto* motion = new Motion;
    motion->state = si_->allocState();
    setTuple(motion->state, vertices);
    motion->vertices = vertices;
    motion->parent = parent;
    nn_->add(motion);
    visited_.insert(vertices);
    return motion;
}

MRdRRT::Motion* MRdRRT::expand(const ob::State* sample, ob::State* work)
{
    Motion query;
    query.state = const_cast<ob::State*>(sample);
    Motion* nearest = nn_->nearest(&query);
    std::vector<std::size_t> next(nearest->vertices.size());
    for (unsigned int r = 0; r < next.size(); ++r)
        next[r] =
            directionNeighbour(*roadmaps_[r], nearest->vertices[r], problem_.space()->position(sample, r));
    if (visited_.count(next))
        return nullptr;
    setTuple(work, next);
    if (!si_->isValid(work) || !si_->checkMotion(nearest->state, work))
        return nullptr;
    return addMotion(next, nearest);
}

bool MRdRRT::connect(const Motion* from, const std::vector<unsigned int>& order,
                     std::vector<ob::State*>& tail) const
{
    std::vector<std::size_t> current = from->vertices;
    const ob::State* previous = from->state;
    for (unsigned int r : order)
        while (current[r] != goalTuple_[r])
        {
            const std::size_t next = roadmaps_[r]->nextTowardsGoal(current[r]);
            if (next == current[r])
                return false;
            current[r] = next;
            ob::State* state = si_->allocState();
            setTuple(state, current);
            tail.push_back(state);
            if (!si_->isValid(state) || !si_->checkMotion(previous, state))
                return false;
            previous = state;
        }
    return true;
}

bool MRdRRT::tryToFinish(const Motion* from)
{
    std::vector<unsigned int> order(roadmaps_.size());
    std::iota(order.begin(), order.end(), 0u);
    std::vector<unsigned int> shuffled = order;
    for (std::size_t k = shuffled.size(); k > 1; --k)
        std::swap(shuffled[k - 1], shuffled[rng_.uniformInt(0, static_cast<int>(k) - 1)]);
    for (const auto& attempt : {order, shuffled})
    {
        ++connectAttempts_;
        std::vector<ob::State*> tail;
        const bool connected = connect(from, attempt, tail);
        if (connected)
        {
            std::vector<const Motion*> chain;
            for (const Motion* m = from; m; m = m->parent)
                chain.push_back(m);
            auto path = std::make_shared<ompl::geometric::PathGeometric>(si_);
            for (auto it = chain.rbegin(); it != chain.rend(); ++it)
                path->append((*it)->state);
            for (const ob::State* state : tail)
                path->append(state);
            if (compositePathValid(si_, *path) &&
                pdef_->getGoal()->isSatisfied(path->getState(path->getStateCount() - 1)))
                solution_ = path;
        }
        for (ob::State* state : tail)
            si_->freeState(state);
        if (solution_)
        {
            solutionMotion_ = from;
            return true;
        }
        if (order.size() < 2)
            break;
    }
    return false;
}

ob::PlannerStatus MRdRRT::solve(const ob::PlannerTerminationCondition& ptc)
{
    checkValidity();
    const RoadmapQuery query = RoadmapQuery::of(*this, solution_);
    if (query.status)
        return *query.status;
    auto* goal = query.goal;
    const ob::State* start = query.start;
    ob::State* sample = si_->allocState();
    ob::State* work = si_->allocState();
    if (roadmaps_.empty())
    {
        goal->sampleGoal(work);
        if (!buildRoadmaps(start, work, ptc))
        {
            si_->freeState(work);
            si_->freeState(sample);
            return ob::PlannerStatus::TIMEOUT;
        }
        std::vector<Motion*> root;
        nn_->list(root);
        tryToFinish(root.front());
    }
    if (!sampler_)
        sampler_ = si_->allocStateSampler();

    unsigned long added = 0;
    while (!ptc && !solution_)
    {
        ++iterations_;
        if (rng_.uniform01() < goalBias_)
            goal->sampleGoal(sample);
        else
            sampler_->sampleUniform(sample);
        Motion* motion = expand(sample, work);
        if (motion && (motion->vertices == goalTuple_ || ++added % connectInterval_ == 0))
            tryToFinish(motion);
    }
    si_->freeState(work);
    si_->freeState(sample);
    OMPL_INFORM("%s: %u tree vertices after %lu iterations, %lu connector attempts", getName().c_str(),
                nn_->size(), iterations_, connectAttempts_);
    if (!solution_)
        return ob::PlannerStatus::TIMEOUT;
    pdef_->addSolutionPath(solution_, false, 0.0, getName());
    return ob::PlannerStatus::EXACT_SOLUTION;
}

void MRdRRT::getPlannerData(ob::PlannerData& data) const
{
    ob::Planner::getPlannerData(data);
    std::vector<Motion*> motions;
    if (nn_)
        nn_->list(motions);
    if (solutionMotion_)
        data.addGoalVertex(ob::PlannerDataVertex(solutionMotion_->state));
    for (const Motion* motion : motions)
    {
        if (!motion->parent)
            data.addStartVertex(ob::PlannerDataVertex(motion->state));
        else
            data.addEdge(ob::PlannerDataVertex(motion->parent->state), ob::PlannerDataVertex(motion->state));
    }
    addRoadmapSizes(data, roadmaps_);
    data.properties["iterations INTEGER"] = std::to_string(iterations_);
    data.properties["connector attempts INTEGER"] = std::to_string(connectAttempts_);
}
}  // namespace ompl_cdr
