// Validity of composite states (robot-obstacle, robot-robot, bounds) in 2D and 3D, and of motions.

#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>
#include <ompl/util/RandomNumbers.h>
#include <random>

#include "FoundationTestUtil.h"
#include "ompl_cdr/CollisionChecker.h"
#include "ompl_cdr/MultiRobotMotionValidator.h"
#include "ompl_cdr/ProblemFactory.h"

using namespace ompl_cdr;
using namespace ompl_cdr::test;

namespace
{
Eigen::Isometry3d at(double x, double y, double yaw = 0.0)
{
    Eigen::Isometry3d tf = Eigen::Isometry3d::Identity();
    tf.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    tf.translation() = Eigen::Vector3d(x, y, 0.0);
    return tf;
}

Eigen::Isometry3d at3(double x, double y, double z,
                      const Eigen::Quaterniond& q = Eigen::Quaterniond::Identity())
{
    Eigen::Isometry3d tf = Eigen::Isometry3d::Identity();
    tf.linear() = q.toRotationMatrix();
    tf.translation() = Eigen::Vector3d(x, y, z);
    return tf;
}

/// 10 x 10 room, a box [4,6]^2 and an L-shaped (non-convex) polygon; discs r = 0.2 and a 1.0 x 0.2 box robot.
Scenario cluttered2()
{
    Scenario s = room2(10, 10);
    s.workspace.boxes.push_back(aabb({4, 4, 0}, {6, 6, 0}));
    skeleton::Polygon l;
    l.vertices = {{7, 1}, {9, 1}, {9, 2}, {8, 2}, {8, 4}, {7, 4}};
    s.workspace.polygons.push_back(l);
    s.robots.push_back(robot("d0", disc(0.2), pose2(1, 1), pose2(9, 9)));
    s.robots.push_back(robot("d1", disc(0.2), pose2(2, 2), pose2(8, 8)));
    s.robots.push_back(robot("b0", box(0.5, 0.1), pose2(1, 8), pose2(3, 8)));
    return s;
}
}  // namespace

TEST(FoundationCollisionChecker, FreeAndCollidingStates2D)
{
    const Scenario s = cluttered2();
    CollisionChecker c(s, 0.0);
    ASSERT_EQ(c.robotCount(), 3u);
    EXPECT_TRUE(c.isSphere(0));
    EXPECT_FALSE(c.isSphere(2));
    EXPECT_FALSE(c.allSpheres());

    EXPECT_TRUE(c.isValid({at(1, 1), at(2, 2), at(1, 8)}));
    // robot vs box obstacle: 0.15 from the face collides, 0.25 does not
    EXPECT_FALSE(c.isValid({at(3.85, 5), at(2, 2), at(1, 8)}));
    EXPECT_TRUE(c.isValid({at(3.75, 5), at(2, 2), at(1, 8)}));
    // robot vs non-convex polygon: inside one arm collides, inside the notch does not
    EXPECT_FALSE(c.robotValid(0, at(7.5, 3)));
    EXPECT_TRUE(c.robotValid(0, at(8.5, 3)));
    EXPECT_FALSE(c.robotValid(0, at(8.5, 2.15)));  // 0.15 above the notch floor
    EXPECT_TRUE(c.robotValid(0, at(8.5, 2.25)));
    // robot vs robot
    EXPECT_FALSE(c.isValid({at(1, 1), at(1.35, 1), at(1, 8)}));
    EXPECT_TRUE(c.isValid({at(1, 1), at(1.45, 1), at(1, 8)}));
    // bounds
    EXPECT_FALSE(c.isValid({at(0.1, 5), at(2, 2), at(1, 8)}));
    // the box robot: its long side reaches 0.5 along its yaw
    EXPECT_TRUE(c.robotValid(2, at(3.45, 5, 0.0)));
    EXPECT_FALSE(c.robotValid(2, at(3.55, 5, 0.0)));
    EXPECT_TRUE(c.robotValid(2, at(3.55, 5, M_PI / 2)));
    EXPECT_FALSE(c.robotValid(2, at(0.4, 8, 0.0)));  // sticks out of the room
    EXPECT_TRUE(c.robotValid(2, at(0.4, 8, M_PI / 2)));
    // box robot vs disc robot
    EXPECT_FALSE(c.isValid({at(1.65, 8), at(2, 2), at(1, 8)}));
    EXPECT_TRUE(c.isValid({at(1.75, 8), at(2, 2), at(1, 8)}));
    EXPECT_TRUE(c.isValid({at(1, 8.35), at(2, 2), at(1, 8)}));
    EXPECT_FALSE(c.isValid({at(1, 8.25), at(2, 2), at(1, 8)}));
}

