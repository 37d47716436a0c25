// drrrt_sweep: DR-RRT under several parameter settings in one ompl::tools::Benchmark run (the tuning
// behind docs/results.md, section DR-RRT). Argument parsing and printing only; the planner is
// ompl_cdr::DRRRT.
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "ToolSupport.h"
#include "ompl_cdr/CommandLine.h"
#include "ompl_cdr/JsonObject.h"
#include "ompl_cdr/ProblemFactory.h"
#include "ompl_cdr/planners/DRRRT.h"

namespace
{
struct Config
{
    std::string label;
    std::vector<std::pair<std::string, std::string>> params;
};

Config parseConfig(const std::string& spec)
{
    Config c;
    const auto colon = spec.find(':');
    c.label = spec.substr(0, colon);
    if (c.label.empty())
        throw ompl_cdr::UsageError("option --config '" + spec + "': empty label");
    if (colon == std::string::npos)
        return c;
    std::stringstream items(spec.substr(colon + 1));
    std::string item;
    while (std::getline(items, item, ','))
    {
        const auto eq = item.find('=');
        if (eq == std::string::npos || eq == 0 || eq + 1 == item.size())
            throw ompl_cdr::UsageError("option --config '" + spec + "': '" + item + "' is not KEY=VALUE");
        c.params.emplace_back(item.substr(0, eq), item.substr(eq + 1));
    }
    return c;
}
}  // namespace

int main(int argc, char** argv)
{
    using namespace ompl_cdr;
    CommandLine cli(
        "drrrt_sweep",
        "Runs DR-RRT once per --config (its parameters set as given, the rest at their defaults) in one "
        "ompl::tools::Benchmark on a one-robot scenario and writes an OMPL benchmark log (planner names are "
        "\"DR-RRT <LABEL>\"; each run records \"validated BOOLEAN\" from the independent plan validator and "
        "\"makespan REAL\"). Parameters: range, explore, region_factor, max_failures, "
        "failures_since_advance, vertex_radius, intermediate_spacing, goal_bias.\n"
        "Exit code: 0 done, 1 cannot write the log, 2 bad input.");
    cli.addOption("scenario", "FILE", "one-robot scenario YAML (or a family with --robots 1)", std::nullopt,
                  true);
    cli.addOption("robots", "N", "team size for a scenario family (must be 1)");
    cli.addRepeatable("config", "LABEL[:KEY=VALUE,...]",
                      "e.g. paper:region_factor=2,failures_since_advance=0,explore=0.5", true);
    cli.addOption("runs", "R", "runs per configuration", "20");
    cli.addOption("time", "SECONDS", "time limit per run", "30");
    cli.addOption("seed", "K", "random seed set once before the first run", "1");
    cli.addOption("out", "LOG", "benchmark log", "drrrt_sweep.log");
    cli.addFlag("json", "print one JSON object as the last line of stdout");
    std::optional<int> robots;
    std::vector<Config> configs;
    unsigned int runs = 0;
    double timeLimit = 0.0;
    long long seed = 1;
    const auto readOptions = [&]
    {
        if (cli.given("robots"))
            robots = static_cast<int>(cli.getInt("robots", 1, 1));
        for (const std::string& spec : cli.getAll("config"))
            configs.push_back(parseConfig(spec));
        runs = static_cast<unsigned int>(cli.getInt("runs", 1, 100000));
        timeLimit = cli.getDouble("time", 1e-3, 1e6);
        seed = cli.getInt("seed", 1, 4294967295LL);
    };
    if (const auto exitCode = cli.parseOrExit(argc, argv, readOptions))
        return *exitCode;
    const std::string scenarioFile = cli.get("scenario"), out = cli.get("out");
    const bool json = cli.flag("json");

    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed));
    MultiRobotProblemPtr problem;
    std::vector<ompl::base::PlannerPtr> planners;
    try
    {
        problem = ProblemFactory::fromFile(scenarioFile, robots);
        for (const Config& c : configs)
        {
            ompl::base::PlannerPtr planner = DRRRT::forProblem(*problem);
            planner->setName("DR-RRT " + c.label);
            for (const auto& [key, v] : c.params)
                if (!planner->params().hasParam(key) || !planner->params().setParam(key, v))
                    throw std::invalid_argument("--config " + c.label + ": cannot set parameter '" + key +
                                                "' to '" + v + "'");
            planners.push_back(planner);
        }
    }
    catch (const std::exception&)
    {
        return tools::reportBadProblem("drrrt_sweep", scenarioFile);
    }

    const Scenario& scenario = problem->scenario();
    ompl::tools::Benchmark benchmark(*problem->setup(), scenario.name + "_drrrt_sweep");
    benchmark.addExperimentParameter("scenario", "TEXT", scenario.name);
    benchmark.addExperimentParameter("robots", "INTEGER", "1");
    for (const auto& p : planners)
        benchmark.addPlanner(p);
    std::map<std::string, unsigned int> validated;
    benchmark.setPostRunEvent(
        [&](const ompl::base::PlannerPtr& planner, ompl::tools::Benchmark::RunProperties& run)
        {
            bool valid = false;
            const auto& pdef = planner->getProblemDefinition();
            if (pdef->hasExactSolution())
            {
                const auto* path = pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
                const Plan plan = problem->makePlan(*path);
                std::ostringstream span;
                span.precision(17);
                span << plan.makespan;
                run["makespan REAL"] = span.str();
                valid = problem->validator().isValid(plan);
            }
            validated[planner->getName()] += valid ? 1 : 0;
            run["validated BOOLEAN"] = valid ? "1" : "0";
        });
    benchmark.benchmark(ompl::tools::Benchmark::Request(timeLimit, 4096.0, runs, 0.05, !json, false, false));
    if (!benchmark.saveResultsToFile(out.c_str()))
    {
        std::cerr << "drrrt_sweep: cannot write " << out << "\n";
        return 1;
    }
    std::cout << "wrote " << out << "\n";
    for (const auto& p : planners)
        std::cout << "  " << p->getName() << ": " << validated[p->getName()] << "/" << runs << " validated\n";
    if (json)
    {
        JsonObject summary;
        summary.add("scenario", scenario.name).add("log", out).add("runs", runs);
        summary.add("time_limit_s", timeLimit).add("seed", seed).add("configs", configs.size());
        std::cout << summary.str() << std::endl;
    }
    return 0;
}
