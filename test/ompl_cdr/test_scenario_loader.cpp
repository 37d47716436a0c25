// The scenario format: every class of bad input is rejected with a message naming the file, the key and
// the line; good input is read exactly (poses, geometry, URDF robots).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "ompl_cdr/ScenarioFamilies.h"
#include "ompl_cdr/ScenarioLoader.h"
#include "ompl_cdr/ScenarioValidation.h"

namespace fs = std::filesystem;
using namespace ompl_cdr;

namespace
{
const fs::path kSource = OMPL_CDR_SOURCE_DIR;
const fs::path kBadDir = kSource / "test" / "data" / "bad_scenarios";
const fs::path kHardeningDir = kSource / "test" / "data" / "hardening";

/// The message of the ScenarioError that loading \a path throws ("" if none is thrown).
std::string loadError(const std::string& path, std::optional<int> robots = std::nullopt)
{
    try
    {
        loadScenario(path, robots);
    }
    catch (const ScenarioError& e)
    {
        return e.what();
    }
    return "";
}

/// Writes \a text to a fresh file in the current test's own folder of the build tree and returns its path
/// (ctest runs the tests of this file as parallel processes).
std::string writeScenario(const std::string& name, const std::string& text)
{
    const testing::TestInfo* test = testing::UnitTest::GetInstance()->current_test_info();
    const fs::path dir = fs::path(OMPL_CDR_BINARY_DIR) / "test_scenario_tmp" /
                         (std::string(test->test_suite_name()) + "." + test->name());
    fs::create_directories(dir);
    const fs::path file = dir / name;
    std::ofstream(file) << text;
    return file.string();
}

/// What a bad scenario file says about itself in its header comments.
struct Expectation
{
    std::string key;
    std::string text;
    int line{0};  ///< 1-based line carrying the "# <- error" marker, 0 if none
};

Expectation readExpectation(const fs::path& file)
{
    Expectation e;
    std::ifstream in(file);
    std::string line;
    for (int n = 1; std::getline(in, line); ++n)
    {
        const auto value = [&](const std::string& tag)
        {
            const std::string v = line.substr(tag.size());
            const std::size_t first = v.find_first_not_of(' ');
            return first == std::string::npos ? std::string() : v.substr(first);
        };
        if (line.rfind("# expect-key:", 0) == 0)
            e.key = value("# expect-key:");
        else if (line.rfind("# expect-text:", 0) == 0)
            e.text = value("# expect-text:");
        else if (line.find("# <- error") != std::string::npos)
            e.line = n;
    }
    return e;
}
}  // namespace

/// Checks every file of \a dir against its header; returns how many were checked.
static int checkBadScenarios(const fs::path& dir)
{
    EXPECT_TRUE(fs::is_directory(dir)) << dir;
    int checked = 0;
    for (const auto& entry : fs::directory_iterator(dir))
    {
        if (entry.path().extension() != ".yaml")
            continue;
        const std::string path = entry.path().string();
        const Expectation expect = readExpectation(entry.path());
        SCOPED_TRACE(path);
        if (expect.text.empty())
        {
            ADD_FAILURE() << path << " lacks an '# expect-text:' header";
            continue;
        }
        const std::string message = loadError(path);
        if (message.empty())
        {
            ADD_FAILURE() << "accepted a bad scenario";
            continue;
        }
        EXPECT_EQ(message.rfind(path, 0), 0u) << "message does not start with the file: " << message;
        if (!expect.key.empty())
        {
            EXPECT_NE(message.find(": " + expect.key + ":"), std::string::npos)
                << "message does not name key '" << expect.key << "': " << message;
        }
        EXPECT_NE(message.find(expect.text), std::string::npos)
            << "message lacks '" << expect.text << "': " << message;
        if (expect.line > 0)
        {
            EXPECT_EQ(message.rfind(path + ":" + std::to_string(expect.line) + ":", 0), 0u)
                << "message does not point at line " << expect.line << ": " << message;
        }
        ++checked;
    }
    return checked;
}

