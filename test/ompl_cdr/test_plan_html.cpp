// The HTML viewer's file: self-contained, only the waypoints the motion needs, bad input rejected.
// (That the page draws the robots where the plan puts them is checked in headless Chromium:
// scripts/viewer_headless.py, ctest viewer_headless_*.)

#include <gtest/gtest.h>

#include <regex>
#include <sstream>

#include "FoundationTestUtil.h"
#include "ompl_cdr/PlanHtml.h"

using namespace ompl_cdr;
using namespace ompl_cdr::test;

namespace
{
std::string html(const Scenario& s, const Plan& p)
{
    std::ostringstream out;
    writePlanHtml(s, p, out);
    return out.str();
}

/// Number of entries of the robot's delta-coded time-index array "ti" (one per stored waypoint).
std::vector<std::size_t> storedWaypoints(const std::string& page)
{
    std::vector<std::size_t> counts;
    const std::regex ti("\"ti\":\\[([-0-9,]*)\\]");
    for (auto it = std::sregex_iterator(page.begin(), page.end(), ti); it != std::sregex_iterator(); ++it)
    {
        const std::string list = (*it)[1];
        counts.push_back(list.empty() ? 0 : std::count(list.begin(), list.end(), ',') + 1);
    }
    return counts;
}

Scenario twoRobots()
{
    Scenario s = room2(20, 10);
    s.robots.push_back(robot("a", disc(0.3), pose2(1, 1), pose2(19, 1)));
    s.robots.push_back(robot("b", box(0.4, 0.2), pose2(1, 5), pose2(10, 9)));
    return s;
}
}  // namespace

TEST(PlanHtml, StoresOnlyTheCornersOfTheMotion)
{
    const Scenario s = twoRobots();
    // a: 101 waypoints on one straight line at constant speed, then 50 at rest; b: one corner (and a turn).
    std::vector<Pose> line;
    for (int k = 0; k <= 100; ++k)
        line.push_back(pose2(1 + 0.18 * k, 1));
    RobotPlan a = trajectory("a", line);
    for (int k = 1; k <= 50; ++k)
        a.waypoints.push_back({a.waypoints.back().time + 0.1, a.waypoints.back().pose});
    const RobotPlan b = trajectory("b", {pose2(1, 5), pose2(4, 5, 0.5), pose2(7, 5, 1.0), pose2(10, 9, 1.0)});
    const std::string page = html(s, planOf(s, {a, b}));
    // a: start, end of the line, end of the rest. b: the corner at (7, 5), where it also stops turning (not
    // (4, 5), halfway along its turn).
    EXPECT_EQ(storedWaypoints(page), (std::vector<std::size_t>{3, 3}));
}

TEST(PlanHtml, IsSelfContained)
{
    const Scenario s = twoRobots();
    const std::string page =
        html(s, planOf(s, {trajectory("a", {pose2(1, 1), pose2(19, 1)}), trajectory("b", {pose2(1, 5)})}));
    EXPECT_EQ(page.rfind("<!DOCTYPE html>", 0), 0u);
    EXPECT_EQ(page.find("/*PLAN_DATA*/"), std::string::npos);
    for (const char* fetch :
         {"src=\"http", "href=\"http", "src='http", "fetch(", "XMLHttpRequest", "import("})
        EXPECT_EQ(page.find(fetch), std::string::npos) << fetch;
}

TEST(PlanHtml, NamesCannotCloseTheDataBlock)
{
    Scenario s = room2(10, 10);
    s.robots.push_back(robot("</script><b>\"x\"", disc(0.3), pose2(1, 1), pose2(9, 1)));
    const std::string page = html(s, planOf(s, {trajectory(s.robots[0].name, {pose2(1, 1), pose2(9, 1)})}));
    EXPECT_EQ(page.find("</script><b>"), std::string::npos);
    EXPECT_NE(page.find("\\u003c/script\\u003e\\u003cb\\u003e\\\"x\\\""), std::string::npos);
}

TEST(PlanHtml, RejectsAPlanOfAnotherTeam)
{
    const Scenario s = twoRobots();
    const RobotPlan a = trajectory("a", {pose2(1, 1)}), b = trajectory("b", {pose2(1, 5)});
    EXPECT_THROW(html(s, planOf(s, {a})), std::invalid_argument);
    EXPECT_THROW(html(s, planOf(s, {b, a})), std::invalid_argument);
    Plan threeD = planOf(s, {a, b});
    threeD.dimension = 3;
    EXPECT_THROW(html(s, threeD), std::invalid_argument);
    Plan empty = planOf(s, {a, b});
    empty.robots[1].waypoints.clear();
    EXPECT_THROW(html(s, empty), std::invalid_argument);
    EXPECT_NO_THROW(html(s, planOf(s, {a, b})));
}
