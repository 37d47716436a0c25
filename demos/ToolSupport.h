// Pieces the planning executables share: planner names and the bad-input report for problem building.
#pragma once

#include <chrono>
#include <ctime>
#include <functional>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <ompl/base/Planner.h>

#include "ompl_cdr/CommandLine.h"
#include "ompl_cdr/MapImport.h"
#include "ompl_cdr/Plan.h"
#include "ompl_cdr/PlannerFactory.h"
#include "ompl_cdr/ProblemFactory.h"
#include "ompl_cdr/Scenario.h"
#include "ompl_cdr/ScenarioLimits.h"
#include "ompl_cdr/ScenarioLoader.h"
#include "ompl_cdr/skeleton/Termination.h"

namespace ompl_cdr::tools
{
/// \brief The registered planner names, comma separated (for --help and error messages).
inline std::string plannerList()
{
    std::string list;
    for (const auto& n : PlannerFactory::instance().names())
        list += (list.empty() ? "" : ", ") + n;
    return list;
}

/// \brief Where the tools' problem comes from: --scenario FILE [--robots N], or an imported map
/// --map FILE [--scen FILE --agents K] [--radius R] [--cell C] [--speed V] (docs/scenarios.md, "Maps").
inline void addScenarioOptions(CommandLine& cli)
{
    cli.addOption("scenario", "FILE", "scenario YAML file (or give --map)");
    cli.addOption("robots", "N", "team size for a scenario family or a scenario with a scen: section");
    cli.addOption("map", "FILE", "instead of --scenario: a MovingAI .map or a ROS map.yaml (PGM/PNG image)");
    cli.addOption("scen", "FILE", "with --map: robots from a MovingAI .scen file (needs --agents)");
    cli.addOption("agents", "K", "with --scen: use its first K agents");
    cli.addOption("radius", "METRES", "with --scen: disc radius of the robots", "0.3");
    cli.addOption("speed", "M/S", "with --scen: the robots' top speed", "1");
    cli.addOption("cell", "METRES", "with a MovingAI --map: cell size", "1");
}

/// \brief Checks the options of addScenarioOptions() for conflicts (throws UsageError).
inline void checkScenarioOptions(const CommandLine& cli)
{
    if (cli.given("scenario") == cli.given("map"))
        throw UsageError("give exactly one of --scenario FILE or --map FILE");
    if (cli.given("map") && cli.given("robots"))
        throw UsageError("option --robots: with --map the team is --scen FILE --agents K");
    for (const char* option : {"scen", "radius", "speed", "cell"})
        if (cli.given(option) && !cli.given("map"))
            throw UsageError(std::string("option --") + option + ": only with --map");
    for (const char* option : {"agents", "radius", "speed"})
        if (cli.given(option) && !cli.given("scen"))
            throw UsageError(std::string("option --") + option + ": only with --scen");
    if (cli.given("scen") && !cli.given("agents"))
        throw UsageError("option --scen: give the number of agents with --agents K");
    if (cli.given("agents"))
        cli.getInt("agents", 1, 1000000);
    cli.getDouble("radius", 1e-6, 1e6);
    cli.getDouble("speed", 1e-9, 1e9);
    cli.getDouble("cell", 1e-6, 1e6);
}

/// \brief The file the problem comes from (--scenario or --map), for messages and logs.
inline std::string scenarioSource(const CommandLine& cli)
{
    return cli.given("map") ? cli.get("map") : cli.get("scenario");
}

/// \brief Loads the scenario of addScenarioOptions() (ScenarioError on bad input). Without \a allowNoRobots a
/// map without --scen is refused, since there is nothing to plan.
inline Scenario loadScenario(const CommandLine& cli, bool allowNoRobots = false)
{
    if (!cli.given("map"))
    {
        std::optional<int> robots;
        if (cli.given("robots"))
            robots = static_cast<int>(cli.getInt("robots", 1, 100000));
        return ompl_cdr::loadScenario(cli.get("scenario"), robots);
    }
    MapImportOptions map;
    map.file = cli.get("map");
    if (resolvedMapFormat(map) == MapFormat::Ros && cli.given("cell"))
        throw ScenarioError(map.file +
                            ": --cell applies to MovingAI maps only (a ROS map has its resolution)");
    map.cellSize = cli.getDouble("cell", 1e-6, 1e6);
    std::optional<ScenAgentsOptions> agents;
    if (cli.given("scen"))
    {
        agents.emplace();
        agents->file = cli.get("scen");
        agents->agents = static_cast<std::size_t>(cli.getInt("agents", 1, 1000000));
        agents->geometry.radius = cli.getDouble("radius", 1e-6, 1e6);
        agents->maxSpeed = cli.getDouble("speed", 1e-9, 1e9);
    }
    else if (!allowNoRobots)
        throw ScenarioError(map.file +
                            ": no robots: give --scen FILE --agents K, or write a scenario YAML with a map: "
                            "section and robots");
    Scenario scenario = importMapScenario(map, agents);
    if (const std::string problem = scenarioLimitProblem(scenario); !problem.empty())
        throw ScenarioError(map.file + ": " + problem + " (docs/scenarios.md, Limits)");
    return scenario;
}

/// \brief The scenario of the tool options for an existing \a plan: a family file given without --robots
/// takes its team size from the plan.
inline Scenario loadScenarioForPlan(const CommandLine& cli, const Plan& plan)
{
    Scenario scenario = loadScenario(cli);
    if (!cli.given("robots") && !cli.given("map") && scenario.robots.size() != plan.robots.size() &&
        !scenario.family.empty())
        scenario = ompl_cdr::loadScenario(cli.get("scenario"), static_cast<int>(plan.robots.size()));
    return scenario;
}

/// \brief The problem options the planning tools share: --resolution, --range, --angular-speed.
inline void addProblemOptions(CommandLine& cli)
{
    cli.addOption("resolution", "METRES", "motion-checking resolution per robot", "0.05");
    cli.addOption("range", "R", "RRT-family extension range in the composite metric (<= 0: OMPL default)",
                  "4");
    cli.addOption("angular-speed", "RAD/S", "turn rate for robots whose rotation matters", "1");
}

/// \brief Seconds since \a start.
inline double secondsSince(std::chrono::steady_clock::time_point start)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// \brief True once \a seconds have passed since \a start: the tools' time limit for the stages before
/// planning (the skeleton), so that a tool returns within --time + 1 s whatever the input.
///
/// The validator asks ~1e6 times on a plan of 100 robots. Linux's coarse monotonic clock costs a few ns a
/// read where steady_clock (CLOCK_MONOTONIC, the same clock read exactly) costs ~60 ns on a kvm-clock
/// machine; it lags by at most its tick (a few ms), by which the stop may come late.
inline std::function<bool()> deadline(std::chrono::steady_clock::time_point start, double seconds)
{
#if defined(__linux__) && defined(CLOCK_MONOTONIC_COARSE)
    const auto end = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                 std::chrono::duration<double>(seconds));
    const long long endNs =
        std::chrono::duration_cast<std::chrono::nanoseconds>(end.time_since_epoch()).count();
    return [endNs]
    {
        timespec now{};
        clock_gettime(CLOCK_MONOTONIC_COARSE, &now);
        return static_cast<long long>(now.tv_sec) * 1'000'000'000LL + now.tv_nsec > endNs;
    };
#else
    return [start, seconds] { return secondsSince(start) > seconds; };
#endif
}