TEST(FoundationCollisionChecker, SafetyMarginGrowsRobots)
{
    const Scenario s = cluttered2();
    CollisionChecker tight(s, 0.0), grown(s, 0.01);
    EXPECT_TRUE(tight.robotValid(0, at(3.795, 5)));
    EXPECT_FALSE(grown.robotValid(0, at(3.795, 5)));
    auto inflated = tight.inflated({0.1, 0.0, 0.0});
    EXPECT_FALSE(inflated->robotValid(0, at(3.75, 5)));
    EXPECT_TRUE(inflated->robotValid(1, at(3.75, 5)));
    EXPECT_DOUBLE_EQ(inflated->growth(0), 0.1);
}

TEST(FoundationCollisionChecker, SpatialHashAgreesWithAllPairs)
{
    // 24 robots (enough for the hash) in a 7 x 7 corner: many near misses and contacts, checked by the
    // spatial hash and by brute force.
    Scenario s = room2(10, 10);
    constexpr int n = 24;
    for (int i = 0; i < n; ++i)
        s.robots.push_back(robot("r" + std::to_string(i), i % 4 == 3 ? box(0.3, 0.1) : disc(0.1 + 0.005 * i),
                                 pose2(1, 1), pose2(9, 9)));
    CollisionChecker c(s, 0.0);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0.5, 7.5), yaw(-M_PI, M_PI);
    int valid = 0, invalid = 0;
    for (int trial = 0; trial < 3000; ++trial)
    {
        std::vector<Eigen::Isometry3d> poses;
        for (int i = 0; i < n; ++i)
            poses.push_back(at(u(rng), u(rng), yaw(rng)));
        bool expected = true;
        for (int a = 0; a < n && expected; ++a)
        {
            expected = c.robotValid(a, poses[a]);
            for (int b = a + 1; b < n && expected; ++b)
                expected = c.pairFree(a, poses[a], b, poses[b]);
        }
        ASSERT_EQ(c.isValid(poses), expected) << "trial " << trial;
        (expected ? valid : invalid)++;
    }
    EXPECT_GT(valid, 20);
    EXPECT_GT(invalid, 20);
}

TEST(FoundationCollisionChecker, FreeAndCollidingStates3D)
{
    Scenario s = room3(5);
    s.workspace.boxes.push_back(aabb({2, 2, 2}, {3, 3, 3}));
    s.robots.push_back(robot("s0", sphere(0.3), pose3(1, 1, 1), pose3(4, 4, 4)));
    s.robots.push_back(robot("s1", sphere(0.3), pose3(4, 4, 4), pose3(1, 1, 1)));
    s.robots.push_back(robot("b0", box(0.5, 0.1, 0.1), pose3(1, 4, 1), pose3(4, 1, 4)));
    s.robots.push_back(robot("c0", cylinder(0.1, 1.0), pose3(4, 1, 1), pose3(1, 4, 4)));
    CollisionChecker c(s, 0.0);
    const auto free = std::vector<Eigen::Isometry3d>{at3(1, 1, 1), at3(4, 4, 4), at3(1, 4, 1), at3(4, 1, 1)};
    EXPECT_TRUE(c.isValid(free));
    EXPECT_FALSE(c.robotValid(0, at3(2.5, 2.5, 1.75)));
    EXPECT_TRUE(c.robotValid(0, at3(2.5, 2.5, 1.65)));
    // corner of the obstacle: distance from (1.8,1.8,1.8) to (2,2,2) is 0.346 > 0.3
    EXPECT_TRUE(c.robotValid(0, at3(1.8, 1.8, 1.8)));
    EXPECT_FALSE(c.robotValid(0, at3(1.85, 1.85, 1.85)));
    EXPECT_FALSE(c.robotValid(0, at3(0.2, 1, 1)));  // out of bounds
    // sphere vs sphere
    EXPECT_FALSE(c.pairFree(0, at3(1, 1, 1), 1, at3(1.55, 1, 1)));
    EXPECT_TRUE(c.pairFree(0, at3(1, 1, 1), 1, at3(1.65, 1, 1)));
    // the box robot's long axis along x reaches 0.5; turned to z it reaches 0.1 in x
    EXPECT_FALSE(c.robotValid(2, at3(1.55, 2.5, 2.5)));
    const Eigen::Quaterniond up(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()));
    EXPECT_TRUE(c.robotValid(2, at3(1.85, 2.5, 2.5, up)));
    // the cylinder (axis z, half length 0.5) below the obstacle
    EXPECT_FALSE(c.robotValid(3, at3(2.5, 2.5, 1.55)));
    EXPECT_TRUE(c.robotValid(3, at3(2.5, 2.5, 1.45)));
    // box robot vs cylinder robot, side by side
    EXPECT_FALSE(c.pairFree(2, at3(1, 1, 4), 3, at3(1.55, 1, 4)));
    EXPECT_TRUE(c.pairFree(2, at3(1, 1, 4), 3, at3(1.65, 1, 4)));
}

