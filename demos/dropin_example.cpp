// dropin_example: CDR-RRT in plain OMPL code (docs/dropin.md).
//
// Everything here is what an OMPL user already has: a SimpleSetup over a compound space of three SE2
// robots, a validity checker of their own (discs against a list of boxes, and against each other), start
// and goal poses with orientations. The only ompl_cdr-specific step is describing the same boxes as an
// ompl_cdr::skeleton::Workspace and passing the robots' bounding radii. The program solves the doorway
// problem with CDRRRT's default parameters, checks the path with the user's checker (every state, every
// motion at the checker's resolution, the goal orientations), then runs an ompl::tools::Benchmark of
// CDRRRT against RRTConnect and PRM.
//
// Usage: dropin_example [--time SECONDS] [--runs N] [--log FILE]   (exit 0: solved and checked)
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>

#include <ompl_cdr/planners/CDRRRT.h>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
constexpr std::size_t kRobots = 3;
constexpr double kRadius = 0.25;
constexpr double kWidth = 10.0, kHeight = 5.0;

/// The user's own world: axis-aligned boxes (x0, y0, x1, y1). A wall at x = 5 with a 0.7 m doorway.
struct Box
{
    double x0, y0, x1, y1;
};
const std::vector<Box> kWalls = {{4.9, 0.0, 5.1, 2.15}, {4.9, 2.85, 5.1, kHeight}};

/// The user's own validity checker: each disc robot clear of every box and of the other robots.
class DoorwayChecker : public ob::StateValidityChecker
{
public:
    using ob::StateValidityChecker::StateValidityChecker;
    bool isValid(const ob::State* state) const override
    {
        const auto* s = state->as<ob::CompoundState>();
        for (std::size_t i = 0; i < kRobots; ++i)
        {
            const auto* a = s->as<ob::SE2StateSpace::StateType>(i);
            for (const Box& b : kWalls)
            {
                const double dx = std::max({b.x0 - a->getX(), 0.0, a->getX() - b.x1});
                const double dy = std::max({b.y0 - a->getY(), 0.0, a->getY() - b.y1});
                if (std::hypot(dx, dy) < kRadius)
                    return false;
            }
            for (std::size_t j = i + 1; j < kRobots; ++j)
            {
                const auto* c = s->as<ob::SE2StateSpace::StateType>(j);
                if (std::hypot(a->getX() - c->getX(), a->getY() - c->getY()) < 2.0 * kRadius)
                    return false;
            }
        }
        return true;
    }
};

og::SimpleSetupPtr makeSetup()
{
    auto space = std::make_shared<ob::CompoundStateSpace>();
    for (std::size_t i = 0; i < kRobots; ++i)
    {
        auto robot = std::make_shared<ob::SE2StateSpace>();
        ob::RealVectorBounds bounds(2);
        bounds.setLow(0, kRadius);
        bounds.setHigh(0, kWidth - kRadius);
        bounds.setLow(1, kRadius);
        bounds.setHigh(1, kHeight - kRadius);
        robot->setBounds(bounds);
        robot->setName("robot" + std::to_string(i));
        space->addSubspace(robot, 1.0);
    }
    space->lock();
    auto ss = std::make_shared<og::SimpleSetup>(space);
    ss->setStateValidityChecker(std::make_shared<DoorwayChecker>(ss->getSpaceInformation()));
    ss->getSpaceInformation()->setStateValidityCheckingResolution(0.002);  // ~2 cm per robot

    // Three robots facing east on the left swap to the right, each ending with another heading.
    ob::ScopedState<> start(space), goal(space);
    const double startPose[kRobots][3] = {{1.5, 1.0, 0.0}, {1.5, 2.5, 0.0}, {1.5, 4.0, 0.0}};
    const double goalPose[kRobots][3] = {{8.5, 4.0, M_PI / 2}, {8.5, 2.5, -M_PI / 2}, {8.5, 1.0, 3.0}};
    for (std::size_t i = 0; i < kRobots; ++i)
    {
        auto* s = start->as<ob::CompoundState>()->as<ob::SE2StateSpace::StateType>(i);
        s->setXY(startPose[i][0], startPose[i][1]);
        s->setYaw(startPose[i][2]);
        auto* g = goal->as<ob::CompoundState>()->as<ob::SE2StateSpace::StateType>(i);
        g->setXY(goalPose[i][0], goalPose[i][1]);
        g->setYaw(goalPose[i][2]);
    }
    ss->setStartAndGoalStates(start, goal, 0.05);
    return ss;
}

/// The same boxes for ompl_cdr (the skeleton and the motion filter are built from it).
ompl_cdr::skeleton::Workspace workspace()
{
    ompl_cdr::skeleton::Workspace ws;
    ws.dimension = 2;
    ws.bounds.min = {0.0, 0.0, 0.0};
    ws.bounds.max = {kWidth, kHeight, 0.0};
    for (const Box& b : kWalls)
        ws.boxes.push_back({{b.x0, b.y0, 0.0}, {b.x1, b.y1, 0.0}});
    return ws;
}