TEST(ScenarioLoader, EveryBadScenarioIsRejectedNamingFileKeyAndLine)
{
    EXPECT_GE(checkBadScenarios(kBadDir), 40);
}

TEST(ScenarioLoader, EveryIssue11InputIsRejectedNamingFileKeyAndLine)
{
    // The fuzz finds of issue 11 (shipped scenarios with one number mutated), and the limits of
    // docs/scenarios.md, "Limits".
    EXPECT_GE(checkBadScenarios(kHardeningDir), 20);
}

TEST(ScenarioLoader, EveryBadInputClassHasAFile)
{
    // The classes of issue #2, section 2, each with at least one file in test/data/bad_scenarios.
    for (const char* name :
         {"unknown_key", "unknown_robot_key", "wrong_type_radius", "wrong_type_bounds", "nonfinite_size",
          "nonpositive_box", "negative_radius", "pose_wrong_dimension_2d", "pose_wrong_dimension_3d",
          "robot_outside_bounds", "start_in_obstacle", "start_too_close", "robots_overlap_start",
          "robots_overlap_goal", "duplicate_names", "zero_robots", "missing_urdf", "malformed",
          "family_default_outside_range"})
        EXPECT_TRUE(fs::exists(kBadDir / (std::string(name) + ".yaml"))) << name;
}

TEST(ScenarioLoader, MissingFileIsAnError)
{
    const std::string message = loadError("/nonexistent/scenario.yaml");
    EXPECT_NE(message.find("/nonexistent/scenario.yaml"), std::string::npos);
    EXPECT_NE(message.find("not found"), std::string::npos) << message;
}

TEST(ScenarioLoader, TeamSizeOutsideAFamilysRangeIsAnError)
{
    const std::string track = (kSource / "scenarios" / "track.yaml").string();
    for (int n : {0, 3, 258, -2})
    {
        const std::string message = loadError(track, n);
        EXPECT_NE(message.find(": family.robots: requested " + std::to_string(n) + " robots"),
                  std::string::npos)
            << message;
        EXPECT_NE(message.find("2..256 step 2"), std::string::npos) << message;
        EXPECT_NE(message.find(track + ":"), std::string::npos) << message;
    }
    const std::string inlet = (kSource / "scenarios" / "inlet.yaml").string();
    const std::string message = loadError(inlet, 4);
    EXPECT_NE(message.find(": robots: requested 4 robots, but this scenario has a fixed team of 2"),
              std::string::npos)
        << message;
    EXPECT_NO_THROW(loadScenario(inlet, 2));
}

