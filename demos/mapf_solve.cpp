// mapf_solve: solve one MAPF instance (MovingAI map + scenario, or a --graph file) with CBS or PBS,
// check the solution independently, and report (optionally as one JSON line).
#include <algorithm>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>

#include "ompl_cdr/mapf/CbsSolver.h"
#include "ompl_cdr/mapf/FallbackSolver.h"
#include "ompl_cdr/mapf/GraphFile.h"
#include "ompl_cdr/mapf/LacamSolver.h"
#include "ompl_cdr/mapf/MovingAiScenario.h"
#include "ompl_cdr/mapf/ParseError.h"
#include "ompl_cdr/mapf/PbsSolver.h"
#include "ompl_cdr/mapf/PrioritizedSolver.h"
#include "ompl_cdr/mapf/SolutionChecker.h"
#include "ompl_cdr/mapf/SolverChain.h"

namespace mapf = ompl_cdr::mapf;

namespace
{
const char* const kUsage = R"(usage: mapf_solve (--map M --scen S --agents K | --graph G) [options]

Solves a multi-agent path finding instance and checks the solution.
  --map FILE           MovingAI .map (4-connected grid, unit capacities)
  --scen FILE          MovingAI .scen; the first K entries become the agents
  --agents K           number of agents taken from the scenario
  --graph FILE         capacity graph file (format in docs/mapf.md)
  --solver cbs|pbs|pbs+cbs|pp|lacam|chain   default cbs; pbs+cbs runs CBS when PBS runs out of priority
                       orders; pp is prioritized planning with random restarts;
                       lacam is complete (LaCAM); chain runs pp (a quarter of the time), then PBS
                       (a third of the rest), then LaCAM (the rest) and says which one answered
  --objective soc|makespan   default soc (or the graph file's objective)
  --time T             time limit in seconds (default 60)
  --exempt             agents at their start (before moving) or at their goal (for good) use no capacity
  --seed N             seed of PBS's improvement phase and of LaCAM (default 0); CBS and plain PBS
                       use no randomness
  --improve-iterations N   PBS and LaCAM: after the solution, N iterations of large neighbourhood search that
                       re-plan 8 agents at a time and keep what does not worsen the objective
                       (default 0 = plain PBS); same seed, same result
  --improve-seconds S  wall-clock cap of that phase (default none; stopping on it is not reproducible)
  --neighborhood K     agents re-planned per improvement iteration (default 8)
  --restart-steps N    LaCAM: steps of its first attempt before a restart with the next seed and
                       twice the steps (default 20000, 0 = no restarts)
  --no-prioritize      CBS without conflict prioritisation
  --no-bypass          CBS without bypass
  --no-heuristic       CBS without the cardinal-conflict heuristic
  --no-target          CBS without target reasoning
  --prover-states N    joint-space budget of the infeasibility prover (default 20000, 0 = off)
  --paths              print each agent's path (vertex per time step)
  --json               print one JSON object as the last line
  --help               this text
Exit codes: 0 solved (and valid), 1 no solution / gave up / invalid, 2 bad input.
)";

struct BadInput
{
    std::string message;
};

std::string jsonString(const std::string& s)
{
    std::string out = "\"";
    for (char c : s)
    {
        if (c == '"' || c == '\\')
            out += '\\';
        if (static_cast<unsigned char>(c) < 0x20)
        {
            char buffer[8];
            std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
            out += buffer;
            continue;
        }
        out += c;
    }
    return out + "\"";
}

long parseInteger(const std::string& flag, const std::string& text, long minimum)
{
    std::size_t used = 0;
    long value = 0;
    try
    {
        value = std::stol(text, &used);
    }
    catch (const std::exception&)
    {
        used = 0;
    }
    if (used != text.size() || value < minimum)
        throw BadInput{flag + ": expected an integer >= " + std::to_string(minimum) + ", got '" + text + "'"};
    return value;
}

double parsePositive(const std::string& flag, const std::string& text)
{
    std::size_t used = 0;
    double value = 0.0;
    try
    {
        value = std::stod(text, &used);
    }
    catch (const std::exception&)
    {
        used = 0;
    }
    if (used != text.size() || !(value > 0.0))
        throw BadInput{flag + ": expected a positive number, got '" + text + "'"};
    return value;
}
}  // namespace

