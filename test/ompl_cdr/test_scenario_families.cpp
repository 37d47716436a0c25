// The shipped scenarios: every listed team size loads with valid, distinct, reachable starts and goals,
// and each environment has the geometry docs/scenarios.md promises.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "ompl_cdr/ScenarioLoader.h"
#include "ompl_cdr/ScenarioValidation.h"

namespace fs = std::filesystem;
using namespace ompl_cdr;

namespace
{
constexpr double kRadius = 0.15;

std::string scenarioPath(const std::string& name)
{
    return (fs::path(OMPL_CDR_SOURCE_DIR) / "scenarios" / (name + ".yaml")).string();
}

/// Loads \a name with \a n robots and checks what every instance must satisfy.
Scenario loadChecked(const std::string& name, int n)
{
    SCOPED_TRACE(name + " N=" + std::to_string(n));
    Scenario s;
    EXPECT_NO_THROW(s = loadScenario(scenarioPath(name), n));
    EXPECT_EQ(static_cast<int>(s.robots.size()), n);
    EXPECT_EQ(s.workspace.dimension, s.dimension);
    EXPECT_FALSE(findStartGoalIssue(s).has_value());
    std::set<std::string> names;
    for (const Robot& r : s.robots)
    {
        names.insert(r.name);
        EXPECT_DOUBLE_EQ(r.geometry.boundingRadius(s.dimension), kRadius) << r.name;
        EXPECT_GT((r.start.position - r.goal.position).norm(), 1.0) << r.name << " has nothing to do";
    }
    EXPECT_EQ(names.size(), s.robots.size()) << "robot names are not distinct";
    // Distinct starts and distinct goals, with room for the robots' bodies.
    for (std::size_t i = 0; i < s.robots.size(); ++i)
        for (std::size_t j = 0; j < i; ++j)
        {
            EXPECT_GE((s.robots[i].start.position - s.robots[j].start.position).norm(), 2 * kRadius);
            EXPECT_GE((s.robots[i].goal.position - s.robots[j].goal.position).norm(), 2 * kRadius);
        }
    const std::vector<bool> reachable = verifyReachability(s);
    for (std::size_t i = 0; i < s.robots.size(); ++i)
        EXPECT_TRUE(reachable[i]) << s.robots[i].name << "'s goal is not proven reachable";
    return s;
}

/// Every goal of the team is some robot's start: the team swaps places.
void expectSwap(const Scenario& s)
{
    for (const Robot& r : s.robots)
    {
        const bool found = std::any_of(s.robots.begin(), s.robots.end(),
                                       [&](const Robot& other)
                                       { return (other.start.position - r.goal.position).norm() < 1e-9; });
        EXPECT_TRUE(found) << r.name << "'s goal is nobody's start";
    }
}

bool touches(const skeleton::Box& a, const skeleton::Box& b)
{
    for (int i = 0; i < 3; ++i)
        if (a.max[i] < b.min[i] - 1e-9 || b.max[i] < a.min[i] - 1e-9)
            return false;
    return true;
}

bool touchesBoundary(const skeleton::Box& box, const skeleton::Box& bounds)
{
    for (int i = 0; i < 3; ++i)
        if (std::abs(box.min[i] - bounds.min[i]) < 1e-9 || std::abs(box.max[i] - bounds.max[i]) < 1e-9)
            return true;
    return false;
}
}  // namespace

TEST(ShippedScenarios, TeamSizeRangesAreAsDocumented)
{
    struct Expected
    {
        const char* name;
        TeamSizeRange range;
    };
    for (const Expected& e : std::vector<Expected>{{"inlet", {2, 2, 1, 2}},
                                                   {"mixed_team", {3, 3, 1, 3}},
                                                   {"hallway_cross", {2, 16, 2, 2}},
                                                   {"hallway_flow", {2, 16, 1, 2}},
                                                   {"track", {2, 256, 2, 2}},
                                                   {"warehouse_1m", {2, 256, 2, 2}},
                                                   {"warehouse_2m", {2, 256, 2, 2}},
                                                   {"warehouse_4m", {2, 256, 2, 2}},
                                                   {"open_cross", {2, 64, 1, 2}},
                                                   {"maze_cross_3d", {2, 18, 2, 2}}})
    {
        const TeamSizeRange r = scenarioTeamSizes(scenarioPath(e.name));
        EXPECT_EQ(r.min, e.range.min) << e.name;
        EXPECT_EQ(r.max, e.range.max) << e.name;
        EXPECT_EQ(r.step, e.range.step) << e.name;
        EXPECT_EQ(r.defaultSize, e.range.defaultSize) << e.name;
        // Loading without a team size gives the default.
        EXPECT_EQ(static_cast<int>(loadScenario(scenarioPath(e.name)).robots.size()), e.range.defaultSize);
    }
}