TEST(ScenarioLoader, ReadsAHandWrittenScenarioExactly)
{
    const std::string path = writeScenario("exact.yaml", R"(
name: exact
description: a test room
dimension: 2
bounds: {min: [-1, -2], max: [5, 4]}
obstacles:
  - box: {min: [1, 1], max: [2, 3]}
  - polygon: [[3, 0], [4, 0], [3.5, 1]]
goal_tolerance: 0.1
robots:
  - name: r0
    geometry: {type: disc, radius: 0.2}
    max_speed: 0.5
    start: [0, 0, 4.71238898038469]
    goal: [4, 3, -3.141592653589793]
  - name: r1
    geometry: {type: cylinder, radius: 0.1, length: 0.3}
    start: [0, 3, 0.5]
    goal: [4.5, -1.5, 0]
)");
    const Scenario s = loadScenario(path);
    EXPECT_EQ(s.name, "exact");
    EXPECT_EQ(s.description, "a test room");
    EXPECT_EQ(s.file, path);
    EXPECT_TRUE(s.family.empty());
    EXPECT_EQ(s.dimension, 2);
    EXPECT_EQ(s.workspace.dimension, 2);
    EXPECT_EQ(s.workspace.bounds.min.head<2>(), Eigen::Vector2d(-1, -2));
    EXPECT_EQ(s.workspace.bounds.max.head<2>(), Eigen::Vector2d(5, 4));
    ASSERT_EQ(s.workspace.boxes.size(), 1u);
    EXPECT_EQ(s.workspace.boxes[0].max.head<2>(), Eigen::Vector2d(2, 3));
    ASSERT_EQ(s.workspace.polygons.size(), 1u);
    EXPECT_EQ(s.workspace.polygons[0].vertices.size(), 3u);
    EXPECT_DOUBLE_EQ(s.goalTolerance, 0.1);
    ASSERT_EQ(s.robots.size(), 2u);
    const Robot& r0 = s.robots[0];
    EXPECT_EQ(r0.name, "r0");
    EXPECT_EQ(r0.geometry.shape, RobotGeometry::Shape::Disc);
    EXPECT_DOUBLE_EQ(r0.geometry.radius, 0.2);
    EXPECT_DOUBLE_EQ(r0.maxSpeed, 0.5);
    // Yaw is normalised to OMPL's SE2 range [-pi, pi).
    EXPECT_NEAR(r0.start.yaw, -M_PI / 2, 1e-12);
    EXPECT_NEAR(r0.goal.yaw, -M_PI, 1e-12);
    EXPECT_NEAR(r0.start.orientation.angularDistance(
                    Eigen::Quaterniond(Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitZ()))),
                0.0, 1e-12);
    EXPECT_EQ(r0.goal.position, Eigen::Vector3d(4, 3, 0));
    const Robot& r1 = s.robots[1];
    EXPECT_DOUBLE_EQ(r1.maxSpeed, 1.0);  // the documented default
    EXPECT_EQ(r1.geometry.shape, RobotGeometry::Shape::Cylinder);
    EXPECT_DOUBLE_EQ(r1.geometry.length, 0.3);
    EXPECT_DOUBLE_EQ(r1.start.yaw, 0.5);
}

TEST(ScenarioLoader, ThreeDimensionalPosesTakeOptionalRollPitchYaw)
{
    const std::string path = writeScenario("pose3d.yaml", R"(
dimension: 3
bounds: {min: [0, 0, 0], max: [4, 4, 4]}
obstacles:
  - box: {min: [1.5, 1.5, 0], max: [2.5, 2.5, 4]}
robots:
  - name: plain
    geometry: {type: sphere, radius: 0.15}
    start: [0.5, 0.5, 0.5]
    goal: [3.5, 3.5, 3.5]
  - name: turned
    geometry: {type: box, size: [0.4, 0.2, 0.2]}
    start: [0.5, 3.5, 1, 0.1, 0.2, 0.3]
    goal: [3.5, 0.5, 1]
)");
    const Scenario s = loadScenario(path);
    EXPECT_EQ(s.dimension, 3);
    EXPECT_EQ(s.workspace.boxes[0].max, Eigen::Vector3d(2.5, 2.5, 4));
    EXPECT_EQ(s.robots[0].start.position, Eigen::Vector3d(0.5, 0.5, 0.5));
    EXPECT_NEAR(s.robots[0].start.orientation.angularDistance(Eigen::Quaterniond::Identity()), 0.0, 1e-15);
    const Eigen::Matrix3d expected =
        (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()))
            .toRotationMatrix();
    EXPECT_TRUE(s.robots[1].start.orientation.toRotationMatrix().isApprox(expected, 1e-12));
    // Roll about x first: the body x axis keeps no z component from roll alone.
    const Eigen::Vector3d euler = s.robots[1].start.orientation.toRotationMatrix().eulerAngles(2, 1, 0);
    EXPECT_NEAR(euler[0], 0.3, 1e-12);
    EXPECT_NEAR(euler[1], 0.2, 1e-12);
    EXPECT_NEAR(euler[2], 0.1, 1e-12);
    EXPECT_EQ(s.robots[1].geometry.halfExtents, Eigen::Vector3d(0.2, 0.1, 0.1));
}

