#include "ompl_cdr/planners/SparseRoadmap.h"

#include <algorithm>
#include <functional>
#include <string>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/geometric/planners/prm/SPARStwo.h>

#include "ompl_cdr/ProblemFactory.h"
#include "ompl_cdr/planners/WholeMotionValidator.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace ompl_cdr
{
namespace
{
const ob::State* component(const ob::State* state, unsigned int robot)
{
    return state->as<ob::CompoundState>()->components[robot];
}

/// The disc alone along a straight motion (exact: its swept capsule).
class DiscMotionValidator : public WholeMotionValidator
{
public:
    DiscMotionValidator(const ob::SpaceInformationPtr& si,
                        std::function<bool(const ob::State*, const ob::State*)> free)
        : WholeMotionValidator(si), free_(std::move(free))
    {
    }
    bool checkMotion(const ob::State* s1, const ob::State* s2) const override
    {
        const bool valid = free_(s1, s2);
        valid ? ++valid_ : ++invalid_;
        return valid;
    }

private:
    std::function<bool(const ob::State*, const ob::State*)> free_;
};

/// A copy of robot \a robot's subspace (same bounds, same state layout) whose rotation does not count in
/// distances: SPARStwo's visibility and spacing are then about positions only.
ob::StateSpacePtr positionMetricCopy(const MultiRobotSpace& space, unsigned int robot)
{
    if (space.dimension() == 2)
    {
        auto copy = std::make_shared<ob::SE2StateSpace>();
        copy->setBounds(space.robotSpace(robot)->as<ob::SE2StateSpace>()->getBounds());
        copy->setSubspaceWeight(1, 0.0);
        return copy;
    }
    auto copy = std::make_shared<ob::SE3StateSpace>();
    copy->setBounds(space.robotSpace(robot)->as<ob::SE3StateSpace>()->getBounds());
    copy->setSubspaceWeight(1, 0.0);
    return copy;
}
}  // namespace

SparseRoadmap::SparseRoadmap(const MultiRobotProblem& problem) : problem_(problem)
{
    const Scenario& scenario = problem.scenario();
    const int dimension = problem.space()->dimension();
    for (unsigned int r = 0; r < problem.robotCount(); ++r)
    {
        const double bounding = scenario.robots[r].geometry.boundingRadius(dimension);
        if (bounding > radius_)
            radius_ = bounding, largest_ = r;
    }
    disc_ = CollisionChecker::forDiscs(scenario.workspace, {radius_}, problem.options().safetyMargin);
    si_ = std::make_shared<ob::SpaceInformation>(positionMetricCopy(*problem.space(), largest_));
    si_->setStateValidityChecker(
        [this](const ob::State* s)
        {
            Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
            pose.translation() = positionOf(s);
            return disc_->robotValid(0, pose);
        });
    si_->setMotionValidator(
        std::make_shared<DiscMotionValidator>(si_, [this](const ob::State* a, const ob::State* b)
                                              { return motionFree(positionOf(a), positionOf(b)); }));
    si_->setup();
    graph_ = std::make_shared<mapf::Graph>();
}

SparseRoadmap::~SparseRoadmap()
{
    clearGraph();
}

void SparseRoadmap::clearGraph()
{
    for (ob::State* s : states_)
        si_->freeState(s);
    states_.clear();
    positions_.clear();
    starts_.clear();
    goals_.clear();
    graph_ = std::make_shared<mapf::Graph>();
}

Eigen::Vector3d SparseRoadmap::positionOf(const ob::State* state) const
{
    if (problem_.space()->dimension() == 2)
    {
        const auto* se2 = state->as<ob::SE2StateSpace::StateType>();
        return {se2->getX(), se2->getY(), 0.0};
    }
    const auto* se3 = state->as<ob::SE3StateSpace::StateType>();
    return {se3->getX(), se3->getY(), se3->getZ()};
}

bool SparseRoadmap::motionFree(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const
{
    return disc_->sweptFree(0, a, b);
}

void SparseRoadmap::setUpSpanner(const ob::State* start, const ob::State* goal, const Options& options)
{
    spanner_ = std::make_shared<og::SPARStwo>(si_);
    const double extent = si_->getMaximumExtent();
    sparseDelta_ = options.deltaScale * (options.sparseDelta > 0.0 ? options.sparseDelta : 4.0 * radius_);
    spanner_->setSparseDeltaFraction(sparseDelta_ / extent);
    if (options.denseDelta > 0.0)
        spanner_->setDenseDeltaFraction(options.denseDelta / extent);
    spanner_->setStretchFactor(options.stretchFactor);
    spanner_->setMaxFailures(options.maxFailures);
    // SPARStwo completes its setup only with a problem definition; the largest robot's own query.
    auto pdef = std::make_shared<ob::ProblemDefinition>(si_);
    ob::State* s = si_->allocState();
    ob::State* g = si_->allocState();
    si_->copyState(s, component(start, largest_));
    si_->copyState(g, component(goal, largest_));
    pdef->setStartAndGoalStates(s, g);
    si_->freeState(s);
    si_->freeState(g);
    spanner_->setProblemDefinition(pdef);
    spanner_->setup();
}

mapf::VertexId SparseRoadmap::addVertex(const ob::State* state)
{
    states_.push_back(si_->cloneState(state));
    positions_.push_back(positionOf(state));
    return graph_->addVertex();
}

bool SparseRoadmap::build(const ob::State* start, const ob::State* goal, const Options& options,
                          const ob::PlannerTerminationCondition& ptc)
{
    if (!spanner_)
        setUpSpanner(start, goal, options);
    spanner_->constructRoadmap(ptc, true);

    clearGraph();
    const auto& spanner = spanner_->getRoadmap();
    if (ptc)
    {
        // Copying a spanner of tens of thousands of vertices and connecting hundreds of terminals to it took
        // 0.2 s past the limit (warehouse_4m, 256 robots), for a graph the caller cannot use any more.
        spannerVertices_ = 0;
        failure_ = "stopped by the termination condition at " + std::to_string(boost::num_vertices(spanner)) +
                   " SPARStwo vertices, before the robots' starts and goals were added";
        return false;
    }
    const auto stateOf = boost::get(og::SPARStwo::vertex_state_t(), spanner);
    std::vector<mapf::VertexId> index(boost::num_vertices(spanner), mapf::kNoVertex);
    for (auto [v, end] = boost::vertices(spanner); v != end; ++v)
        if (stateOf[*v])  // SPARStwo keeps a stateless query vertex
            index[*v] = addVertex(stateOf[*v]);
    spannerVertices_ = states_.size();
    for (auto [e, end] = boost::edges(spanner); e != end; ++e)
    {
        const mapf::VertexId u = index[boost::source(*e, spanner)];
        const mapf::VertexId v = index[boost::target(*e, spanner)];
        if (u != mapf::kNoVertex && v != mapf::kNoVertex && u != v)
            graph_->addEdge(u, v, 1.0, (positions_[u] - positions_[v]).norm());
    }
    return addTerminals(start, goal) && terminalsConnected();
}

bool SparseRoadmap::addTerminals(const ob::State* start, const ob::State* goal)
{
    const auto& robots = problem_.scenario().robots;
    for (unsigned int r = 0; r < problem_.robotCount(); ++r)
    {
        auto s = addTerminal(component(start, r), "robot " + robots[r].name + "'s start");
        auto g = addTerminal(component(goal, r), "robot " + robots[r].name + "'s goal");
        if (!s || !g)
            return false;
        starts_.push_back(*s);
        goals_.push_back(*g);
    }
    return true;
}

std::optional<mapf::VertexId> SparseRoadmap::addTerminal(const ob::State* state, const std::string& what)
{
    const Eigen::Vector3d p = positionOf(state);
    // Robots whose start and goal coincide (one's start, another's goal) share a vertex.
    for (std::size_t v = spannerVertices_; v < positions_.size(); ++v)
        if ((positions_[v] - p).norm() < 1e-9)
            return static_cast<mapf::VertexId>(v);
    if (!si_->isValid(state))
    {
        failure_ = what + " is not valid for a disc of the team's largest bounding radius " +
                   std::to_string(radius_) + " m (MAPFC plans every robot on that disc's roadmap)";
        failedForGood_ = true;
        return std::nullopt;
    }
    const mapf::VertexId added = addVertex(state);
    // Connect to every vertex it sees within the sparse delta; without one, to the nearest it sees. Only
    // the vertices within the delta are sorted: a long hall's spanner has tens of thousands.
    std::vector<std::pair<double, mapf::VertexId>> byDistance(added);
    for (mapf::VertexId v = 0; v < added; ++v)
        byDistance[v] = {(positions_[v] - p).norm(), v};
    const auto beyond = std::partition(byDistance.begin(), byDistance.end(),
                                       [&](const auto& entry) { return entry.first <= sparseDelta_; });
    std::sort(byDistance.begin(), beyond);
    for (auto it = byDistance.begin(); it != beyond; ++it)
        if (motionFree(p, positions_[it->second]))
            graph_->addEdge(added, it->second, 1.0, it->first);
    // The rest nearest first from a heap: usually the first few are enough.
    if (graph_->neighbors(added).empty())
        std::make_heap(beyond, byDistance.end(), std::greater<>());
    for (auto end = byDistance.end(); end != beyond && graph_->neighbors(added).empty(); --end)
    {
        std::pop_heap(beyond, end, std::greater<>());
        const auto [d, v] = *(end - 1);
        if (motionFree(p, positions_[v]))
            graph_->addEdge(added, v, 1.0, d);
    }
    if (graph_->neighbors(added).empty())
    {
        failure_ = what + " sees no roadmap vertex";
        return std::nullopt;
    }
    return added;
}

bool SparseRoadmap::terminalsConnected()
{
    std::vector<std::uint32_t> component(graph_->numVertices(), UINT32_MAX);
    std::uint32_t components = 0;
    for (mapf::VertexId root = 0; root < graph_->numVertices(); ++root)
    {
        if (component[root] != UINT32_MAX)
            continue;
        std::vector<mapf::VertexId> stack{root};
        component[root] = components;
        while (!stack.empty())
        {
            const mapf::VertexId v = stack.back();
            stack.pop_back();
            for (const mapf::Adjacent& a : graph_->neighbors(v))
                if (component[a.vertex] == UINT32_MAX)
                    component[a.vertex] = components, stack.push_back(a.vertex);
        }
        ++components;
    }
    for (unsigned int r = 0; r < problem_.robotCount(); ++r)
        if (component[starts_[r]] != component[goals_[r]])
        {
            failure_ =
                "robot " + problem_.scenario().robots[r].name + "'s start and goal are not connected yet";
            return false;
        }
    return true;
}
}  // namespace ompl_cdr