TEST(ShippedScenarios, InletHasTheAuthorsGeometry)
{
    const Scenario s = loadChecked("inlet", 2);
    EXPECT_EQ(s.dimension, 2);
    EXPECT_EQ(s.workspace.bounds.min.head<2>(), Eigen::Vector2d(-6.25, -2.0));
    EXPECT_EQ(s.workspace.bounds.max.head<2>(), Eigen::Vector2d(6.25, 1.5));
    ASSERT_EQ(s.workspace.boxes.size(), 2u);
    EXPECT_EQ(s.workspace.boxes[0].min.head<2>(), Eigen::Vector2d(-6.25, -2.0));
    EXPECT_EQ(s.workspace.boxes[0].max.head<2>(), Eigen::Vector2d(-0.25, 1.0));
    EXPECT_EQ(s.workspace.boxes[1].min.head<2>(), Eigen::Vector2d(0.25, -2.0));
    EXPECT_EQ(s.workspace.boxes[1].max.head<2>(), Eigen::Vector2d(6.25, 1.0));
    EXPECT_TRUE(s.workspace.polygons.empty());
    EXPECT_EQ(s.robots[0].start.position.head<2>(), Eigen::Vector2d(-6, 1.25));
    EXPECT_EQ(s.robots[0].goal.position.head<2>(), Eigen::Vector2d(6, 1.25));
    EXPECT_EQ(s.robots[1].start.position.head<2>(), Eigen::Vector2d(6, 1.25));
    EXPECT_EQ(s.robots[1].goal.position.head<2>(), Eigen::Vector2d(-6, 1.25));
    // Single file: the corridor and the inlet are too narrow for two robots side by side.
    EXPECT_LT(s.workspace.clearance(Eigen::Vector3d(-3, 1.25, 0)), 2 * kRadius);
    EXPECT_LT(s.workspace.clearance(Eigen::Vector3d(0, -1, 0)), 2 * kRadius);
    EXPECT_GE(s.workspace.clearance(Eigen::Vector3d(0, -1, 0)), kRadius);
}

TEST(ShippedScenarios, HallwaysAreSingleFileBetweenBays)
{
    for (const char* name : {"hallway_cross", "hallway_flow"})
    {
        const bool cross = std::string(name) == "hallway_cross";
        const std::vector<int> sizes =
            cross ? std::vector<int>{2, 4, 6, 8, 16} : std::vector<int>{2, 3, 4, 5, 6, 7, 8, 16};
        double previousWidth = 0.0;
        for (int n : sizes)
        {
            SCOPED_TRACE(std::string(name) + " N=" + std::to_string(n));
            const Scenario s = loadChecked(name, n);
            // The tunnel: 0.5 m wide, 8 m long, centred on the origin.
            for (double x : {-3.9, -2.0, 0.0, 2.0, 3.9})
            {
                EXPECT_NEAR(s.workspace.clearance(Eigen::Vector3d(x, 0, 0)), 0.25, 1e-9);
                EXPECT_FALSE(s.workspace.isFree(Eigen::Vector3d(x, 0.3, 0)));
            }
            EXPECT_GT(s.workspace.clearance(Eigen::Vector3d(4.3, 0, 0)), 2 * kRadius);
            // Everybody starts and ends in a bay, and has to pass the tunnel.
            for (const Robot& r : s.robots)
            {
                EXPECT_GT(std::abs(r.start.position.x()), 4.0 + kRadius) << r.name;
                EXPECT_GT(std::abs(r.goal.position.x()), 4.0 + kRadius) << r.name;
                EXPECT_LT(r.start.position.x() * r.goal.position.x(), 0.0) << r.name;
                if (!cross)
                {
                    EXPECT_LT(r.start.position.x(), 0.0) << r.name;
                }
            }
            if (cross)
                expectSwap(s);
            // Each bay holds the whole team at once, with at least a free slot row of room.
            const double bayArea = (s.workspace.bounds.max.x() - 4.0) *
                                   (s.workspace.bounds.max.y() - s.workspace.bounds.min.y());
            EXPECT_GT(bayArea, n * 4 * (2 * kRadius) * (2 * kRadius));
            const double width = s.workspace.bounds.max.x() - s.workspace.bounds.min.x();
            EXPECT_GE(width, previousWidth);
            previousWidth = width;
        }
    }
}

