#include "ompl_cdr/planners/RoadmapQuery.h"

#include <ompl/util/Console.h>

#include "ompl_cdr/planners/RobotRoadmap.h"

namespace ob = ompl::base;

namespace ompl_cdr
{
RoadmapQuery RoadmapQuery::of(const ob::Planner& planner,
                              const std::shared_ptr<ompl::geometric::PathGeometric>& solution)
{
    RoadmapQuery query;
    const ob::ProblemDefinitionPtr& pdef = planner.getProblemDefinition();
    if (solution)
    {
        pdef->addSolutionPath(solution, false, 0.0, planner.getName());
        query.status = ob::PlannerStatus::EXACT_SOLUTION;
        return query;
    }
    query.goal = dynamic_cast<ob::GoalSampleableRegion*>(pdef->getGoal().get());
    if (!query.goal || !query.goal->canSample())
    {
        OMPL_ERROR("%s: needs a goal it can sample (one goal configuration per robot)",
                   planner.getName().c_str());
        query.status = ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
        return query;
    }
    query.start = pdef->getStartStateCount() > 0 ? pdef->getStartState(0) : nullptr;
    if (!query.start || !planner.getSpaceInformation()->isValid(query.start))
        query.status = ob::PlannerStatus::INVALID_START;
    return query;
}

void addPathToPlannerData(ob::PlannerData& data, const ompl::geometric::PathGeometric& path)
{
    const std::size_t n = path.getStateCount();
    if (n == 0)
        return;
    data.addStartVertex(ob::PlannerDataVertex(path.getState(0)));
    for (std::size_t k = 1; k < n; ++k)
        data.addEdge(ob::PlannerDataVertex(path.getState(k - 1)), ob::PlannerDataVertex(path.getState(k)));
    data.addGoalVertex(ob::PlannerDataVertex(path.getState(n - 1)));
}

void addRoadmapSizes(ob::PlannerData& data, const std::vector<std::unique_ptr<RobotRoadmap>>& roadmaps)
{
    std::size_t vertices = 0, edges = 0;
    for (const auto& roadmap : roadmaps)
        if (roadmap)
            vertices += roadmap->size(), edges += roadmap->edgeCount();
    data.properties["roadmap vertices INTEGER"] = std::to_string(vertices);
    data.properties["roadmap edges INTEGER"] = std::to_string(edges);
}
}  // namespace ompl_cdr