int main(int argc, char** argv)
{
    std::string mapPath, scenPath, graphPath, solverName = "cbs";
    std::optional<long> agents;
    std::optional<mapf::Objective> objective;
    double timeLimit = 60.0;
    bool json = false, printPaths = false, exempt = false;
    mapf::CbsOptions cbsOptions;
    mapf::PbsOptions pbsOptions;
    std::uint64_t restartSteps = mapf::LacamOptions{}.restartSteps;
    try
    {
        for (int i = 1; i < argc; ++i)
        {
            const std::string arg = argv[i];
            const auto value = [&]() -> std::string
            {
                if (i + 1 >= argc)
                    throw BadInput{arg + ": missing value"};
                return argv[++i];
            };
            if (arg == "--help" || arg == "-h")
            {
                std::cout << kUsage;
                return 0;
            }
            else if (arg == "--map")
                mapPath = value();
            else if (arg == "--scen")
                scenPath = value();
            else if (arg == "--agents")
                agents = parseInteger(arg, value(), 1);
            else if (arg == "--graph")
                graphPath = value();
            else if (arg == "--solver")
            {
                solverName = value();
                const std::string known[] = {"cbs", "pbs", "pbs+cbs", "pp", "lacam", "chain"};
                if (std::find(std::begin(known), std::end(known), solverName) == std::end(known))
                    throw BadInput{"--solver: expected cbs, pbs, pbs+cbs, pp, lacam or chain, got '" +
                                   solverName + "'"};
            }
            else if (arg == "--objective")
            {
                const std::string text = value();
                objective = mapf::parseObjective(text);
                if (!objective)
                    throw BadInput{"--objective: expected soc or makespan, got '" + text + "'"};
            }
            else if (arg == "--time")
                timeLimit = parsePositive(arg, value());
            else if (arg == "--seed")
                pbsOptions.seed = static_cast<std::uint64_t>(parseInteger(arg, value(), 0));
            else if (arg == "--improve-iterations")
                pbsOptions.improveIterations = static_cast<std::uint64_t>(parseInteger(arg, value(), 0));
            else if (arg == "--improve-seconds")
                pbsOptions.improveSeconds = parsePositive(arg, value());
            else if (arg == "--neighborhood")
                pbsOptions.neighborhoodSize = static_cast<std::size_t>(parseInteger(arg, value(), 2));
            else if (arg == "--restart-steps")
                restartSteps = static_cast<std::uint64_t>(parseInteger(arg, value(), 0));
            else if (arg == "--exempt")
                exempt = true;
            else if (arg == "--no-prioritize")
                cbsOptions.prioritizeConflicts = false;
            else if (arg == "--no-bypass")
                cbsOptions.bypass = false;
            else if (arg == "--no-heuristic")
                cbsOptions.heuristic = false;
            else if (arg == "--no-target")
                cbsOptions.targetReasoning = false;
            else if (arg == "--prover-states")
                cbsOptions.proverStates = pbsOptions.proverStates =
                    static_cast<std::size_t>(parseInteger(arg, value(), 0));
            else if (arg == "--paths")
                printPaths = true;
            else if (arg == "--json")
                json = true;
            else
                throw BadInput{"unknown argument '" + arg + "' (see --help)"};
        }
        const bool grid = !mapPath.empty() || !scenPath.empty() || agents;
        if (grid == !graphPath.empty())
            throw BadInput{"give either --map, --scen and --agents, or --graph"};
        if (grid && (mapPath.empty() || scenPath.empty() || !agents))
            throw BadInput{"--map, --scen and --agents go together"};
    }
    catch (const BadInput& e)
    {
        std::cerr << "mapf_solve: " << e.message << "\n";
        return 2;
    }

    mapf::Problem problem;
    try
    {
        if (!graphPath.empty())
            problem = mapf::GraphFile::read(graphPath);
        else
        {
            const mapf::GridMap map = mapf::GridMap::readMovingAi(mapPath);
            const mapf::MovingAiScenario scen = mapf::MovingAiScenario::read(scenPath);
            problem = scen.toProblem(map, map.toGraph(), static_cast<std::size_t>(*agents));
        }
    }
    catch (const mapf::ParseError& e)
    {
        std::cerr << "mapf_solve: " << e.what() << "\n";
        return 2;
    }
    if (objective)
        problem.objective = *objective;
    if (exempt)
        problem.exemptStartAndGoalOccupancy = true;

    mapf::LacamOptions lacamOptions;
    lacamOptions.seed = pbsOptions.seed;
    lacamOptions.improveIterations = pbsOptions.improveIterations;
    lacamOptions.neighborhoodSize = pbsOptions.neighborhoodSize;
    lacamOptions.restartSteps = restartSteps;
    std::unique_ptr<mapf::Solver> solver;
    if (solverName == "cbs")
        solver = std::make_unique<mapf::CbsSolver>(cbsOptions);
    else if (solverName == "pbs")
        solver = std::make_unique<mapf::PbsSolver>(pbsOptions);
    else if (solverName == "pp")
    {
        mapf::PrioritizedOptions pp;
        pp.seed = pbsOptions.seed;
        solver = std::make_unique<mapf::PrioritizedSolver>(pp);
    }
    else if (solverName == "lacam")
        solver = std::make_unique<mapf::LacamSolver>(lacamOptions);
    else if (solverName == "chain")
    {
        auto chain = std::make_unique<mapf::SolverChain>();
        mapf::StageLimits ppStage;
        ppStage.timeShare = 0.25;
        mapf::StageLimits pbsStage;
        pbsStage.timeShare = 1.0 / 3.0;
        mapf::PrioritizedOptions pp;
        pp.seed = pbsOptions.seed;
        chain->add(std::make_unique<mapf::PrioritizedSolver>(pp), ppStage)
            .add(std::make_unique<mapf::PbsSolver>(pbsOptions), pbsStage)
            .add(std::make_unique<mapf::LacamSolver>(lacamOptions));
        solver = std::move(chain);
    }
    else
        solver = std::make_unique<mapf::FallbackSolver>(std::make_unique<mapf::PbsSolver>(pbsOptions),
                                                        std::make_unique<mapf::CbsSolver>(cbsOptions));
    mapf::Limits limits;
    limits.timeSeconds = timeLimit;
    const std::clock_t cpuStart = std::clock();
    const mapf::Result result = solver->solve(problem, limits);
    const double cpuSeconds = static_cast<double>(std::clock() - cpuStart) / CLOCKS_PER_SEC;

    bool valid = false;
    std::string firstError;
    if (result.solved())
    {
        const mapf::CheckReport report = mapf::SolutionChecker::check(problem, result.paths);
        valid = report.valid && report.sumOfCosts == result.sumOfCosts && report.makespan == result.makespan;
        if (!report.errors.empty())
            firstError = report.errors.front();
        else if (!valid)
            firstError = "reported costs differ from the checker's";
    }

    const mapf::Graph& g = *problem.graph;
    std::cout << "solver " << solver->name() << ", objective " << mapf::toString(problem.objective) << ", "
              << problem.agents.size() << " agents, " << g.numVertices() << " vertices, " << g.numEdges()
              << " edges\n";
    std::cout << "status " << mapf::toString(result.status);
    if (result.reason != mapf::StopReason::None)
        std::cout << " (" << mapf::toString(result.reason) << ")";
    if (!result.message.empty())
        std::cout << ": " << result.message;
    std::cout << "\n";
    if (!result.solver.empty())
        std::cout << "answered by " << result.solver << "\n";
    if (result.solved())
        std::cout << "soc " << result.sumOfCosts << ", makespan " << result.makespan << ", lower bound "
                  << result.lowerBound << (result.optimal ? " (optimal)" : "") << ", checker "
                  << (valid ? "valid" : "INVALID: " + firstError) << "\n";
    std::cout << "runtime " << result.runtimeSeconds << " s (cpu " << cpuSeconds
              << " s), high-level expanded " << result.highLevelExpanded << ", low-level expanded "
              << result.lowLevelExpanded << "\n";
    if (printPaths && result.solved())
        for (std::size_t i = 0; i < result.paths.size(); ++i)
        {
            std::cout << "agent " << i << ":";
            for (mapf::VertexId v : result.paths[i].vertices)
                std::cout << " " << v;
            std::cout << "\n";
        }
    if (json)
    {
        std::ostringstream j;
        j << "{\"solver\":" << jsonString(solver->name())
          << ",\"objective\":" << jsonString(mapf::toString(problem.objective))
          << ",\"agents\":" << problem.agents.size() << ",\"vertices\":" << g.numVertices()
          << ",\"edges\":" << g.numEdges() << ",\"status\":" << jsonString(mapf::toString(result.status))
          << ",\"reason\":" << jsonString(mapf::toString(result.reason))
          << ",\"solved\":" << (result.solved() ? "true" : "false")
          << ",\"valid\":" << (valid ? "true" : "false")
          << ",\"optimal\":" << (result.optimal ? "true" : "false") << ",\"soc\":" << result.sumOfCosts
          << ",\"makespan\":" << result.makespan << ",\"lower_bound\":" << result.lowerBound
          << ",\"runtime_s\":" << result.runtimeSeconds << ",\"cpu_s\":" << cpuSeconds
          << ",\"high_level_expanded\":" << result.highLevelExpanded
          << ",\"high_level_generated\":" << result.highLevelGenerated
          << ",\"low_level_expanded\":" << result.lowLevelExpanded
          << ",\"low_level_calls\":" << result.lowLevelCalls << ",\"message\":" << jsonString(result.message)
          << ",\"answered_by\":" << jsonString(result.solver.empty() ? solver->name() : result.solver) << "}";
        std::cout << j.str() << std::endl;
    }
    return result.solved() && valid ? 0 : 1;
}
