#include "ompl_cdr/planners/RobotRoadmap.h"

#include <algorithm>
#include <functional>
#include <limits>
#include <queue>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/geometric/planners/prm/PRM.h>

#include "ompl_cdr/ProblemFactory.h"
#include "ompl_cdr/planners/WholeMotionValidator.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace ompl_cdr
{
/// Exposes what growing a roadmap by hand needs from OMPL's PRM (milestones and components are protected).
class RobotPRM : public og::PRM
{
public:
    using og::PRM::PRM;
    Vertex addState(const ob::State* state) { return addMilestone(si_->cloneState(state)); }
    bool connected(Vertex a, Vertex b) { return sameComponent(a, b); }
    bool joined(Vertex v) const { return boost::out_degree(v, g_) > 0; }
    const ob::State* stateOf(Vertex v) const { return stateProperty_[v]; }
};

namespace
{
/// The robot alone against the workspace, exactly (swept capsule) for a round robot under an exact
/// composite validator, otherwise at the composite validator's resolution against its inflated checker.
class RobotMotionValidator : public WholeMotionValidator
{
public:
    RobotMotionValidator(const ob::SpaceInformationPtr& si, const RobotRoadmap& roadmap,
                         const MultiRobotProblem& problem)
        : WholeMotionValidator(si), roadmap_(roadmap), problem_(problem)
    {
    }

    bool checkMotion(const ob::State* s1, const ob::State* s2) const override
    {
        const unsigned int robot = roadmap_.robot();
        const auto& validator = *problem_.motionValidator();
        if (validator.exact())
            return problem_.checker()->sweptFree(robot, roadmap_.transform(s1).translation(),
                                                 roadmap_.transform(s2).translation());
        const CollisionChecker& checker = *validator.inflatedChecker();
        const Eigen::Isometry3d a = roadmap_.transform(s1);
        const Eigen::Isometry3d b = roadmap_.transform(s2);
        const double angle = Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
        const double travel =
            (a.translation() - b.translation()).norm() + angle * checker.boundingRadius(robot);
        const auto steps = static_cast<unsigned int>(std::ceil(travel / validator.resolution()));
        ob::State* work = si_->allocState();
        bool valid = true;
        for (unsigned int k = 0; valid && k <= steps; ++k)
        {
            // A kilometre-long edge is 20 000 poses: stop with the composite checks (conservatively).
            if (k % 16 == 0 && validator.stopRequested())
            {
                valid = false;
                break;
            }
            si_->getStateSpace()->interpolate(s1, s2, steps == 0 ? 0.0 : double(k) / steps, work);
            valid = checker.robotValid(robot, roadmap_.transform(work));
        }
        si_->freeState(work);
        valid ? ++valid_ : ++invalid_;
        return valid;
    }

private:
    const RobotRoadmap& roadmap_;
    const MultiRobotProblem& problem_;
};
}  // namespace

RobotRoadmap::RobotRoadmap(const MultiRobotProblem& problem, unsigned int robot)
    : problem_(problem),
      robot_(robot),
      dimension_(problem.space()->dimension()),
      round_(problem.checker()->isSphere(robot)),
      speed_(problem.scenario().robots[robot].maxSpeed),
      angularSpeed_(problem.options().angularSpeed),
      si_(std::make_shared<ob::SpaceInformation>(problem.space()->robotSpace(robot)))
{
    si_->setStateValidityChecker([this](const ob::State* state)
                                 { return problem_.checker()->robotValid(robot_, transform(state)); });
    si_->setMotionValidator(std::make_shared<RobotMotionValidator>(si_, *this, problem_));
    si_->setup();
    scratch_ = si_->allocState();
}

RobotRoadmap::~RobotRoadmap()
{
    for (ob::State* state : states_)
        si_->freeState(state);
    si_->freeState(scratch_);
}

bool RobotRoadmap::build(const ob::State* start, const ob::State* goal, unsigned int minVertices,
                         const ob::PlannerTerminationCondition& ptc)
{
    begin(start, goal);
    growUntil([&] { return prm_->milestoneCount() >= minVertices && prm_->connected(prmStart_, prmGoal_); },
              ptc, nullptr);
    return finishBuild();
}

bool RobotRoadmap::build(const ob::State* start, const ob::State* goal, unsigned int minVertices,
                         const ob::PlannerTerminationCondition& ptc, RoadmapGuide& guide)
{
    begin(start, goal);
    guide.added(start, true, true);
    growUntil([&] { return prm_->milestoneCount() >= minVertices && prm_->connected(prmStart_, prmGoal_); },
              ptc, &guide);
    return finishBuild();
}

bool RobotRoadmap::finishBuild()
{
    // Stopped before start and goal connect: every caller drops the roadmap, and copying the PRM's
    // (26 000 milestones on a MovingAI warehouse) and its times to goal took 0.2 s past the limit. A later
    // grow() copies what was skipped.
    if (!prm_->connected(prmStart_, prmGoal_))
        return false;
    return sync();
}

bool RobotRoadmap::grow(unsigned int vertices, const ob::PlannerTerminationCondition& ptc,
                        RoadmapGuide* guide)
{
    if (!prm_)
        return false;
    const std::size_t target = prm_->milestoneCount() + vertices;
    growUntil([&] { return prm_->milestoneCount() >= target; }, ptc, guide);
    return sync();
}

void RobotRoadmap::begin(const ob::State* start, const ob::State* goal)
{
    prm_ = std::make_shared<RobotPRM>(si_);
    // PRM completes its setup (connection strategy, objective) only with a problem definition.
    auto pdef = std::make_shared<ob::ProblemDefinition>(si_);
    pdef->setStartAndGoalStates(start, goal);
    prm_->setProblemDefinition(pdef);
    prm_->setup();
    if (maxEdgeLength_ > 0.0)
        prm_->setConnectionFilter(
            [this](const og::PRM::Vertex& a, const og::PRM::Vertex& b)
            {
                return (transform(prm_->stateOf(a)).translation() - transform(prm_->stateOf(b)).translation())
                           .norm() <= maxEdgeLength_;
            });
    offset_ = size();
    synced_ = 0;
    prmStart_ = prm_->addState(start);
    prmGoal_ = prm_->addState(goal);
}

void RobotRoadmap::growUntil(const std::function<bool()>& done, const ob::PlannerTerminationCondition& ptc,
                             RoadmapGuide* guide)
{
    // A termination condition evaluated at every sample: no time slicing, so the roadmap depends on the
    // seed only.
    if (!guide)
    {
        prm_->growRoadmap(ob::PlannerTerminationCondition([&] { return ptc() || done(); }));
        return;
    }
    ob::State* work = si_->allocState();
    while (!ptc() && !done())
        if (guide->sample(work))
        {
            const auto v = prm_->addState(work);
            guide->added(work, prm_->joined(v), prm_->connected(v, prmStart_));
        }
    si_->freeState(work);
}

bool RobotRoadmap::sync()
{
    // PRM only appends milestones and joins each new one to older ones: every edge not copied yet has an
    // endpoint not copied yet.
    const auto& graph = prm_->getRoadmap();
    auto index = boost::get(boost::vertex_index, graph);
    const std::size_t before = synced_;
    for (auto [v, end] = boost::vertices(graph); v != end; ++v)
        if (index[*v] >= before)
            addVertex(prm_->stateOf(*v));
    synced_ = boost::num_vertices(graph);
    for (auto [e, end] = boost::edges(graph); e != end; ++e)
    {
        const std::size_t a = index[boost::source(*e, graph)], b = index[boost::target(*e, graph)];
        if (std::max(a, b) >= before)
            addEdge(offset_ + a, offset_ + b);
    }
    setQuery(offset_ + prmStart_, offset_ + prmGoal_);
    return prm_->connected(prmStart_, prmGoal_);
}

std::size_t RobotRoadmap::addVertex(const ob::State* state)
{
    states_.push_back(si_->cloneState(state));
    positions_.push_back(transform(state).translation());
    edges_.emplace_back();
    return states_.size() - 1;
}

void RobotRoadmap::addEdge(std::size_t u, std::size_t v)
{
    const double d = duration(states_[u], states_[v]);
    edges_[u].push_back({v, d});
    edges_[v].push_back({u, d});
}

std::size_t RobotRoadmap::edgeCount() const
{
    std::size_t twice = 0;
    for (const auto& e : edges_)
        twice += e.size();
    return twice / 2;
}

void RobotRoadmap::setQuery(std::size_t start, std::size_t goal)
{
    start_ = start;
    goal_ = goal;
    computeTimesToGoal();
}

void RobotRoadmap::computeTimesToGoal()
{
    timeToGoal_.assign(size(), std::numeric_limits<double>::infinity());
    nextTowardsGoal_.resize(size());
    for (std::size_t v = 0; v < size(); ++v)
        nextTowardsGoal_[v] = v;
    using Item = std::pair<double, std::size_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
    timeToGoal_[goal_] = 0.0;
    open.push({0.0, goal_});
    while (!open.empty())
    {
        const auto [t, v] = open.top();
        open.pop();
        if (t > timeToGoal_[v])
            continue;
        for (const Edge& e : edges_[v])
            if (t + e.duration < timeToGoal_[e.to])
            {
                timeToGoal_[e.to] = t + e.duration;
                nextTowardsGoal_[e.to] = v;
                open.push({timeToGoal_[e.to], e.to});
            }
    }
}

double RobotRoadmap::duration(const ob::State* a, const ob::State* b) const
{
    const Eigen::Isometry3d ta = transform(a);
    const Eigen::Isometry3d tb = transform(b);
    double t = (ta.translation() - tb.translation()).norm() / speed_;
    if (!round_ && angularSpeed_ > 0.0)
        t = std::max(t, Eigen::AngleAxisd(ta.linear().transpose() * tb.linear()).angle() / angularSpeed_);
    return t;
}

Eigen::Isometry3d RobotRoadmap::transform(const ob::State* state) const
{
    Eigen::Isometry3d tf = Eigen::Isometry3d::Identity();
    if (dimension_ == 2)
    {
        const auto* se2 = state->as<ob::SE2StateSpace::StateType>();
        tf.translation() = Eigen::Vector3d(se2->getX(), se2->getY(), 0.0);
        tf.linear() = Eigen::AngleAxisd(se2->getYaw(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
        return tf;
    }
    const auto* se3 = state->as<ob::SE3StateSpace::StateType>();
    const auto& q = se3->rotation();
    tf.translation() = Eigen::Vector3d(se3->getX(), se3->getY(), se3->getZ());
    tf.linear() = Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized().toRotationMatrix();
    return tf;
}

Eigen::Isometry3d RobotRoadmap::transformBetween(std::size_t u, std::size_t v, double fraction) const
{
    if (u == v || fraction <= 0.0)
        return transform(states_[u]);
    if (fraction >= 1.0)
        return transform(states_[v]);
    si_->getStateSpace()->interpolate(states_[u], states_[v], fraction, scratch_);
    return transform(scratch_);
}
}  // namespace ompl_cdr