TEST(ScenarioLoader, UrdfRobotsGetTheirCollisionShape)
{
    const Scenario s = loadScenario((kSource / "scenarios" / "mixed_team.yaml").string());
    ASSERT_EQ(s.robots.size(), 3u);
    const RobotGeometry& icreate = s.robots[0].geometry;
    EXPECT_EQ(icreate.shape, RobotGeometry::Shape::Cylinder);
    EXPECT_DOUBLE_EQ(icreate.radius, 0.15);
    EXPECT_DOUBLE_EQ(icreate.length, 0.09);
    EXPECT_EQ(fs::path(icreate.urdf).filename(), "icreate.urdf");
    EXPECT_TRUE(fs::exists(icreate.urdf));
    EXPECT_DOUBLE_EQ(icreate.boundingRadius(2), 0.15);
    EXPECT_TRUE(icreate.rotationInvariant(2));
    EXPECT_DOUBLE_EQ(s.robots[0].maxSpeed, 0.5);

    const RobotGeometry& cart = s.robots[1].geometry;
    EXPECT_EQ(cart.shape, RobotGeometry::Shape::Box);
    EXPECT_EQ(cart.halfExtents, Eigen::Vector3d(0.25, 0.15, 0.2));
    EXPECT_DOUBLE_EQ(cart.boundingRadius(2), std::hypot(0.25, 0.15));
    EXPECT_FALSE(cart.rotationInvariant(2));
    EXPECT_EQ(fs::path(cart.urdf).filename(), "cart.urdf");

    EXPECT_EQ(s.robots[2].geometry.shape, RobotGeometry::Shape::Disc);
    EXPECT_TRUE(s.robots[2].geometry.urdf.empty());
    EXPECT_EQ(s.workspace.polygons.size(), 1u);
}

TEST(ScenarioLoader, FamiliesAcceptUrdfRobots)
{
    const std::string urdf = (kSource / "scenarios" / "robots" / "icreate.urdf").string();
    const std::string path = writeScenario("track_icreate.yaml",
                                           "family:\n"
                                           "  type: track\n"
                                           "  robots: {min: 2, max: 10, default: 6}\n"
                                           "  robot:\n"
                                           "    geometry: {type: urdf, file: " +
                                               urdf +
                                               "}\n"
                                               "    max_speed: 0.7\n");
    const Scenario s = loadScenario(path);
    ASSERT_EQ(s.robots.size(), 6u);
    for (const Robot& r : s.robots)
    {
        EXPECT_EQ(r.geometry.shape, RobotGeometry::Shape::Cylinder);
        EXPECT_DOUBLE_EQ(r.maxSpeed, 0.7);
    }
    const TeamSizeRange range = scenarioTeamSizes(path);
    EXPECT_EQ(range.step, 2);  // the default step of a family of swapping pairs
}

