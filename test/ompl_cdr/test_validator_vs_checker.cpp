// Two independent geometry code paths must agree: the validator's exact static tests (polygons, separating
// axes, GJK) and the planner's FCL checker, on random poses that are clearly free or clearly in contact.

#include <gtest/gtest.h>

#include <random>

#include "FoundationTestUtil.h"
#include "ompl_cdr/CollisionChecker.h"
#include "ompl_cdr/PlanValidator.h"

using namespace ompl_cdr;
using namespace ompl_cdr::test;

namespace
{
Eigen::Isometry3d isometry(const Pose& p)
{
    Eigen::Isometry3d tf = Eigen::Isometry3d::Identity();
    tf.linear() = p.orientation.toRotationMatrix();
    tf.translation() = p.position;
    return tf;
}

/// The validator's verdict on a team standing still at \a poses (start = goal = pose).
bool validatorSaysFree(Scenario s, const std::vector<Pose>& poses)
{
    std::vector<RobotPlan> robots;
    for (std::size_t i = 0; i < poses.size(); ++i)
    {
        s.robots[i].start = s.robots[i].goal = poses[i];
        robots.push_back({s.robots[i].name, {{0.0, poses[i]}}});
    }
    const PlanValidator v(s);
    return v.isValid(planOf(s, robots));
}

/// +1 clearly free, -1 clearly in contact, 0 within 0.1 mm of touching (FCL's tolerance: not compared).
int fclVerdict(const Scenario& s, const std::vector<Pose>& poses)
{
    const double eps = 1e-4;
    const CollisionChecker exact(s, 0.0);
    auto grown = exact.inflated(std::vector<double>(s.robots.size(), eps));
    auto shrunk = exact.inflated(std::vector<double>(s.robots.size(), -eps));
    std::vector<Eigen::Isometry3d> tfs;
    for (const Pose& p : poses)
        tfs.push_back(isometry(p));
    if (grown->isValid(tfs))
        return 1;
    if (!shrunk->isValid(tfs))
        return -1;
    return 0;
}

Eigen::Quaterniond randomRotation(std::mt19937& rng)
{
    std::normal_distribution<double> g;
    return Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized();
}
}  // namespace

TEST(FoundationValidatorVsChecker, ThreeDimensionalShapesAgainstBoxes)
{
    Scenario s = room3(6);
    s.workspace.boxes.push_back(aabb({2, 2, 2}, {4, 4, 4}));
    s.workspace.boxes.push_back(aabb({0, 0, 0}, {6, 6, 0.5}));  // a floor slab
    const std::vector<RobotGeometry> shapes = {cylinder(0.2, 1.0), box(0.5, 0.2, 0.1), sphere(0.3)};
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(1.2, 4.8);
    int compared[2] = {0, 0};
    for (const RobotGeometry& g : shapes)
    {
        Scenario one = s;
        one.robots = {robot("r", g, pose3(1, 1, 1), pose3(1, 1, 1))};
        for (int trial = 0; trial < 600; ++trial)
        {
            const Pose p = pose3(u(rng), u(rng), u(rng), randomRotation(rng));
            const int fcl = fclVerdict(one, {p});
            if (fcl == 0)
                continue;
            ASSERT_EQ(validatorSaysFree(one, {p}), fcl > 0) << "trial " << trial;
            ++compared[fcl > 0];
        }
    }
    EXPECT_GT(compared[0], 100);
    EXPECT_GT(compared[1], 100);
}

TEST(FoundationValidatorVsChecker, ThreeDimensionalRobotPairs)
{
    Scenario s = room3(10);
    s.robots = {robot("c", cylinder(0.2, 1.0), pose3(1, 1, 1), pose3(1, 1, 1)),
                robot("b", box(0.5, 0.2, 0.1), pose3(1, 1, 1), pose3(1, 1, 1)),
                robot("s", sphere(0.3), pose3(1, 1, 1), pose3(1, 1, 1))};
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(4.2, 5.8);
    int compared[2] = {0, 0};
    for (int trial = 0; trial < 1500; ++trial)
    {
        std::vector<Pose> poses;
        for (int i = 0; i < 3; ++i)
            poses.push_back(pose3(u(rng), u(rng), u(rng), randomRotation(rng)));
        const int fcl = fclVerdict(s, poses);
        if (fcl == 0)
            continue;
        ASSERT_EQ(validatorSaysFree(s, poses), fcl > 0) << "trial " << trial;
        ++compared[fcl > 0];
    }
    EXPECT_GT(compared[0], 100);
    EXPECT_GT(compared[1], 100);
}

