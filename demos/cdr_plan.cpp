// cdr_plan: plan a scenario with one planner, validate the plan independently, write the plan and a picture.

#include <ompl/base/PlannerData.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <chrono>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "PathSimplify.h"
#include "ToolSupport.h"
#include "ViewerSupport.h"
#include "ompl_cdr/CommandLine.h"
#include "ompl_cdr/JsonObject.h"
#include "ompl_cdr/LowerBound.h"
#include "ompl_cdr/PlanIO.h"
#include "ompl_cdr/PlanShortener.h"
#include "ompl_cdr/PlanSvg.h"
#include "ompl_cdr/PlanValidator.h"
#include "ompl_cdr/PlannerFactory.h"
#include "ompl_cdr/ProblemFactory.h"
#include "ompl_cdr/Retimer.h"
#include "ompl_cdr/ScenarioLoader.h"
#include "ompl_cdr/ScenarioWriter.h"
#include "ompl_cdr/planners/CDRRRT.h"

using namespace ompl_cdr;

namespace
{
std::string defaultPlanner()
{
    return PlannerFactory::instance().has("CDRRRT") ? "CDRRRT" : "RRTConnect";
}

// What follows planning must end within --time + 1 s: the validator stops at --time + kValidationSlack,
// the lower bound at --time + kLowerBoundSlack; writing the files takes milliseconds.
constexpr double kValidationSlack = 0.7;
constexpr double kLowerBoundSlack = 0.85;
// --simplify ends at --time + kSimplifySlack, its motion checks too (tools::simplifyWithin).
constexpr double kSimplifySlack = 0.3;

std::string fixed2(double v)
{
    std::ostringstream s;
    s << std::fixed << std::setprecision(2) << v;
    return s.str();
}

}  // namespace

