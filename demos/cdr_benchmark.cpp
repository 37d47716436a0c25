// cdr_benchmark: ompl::tools::Benchmark over planners on one scenario; each run's solution is timed and
// checked by the independent validator (columns `makespan REAL` and `validated BOOLEAN`). The log loads with
// ompl_benchmark_statistics.

#include <ompl/config.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <algorithm>
#include <cctype>
#include <chrono>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include "PathSimplify.h"
#include "ProgressLine.h"
#include "StoppablePlanner.h"
#include "ToolSupport.h"
#include "ompl_cdr/CommandLine.h"
#include "ompl_cdr/JsonObject.h"
#include "ompl_cdr/LowerBound.h"
#include "ompl_cdr/PlanShortener.h"
#include "ompl_cdr/PlanValidator.h"
#include "ompl_cdr/PlannerFactory.h"
#include "ompl_cdr/ProblemFactory.h"
#include "ompl_cdr/Retimer.h"
#include "ompl_cdr/ScenarioLoader.h"
#include "ompl_cdr/planners/CDRRRT.h"

using namespace ompl_cdr;
namespace ot = ompl::tools;

namespace
{
/// Seconds the validator may take per run before the plan counts as not validated.
constexpr double kValidationSeconds = 3.0;
/// Seconds past a run's time limit until which Benchmark's own path checks may run.
constexpr double kOmplChecksSeconds = 0.3;
/// Seconds Benchmark's setup report may spend checking motions.
constexpr double kSetupChecksSeconds = 0.1;

/// --simplify: the solution of \a ss simplified within \a stop (tools::simplifyWithin, \a secondsLeft until
/// it), and the columns Benchmark writes for its own simplification. Benchmark's (Request::simplify) has no
/// time limit, and its collapseCloseVertices is cubic in the path's states and never asks a condition:
/// CDR-RRT's 653-state path of maze_cross_3d N = 6 took 14.5 s after a --time 3 run.
void simplifyRun(ompl::geometric::SimpleSetup& ss, const ompl::base::PlannerTerminationCondition& stop,
                 const std::function<double()>& secondsLeft, ot::Benchmark::RunProperties& run)
{
    const auto begin = std::chrono::steady_clock::now();
    tools::simplifyWithin(ss, stop, secondsLeft, tools::kFullSimplifyStates);
    run["simplification time REAL"] = JsonObject::number(tools::secondsSince(begin));
    const auto& path = ss.getSolutionPath();
    run["simplified solution length REAL"] = JsonObject::number(path.length());
    run["simplified solution smoothness REAL"] = JsonObject::number(path.smoothness());
    run["simplified solution clearance REAL"] = JsonObject::number(path.clearance());
    run["simplified solution segments INTEGER"] = std::to_string(path.getStateCount() - 1);
    run["simplified correct solution BOOLEAN"] = path.check() ? "1" : "0";
    // As Benchmark: again at 4x the checking resolution.
    const auto& space = ss.getStateSpace();
    const unsigned int factor = space->getValidSegmentCountFactor();
    space->setValidSegmentCountFactor(4 * factor);
    run["simplified correct solution strict BOOLEAN"] = path.check() ? "1" : "0";
    space->setValidSegmentCountFactor(factor);
}

/// Debian's ompl/config.h leaves OMPL_VERSION empty; the numeric macros are right.
std::string omplVersion()
{
    return std::to_string(OMPL_MAJOR_VERSION) + "." + std::to_string(OMPL_MINOR_VERSION) + "." +
           std::to_string(OMPL_PATCH_VERSION);
}
}  // namespace

