// An outside project using the installed ompl_cdr: a skeleton, a MAPF solve and an OMPL problem.
#include <iostream>

#include <ompl_cdr/PlannerFactory.h>
#include <ompl_cdr/ProblemFactory.h>
#include <ompl_cdr/mapf/Solver.h>
#include <ompl_cdr/skeleton/Skeleton.h>

int main()
{
    ompl_cdr::skeleton::Skeleton skeleton(2);
    const auto a = skeleton.addVertex({0, 0, 0}, 0.5);
    const auto b = skeleton.addVertex({1, 0, 0}, 0.5);
    skeleton.addEdge(a, b, {{0, 0, 0}, {1, 0, 0}}, {0.5, 0.5});

    auto graph = std::make_shared<ompl_cdr::mapf::Graph>();
    graph->addVertex(1.0);
    graph->addVertex(1.0);
    graph->addEdge(0, 1);
    ompl_cdr::mapf::Problem mapfProblem;
    mapfProblem.graph = graph;
    mapfProblem.agents = {{0, 1, 1.0}};
    const auto result = ompl_cdr::mapf::makeSolver("cbs")->solve(mapfProblem);

    ompl_cdr::Scenario scenario;
    scenario.name = "consumer";
    scenario.dimension = 2;
    scenario.workspace.dimension = 2;
    scenario.workspace.bounds.min = {0, 0, 0};
    scenario.workspace.bounds.max = {4, 2, 0};
    ompl_cdr::Robot robot;
    robot.name = "r0";
    robot.geometry.radius = 0.15;
    robot.start.position = {0.5, 1, 0};
    robot.goal.position = {3.5, 1, 0};
    scenario.robots.push_back(robot);
    const auto problem = ompl_cdr::ProblemFactory::create(scenario);
    const auto planner = ompl_cdr::PlannerFactory::instance().create("RRTConnect", *problem);
    problem->setup()->setPlanner(planner);
    const bool solved = problem->setup()->solve(5.0) == ompl::base::PlannerStatus::EXACT_SOLUTION;

    std::cout << "skeleton edges " << skeleton.numEdges() << ", mapf paths " << result.paths.size()
              << ", solved " << solved << "\n";
    return skeleton.numEdges() == 1 && result.paths.size() == 1 && solved ? 0 : 1;
}
