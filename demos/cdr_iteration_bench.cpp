// Cost of one CDR-RRT iteration as the team grows, and (with --time) full solves with validation.
//
//   cdr_iteration_bench --scenario scenarios/track.yaml --robots 10,50,100 --iterations 2000 --seed 1 --json
//
// For each team size: builds the problem, runs CDR-RRT for --iterations iterations (or until solved) and
// reports wall time per iteration with and without the MAPF calls, the tree size and the nearest-neighbour
// share. With --time T it instead solves with a T-second limit and validates the plan.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <ompl/base/PlannerData.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "ompl_cdr/ProblemFactory.h"
#include "ompl_cdr/Scenario.h"
#include "ompl_cdr/planners/CDRRRT.h"

namespace
{
void usage()
{
    std::cout
        << "usage: cdr_iteration_bench --scenario FILE [--robots N[,N...]] [--iterations K] [--time T]\n"
           "                           [--seed S] [--param name=value]... [--json] [--verbose]\n"
           "Per-iteration cost of CDR-RRT (fixed iteration count), or with --time a timed solve that is\n"
           "validated. --json prints one JSON object as the last line.\n"
           "Exit codes: 0 ok, 1 a solve failed or was invalid, 2 bad input.\n";
}

std::vector<int> parseList(const std::string& text)
{
    std::vector<int> out;
    std::stringstream ss(text);
    std::string item;
    while (std::getline(ss, item, ','))
        out.push_back(std::stoi(item));
    return out;
}
}  // namespace

int main(int argc, char** argv)
{
    std::string scenarioPath;
    std::vector<int> teams;
    long iterations = 2000;
    double timeLimit = 0.0;
    unsigned long seed = 1;
    bool json = false;
    bool verbose = false;
    std::vector<std::pair<std::string, std::string>> params;
    try
    {
        for (int i = 1; i < argc; ++i)
        {
            const std::string a = argv[i];
            auto next = [&]() -> std::string
            {
                if (i + 1 >= argc)
                    throw std::invalid_argument(a + " needs a value");
                return argv[++i];
            };
            if (a == "--help" || a == "-h")
            {
                usage();
                return 0;
            }
            else if (a == "--scenario")
                scenarioPath = next();
            else if (a == "--robots")
                teams = parseList(next());
            else if (a == "--iterations")
                iterations = std::stol(next());
            else if (a == "--time")
                timeLimit = std::stod(next());
            else if (a == "--seed")
                seed = std::stoul(next());
            else if (a == "--json")
                json = true;
            else if (a == "--verbose")
                verbose = true;
            else if (a == "--param")
            {
                const std::string kv = next();
                const auto eq = kv.find('=');
                if (eq == std::string::npos)
                    throw std::invalid_argument("--param needs name=value");
                params.emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
            }
            else
                throw std::invalid_argument("unknown argument " + a);
        }
        if (scenarioPath.empty())
            throw std::invalid_argument("--scenario is required");
    }
    catch (const std::exception& e)
    {
        std::cerr << "cdr_iteration_bench: " << e.what() << "\n";
        usage();
        return 2;
    }
    ompl::msg::setLogLevel(verbose ? ompl::msg::LOG_DEBUG : ompl::msg::LOG_WARN);
    if (teams.empty())
        teams.push_back(-1);
    ompl::RNG::setSeed(seed);  // before anything draws a random number

    std::ostringstream out;
    out << "{\"scenario\":\"" << scenarioPath << "\",\"seed\":" << seed << ",\"runs\":[";
    bool allOk = true;
    for (std::size_t t = 0; t < teams.size(); ++t)
    {
        ompl_cdr::MultiRobotProblemPtr problem;
        try
        {
            problem = ompl_cdr::ProblemFactory::fromFile(
                scenarioPath, teams[t] > 0 ? std::optional<int>(teams[t]) : std::nullopt);
        }
        catch (const std::exception& e)
        {
            std::cerr << "cdr_iteration_bench: " << e.what() << "\n";
            return 2;
        }
        auto setupStart = std::chrono::steady_clock::now();
        auto planner = ompl_cdr::CDRRRT::forProblem(*problem);
        for (const auto& [name, value] : params)
            if (!planner->params().setParam(name, value))
            {
                std::cerr << "cdr_iteration_bench: bad --param " << name << "=" << value << "\n";
                return 2;
            }
        auto& ss = *problem->setup();
        ss.setPlanner(planner);
        ss.setup();
        const double setupSeconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - setupStart).count();

        const auto start = std::chrono::steady_clock::now();
        ompl::base::PlannerStatus status;
        if (timeLimit > 0.0)
            status = problem->solve(timeLimit);
        else
        {
            const ompl::base::PlannerTerminationCondition ptc(
                [&] { return planner->iterations() >= static_cast<std::uint64_t>(iterations); });
            status = planner->solve(ptc);
        }
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const bool solved = status == ompl::base::PlannerStatus::EXACT_SOLUTION;
        bool valid = false;
        double makespan = 0.0;
        std::string violation;
        if (solved)
        {
            const auto plan = problem->makePlan(
                *ss.getProblemDefinition()->getSolutionPath()->as<ompl::geometric::PathGeometric>());
            makespan = plan.makespan;
            const auto v = problem->validator().firstViolation(plan);
            valid = !v;
            if (v)
                violation = v->describe();
        }
        if (timeLimit > 0.0 && !(solved && valid))
            allOk = false;
        if (solved && !valid)
            allOk = false;
        ompl::base::PlannerData data(problem->spaceInformation());
        planner->getPlannerData(data);
        const double its = static_cast<double>(planner->iterations());
        const double perIt = its > 0 ? (seconds - planner->mapfSeconds()) / its : 0.0;
        std::printf(
            "robots %3u: %s%s in %.3f s, %.0f iterations, %.1f us/iteration (without MAPF), tree %u, "
            "MAPF %lu calls %.3f s, edges traversed %lu, failed %lu, backtracks %lu, makespan %.2f%s%s\n",
            problem->robotCount(), solved ? "solved" : "not solved",
            solved ? (valid ? " (valid)" : " (INVALID)") : "", seconds, its, perIt * 1e6, data.numVertices(),
            static_cast<unsigned long>(planner->mapfCalls()), planner->mapfSeconds(),
            static_cast<unsigned long>(planner->edgesTraversed()),
            static_cast<unsigned long>(planner->failedEdges()),
            static_cast<unsigned long>(planner->backtracks()), makespan, violation.empty() ? "" : ": ",
            violation.c_str());
        std::fflush(stdout);
        out << (t ? "," : "") << "{\"robots\":" << problem->robotCount()
            << ",\"solved\":" << (solved ? "true" : "false") << ",\"valid\":" << (valid ? "true" : "false")
            << ",\"seconds\":" << seconds << ",\"setup_seconds\":" << setupSeconds
            << ",\"iterations\":" << its << ",\"us_per_iteration\":" << perIt * 1e6
            << ",\"tree\":" << data.numVertices() << ",\"mapf_calls\":" << planner->mapfCalls()
            << ",\"mapf_seconds\":" << planner->mapfSeconds()
            << ",\"edges_traversed\":" << planner->edgesTraversed()
            << ",\"failed_edges\":" << planner->failedEdges() << ",\"backtracks\":" << planner->backtracks()
            << ",\"makespan\":" << makespan << "}";
    }
    out << "]}";
    if (json)
        std::cout << out.str() << std::endl;
    return allOk ? 0 : 1;
}