int main(int argc, char** argv)
{
    CommandLine cli(
        "cdr_benchmark",
        "Runs ompl::tools::Benchmark for several planners on one scenario and writes an OMPL benchmark "
        "log (load it with ompl_benchmark_statistics LOG -d DB). Each run also records the plan's "
        "makespan and whether the independent validator accepts it.\n"
        "Exit code: 0 done, 2 bad input.");
    tools::addScenarioOptions(cli);
    cli.addOption("planners", "A,B,...", "planners (known: " + tools::plannerList() + ")",
                  "RRT,RRTConnect,PRM");
    cli.addOption("runs", "R", "runs per planner", "10");
    cli.addOption("time", "SECONDS", "time limit per run", "60");
    cli.addOption(
        "setup-time", "SECONDS",
        "time limit of building the planners before the runs (the workspace skeleton, shared by all "
        "runs; default: the --time)");
    cli.addOption("memory", "MB", "memory limit per run", "4096");
    cli.addOption("out", "LOG", "benchmark log file (default: <scenario>_<N>robots.log)");
    cli.addOption("seed", "K", "random seed set once before the first run", "1");
    tools::addProblemOptions(cli);
    cli.addOption("name", "TEXT", "experiment name, spaces become _ (default: <scenario>_<N>robots)");
    cli.addOption("param", "NAME=VALUE,...",
                  "planner parameters, set on every listed planner that declares them (e.g. mapf=PBS)");
    cli.addOption("stop-after", "K",
                  "stop a planner after K failed runs in a row (unsolved or invalid): its remaining runs are "
                  "recorded unsolved at the time cap without running (column cell_stopped); 0: never",
                  "0");
    cli.addFlag(
        "simplify",
        "simplify each solution (OMPL's PathSimplifier) within the run's --time + 0.3 s, into Benchmark's "
        "simplified-solution columns (makespan is then the simplified one's)");
    cli.addFlag("retime",
                "retime every solution along its temporal plan graph (column retime_time; makespan and soc "
                "are then the retimed plan's, lockstep_makespan the path's)");
    cli.addFlag("json", "print a one-line JSON summary as the last line of stdout");
    cli.addFlag("verbose", "show OMPL's informational messages");

    ProblemOptions options;
    std::vector<std::string> planners;
    unsigned int runs = 0, stopAfter = 0;
    double timeLimit = 0.0, setupLimit = 0.0, memory = 0.0;
    long long seed = 1;
    const auto readOptions = [&]
    {
        tools::checkScenarioOptions(cli);
        planners = cli.getList("planners");
        for (const auto& p : planners)
            if (!PlannerFactory::instance().has(p))
                throw UsageError("option --planners: unknown planner '" + p +
                                 "' (known: " + tools::plannerList() + ")");
        runs = static_cast<unsigned int>(cli.getInt("runs", 1, 1000000));
        stopAfter = static_cast<unsigned int>(cli.getInt("stop-after", 0, 1000000));
        timeLimit = cli.getDouble("time", 1e-3, 1e7);
        memory = cli.getDouble("memory", 1.0, 1e7);
        seed = cli.getInt("seed", 1, 4294967295LL);
        options = tools::readProblemOptions(cli);
        // Building the planners (the skeleton) gets one run's time limit unless given its own.
        setupLimit = cli.has("setup-time") ? cli.getDouble("setup-time", 1e-3, 1e7) : timeLimit;
        options.stopPreparation = tools::deadline(std::chrono::steady_clock::now(), setupLimit);
    };
    if (const auto exitCode = cli.parseOrExit(argc, argv, readOptions))
        return *exitCode;
    ompl::msg::setLogLevel(cli.flag("verbose") ? ompl::msg::LOG_INFO : ompl::msg::LOG_WARN);
    ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed));

    const std::string scenarioFile = tools::scenarioSource(cli);
    MultiRobotProblemPtr problem;
    try
    {
        problem = ProblemFactory::create(tools::loadScenario(cli), options);
    }
    catch (const std::exception&)
    {
        return tools::reportBadProblem("cdr_benchmark", scenarioFile);
    }
    const Scenario& scenario = problem->scenario();
    const unsigned int n = problem->robotCount();
    // ompl_benchmark_statistics keeps only the last word of the experiment name: no spaces.
    std::string name = cli.has("name") ? cli.get("name") : scenario.name + "_" + std::to_string(n) + "robots";
    std::replace_if(
        name.begin(), name.end(), [](unsigned char c) { return std::isspace(c) != 0; }, '_');
    const std::string logFile =
        cli.has("out") ? cli.get("out") : scenario.name + "_" + std::to_string(n) + "robots.log";

    ot::Benchmark benchmark(*problem->setup(), name);
    benchmark.addExperimentParameter("scenario", "TEXT", scenario.name);
    benchmark.addExperimentParameter("scenario_file", "TEXT", scenarioFile);
    benchmark.addExperimentParameter("robots", "INTEGER", std::to_string(n));
    if (cli.given("scen"))
        benchmark.addExperimentParameter("scen", "TEXT", cli.get("scen"));
    benchmark.addExperimentParameter("resolution", "REAL", JsonObject::number(options.resolution));
    benchmark.addExperimentParameter("range", "REAL", JsonObject::number(options.range));
    std::vector<ompl::base::PlannerPtr> made;
    try
    {
        for (const auto& p : planners)
            made.push_back(PlannerFactory::instance().create(p, *problem));
    }
    catch (const skeleton::SkeletonTerminated& e)
    {
        std::cerr << "cdr_benchmark: " << e.what() << " (within " << setupLimit
                  << " s; give building the planners more with --setup-time)\n";
        return 1;
    }
    catch (const std::exception&)
    {
        return tools::reportBadProblem("cdr_benchmark", scenarioFile);
    }
    if (cli.has("param"))
    {
        try
        {
            tools::applyPlannerParams(made, cli.get("param"));
        }
        catch (const std::invalid_argument& e)
        {
            std::cerr << "cdr_benchmark: " << e.what() << "\n";
            return 2;
        }
        benchmark.addExperimentParameter("planner_params", "TEXT", cli.get("param"));
    }
    // Each planner runs inside a StoppablePlanner, so that --stop-after can skip its remaining runs.
    std::map<const ompl::base::Planner*, unsigned int> failuresInARow;
    for (const auto& planner : made)
    {
        auto stoppable = std::make_shared<tools::StoppablePlanner>(planner);
        failuresInARow[stoppable.get()] = 0;
        benchmark.addPlanner(stoppable);
    }
    if (stopAfter > 0)
        benchmark.addExperimentParameter("stop_after", "INTEGER", std::to_string(stopAfter));

    const LowerBound bound = LowerBound::compute(scenario);
    const bool retime = cli.flag("retime");
    if (retime)
        benchmark.addExperimentParameter("retime", "BOOLEAN", "1");
    unsigned int validated = 0, solvedRuns = 0, stoppedRuns = 0;
    tools::ProgressLine progress("cdr_benchmark", runs * static_cast<unsigned int>(planners.size()), "runs");
    // Benchmark checks each solution path twice (once at 4x the resolution), and --simplify simplifies it
    // (simplifyRun, in the post-run event): a run's motion checks stop kOmplChecksSeconds past its time limit
    // (the planner's own ones at the limit, StoppablePlanner), the simplification too. A path cut there
    // reads "correct solution" 0; column motion_checks_stopped says so, and the validator's column stays the
    // verdict.
    const bool simplify = cli.flag("simplify");
    std::chrono::steady_clock::time_point runStart;
    benchmark.setPreRunEvent(
        [&](const ompl::base::PlannerPtr&)
        {
            runStart = std::chrono::steady_clock::now();
            problem->motionValidator()->setStopCondition(ompl::base::PlannerTerminationCondition(
                tools::deadline(runStart, timeLimit + kOmplChecksSeconds)));
        });
    benchmark.setPostRunEvent(
        [&](const ompl::base::PlannerPtr& planner, ot::Benchmark::RunProperties& run)
        {
            if (simplify && planner->getProblemDefinition()->hasExactSolution())
                simplifyRun(
                    *problem->setup(),
                    ompl::base::PlannerTerminationCondition(
                        tools::deadline(runStart, timeLimit + kOmplChecksSeconds)),
                    [&] { return timeLimit + kOmplChecksSeconds - tools::secondsSince(runStart); }, run);
            run["motion_checks_stopped BOOLEAN"] = problem->motionValidator()->stopRequested() ? "1" : "0";
            problem->motionValidator()->setStopCondition(std::nullopt);
            bool valid = false;
            run["makespan_lb REAL"] = JsonObject::number(bound.makespan);
            run["soc_lb REAL"] = JsonObject::number(bound.sumOfCosts);
            const auto& pdef = planner->getProblemDefinition();
            if (pdef->hasExactSolution())
            {
                ++solvedRuns;
                const auto* path = pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
                Plan plan = problem->makePlan(*path);
                run["lockstep_makespan REAL"] = JsonObject::number(plan.makespan);
                const auto cdr = std::dynamic_pointer_cast<CDRRRT>(planner);
                if (retime && cdr && cdr->retimedPlan())
                    run["retime_time REAL"] = JsonObject::number(cdr->retimeSeconds());  // done in solve()
                else if (retime)
                {
                    const auto begin = std::chrono::steady_clock::now();
                    // Bounded by the retimer's work budget (Retimer::kPairTestBudget), not by seconds,
                    // so the same seed gives the same row however busy the machine is.
                    if (auto retimed = PlanShortener::retimeAndShorten(
                            *problem, plan, static_cast<std::uint32_t>(seed), [] { return false; }))
                        plan = std::move(*retimed);
                    run["retime_time REAL"] = JsonObject::number(
                        std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count());
                }
                run["makespan REAL"] = JsonObject::number(plan.makespan);
                run["soc REAL"] = JsonObject::number(plan.sumOfCosts());
                try
                {
                    // Seconds from now, not from the run's end: retiming before this is bounded by work.
                    const auto violation = problem->validator().firstViolation(
                        plan, tools::deadline(std::chrono::steady_clock::now(), kValidationSeconds));
                    valid = !violation;
                    if (violation)
                        std::cerr << "cdr_benchmark: " << planner->getName()
                                  << " produced an invalid plan: " << violation->describe() << "\n";
                }
                catch (const PlanValidator::Stopped&)
                {
                    std::cerr << "cdr_benchmark: " << planner->getName()
                              << "'s plan was not validated in time; counted as not validated\n";
                }
            }
            validated += valid ? 1 : 0;
            run["validated BOOLEAN"] = valid ? "1" : "0";
            auto* stoppable = static_cast<tools::StoppablePlanner*>(planner.get());
            run["cell_stopped BOOLEAN"] = stoppable->skippedLastRun() ? "1" : "0";
            if (stoppable->skippedLastRun())
            {
                ++stoppedRuns;  // a skipped run is a failure at the cap, as if it had run out of time
                run["time REAL"] = JsonObject::number(timeLimit);
            }
            unsigned int& failures = failuresInARow[planner.get()];
            failures = valid ? 0 : failures + 1;
            if (stopAfter > 0 && failures >= stopAfter)
                stoppable->stop();
            progress.step(planner->getName());
        });

    // Progress comes from ProgressLine (runs done, elapsed, ETA on stderr), not Benchmark's bar; the
    // simplification from simplifyRun, not Benchmark's.
    ot::Benchmark::Request request(timeLimit, memory, runs, 0.05, false, false, false);
    // Before the runs, Benchmark logs the space's "average length of a valid motion" from 100 random
    // motions, each checked from its start to the first invalid state: 9 s in a 10 km hall. Its checks stop
    // after kSetupChecksSeconds (the logged figure is then too short); the runs set their own stops.
    problem->motionValidator()->setStopCondition(ompl::base::PlannerTerminationCondition(
        tools::deadline(std::chrono::steady_clock::now(), kSetupChecksSeconds)));
    benchmark.benchmark(request);
    progress.finish();

    // Benchmark writes "OMPL version " + OMPL_VERSION, empty on Debian: put the real version in.
    std::ostringstream log;
    if (!benchmark.saveResultsToStream(log))
    {
        std::cerr << "cdr_benchmark: no results to save\n";
        return 1;
    }
    std::string text = log.str();
    const std::string header = "OMPL version ";
    if (text.rfind(header, 0) == 0)
    {
        const auto eol = text.find('\n');
        text = header + omplVersion() + text.substr(eol);
    }
    std::ofstream file(logFile);
    file << text;
    if (!file)
    {
        std::cerr << "cdr_benchmark: cannot write " << logFile << "\n";
        return 2;
    }
    file.close();
    const unsigned int total = runs * static_cast<unsigned int>(planners.size());
    std::cout << "wrote " << logFile << ": " << total << " runs, " << solvedRuns << " solved, " << validated
              << " validated";
    if (stoppedRuns > 0)
        std::cout << ", " << stoppedRuns << " not run (stopped after " << stopAfter << " failures in a row)";
    std::cout << "\n";
    if (cli.flag("json"))
    {
        JsonObject out;
        out.add("scenario", scenario.name).add("robots", n).add("planners", planners).add("runs", runs);
        out.add("time_limit_s", timeLimit).add("seed", seed).add("log", logFile);
        out.add("total_runs", total).add("solved_runs", solvedRuns).add("validated_runs", validated);
        out.add("stopped_runs", stoppedRuns);
        out.add("ompl_version", omplVersion());
        std::cout << out.str() << std::endl;
    }
    return 0;
}