TEST(ShippedScenarios, TrackIsASingleFileRingGrowingWithTheTeam)
{
    double previousLength = 0.0;
    for (int n : {2, 4, 6, 10, 32, 64, 100, 128, 256})
    {
        SCOPED_TRACE("track N=" + std::to_string(n));
        const Scenario s = loadChecked("track", n);
        ASSERT_EQ(s.workspace.boxes.size(), 1u);
        const skeleton::Box& centre = s.workspace.boxes[0];
        const skeleton::Box& bounds = s.workspace.bounds;
        // A ring of one corridor width on all four sides of the central block, too narrow to overtake.
        for (int axis : {0, 1})
        {
            EXPECT_NEAR(centre.min[axis] - bounds.min[axis], 0.5, 1e-9);
            EXPECT_NEAR(bounds.max[axis] - centre.max[axis], 0.5, 1e-9);
        }
        for (const Robot& r : s.robots)
        {
            EXPECT_LT(s.workspace.clearance(r.start.position), 2 * kRadius);
            // Half a turn of the whole team: each goal is the start reflected through the centre.
            EXPECT_NEAR((r.goal.position + r.start.position).norm(), 0.0, 1e-9) << r.name;
            EXPECT_GT(std::abs(r.start.position.y()), centre.max.y()) << r.name << " is not on a straight";
        }
        expectSwap(s);
        const double length = bounds.max.x() - bounds.min.x();
        EXPECT_GT(length, previousLength);
        previousLength = length;
    }
}

TEST(ShippedScenarios, WarehousesHaveOneAislePerPairAndACrossAisle)
{
    for (double aisle : {1.0, 2.0, 4.0})
    {
        const std::string name = "warehouse_" + std::to_string(static_cast<int>(aisle)) + "m";
        for (int n : {2, 4, 6, 16, 64, 128})
        {
            SCOPED_TRACE(name + " N=" + std::to_string(n));
            const Scenario s = loadChecked(name, n);
            const int aisles = n / 2;
            // Two shelf blocks (above and below the cross aisle) on each side of every aisle.
            EXPECT_EQ(static_cast<int>(s.workspace.boxes.size()), 2 * (aisles + 1));
            for (const Robot& r : s.robots)
            {
                // Swaps with the robot aligned with it vertically, through its aisle of the given width.
                EXPECT_DOUBLE_EQ(r.goal.position.x(), r.start.position.x()) << r.name;
                EXPECT_DOUBLE_EQ(r.goal.position.y(), -r.start.position.y()) << r.name;
                const Eigen::Vector3d inAisle(r.start.position.x(), aisle / 2 + 2.0, 0.0);
                EXPECT_NEAR(s.workspace.clearance(inAisle), aisle / 2, 1e-9) << r.name;
                // The cross aisle at y = 0 runs through the 1 m shelf column beside the aisle.
                const Eigen::Vector3d crossAisle(r.start.position.x() + aisle / 2 + 0.5, 0.0, 0.0);
                if (crossAisle.x() < s.workspace.bounds.max.x() - 1.0)
                {
                    EXPECT_NEAR(s.workspace.clearance(crossAisle), aisle / 2, 1e-9) << r.name;
                }
                EXPECT_GT(s.workspace.clearance(crossAisle), kRadius) << r.name;
            }
            expectSwap(s);
        }
    }
}

TEST(ShippedScenarios, OpenCrossIsEmptyAndCrossesAtRightAngles)
{
    for (int n : {2, 3, 4, 6, 8, 16, 31, 32, 64})
    {
        SCOPED_TRACE("open_cross N=" + std::to_string(n));
        const Scenario s = loadChecked("open_cross", n);
        EXPECT_TRUE(s.workspace.boxes.empty());
        EXPECT_TRUE(s.workspace.polygons.empty());
        int horizontal = 0, vertical = 0;
        for (const Robot& r : s.robots)
        {
            const Eigen::Vector3d d = r.goal.position - r.start.position;
            if (d.x() > 0 && d.y() == 0)
                ++horizontal;  // left to right
            else if (d.x() == 0 && d.y() < 0)
                ++vertical;  // top to bottom
            else
                ADD_FAILURE() << r.name << " does not cross straight left-right or top-bottom";
        }
        EXPECT_EQ(horizontal, (n + 1) / 2);
        EXPECT_EQ(vertical, n / 2);
    }
}

