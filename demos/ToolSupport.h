// Pieces the planning executables share: planner names and the bad-input report for problem building.
#pragma once

#include <iostream>
#include <stdexcept>
#include <string>

#include "ompl_cdr/PlannerFactory.h"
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