TEST(ScenarioLoader, UrdfCollisionOriginsMustNotMoveTheShape)
{
    const std::string urdf = writeScenario("offset.urdf", R"(<?xml version="1.0"?>
<robot name="offset">
  <link name="base_link">
    <collision>
      <origin xyz="0.1 0 0"/>
      <geometry><sphere radius="0.15"/></geometry>
    </collision>
  </link>
</robot>
)");
    const std::string path = writeScenario("offset.yaml", R"(
dimension: 2
bounds: {min: [0, 0], max: [4, 4]}
robots:
  - {name: a, geometry: {type: urdf, file: offset.urdf}, start: [1, 1, 0], goal: [3, 3, 0]}
)");
    const std::string message = loadError(path);
    EXPECT_NE(message.find(": robots[0].geometry.file: " + urdf), std::string::npos) << message;
    EXPECT_NE(message.find("no x/y offset"), std::string::npos) << message;

    // A sphere collision shape becomes a disc in 2D and a sphere in 3D.
    const std::string sphere = writeScenario("sphere.urdf", R"(<?xml version="1.0"?>
<robot name="ball"><link name="base_link"><collision><geometry><sphere radius="0.2"/></geometry></collision></link></robot>
)");
    const std::string ball2 = writeScenario("ball2.yaml", R"(
dimension: 2
bounds: {min: [0, 0], max: [4, 4]}
robots:
  - {name: a, geometry: {type: urdf, file: sphere.urdf}, start: [1, 1, 0], goal: [3, 3, 0]}
)");
    EXPECT_EQ(loadScenario(ball2).robots[0].geometry.shape, RobotGeometry::Shape::Disc);
    const std::string ball3 = writeScenario("ball3.yaml", R"(
dimension: 3
bounds: {min: [0, 0, 0], max: [4, 4, 4]}
robots:
  - {name: a, geometry: {type: urdf, file: sphere.urdf}, start: [1, 1, 1], goal: [3, 3, 3]}
)");
    const RobotGeometry g = loadScenario(ball3).robots[0].geometry;
    EXPECT_EQ(g.shape, RobotGeometry::Shape::Sphere);
    EXPECT_DOUBLE_EQ(g.radius, 0.2);
    EXPECT_EQ(g.urdf, sphere);
}

TEST(ScenarioLoader, TouchingIsAllowedOverlapIsNot)
{
    // Robots exactly one diameter apart, and a start exactly one radius from a wall, are valid.
    const std::string ok = writeScenario("touching.yaml", R"(
dimension: 2
bounds: {min: [0, 0], max: [4, 4]}
robots:
  - {name: a, geometry: {type: disc, radius: 0.25}, start: [0.25, 1, 0], goal: [3, 3, 0]}
  - {name: b, geometry: {type: disc, radius: 0.25}, start: [0.75, 1, 0], goal: [3, 2.5, 0]}
)");
    EXPECT_NO_THROW(loadScenario(ok));
    const std::string bad = writeScenario("overlapping.yaml", R"(
dimension: 2
bounds: {min: [0, 0], max: [4, 4]}
robots:
  - {name: a, geometry: {type: disc, radius: 0.25}, start: [0.25, 1, 0], goal: [3, 3, 0]}
  - {name: b, geometry: {type: disc, radius: 0.25}, start: [0.74, 1, 0], goal: [3, 2.5, 0]}
)");
    EXPECT_NE(loadError(bad).find(": robots[1].start: overlaps"), std::string::npos) << loadError(bad);
}

TEST(RobotGeometry, BoundingRadiusAndRotationInvariance)
{
    RobotGeometry disc;
    disc.shape = RobotGeometry::Shape::Disc;
    disc.radius = 0.15;
    EXPECT_DOUBLE_EQ(disc.boundingRadius(2), 0.15);
    EXPECT_TRUE(disc.rotationInvariant(2));

    RobotGeometry sphere = disc;
    sphere.shape = RobotGeometry::Shape::Sphere;
    EXPECT_DOUBLE_EQ(sphere.boundingRadius(3), 0.15);
    EXPECT_TRUE(sphere.rotationInvariant(3));

    RobotGeometry cylinder;
    cylinder.shape = RobotGeometry::Shape::Cylinder;
    cylinder.radius = 0.3;
    cylinder.length = 0.8;
    EXPECT_DOUBLE_EQ(cylinder.boundingRadius(2), 0.3);
    EXPECT_DOUBLE_EQ(cylinder.boundingRadius(3), 0.5);
    EXPECT_TRUE(cylinder.rotationInvariant(2));
    EXPECT_FALSE(cylinder.rotationInvariant(3));

    RobotGeometry box;
    box.shape = RobotGeometry::Shape::Box;
    box.halfExtents = Eigen::Vector3d(0.3, 0.4, 1.2);
    EXPECT_DOUBLE_EQ(box.boundingRadius(2), 0.5);
    EXPECT_DOUBLE_EQ(box.boundingRadius(3), 1.3);
    EXPECT_FALSE(box.rotationInvariant(2));
    EXPECT_FALSE(box.rotationInvariant(3));
}