TEST(ShippedScenarios, MazeCrossIsOneConnectedSingleFileTunnel)
{
    for (int n : {2, 4, 6, 12, 18})
    {
        SCOPED_TRACE("maze_cross_3d N=" + std::to_string(n));
        const Scenario s = loadChecked("maze_cross_3d", n);
        EXPECT_EQ(s.dimension, 3);
        expectSwap(s);
        for (const Robot& r : s.robots)
            EXPECT_EQ(r.geometry.shape, RobotGeometry::Shape::Sphere);
    }
    const Scenario s = loadScenario(scenarioPath("maze_cross_3d"), 6);
    const skeleton::Workspace& ws = s.workspace;
    const auto& boxes = ws.boxes;
    ASSERT_FALSE(boxes.empty());

    // Boxes lie inside the bounds, do not overlap, and every one is attached to the boundary through
    // a chain of touching boxes: no floating obstacle, so no inner void in the free space.
    double blockMinX = ws.bounds.max.x(), blockMaxX = ws.bounds.min.x();
    for (std::size_t i = 0; i < boxes.size(); ++i)
    {
        for (int a = 0; a < 3; ++a)
        {
            EXPECT_GE(boxes[i].min[a], ws.bounds.min[a]);
            EXPECT_LE(boxes[i].max[a], ws.bounds.max[a]);
        }
        blockMinX = std::min(blockMinX, boxes[i].min.x());
        blockMaxX = std::max(blockMaxX, boxes[i].max.x());
        for (std::size_t j = 0; j < i; ++j)
        {
            double overlap = 1.0;
            for (int a = 0; a < 3; ++a)
                overlap *= std::max(0.0, std::min(boxes[i].max[a], boxes[j].max[a]) -
                                             std::max(boxes[i].min[a], boxes[j].min[a]));
            EXPECT_LT(overlap, 1e-12) << "boxes " << i << " and " << j << " overlap";
        }
    }
    std::vector<bool> attached(boxes.size(), false);
    std::vector<std::size_t> stack;
    for (std::size_t i = 0; i < boxes.size(); ++i)
        if (touchesBoundary(boxes[i], ws.bounds))
        {
            attached[i] = true;
            stack.push_back(i);
        }
    while (!stack.empty())
    {
        const std::size_t i = stack.back();
        stack.pop_back();
        for (std::size_t j = 0; j < boxes.size(); ++j)
            if (!attached[j] && touches(boxes[i], boxes[j]))
            {
                attached[j] = true;
                stack.push_back(j);
            }
    }
    for (std::size_t i = 0; i < boxes.size(); ++i)
        EXPECT_TRUE(attached[i]) << "box " << i << " floats";

    // The free space is one connected region: flood the lattice of points with clearance >= 0.1 m.
    const double h = 0.125;
    const Eigen::Vector3d size = ws.bounds.max - ws.bounds.min;
    const int nx = static_cast<int>(std::round(size.x() / h)),
              ny = static_cast<int>(std::round(size.y() / h)),
              nz = static_cast<int>(std::round(size.z() / h));
    auto at = [&](int i, int j, int k) -> Eigen::Vector3d
    { return ws.bounds.min + h * Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5); };
    std::vector<int> label(static_cast<std::size_t>(nx * ny * nz), -1);
    auto index = [&](int i, int j, int k) { return static_cast<std::size_t>((k * ny + j) * nx + i); };
    int freeCount = 0, components = 0;
    double maxClearanceInBlock = 0.0;
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i)
            {
                const Eigen::Vector3d p = at(i, j, k);
                const double c = ws.clearance(p);
                if (c >= 0.1)
                {
                    label[index(i, j, k)] = 0;
                    ++freeCount;
                }
                if (p.x() > blockMinX + 2 * kRadius && p.x() < blockMaxX - 2 * kRadius)
                    maxClearanceInBlock = std::max(maxClearanceInBlock, c);
            }
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i)
            {
                if (label[index(i, j, k)] != 0)
                    continue;
                ++components;
                std::vector<std::array<int, 3>> queue{{i, j, k}};
                label[index(i, j, k)] = components;
                while (!queue.empty())
                {
                    const auto c = queue.back();
                    queue.pop_back();
                    const int d[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
                    for (const auto& o : d)
                    {
                        const int a = c[0] + o[0], b = c[1] + o[1], e = c[2] + o[2];
                        if (a < 0 || b < 0 || e < 0 || a >= nx || b >= ny || e >= nz ||
                            label[index(a, b, e)] != 0)
                            continue;
                        label[index(a, b, e)] = components;
                        queue.push_back({a, b, e});
                    }
                }
            }
    EXPECT_GT(freeCount, 1000);
    EXPECT_EQ(components, 1);
    // Inside the maze block nowhere is wide enough for two robots to pass each other.
    EXPECT_LT(maxClearanceInBlock, 2 * kRadius);
    EXPECT_GE(maxClearanceInBlock, kRadius);
    // Starts in the left bay go to the right bay and vice versa: everyone crosses the maze.
    for (const Robot& r : s.robots)
    {
        EXPECT_TRUE(r.start.position.x() < blockMinX || r.start.position.x() > blockMaxX);
        EXPECT_LT(r.start.position.x() * r.goal.position.x(), 0.0);
    }
}

TEST(ShippedScenarios, MixedTeamWithUrdfRobotsIsValid)
{
    const Scenario s = loadScenario(scenarioPath("mixed_team"));
    EXPECT_FALSE(findStartGoalIssue(s).has_value());
    for (bool ok : verifyReachability(s))
        EXPECT_TRUE(ok);
}