/// \brief Reads the options of addProblemOptions() (throws UsageError on bad values).
inline ProblemOptions readProblemOptions(const CommandLine& cli)
{
    ProblemOptions options;
    options.resolution = cli.getDouble("resolution", 1e-4, 10.0);
    options.range = cli.getDouble("range", -1.0, 1e6);
    options.angularSpeed = cli.getDouble("angular-speed", 1e-6, 1e6);
    return options;
}

/// \brief Sets planner parameters from "name=value,name=value" (the --param option) on every planner of
/// \a planners that declares the name. A name no planner declares, or a value one rejects, throws
/// std::invalid_argument naming it (and the declared names).
inline void applyPlannerParams(const std::vector<ompl::base::PlannerPtr>& planners, const std::string& spec)
{
    std::stringstream items(spec);
    std::string item;
    while (std::getline(items, item, ','))
    {
        if (item.empty())
            continue;
        const auto eq = item.find('=');
        if (eq == std::string::npos || eq == 0)
            throw std::invalid_argument("option --param: '" + item + "' is not name=value");
        const std::string name = item.substr(0, eq), value = item.substr(eq + 1);
        bool declared = false;
        std::string known;
        for (const auto& planner : planners)
        {
            if (!planner->params().hasParam(name))
            {
                std::vector<std::string> names;
                planner->params().getParamNames(names);
                known += (known.empty() ? "" : "; ") + planner->getName() + ":";
                for (const auto& n : names)
                    known += " " + n;
                continue;
            }
            declared = true;
            std::string why;
            try
            {
                if (!planner->params().setParam(name, value))
                    why = "not a value of its type";
            }
            catch (const std::exception& e)  // a setter's ompl::Exception
            {
                why = e.what();
            }
            if (!why.empty())
                throw std::invalid_argument("option --param: planner " + planner->getName() + " rejects " +
                                            name + " = '" + value + "': " + why);
        }
        if (!declared)
            throw std::invalid_argument("option --param: no planner has a parameter '" + name + "' (" +
                                        known + ")");
    }
}

/// \brief Call inside a catch block around problem building: prints what was wrong with the input (the
/// loader's ScenarioError already names file, key and line) and returns exit code 2.
inline int reportBadProblem(const std::string& program, const std::string& scenarioFile)
{
    try
    {
        throw;
    }
    catch (const ScenarioError& e)
    {
        std::cerr << program << ": " << e.what() << "\n";
    }
    catch (const std::invalid_argument& e)
    {
        std::cerr << program << ": " << scenarioFile << ": " << e.what() << "\n";
    }
    catch (const std::exception& e)  // e.g. a robot model the problem cannot be built for
    {
        std::cerr << program << ": " << scenarioFile << ": cannot build the problem: " << e.what() << "\n";
    }
    return 2;
}
}  // namespace ompl_cdr::tools
