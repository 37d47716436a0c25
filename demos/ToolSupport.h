// Pieces the planning executables share: planner names and the bad-input report for problem building.
#pragma once

#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <ompl/base/Planner.h>

#include "ompl_cdr/CommandLine.h"
#include "ompl_cdr/PlannerFactory.h"
#include "ompl_cdr/ProblemFactory.h"
#include "ompl_cdr/Scenario.h"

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

/// \brief The problem options the planning tools share: --resolution, --range, --angular-speed.
inline void addProblemOptions(CommandLine& cli)
{
    cli.addOption("resolution", "METRES", "motion-checking resolution per robot", "0.05");
    cli.addOption("range", "R", "RRT-family extension range in the composite metric (<= 0: OMPL default)",
                  "4");
    cli.addOption("angular-speed", "RAD/S", "turn rate for robots whose rotation matters", "1");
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
            if (!planner->params().setParam(name, value))
                throw std::invalid_argument("option --param: planner " + planner->getName() + " rejects " +
                                            name + " = '" + value + "'");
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
