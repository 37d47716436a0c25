// Plan files: exact round trip, and malformed files rejected with the key named.

#include <gtest/gtest.h>

#include <sstream>

#include "FoundationTestUtil.h"
#include "ompl_cdr/PlanIO.h"

using namespace ompl_cdr;
using namespace ompl_cdr::test;

namespace
{
Plan samplePlan2()
{
    Plan p;
    p.scenario = "room";
    p.dimension = 2;
    p.robots.push_back({"a", {{0.0, pose2(1.0 / 3.0, 2.0, 0.1)}, {1.25, pose2(2.0, 2.5, -3.0)}}});
    p.robots.push_back({"b", {{0.0, pose2(5, 5, 0)}, {0.7, pose2(5, 6, 1e-17)}, {1.25, pose2(5, 6, 0)}}});
    p.makespan = 1.25;
    return p;
}

std::string errorOf(const std::string& text)
{
    try
    {
        parsePlan(text, "bad.yaml");
    }
    catch (const PlanError& e)
    {
        return e.what();
    }
    return "";
}
}  // namespace

TEST(FoundationPlanIO, RoundTripIsExact2D)
{
    const Plan p = samplePlan2();
    std::ostringstream out;
    writePlan(p, out);
    const Plan q = parsePlan(out.str());
    EXPECT_EQ(q.scenario, p.scenario);
    EXPECT_EQ(q.dimension, 2);
    EXPECT_EQ(q.makespan, p.makespan);
    ASSERT_EQ(q.robots.size(), p.robots.size());
    for (std::size_t i = 0; i < p.robots.size(); ++i)
    {
        EXPECT_EQ(q.robots[i].name, p.robots[i].name);
        ASSERT_EQ(q.robots[i].waypoints.size(), p.robots[i].waypoints.size());
        for (std::size_t k = 0; k < p.robots[i].waypoints.size(); ++k)
        {
            const Waypoint& a = p.robots[i].waypoints[k];
            const Waypoint& b = q.robots[i].waypoints[k];
            EXPECT_EQ(a.time, b.time);
            EXPECT_EQ(a.pose.position, b.pose.position);
            EXPECT_EQ(a.pose.yaw, b.pose.yaw);
        }
    }
}

TEST(FoundationPlanIO, RoundTripIsExact3D)
{
    Plan p;
    p.scenario = "maze \"3d\"";
    p.dimension = 3;
    const Eigen::Quaterniond q(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
    p.robots.push_back({"r:0", {{0.0, pose3(1, 2, 3, q)}, {2.5, pose3(1.1, 2.2, 3.3)}}});
    p.makespan = 2.5;
    std::ostringstream out;
    writePlan(p, out);
    const Plan r = parsePlan(out.str());
    EXPECT_EQ(r.scenario, p.scenario);
    ASSERT_EQ(r.robots.size(), 1u);
    EXPECT_EQ(r.robots[0].name, "r:0");
    EXPECT_EQ(r.robots[0].waypoints[0].pose.position, p.robots[0].waypoints[0].pose.position);
    EXPECT_NEAR(r.robots[0].waypoints[0].pose.orientation.angularDistance(q), 0.0, 1e-15);
    EXPECT_EQ(r.robots[0].waypoints[1].time, 2.5);
}

TEST(FoundationPlanIO, MalformedFilesNameTheProblem)
{
    std::ostringstream out;
    writePlan(samplePlan2(), out);
    const std::string good = out.str();
    EXPECT_EQ(errorOf(good), "");
    auto replaced = [&](const std::string& from, const std::string& to)
    {
        std::string s = good;
        const auto at = s.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        return s.replace(at, from.size(), to);
    };
    EXPECT_NE(errorOf(replaced("makespan:", "makespam:")).find("makespam"), std::string::npos);
    EXPECT_NE(errorOf(replaced("dimension: 2", "dimension: 4")).find("dimension"), std::string::npos);
    EXPECT_NE(errorOf(replaced("[0, 5, 5, 0]", "[0, 5, 5]")).find("robots[1].waypoints[0]"),
              std::string::npos);
    EXPECT_NE(errorOf(replaced("[0, 5, 5, 0]", "[0, 5, .nan, 0]")).find("finite"), std::string::npos);
    EXPECT_NE(errorOf(replaced("[0, 5, 5, 0]", "[0, five, 5, 0]")).find("number"), std::string::npos);
    EXPECT_NE(errorOf(replaced("[0.69999999999999996,", "[1.5,")).find("decrease"), std::string::npos);
    EXPECT_NE(errorOf(replaced("name: \"b\"", "name: \"a\"")).find("duplicate"), std::string::npos);
    EXPECT_NE(errorOf(replaced("format: ompl_cdr_plan", "format: other")).find("format"), std::string::npos);
    EXPECT_NE(errorOf("robots: [").find("bad.yaml"), std::string::npos);
    EXPECT_THROW(readPlan("/nonexistent/plan.yaml"), PlanError);
}
