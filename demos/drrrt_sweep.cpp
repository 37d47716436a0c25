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

#include "ompl_cdr/ProblemFactory.h"
#include "ompl_cdr/planners/DRRRT.h"

namespace
{
const char* kUsage =
    R"(Usage: drrrt_sweep --scenario FILE [--robots N] --config LABEL[:KEY=VALUE,...] [--config ...]
                   [--runs R] [--time SECONDS] [--seed K] [--out LOG] [--json]

Runs DR-RRT once per --config (its parameters set as given, the rest at their defaults) in one
ompl::tools::Benchmark on a one-robot scenario and writes an OMPL benchmark log (planner names are
"DR-RRT <LABEL>"; each run records "validated BOOLEAN" from the independent plan validator and
"makespan REAL"). Parameters: range, explore, region_factor, max_failures, failures_since_advance,
vertex_radius, intermediate_spacing, goal_bias.
  --scenario FILE  one-robot scenario YAML (or a family with --robots 1)
  --robots N       team size for a scenario family
  --config SPEC    e.g. paper:region_factor=2,failures_since_advance=0,explore=0.5 (repeatable)
  --runs R         runs per configuration (default 20)
  --time SECONDS   time limit per run (default 30)
  --seed K         random seed set once before the first run (default 1)
  --out LOG        benchmark log (default drrrt_sweep.log)
  --json           print a one-line JSON summary as the last line of stdout
Exit codes: 0 done, 1 no results, 2 bad input.
)";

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
        throw std::invalid_argument("--config '" + spec + "': empty label");
    if (colon == std::string::npos)
        return c;
    std::stringstream items(spec.substr(colon + 1));
    std::string item;
    while (std::getline(items, item, ','))
    {
        const auto eq = item.find('=');
        if (eq == std::string::npos || eq == 0 || eq + 1 == item.size())
            throw std::invalid_argument("--config '" + spec + "': '" + item + "' is not KEY=VALUE");
        c.params.emplace_back(item.substr(0, eq), item.substr(eq + 1));
    }
    return c;
}

/// \a text as a JSON string literal.
std::string quoted(const std::string& text)
{
    std::string q = "\"";
    for (char c : text)
    {
        if (c == '"' || c == '\\')
            q += '\\';
        if (static_cast<unsigned char>(c) >= 0x20)
            q += c;
    }
    return q + "\"";
}

long long parseInt(const std::string& option, const std::string& text, long long lo, long long hi)
{
    std::size_t used = 0;
    long long v = 0;
    try
    {
        v = std::stoll(text, &used);
    }
    catch (const std::exception&)
    {
        used = 0;
    }
    if (used != text.size() || v < lo || v > hi)
        throw std::invalid_argument(option + ": expected an integer in [" + std::to_string(lo) + ", " +
                                    std::to_string(hi) + "], got '" + text + "'");
    return v;
}

double parseDouble(const std::string& option, const std::string& text, double lo, double hi)
{
    std::size_t used = 0;
    double v = 0.0;
    try
    {
        v = std::stod(text, &used);
    }
    catch (const std::exception&)
    {
        used = 0;
    }
    if (used != text.size() || !(v >= lo && v <= hi))
        throw std::invalid_argument(option + ": expected a number in [" + std::to_string(lo) + ", " +
                                    std::to_string(hi) + "], got '" + text + "'");
    return v;
}
}  // namespace

int main(int argc, char** argv)
{
    using namespace ompl_cdr;
    std::string scenarioFile, out = "drrrt_sweep.log";
    std::optional<int> robots;
    std::vector<Config> configs;
    unsigned int runs = 20;
    double timeLimit = 30.0;
    long long seed = 1;
    bool json = false;
    try
    {
        for (int i = 1; i < argc; ++i)
        {
            const std::string arg = argv[i];
            auto value = [&]() -> std::string
            {
                if (i + 1 >= argc)
                    throw std::invalid_argument(arg + " needs a value");
                return argv[++i];
            };
            if (arg == "--help" || arg == "-h")
            {
                std::cout << kUsage;
                return 0;
            }
            else if (arg == "--scenario")
                scenarioFile = value();
            else if (arg == "--robots")
                robots = static_cast<int>(parseInt(arg, value(), 1, 1));
            else if (arg == "--config")
                configs.push_back(parseConfig(value()));
            else if (arg == "--runs")
                runs = static_cast<unsigned int>(parseInt(arg, value(), 1, 100000));
            else if (arg == "--time")
                timeLimit = parseDouble(arg, value(), 1e-3, 1e6);
            else if (arg == "--seed")
                seed = parseInt(arg, value(), 1, 4294967295LL);
            else if (arg == "--out")
                out = value();
            else if (arg == "--json")
                json = true;
            else
                throw std::invalid_argument("unknown argument '" + arg + "'");
        }
        if (scenarioFile.empty())
            throw std::invalid_argument("--scenario is required");
        if (configs.empty())
            throw std::invalid_argument("at least one --config is required");
    }
    catch (const std::invalid_argument& e)
    {
        std::cerr << "drrrt_sweep: " << e.what() << "\n" << kUsage;
        return 2;
    }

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
    catch (const ScenarioError& e)
    {
        std::cerr << "drrrt_sweep: " << e.what() << "\n";
        return 2;
    }
    catch (const std::invalid_argument& e)
    {
        std::cerr << "drrrt_sweep: " << scenarioFile << ": " << e.what() << "\n";
        return 2;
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
        std::cout << "{\"scenario\":" << quoted(scenario.name) << ",\"log\":" << quoted(out)
                  << ",\"runs\":" << runs << ",\"time_limit_s\":" << timeLimit << ",\"seed\":" << seed
                  << ",\"configs\":" << configs.size() << "}" << std::endl;
    }
    return 0;
}