int main(int argc, char** argv)
{
    CommandLine cli(
        "cdr_plan",
        "Plans a multi-robot scenario with one planner, checks the plan with the independent validator "
        "and writes it.\nExit code: 0 solved and valid, 1 no (valid) solution in time, 2 bad input.");
    tools::addScenarioOptions(cli);
    cli.addOption("planner", "NAME", "planner: " + tools::plannerList(), defaultPlanner());
    cli.addOption("time", "SECONDS", "planning time limit", "60");
    cli.addOption("seed", "K", "random seed (same seed, same result; PRM is not reproducible)", "1");
    cli.addOption("out", "PLAN", "write the plan (YAML) here when solved and valid");
    cli.addOption("svg", "FILE", "write an SVG picture of the scenario and the plan here");
    tools::addViewerOptions(cli);
    cli.addOption("dump-scenario", "FILE",
                  "write the fully expanded scenario (fixed YAML format, no family) here before planning");
    tools::addProblemOptions(cli);
    cli.addOption("param", "NAME=VALUE,...",
                  "planner parameters (OMPL's declared ones, e.g. CDRRRT mapf=PBS,explore=0.1)");
    cli.addFlag("simplify", "shortcut the solution path (OMPL's PathSimplifier) before timing it");
    cli.addFlag("retime",
                "retime the solution along its temporal plan graph (robots move asynchronously; the plan "
                "file gets the precedences); CDRRRT does it itself unless --param retime=0");
    cli.addOption("lb-time", "SECONDS", "time limit of the makespan lower bound (then straight lines)",
                  "0.5");
    cli.addFlag("json", "print one JSON object as the last line of stdout");
    cli.addFlag("verbose", "show OMPL's informational messages");
    cli.addFlag("debug", "show OMPL's debug messages too (the planners' MAPF calls and failed regions)");

    const auto toolStart = std::chrono::steady_clock::now();
    ProblemOptions options;
    std::string scenarioFile, plannerName;
    double timeLimit = 0.0, lowerBoundTime = 0.5;
    long long seed = 1;
    const auto readOptions = [&]
    {
        tools::checkScenarioOptions(cli);
        scenarioFile = tools::scenarioSource(cli);
        plannerName = cli.get("planner");
        if (!PlannerFactory::instance().has(plannerName))
            throw UsageError("option --planner: unknown planner '" + plannerName +
                             "' (known: " + tools::plannerList() + ")");
        timeLimit = cli.getDouble("time", 0.0, 1e7);
        lowerBoundTime = cli.getDouble("lb-time", 0.0, 1e7);
        seed = cli.getInt("seed", 1, 4294967295LL);
        options = tools::readProblemOptions(cli);
        options.stopPreparation = tools::deadline(toolStart, timeLimit);
    };
    if (const auto exitCode = cli.parseOrExit(argc, argv, readOptions))
        return *exitCode;
    const bool json = cli.flag("json");
    ompl::msg::setLogLevel(cli.flag("debug")     ? ompl::msg::LOG_DEBUG
                           : cli.flag("verbose") ? ompl::msg::LOG_INFO
                                                 : ompl::msg::LOG_WARN);
    // Before anything allocates an RNG: every OMPL RNG derives from this seed.
    ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed));

    MultiRobotProblemPtr problem;
    try
    {
        problem = ProblemFactory::create(tools::loadScenario(cli), options);
    }
    catch (const std::exception&)
    {
        return tools::reportBadProblem("cdr_plan", scenarioFile);
    }
    // A copy: the problem is freed before the lower bound (below).
    const Scenario scenario = problem->scenario();
    if (cli.has("dump-scenario"))
    {
        try
        {
            writeScenario(scenario, cli.get("dump-scenario"));
        }
        catch (const ScenarioError& e)
        {
            std::cerr << "cdr_plan: option --dump-scenario: " << e.what() << "\n";
            return 2;
        }
    }

    JsonObject out;
    out.add("scenario", scenario.name)
        .add("scenario_file", scenarioFile)
        .add("robots", problem->robotCount());
    out.add("planner", plannerName).add("seed", seed).add("time_limit_s", timeLimit);
    bool solved = false, valid = false, unvalidated = false;
    std::optional<double> makespan, rawMakespan, retimeTime, anytimeTime, anytimeFirst;
    std::size_t precedences = 0;
    std::optional<std::string> violation;
    std::optional<std::string> error;
    unsigned int graphStates = 0, pathStates = 0;
    double planningTime = 0.0;
    Plan plan;
    plan.scenario = scenario.name;
    plan.dimension = scenario.dimension;
    try
    {
        auto& ss = *problem->setup();
        auto planner = PlannerFactory::instance().create(plannerName, *problem);
        if (cli.has("param"))
        {
            try
            {
                tools::applyPlannerParams({planner}, cli.get("param"));
            }
            catch (const std::invalid_argument& e)
            {
                std::cerr << "cdr_plan: " << e.what() << "\n";
                return 2;
            }
        }
        ss.setPlanner(planner);
        // The skeleton was built within the limit too: planning gets what is left of it.
        problem->solve(std::max(0.0, timeLimit - tools::secondsSince(toolStart)));
        planningTime = ss.getLastPlanComputationTime();
        solved = ss.haveExactSolutionPath();
        ompl::base::PlannerData data(problem->spaceInformation());
        planner->getPlannerData(data);
        graphStates = data.numVertices();
        if (solved)
        {
            if (cli.flag("simplify"))
                tools::simplifyWithin(
                    ss,
                    ompl::base::PlannerTerminationCondition(
                        tools::deadline(toolStart, timeLimit + kSimplifySlack)),
                    [&] { return timeLimit + kSimplifySlack - tools::secondsSince(toolStart); },
                    tools::kFullSimplifyStates);
            const auto& path = ss.getSolutionPath();
            pathStates = static_cast<unsigned int>(path.getStateCount());
            const auto cdr = std::dynamic_pointer_cast<CDRRRT>(planner);
            if (cdr && cdr->retimedPlan() && !cli.flag("simplify"))
            {
                // Its own schedule with the precedences (a retiming of its retimed path may give up). The
                // path's lockstep plan is only needed for its makespan: at N = 100 it has ~1e6 poses.
                rawMakespan = problem->makespan().pathMakespan(*problem->space(), path);
                plan = *cdr->retimedPlan();
                plan.scenario = problem->scenario().name;
                for (std::size_t i = 0; i < plan.robots.size(); ++i)
                    plan.robots[i].name = problem->scenario().robots[i].name;
                retimeTime = cdr->retimeSeconds();
                if (cdr->getAnytimeBudget() > 0)
                    anytimeTime = cdr->anytimeSeconds(), anytimeFirst = cdr->firstMakespan();
            }
            else
            {
                plan = problem->makePlan(path);
                rawMakespan = plan.makespan;
                if (cli.flag("retime") || (cdr && cdr->getRetime()))
                {
                    const auto begin = std::chrono::steady_clock::now();
                    const auto pastLimit = tools::deadline(toolStart, timeLimit + 0.5);
                    if (auto retimed = PlanShortener::retimeAndShorten(
                            *problem, plan, static_cast<std::uint32_t>(seed), pastLimit))
                        plan = std::move(*retimed);
                    retimeTime =
                        std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
                }
            }
            for (const RobotPlan& r : plan.robots)
                precedences += r.precedences.size();
            makespan = plan.makespan;
            try
            {
                const auto v = problem->validator().firstViolation(
                    plan, tools::deadline(toolStart, timeLimit + kValidationSlack));
                valid = !v;
                if (v)
                    violation = v->describe();
            }
            catch (const PlanValidator::Stopped&)
            {
                unvalidated = true;  // never reported valid, never written as a plan file
            }
        }
    }
    catch (const std::exception& e)
    {
        error = e.what();
        std::cerr << "cdr_plan: planning failed: " << e.what() << "\n";
    }

    std::optional<std::string> planFile, svgFile, htmlFile;
    const std::string notValid = unvalidated ? ", NOT VALIDATED plan" : ", INVALID plan";
    try
    {
        if (solved && valid && cli.has("out"))
        {
            writePlan(plan, cli.get("out"));
            planFile = cli.get("out");
        }
        if (cli.has("svg"))
        {
            PlanSvgOptions svg;
            svg.title = scenario.name + ", " + std::to_string(problem->robotCount()) + " robots, " +
                        plannerName +
                        (solved ? (valid ? ", makespan " + fixed2(plan.makespan) + " s" : notValid)
                                : ", no solution");
            // An invalid plan is drawn so it can be inspected, but never written as a plan file.
            writePlanSvg(scenario, solved ? plan : Plan{scenario.name, scenario.dimension, {}, 0.0},
                         cli.get("svg"), svg);
            svgFile = cli.get("svg");
        }
        if (solved)  // an invalid plan too, so it can be watched
            htmlFile = tools::writeViewer(cli, scenario, plan,
                                          scenario.name + ", " + plannerName + (valid ? "" : notValid));
        else if (cli.has("html"))
            std::cerr << "cdr_plan: no plan, so no " << cli.get("html") << "\n";
    }
    catch (const std::exception& e)
    {
        std::cerr << "cdr_plan: " << e.what() << "\n";
        error = e.what();
    }

    std::cout << scenario.name << " (" << problem->robotCount() << " robots), " << plannerName << ": ";
    if (!solved)
        std::cout << "no exact solution in " << planningTime << " s";
    else if (unvalidated)
        std::cout << "solution NOT VALIDATED: the validator did not finish within the time limit";
    else if (!valid)
        std::cout << "solution REJECTED by the validator: " << *violation;
    else
        std::cout << "solved in " << planningTime << " s, makespan " << plan.makespan << " s, " << pathStates
                  << " states";
    std::cout << "\n";
    if (unvalidated)
        std::cerr << "cdr_plan: the validator did not finish by --time + " << kValidationSlack
                  << " s; the plan is not reported as valid and not written\n";
    else if (solved && !valid)
        std::cerr << "cdr_plan: the planner's solution is invalid: " << *violation << "\n";

    out.add("solved", solved).add("valid", solved && valid).add("planning_time_s", planningTime);
    if (unvalidated)
        out.add("validation", "stopped at the time limit");
    out.addOptional("makespan_s", makespan).add("states", graphStates).add("path_states", pathStates);
    out.addOptional("lockstep_makespan_s", rawMakespan).addOptional("retime_time_s", retimeTime);
    out.addOptional("anytime_time_s", anytimeTime).addOptional("first_makespan_s", anytimeFirst);
    out.add("precedences", static_cast<unsigned long>(precedences));
    // The planner and the problem are freed here, before the lower bound's deadline, not after it at exit:
    // MAPFC's roadmaps and the checker of warehouse_4m N = 256 took 0.25 s of CPU to free (0.4 s under
    // load), past --time + 1 s.
    problem.reset();
    LowerBound::Options boundOptions;
    // Within --time + 1 s: the bound gets what is left (then straight lines, which take no time).
    boundOptions.timeLimit = std::max(
        0.0, std::min(lowerBoundTime, timeLimit + kLowerBoundSlack - tools::secondsSince(toolStart)));
    const LowerBound bound = LowerBound::compute(scenario, boundOptions);
    out.add("makespan_lower_bound_s", bound.makespan).add("soc_lower_bound_s", bound.sumOfCosts);
    if (solved)
        out.add("soc_s", plan.sumOfCosts());
    else
        out.addNull("soc_s");
    out.add("lower_bound_time_s", bound.seconds);
    out.addOptional("violation", violation)
        .addOptional("plan_file", planFile)
        .addOptional("svg_file", svgFile)
        .addOptional("html_file", htmlFile);
    out.addOptional("error", error);
    if (json)
        std::cout << out.str() << std::endl;
    return solved && valid ? 0 : 1;
}
