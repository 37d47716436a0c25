// cdr_validate: check a plan file against its scenario with the independent validator.

#include <iostream>
#include <optional>
#include <random>

#include "ToolSupport.h"
#include "ompl_cdr/CommandLine.h"
#include "ompl_cdr/JsonObject.h"
#include "ompl_cdr/PlanIO.h"
#include "ompl_cdr/PlanReplay.h"
#include "ompl_cdr/PlanValidator.h"
#include "ompl_cdr/ScenarioLoader.h"

using namespace ompl_cdr;

int main(int argc, char** argv)
{
    CommandLine cli(
        "cdr_validate",
        "Checks a plan against its scenario: starts, goals, speeds, bounds, and no robot-obstacle or "
        "robot-robot contact along the continuous motion. Reports the first violation.\n"
        "Exit code: 0 valid, 1 invalid, 2 bad input.");
    tools::addScenarioOptions(cli);  // a family without --robots takes the plan's robot count
    cli.addOption("plan", "FILE", "plan file (YAML, as written by cdr_plan)", std::nullopt, true);
    cli.addOption("resolution", "METRES",
                  "the planner's checking resolution; shapes other than discs and "
                  "spheres are checked every resolution/4",
                  "0.05");
    cli.addOption("angular-speed", "RAD/S", "turn-rate limit for robots whose rotation matters", "1");
    cli.addOption("goal-angle-tolerance", "RAD", "goal orientation tolerance for such robots", "0.1");
    cli.addOption("delays", "K",
                  "also replay the plan K times with random per-robot delays that respect its precedences "
                  "and check every replay",
                  "0");
    cli.addOption("max-delay", "SECONDS",
                  "longest hold-up per waypoint in a replay (default: makespan / 20)");
    cli.addOption("seed", "S", "random seed of the delays", "1");
    cli.addFlag("ignore-precedences", "replay without waiting for the precedences (to see that they matter)");
    cli.addFlag("json", "print one JSON object as the last line of stdout");
    PlanValidator::Options options;
    long long delays = 0, seed = 1;
    std::optional<double> maxDelay;
    const auto readOptions = [&]
    {
        tools::checkScenarioOptions(cli);
        options.resolution = cli.getDouble("resolution", 1e-5, 10.0);
        options.angularSpeed = cli.getDouble("angular-speed", 1e-6, 1e6);
        options.goalAngleTolerance = cli.getDouble("goal-angle-tolerance", 0.0, 3.2);
        delays = cli.getInt("delays", 0, 1000000);
        seed = cli.getInt("seed", 1, 4294967295LL);
        if (cli.given("max-delay"))
            maxDelay = cli.getDouble("max-delay", 0.0, 1e7);
    };
    if (const auto exitCode = cli.parseOrExit(argc, argv, readOptions))
        return *exitCode;
    const std::string scenarioFile = tools::scenarioSource(cli), planFile = cli.get("plan");
    Plan plan;
    Scenario scenario;
    try
    {
        plan = readPlan(planFile);
        scenario = tools::loadScenarioForPlan(cli, plan);
    }
    catch (const std::exception& e)  // UsageError, PlanError and ScenarioError name the option or file
    {
        std::cerr << "cdr_validate: " << e.what() << "\n";
        return 2;
    }

    const PlanValidator validator(scenario, options);
    const auto violation = validator.firstViolation(plan);
    // Replays with delays: the first one that fails, if any.
    long long replaysFailed = 0;
    std::optional<std::string> replayViolation;
    if (delays > 0 && !violation)
    {
        PlanReplay replay;
        replay.maxDelay = maxDelay ? *maxDelay : plan.makespan / 20.0;
        replay.honourPrecedences = !cli.flag("ignore-precedences");
        std::mt19937 rng(static_cast<std::mt19937::result_type>(seed));
        for (long long k = 0; k < delays; ++k)
        {
            Plan executed;
            try
            {
                executed = replay.run(plan, rng);
            }
            catch (const std::invalid_argument& e)
            {
                std::cerr << "cdr_validate: " << planFile << ": " << e.what() << "\n";
                return 2;
            }
            if (const auto v = validator.firstViolation(executed))
            {
                if (!replayViolation)
                    replayViolation = "replay " + std::to_string(k + 1) + ": " + v->describe();
                ++replaysFailed;
            }
        }
    }
    std::cout << planFile << " on " << scenario.name << " (" << scenario.robots.size() << " robots): "
              << (violation ? "INVALID, " + violation->describe()
                            : "valid, makespan " + JsonObject::number(plan.makespan) + " s")
              << "\n";
    std::size_t precedenceCount = 0;
    for (const RobotPlan& r : plan.robots)
        precedenceCount += r.precedences.size();
    if (delays > 0 && !violation)
        std::cout << "replays with delays: " << delays - replaysFailed << " of " << delays << " valid ("
                  << precedenceCount << " precedences" << (cli.flag("ignore-precedences") ? ", ignored" : "")
                  << ")" << (replayViolation ? "; first failure " + *replayViolation : "") << "\n";
    if (cli.flag("json"))
    {
        JsonObject out;
        out.add("scenario", scenario.name).add("scenario_file", scenarioFile).add("plan_file", planFile);
        out.add("robots", static_cast<unsigned long>(scenario.robots.size())).add("valid", !violation);
        out.add("makespan_s", plan.makespan).add("precedences", static_cast<unsigned long>(precedenceCount));
        out.add("replays", delays).add("replays_failed", replaysFailed);
        out.addOptional("replay_violation", replayViolation);
        if (violation)
        {
            JsonObject v;
            v.add("kind", toString(violation->kind))
                .add("time_s", violation->time)
                .add("robots", violation->robots);
            v.add("detail", violation->detail);
            out.add("violation", v);
        }
        else
            out.addNull("violation");
        std::cout << out.str() << std::endl;
    }
    return violation || replaysFailed > 0 ? 1 : 0;
}