TEST(FoundationCollisionChecker, ExactMotionsCatchWhatEndpointsMiss)
{
    Scenario s = room2(10, 10);
    s.workspace.boxes.push_back(aabb({4, 4, 0}, {6, 6, 0}));
    s.robots.push_back(robot("a", disc(0.2), pose2(1, 5), pose2(9, 5)));
    s.robots.push_back(robot("b", disc(0.2), pose2(3.25, 5.39), pose2(1.25, 5.39)));
    CollisionChecker c(s, 0.0);
    using V = Eigen::Vector3d;
    // through the box, both ends free
    EXPECT_FALSE(c.sweptFree(0, V(3, 5, 0), V(7, 5, 0)));
    EXPECT_TRUE(c.sweptFree(0, V(3, 3.7, 0), V(7, 3.7, 0)));
    // grazing the box corner by 0.1 mm
    const double off = 0.1999 * std::sqrt(2.0);
    EXPECT_FALSE(c.sweptFree(0, V(3.5, 4.5 - off, 0), V(4.5 - off, 3.5, 0)));
    // two robots passing side by side, 0.39 apart (< 0.4): contact only between the ends
    EXPECT_FALSE(c.sweptPairFree(0, V(1, 5, 0), V(3, 5, 0), 1, V(3.25, 5.39, 0), V(1.25, 5.39, 0)));
    EXPECT_TRUE(c.sweptPairFree(0, V(1, 5, 0), V(3, 5, 0), 1, V(3.25, 5.45, 0), V(1.25, 5.45, 0)));
    EXPECT_FALSE(c.isMotionValid({V(1, 2, 0), V(3.25, 2.39, 0)}, {V(3, 2, 0), V(1.25, 2.39, 0)}));
    EXPECT_TRUE(c.isMotionValid({V(1, 2, 0), V(3.25, 2.45, 0)}, {V(3, 2, 0), V(1.25, 2.45, 0)}));
}

TEST(FoundationCollisionChecker, MotionValidatorExactAndInflatedDiscrete)
{
    // The side-by-side pass above, through OMPL: exact mode and discrete mode at a coarse 0.5 m
    // resolution (where plain discrete checking would miss it) both reject it.
    Scenario s = room2(10, 10);
    s.robots.push_back(robot("a", disc(0.2), pose2(1, 2), pose2(3, 2)));
    s.robots.push_back(robot("b", disc(0.2), pose2(3.25, 2.39), pose2(1.25, 2.39)));
    for (auto mode : {MultiRobotMotionValidator::Mode::Auto, MultiRobotMotionValidator::Mode::Discrete})
    {
        ProblemOptions o;
        o.resolution = 0.5;
        o.motionCheck = mode;
        auto p = ProblemFactory::create(s, o);
        EXPECT_EQ(p->motionValidator()->exact(), mode == MultiRobotMotionValidator::Mode::Auto);
        ompl::base::ScopedState<> a(p->space()), b(p->space());
        p->space()->setStartState(a.get(), s);
        p->space()->setGoalState(b.get(), s);
        const auto& si = p->spaceInformation();
        EXPECT_TRUE(si->isValid(a.get()));
        EXPECT_TRUE(si->isValid(b.get()));
        EXPECT_FALSE(si->checkMotion(a.get(), b.get()));
        std::pair<ompl::base::State*, double> last{si->allocState(), -1.0};
        EXPECT_FALSE(si->checkMotion(a.get(), b.get(), last));
        EXPECT_GE(last.second, 0.0);
        EXPECT_LT(last.second, 0.5625);  // they touch first at t ~ 0.5625 - 0.026
        EXPECT_TRUE(si->isValid(last.first));
        si->freeState(last.first);
        // the same pass 0.8 apart is fine (also for the grown robots of discrete mode)
        p->space()->setPose(a.get(), 1, pose2(3.25, 2.8));
        p->space()->setPose(b.get(), 1, pose2(1.25, 2.8));
        EXPECT_TRUE(si->checkMotion(a.get(), b.get()));
    }
}