TEST(Reachability, ProvesOnlyRealPaths)
{
    // A wall splits the room except for a gap of width g; a 0.15 m disc passes iff g >= 0.3.
    auto room = [](double gap)
    {
        Scenario s;
        s.dimension = 2;
        s.workspace.dimension = 2;
        s.workspace.bounds = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(4, 2, 0)};
        s.workspace.boxes = {{Eigen::Vector3d(1.9, 0, 0), Eigen::Vector3d(2.1, 1.0 - gap / 2, 0)},
                             {Eigen::Vector3d(1.9, 1.0 + gap / 2, 0), Eigen::Vector3d(2.1, 2, 0)}};
        Robot r;
        r.name = "r";
        r.geometry.radius = 0.15;
        r.start.position = Eigen::Vector3d(0.5, 1.0, 0);
        r.goal.position = Eigen::Vector3d(3.5, 1.0, 0);
        s.robots = {r};
        return s;
    };
    EXPECT_TRUE(verifyReachability(room(0.5))[0]);
    EXPECT_FALSE(verifyReachability(room(0.29))[0]);  // really blocked
    EXPECT_FALSE(verifyReachability(room(0.0))[0]);

    // Same room in 3D: a slab with a square hole.
    Scenario s;
    s.dimension = 3;
    s.workspace.dimension = 3;
    s.workspace.bounds = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(3, 2, 2)};
    const double lo = 0.75, hi = 1.25;  // a 0.5 m hole
    s.workspace.boxes = {{Eigen::Vector3d(1.4, 0, 0), Eigen::Vector3d(1.6, 2, lo)},
                         {Eigen::Vector3d(1.4, 0, hi), Eigen::Vector3d(1.6, 2, 2)},
                         {Eigen::Vector3d(1.4, 0, lo), Eigen::Vector3d(1.6, lo, hi)},
                         {Eigen::Vector3d(1.4, hi, lo), Eigen::Vector3d(1.6, 2, hi)}};
    Robot r;
    r.name = "r";
    r.geometry.shape = RobotGeometry::Shape::Sphere;
    r.geometry.radius = 0.15;
    r.start.position = Eigen::Vector3d(0.5, 1, 1);
    r.goal.position = Eigen::Vector3d(2.5, 1, 1);
    s.robots = {r};
    EXPECT_TRUE(verifyReachability(s)[0]);
    s.robots[0].geometry.radius = 0.26;
    EXPECT_FALSE(verifyReachability(s)[0]);
}

TEST(ScenarioFamilies, GeneratorRejectsBadRequestsDirectly)
{
    FamilySpec spec;
    spec.type = "warehouse";
    spec.robot.geometry.radius = 0.15;
    EXPECT_THROW(generateFamily(spec, 3), FamilyError);  // pairs only
    EXPECT_THROW(generateFamily(spec, 0), FamilyError);
    spec.parameters["aisle_width"] = -1.0;
    try
    {
        generateFamily(spec, 2);
        ADD_FAILURE() << "accepted a negative aisle width";
    }
    catch (const FamilyError& e)
    {
        EXPECT_EQ(e.parameter(), "aisle_width");
    }
    spec.type = "no_such_family";
    EXPECT_THROW(generateFamily(spec, 2), FamilyError);
    EXPECT_EQ(findFamilyType("no_such_family"), nullptr);
    for (const char* name :
         {"hallway_cross", "hallway_flow", "track", "warehouse", "open_cross", "maze_cross_3d"})
        EXPECT_NE(findFamilyType(name), nullptr) << name;
}
