// Every planner of PlannerFactory under ompl::tools::Benchmark: ompl_benchmark_statistics turns each planner
// data and progress property into an SQL column, so a name it cannot load (CBSMP's "low-level searches")
// makes the whole log unusable. Names must be words of letters, digits, '_' and spaces, then a type.

#include <gtest/gtest.h>

#include <ompl/util/Console.h>
#include <filesystem>
#include <regex>

#include "ompl_cdr/PlannerFactory.h"
#include "ompl_cdr/ProblemFactory.h"

using namespace ompl_cdr;
namespace ob = ompl::base;

TEST(PlannerFactory, BenchmarkPropertyNamesLoadIntoTheStatisticsDatabase)
{
    const std::string dir = std::string(OMPL_CDR_SOURCE_DIR) + "/scenarios/";
    const std::string inlet = dir + "inlet.yaml", oneRobot = dir + "hallway_1robot.yaml";
    for (const auto& file : {inlet, oneRobot})
        if (!std::filesystem::exists(file))
            GTEST_SKIP() << file << " not found";
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    const std::regex column("[A-Za-z0-9_ ]+ (BOOLEAN|INTEGER|REAL|STRING|ENUM)");
    for (const auto& name : PlannerFactory::instance().names())
    {
        auto problem = ProblemFactory::fromFile(inlet, 2);
        ob::PlannerPtr planner;
        try
        {
            planner = PlannerFactory::instance().create(name, *problem);
        }
        catch (const std::exception&)  // a single-robot planner (DR-RRT)
        {
            problem = ProblemFactory::fromFile(oneRobot);
            planner = PlannerFactory::instance().create(name, *problem);
        }
        problem->setup()->setPlanner(planner);
        problem->setup()->solve(2.0);  // some properties exist only once the planner has run
        ob::PlannerData data(problem->spaceInformation());
        planner->getPlannerData(data);
        for (const auto& property : data.properties)
            EXPECT_TRUE(std::regex_match(property.first, column)) << name << ": '" << property.first << "'";
        for (const auto& property : planner->getPlannerProgressProperties())
            EXPECT_TRUE(std::regex_match(property.first, column)) << name << ": '" << property.first << "'";
    }
}
