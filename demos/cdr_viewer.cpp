// cdr_viewer: the animated HTML viewer of an existing plan file.

#include <iostream>

#include "ToolSupport.h"
#include "ViewerSupport.h"
#include "ompl_cdr/CommandLine.h"
#include "ompl_cdr/JsonObject.h"
#include "ompl_cdr/PlanIO.h"
#include "ompl_cdr/ScenarioLoader.h"

using namespace ompl_cdr;

int main(int argc, char** argv)
{
    CommandLine cli("cdr_viewer",
                    "Writes one self-contained HTML page (no network) that plays a plan on its scenario: "
                    "robots moving in time, play/pause, time slider, speed, trails, names on hover; 3D "
                    "scenarios in an orbit view (docs/viewer.md).\nExit code: 0 written, 2 bad input.");
    tools::addScenarioOptions(cli);  // a family's team size defaults to the plan's robot count
    cli.addOption("plan", "FILE", "plan file (YAML, as written by cdr_plan --out)", std::nullopt, true);
    cli.addOption("title", "TEXT", "caption of the page (default: the scenario's name)");
    tools::addViewerOptions(cli);
    cli.addFlag("json", "print one JSON object as the last line of stdout");
    const auto readOptions = [&]
    {
        if (!cli.has("html"))
            throw UsageError("option --html is required");
        tools::checkScenarioOptions(cli);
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
        std::cerr << "cdr_viewer: " << e.what() << "\n";
        return 2;
    }
    try
    {
        tools::writeViewer(cli, scenario, plan, cli.has("title") ? cli.get("title") : scenario.name);
    }
    catch (const std::invalid_argument& e)  // the plan does not fit the scenario
    {
        std::cerr << "cdr_viewer: " << planFile << " does not fit " << scenarioFile << ": " << e.what()
                  << "\n";
        return 2;
    }
    catch (const std::exception& e)
    {
        std::cerr << "cdr_viewer: " << e.what() << "\n";
        return 2;
    }
    std::cout << "wrote " << cli.get("html") << ": " << plan.robots.size() << " robots, makespan "
              << plan.makespan << " s\n";
    if (cli.flag("json"))
    {
        JsonObject out;
        out.add("scenario", scenario.name).add("plan_file", planFile).add("html_file", cli.get("html"));
        out.add("robots", static_cast<unsigned long>(plan.robots.size())).add("makespan_s", plan.makespan);
        std::cout << out.str() << std::endl;
    }
    return 0;
}
