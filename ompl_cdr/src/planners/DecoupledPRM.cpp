#include "ompl_cdr/planners/DecoupledPRM.h"

#include <numeric>
#include <string>

#include <ompl/base/goals/GoalSampleableRegion.h>

#include "ompl_cdr/ProblemFactory.h"
#include "ompl_cdr/planners/RoadmapQuery.h"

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

DecoupledPRM::DecoupledPRM(const MultiRobotProblem& problem)
    : ob::Planner(problem.spaceInformation(), "DecoupledPRM"), problem_(problem)
{
    specs_.approximateSolutions = false;
    specs_.multithreaded = false;
    declareParam<unsigned int>("roadmap_vertices", this, &DecoupledPRM::setRoadmapVertices,
                               &DecoupledPRM::getRoadmapVertices, "2:1:100000");
    declareParam<double>("wait_time", this, &DecoupledPRM::setWaitTime, &DecoupledPRM::getWaitTime,
                         "0.01:0.05:10.");
    declareParam<unsigned int>("max_expansions", this, &DecoupledPRM::setMaxExpansions,
                               &DecoupledPRM::getMaxExpansions, "1:1:100000000");
    declareParam<double>("max_start_delay", this, &DecoupledPRM::setMaxStartDelay,
                         &DecoupledPRM::getMaxStartDelay, "0.:0.5:1000.");
    declareParam<bool>("reprioritise", this, &DecoupledPRM::setReprioritise, &DecoupledPRM::getReprioritise,
                       "0,1");
    addPlannerProgressProperty("attempts INTEGER", [this] { return std::to_string(attempts_); });
}

DecoupledPRM::~DecoupledPRM() = default;

ob::PlannerPtr DecoupledPRM::forProblem(const MultiRobotProblem& problem)
{
    return std::make_shared<DecoupledPRM>(problem);
}

void DecoupledPRM::setup()
{
    ob::Planner::setup();
}

void DecoupledPRM::clear()
{
    ob::Planner::clear();
    search_.reset();
    roadmaps_.clear();
    solution_.reset();
    attempts_ = 0;
}

bool DecoupledPRM::buildRoadmaps(const ob::State* start, const ob::State* goal,
                                 const ob::PlannerTerminationCondition& ptc)
{
    roadmaps_.resize(problem_.robotCount());
    for (unsigned int r = 0; r < problem_.robotCount(); ++r)
    {
        if (roadmaps_[r])
            continue;
        auto roadmap = std::make_unique<RobotRoadmap>(problem_, r);
        if (!roadmap->build(component(start, r), component(goal, r), roadmapVertices_, ptc))
        {
            if (!ptc())
                OMPL_WARN("%s: robot %u's roadmap does not connect its start and goal", getName().c_str(), r);
            return false;
        }
        roadmaps_[r] = std::move(roadmap);
    }
    search_ = std::make_unique<SpaceTimeSearch>(roadmaps_, problem_.checker(),
                                                problem_.motionValidator()->inflatedChecker(),
                                                problem_.options().resolution);
    search_->setWaitTime(waitTime_);
    search_->setMaxExpansions(maxExpansions_);
    return true;
}

std::optional<std::vector<TimedPath>> DecoupledPRM::planInOrder(const std::vector<unsigned int>& order,
                                                                const std::vector<double>& delays,
                                                                unsigned int& failed,
                                                                const ob::PlannerTerminationCondition& ptc)
{
    std::vector<TimedPath> planned;
    for (unsigned int robot : order)
    {
        auto path = search_->plan(robot, roadmaps_[robot]->start(), planned, ptc, delays[robot]);
        if (!path)
        {
            failed = robot;
            return std::nullopt;
        }
        planned.push_back(std::move(*path));
    }
    std::sort(planned.begin(), planned.end(),
              [](const TimedPath& a, const TimedPath& b) { return a.robot < b.robot; });
    return planned;
}

void DecoupledPRM::reprioritise(std::vector<unsigned int>& order, std::vector<double>& delays,
                                unsigned int failed)
{
    // A robot planned early knows nothing of the later ones and leaves at once; the inlet's swap is solvable
    // in no order then (both robots reach the inlet together). Random start delays, in whole wait steps,
    // let a later robot get out of the way first.
    const int steps = static_cast<int>(std::floor(maxStartDelay_ / waitTime_));
    for (double& delay : delays)
        delay = waitTime_ * rng_.uniformInt(0, std::max(0, steps));
    // The robot that failed goes first (it now plans in a world of resting robots only); the others are
    // shuffled, so repeated failures explore different orders.
    order.erase(std::find(order.begin(), order.end(), failed));
    for (std::size_t k = order.size(); k > 1; --k)
        std::swap(order[k - 1], order[rng_.uniformInt(0, static_cast<int>(k) - 1)]);
    order.insert(order.begin(), failed);
}

ob::PlannerStatus DecoupledPRM::solve(const ob::PlannerTerminationCondition& ptc)
{
    checkValidity();
    const RoadmapQuery query = RoadmapQuery::of(*this, solution_);
    if (query.status)
        return *query.status;
    auto* goal = query.goal;
    const ob::State* start = query.start;
    ob::State* goalState = si_->allocState();
    goal->sampleGoal(goalState);
    const bool roadmapsReady = buildRoadmaps(start, goalState, ptc);
    si_->freeState(goalState);
    if (!roadmapsReady)
        return ob::PlannerStatus::TIMEOUT;

    std::vector<unsigned int> order(problem_.robotCount());
    std::iota(order.begin(), order.end(), 0u);
    std::vector<double> delays(problem_.robotCount(), 0.0);
    while (!ptc)
    {
        ++attempts_;
        unsigned int failed = 0;
        if (auto paths = planInOrder(order, delays, failed, ptc))
        {
            auto path = search_->compose(si_, *paths);
            if (compositePathValid(si_, *path) &&
                goal->isSatisfied(path->getState(path->getStateCount() - 1)))
            {
                solution_ = path;
                pdef_->addSolutionPath(path, false, 0.0, getName());
                OMPL_INFORM("%s: solved after %u priority orders, %zu search expansions", getName().c_str(),
                            attempts_, search_->expansions());
                return ob::PlannerStatus::EXACT_SOLUTION;
            }
            // The space-time checks and the motion validator disagree (discrete checks of rotating
            // robots); never return such a path.
            OMPL_WARN("%s: a composed path failed the motion validator; trying another order",
                      getName().c_str());
            failed = order.back();
        }
        if (!reprioritise_)
            break;
        reprioritise(order, delays, failed);
    }
    OMPL_INFORM("%s: no solution after %u priority orders", getName().c_str(), attempts_);
    return ob::PlannerStatus::TIMEOUT;
}

void DecoupledPRM::getPlannerData(ob::PlannerData& data) const
{
    ob::Planner::getPlannerData(data);
    if (solution_)
        addPathToPlannerData(data, *solution_);
    addRoadmapSizes(data, roadmaps_);
    data.properties["priority orders INTEGER"] = std::to_string(attempts_);
    data.properties["search expansions INTEGER"] = std::to_string(search_ ? search_->expansions() : 0);
}
}  // namespace ompl_cdr