TEST(FoundationValidatorVsChecker, TwoDimensionalBoxesAndPolygons)
{
    Scenario s = room2(6, 6);
    skeleton::Polygon star;  // a non-convex obstacle
    for (int k = 0; k < 10; ++k)
    {
        const double a = k * M_PI / 5, r = k % 2 == 0 ? 1.5 : 0.6;
        star.vertices.emplace_back(3 + r * std::cos(a), 3 + r * std::sin(a));
    }
    s.workspace.polygons.push_back(star);
    s.workspace.boxes.push_back(aabb({0, 0, 0}, {1, 6, 0}));
    s.robots = {robot("b", box(0.4, 0.1), pose2(1, 1), pose2(1, 1)),
                robot("d", disc(0.25), pose2(1, 1), pose2(1, 1)),
                robot("b2", box(0.3, 0.2), pose2(1, 1), pose2(1, 1))};
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(1.0, 5.0), yaw(-M_PI, M_PI);
    int compared[2] = {0, 0};
    for (int trial = 0; trial < 1500; ++trial)
    {
        std::vector<Pose> poses;
        for (int i = 0; i < 3; ++i)
            poses.push_back(pose2(u(rng), u(rng), yaw(rng)));
        const int fcl = fclVerdict(s, poses);
        if (fcl == 0)
            continue;
        ASSERT_EQ(validatorSaysFree(s, poses), fcl > 0) << "trial " << trial;
        ++compared[fcl > 0];
    }
    EXPECT_GT(compared[0], 100);
    EXPECT_GT(compared[1], 100);
}

TEST(FoundationValidatorVsChecker, HugeObstaclesAgreeWithTheValidator)
{
    // Issue 11: a box reaching to x = 1e30 made FCL miss contacts the validator caught (its centre and half
    // extents round off the robot's offset), one reaching to 1e308 crashed FCL's AABB tree. The checker
    // clips obstacles to the bounds grown by more than any robot, so the magnitude no longer matters.
    for (const double far : {5.0, 1e30, 1e308})
    {
        SCOPED_TRACE(far);
        Scenario s = room2(6, 6);
        s.workspace.boxes.push_back(aabb({2, 2, 0}, {far, 3, 0}));
        skeleton::Polygon sliver;  // a thin triangle reaching far out of the bounds
        sliver.vertices = {{3, 4}, {std::min(far, 1e9), 4.5}, {3, 5}};
        s.workspace.polygons.push_back(sliver);
        s.robots = {robot("d", disc(0.25), pose2(1, 1), pose2(1, 1)),
                    robot("b", box(0.4, 0.1), pose2(1, 1), pose2(1, 1))};
        std::mt19937 rng(5);
        std::uniform_real_distribution<double> u(0.5, 5.5), yaw(-M_PI, M_PI);
        int compared[2] = {0, 0};
        for (int trial = 0; trial < 600; ++trial)
        {
            const std::vector<Pose> poses{pose2(u(rng), u(rng), yaw(rng)), pose2(u(rng), u(rng), yaw(rng))};
            const int fcl = fclVerdict(s, poses);
            if (fcl == 0)
                continue;
            ASSERT_EQ(validatorSaysFree(s, poses), fcl > 0) << "trial " << trial;
            ++compared[fcl > 0];
        }
        EXPECT_GT(compared[0], 50);
        EXPECT_GT(compared[1], 50);
        // A swept disc through the box, beyond its left end, is caught.
        const CollisionChecker checker(s, 0.0);
        EXPECT_FALSE(checker.sweptFree(0, {1.0, 1.0, 0.0}, {5.0, 2.5, 0.0}));
        EXPECT_TRUE(checker.sweptFree(0, {0.5, 1.0, 0.0}, {5.5, 1.0, 0.0}));
    }
}