ob::PlannerPtr makeCdrRrt(const ob::SpaceInformationPtr& si)
{
    return std::make_shared<ompl_cdr::CDRRRT>(si, workspace(), std::vector<double>(kRobots, kRadius));
}

/// The user's own acceptance test: valid states, valid motions, goal positions and headings reached.
bool checkPath(const og::SimpleSetup& ss, const og::PathGeometric& path)
{
    const ob::SpaceInformationPtr& si = ss.getSpaceInformation();
    for (std::size_t k = 0; k < path.getStateCount(); ++k)
        if (!si->isValid(path.getState(k)) ||
            (k > 0 && !si->checkMotion(path.getState(k - 1), path.getState(k))))
        {
            std::cerr << "dropin_example: the path is invalid at state " << k << "\n";
            return false;
        }
    const auto* last = path.getState(path.getStateCount() - 1)->as<ob::CompoundState>();
    const auto* goal = ss.getGoal()->as<ob::GoalState>()->getState()->as<ob::CompoundState>();
    for (std::size_t i = 0; i < kRobots; ++i)
    {
        const auto* r = last->as<ob::SE2StateSpace::StateType>(i);
        const auto* g = goal->as<ob::SE2StateSpace::StateType>(i);
        const double position = std::hypot(r->getX() - g->getX(), r->getY() - g->getY());
        const double heading = std::abs(std::remainder(r->getYaw() - g->getYaw(), 2.0 * M_PI));
        std::cout << "  robot " << i << ": goal position error " << position << " m, heading error "
                  << heading << " rad\n";
        if (position > 0.05 || heading > 0.1)
            return false;
    }
    return true;
}

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}
}  // namespace

int main(int argc, char** argv)
{
    double time = 10.0;
    unsigned int runs = 5;
    std::string log = "dropin_benchmark.log";
    for (int i = 1; i + 1 < argc; i += 2)
    {
        const std::string arg = argv[i];
        if (arg == "--time")
            time = std::atof(argv[i + 1]);
        else if (arg == "--runs")
            runs = static_cast<unsigned int>(std::atoi(argv[i + 1]));
        else if (arg == "--log")
            log = argv[i + 1];
        else
        {
            std::cerr << "usage: dropin_example [--time SECONDS] [--runs N] [--log FILE]\n";
            return 2;
        }
    }
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);

    // 1. One solve with default parameters.
    og::SimpleSetupPtr ss = makeSetup();
    ss->setPlanner(makeCdrRrt(ss->getSpaceInformation()));
    const ob::PlannerStatus status = ss->solve(time);
    if (status != ob::PlannerStatus::EXACT_SOLUTION)
    {
        std::cerr << "dropin_example: CDR-RRT found no exact solution in " << time << " s\n";
        return 1;
    }
    std::cout << "CDR-RRT solved the doorway in " << ss->getLastPlanComputationTime() << " s, "
              << ss->getSolutionPath().getStateCount() << " states\n";
    if (!checkPath(*ss, ss->getSolutionPath()))
    {
        std::cerr << "dropin_example: the solution fails the user's own checks\n";
        return 1;
    }
    std::cout << "the path passes the user's validity checker and reaches every goal heading\n";

    // 2. The same problem under OMPL's Benchmark, beside stock planners.
    if (runs == 0)
        return 0;
    og::SimpleSetupPtr bench = makeSetup();
    ompl::tools::Benchmark benchmark(*bench, "doorway_3_se2");
    benchmark.addPlanner(makeCdrRrt(bench->getSpaceInformation()));
    benchmark.addPlanner(std::make_shared<og::RRTConnect>(bench->getSpaceInformation()));
    benchmark.addPlanner(std::make_shared<og::PRM>(bench->getSpaceInformation()));
    ompl::tools::Benchmark::Request request(time, 4096.0, runs);
    request.displayProgress = false;
    benchmark.benchmark(request);
    benchmark.saveResultsToFile(log.c_str());
    std::cout << "Benchmark (" << runs << " runs, " << time << " s cap, log " << log << "):\n";
    for (const auto& planner : benchmark.getRecordedExperimentData().planners)
    {
        unsigned int solved = 0;
        std::vector<double> times;
        for (const auto& run : planner.runs)
        {
            const bool ok = run.at("solved BOOLEAN") == "1";
            solved += ok ? 1 : 0;
            times.push_back(ok ? std::atof(run.at("time REAL").c_str()) : time);  // failures at the cap
        }
        std::cout << "  " << planner.name << ": solved " << solved << "/" << planner.runs.size()
                  << ", median time " << median(times) << " s\n";
    }
    return 0;
}