TEST(FoundationCollisionChecker, DiscreteModeChecksRotation)
{
    // A 1.0 x 0.2 box turning a quarter turn next to a wall: both ends fit, the sweep does not.
    Scenario s = room2(10, 10);
    s.workspace.boxes.push_back(aabb({5.3, 0, 0}, {6, 10, 0}));
    s.robots.push_back(robot("b", box(0.5, 0.1), pose2(5.0, 5, M_PI / 2), pose2(4.7, 5, 0.0)));
    auto p = ProblemFactory::create(s, {});
    EXPECT_FALSE(p->motionValidator()->exact());
    ompl::base::ScopedState<> a(p->space()), b(p->space());
    p->space()->setPose(a.get(), 0, pose2(5.0, 5, M_PI / 2));
    p->space()->setPose(b.get(), 0, pose2(5.0, 5, 0.0));
    EXPECT_TRUE(p->spaceInformation()->isValid(a.get()));
    EXPECT_FALSE(p->spaceInformation()->isValid(b.get()));
    p->space()->setPose(b.get(), 0, pose2(4.7, 5, 0.0));
    EXPECT_TRUE(p->spaceInformation()->isValid(b.get()));
    // Translating and turning together: the box reaches at most x = 5.18 on the way (5.21 grown).
    p->space()->setPose(a.get(), 0, pose2(4.9, 5, M_PI / 2));
    p->space()->setPose(b.get(), 0, pose2(4.6, 5, 0.0));
    EXPECT_TRUE(p->spaceInformation()->checkMotion(a.get(), b.get()));
    p->space()->setPose(b.get(), 0, pose2(4.75, 5, 0.0));
    p->space()->setPose(a.get(), 0, pose2(5.15, 5, M_PI / 2));
    EXPECT_TRUE(p->spaceInformation()->isValid(a.get()));
    EXPECT_TRUE(p->spaceInformation()->isValid(b.get()));
    // both ends fit, but on the way the box reaches x = 5.375 > 5.3
    EXPECT_FALSE(p->spaceInformation()->checkMotion(a.get(), b.get()));
}

TEST(FoundationCollisionChecker, AStopConditionMakesMotionChecksInvalidWhileItsScopeLasts)
{
    // A free 8 m motion; once the stop condition holds, every check (also one under way) says invalid,
    // never valid; scopes nest and restore what was installed before.
    for (auto mode : {MultiRobotMotionValidator::Mode::Auto, MultiRobotMotionValidator::Mode::Discrete})
    {
        Scenario s = room2(10, 10);
        s.robots.push_back(robot("a", disc(0.2), pose2(1, 1), pose2(9, 1)));
        s.robots.push_back(robot("b", disc(0.2), pose2(1, 9), pose2(9, 9)));
        ProblemOptions o;
        o.motionCheck = mode;
        auto p = ProblemFactory::create(s, o);
        const auto& si = p->spaceInformation();
        ompl::base::ScopedState<> a(p->space()), b(p->space());
        p->space()->setStartState(a.get(), s);
        p->space()->setGoalState(b.get(), s);
        ASSERT_TRUE(si->checkMotion(a.get(), b.get()));
        const ompl::base::PlannerTerminationCondition always([] { return true; });
        const ompl::base::PlannerTerminationCondition never([] { return false; });
        {
            const MultiRobotMotionValidator::ScopedStop stop(si, always);
            EXPECT_FALSE(si->checkMotion(a.get(), b.get()));
            {
                const MultiRobotMotionValidator::ScopedStop inner(si, never);
                EXPECT_TRUE(si->checkMotion(a.get(), b.get()));
            }
            EXPECT_FALSE(si->checkMotion(a.get(), b.get()));
        }
        EXPECT_TRUE(si->checkMotion(a.get(), b.get()));

        // Stopped part of the way (the third look, 32 of 160 steps in): the last valid state is one
        // that was checked, before the end.
        int looks = 0;
        const MultiRobotMotionValidator::ScopedStop stop(
            si, ompl::base::PlannerTerminationCondition([&] { return ++looks > 2; }));
        std::pair<ompl::base::State*, double> last{si->allocState(), -1.0};
        EXPECT_FALSE(si->checkMotion(a.get(), b.get(), last));
        EXPECT_GT(last.second, 0.0);
        EXPECT_LT(last.second, 0.5);
        EXPECT_TRUE(si->isValid(last.first));
        si->freeState(last.first);
        if (mode == MultiRobotMotionValidator::Mode::Discrete)
        {
            looks = 0;
            EXPECT_FALSE(si->checkMotion(a.get(), b.get()));  // stopped inside the bisection
            EXPECT_EQ(looks, 3);
        }
    }
}
