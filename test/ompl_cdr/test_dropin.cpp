// CDR-RRT and DR-RRT as drop-ins for plain OMPL code: built from a workspace and radii, orientations
// reached by default, bad arguments rejected with ompl::Exception naming the planner, argument and counts,
// a repeated solve() returning the solution at once.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include "ompl_cdr/planners/CDRRRT.h"
#include "ompl_cdr/planners/DRRRT.h"
#include "ompl_cdr/skeleton/MedialAxis2D.h"

namespace
{
namespace ob = ompl::base;
namespace og = ompl::geometric;
using ompl_cdr::CDRRRT;
using ompl_cdr::DRRRT;
using ompl_cdr::skeleton::Workspace;

/// 8 x 4 m room split by a wall at x = 4 with a 1 m doorway in the middle.
Workspace doorway()
{
    Workspace ws;
    ws.dimension = 2;
    ws.bounds.min = {0, 0, 0};
    ws.bounds.max = {8, 4, 0};
    ws.boxes.push_back({{3.9, 0, 0}, {4.1, 1.5, 0}});
    ws.boxes.push_back({{3.9, 2.5, 0}, {4.1, 4, 0}});
    return ws;
}

/// A user's own setup: N SE2 robots of radius \a radius, validity by hand (bounds, two wall boxes, pairs).
og::SimpleSetupPtr userSetup(std::size_t robots, double radius)
{
    auto space = std::make_shared<ob::CompoundStateSpace>();
    for (std::size_t i = 0; i < robots; ++i)
    {
        auto se2 = std::make_shared<ob::SE2StateSpace>();
        ob::RealVectorBounds b(2);
        b.setLow(0, radius);
        b.setHigh(0, 8 - radius);
        b.setLow(1, radius);
        b.setHigh(1, 4 - radius);
        se2->setBounds(b);
        space->addSubspace(se2, 1.0);
    }
    space->lock();
    auto ss = std::make_shared<og::SimpleSetup>(space);
    ss->setStateValidityChecker(
        [robots, radius](const ob::State* s)
        {
            const auto* c = s->as<ob::CompoundState>();
            for (std::size_t i = 0; i < robots; ++i)
            {
                const auto* a = c->as<ob::SE2StateSpace::StateType>(i);
                // Wall pieces [3.9, 4.1] x [0, 1.5] and [3.9, 4.1] x [2.5, 4].
                const double dx = std::max({3.9 - a->getX(), 0.0, a->getX() - 4.1});
                for (double lo : {0.0, 2.5})
                {
                    const double dy = std::max({lo - a->getY(), 0.0, a->getY() - (lo + 1.5)});
                    if (std::hypot(dx, dy) < radius)
                        return false;
                }
                for (std::size_t j = i + 1; j < robots; ++j)
                {
                    const auto* b = c->as<ob::SE2StateSpace::StateType>(j);
                    if (std::hypot(a->getX() - b->getX(), a->getY() - b->getY()) < 2 * radius)
                        return false;
                }
            }
            return true;
        });
    ss->getSpaceInformation()->setStateValidityCheckingResolution(0.002);
    return ss;
}

void setPose(ob::ScopedState<>& s, std::size_t robot, double x, double y, double yaw)
{
    auto* r = s->as<ob::CompoundState>()->as<ob::SE2StateSpace::StateType>(robot);
    r->setXY(x, y);
    r->setYaw(yaw);
}

std::string messageOf(const std::function<void()>& f)
{
    try
    {
        f();
    }
    catch (const ompl::Exception& e)
    {
        return e.what();
    }
    return "(no ompl::Exception)";
}
}  // namespace

TEST(Dropin, ArgumentErrorsNameThePlannerTheArgumentAndTheCounts)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    auto si = userSetup(3, 0.2)->getSpaceInformation();
    const Workspace ws = doorway();
    auto skeleton =
        std::make_shared<const ompl_cdr::skeleton::Skeleton>(ompl_cdr::skeleton::computeMedialAxis2D(ws));

    const std::string null = messageOf(
        [&] {
            CDRRRT(si, std::shared_ptr<const ompl_cdr::skeleton::Skeleton>(), {.2, .2, .2});
        });
    EXPECT_NE(null.find("CDRRRT"), std::string::npos) << null;
    EXPECT_NE(null.find("skeleton"), std::string::npos) << null;

    const std::string count = messageOf([&] { CDRRRT(si, skeleton, {0.2, 0.2}); });
    EXPECT_NE(count.find("CDRRRT"), std::string::npos) << count;
    EXPECT_NE(count.find("2 radii for 3 robot"), std::string::npos) << count;

    const std::string negative = messageOf([&] { CDRRRT(si, ws, {0.2, -1.0, 0.2}); });
    EXPECT_NE(negative.find("CDRRRT"), std::string::npos) << negative;
    EXPECT_NE(negative.find("radius of robot 1"), std::string::npos) << negative;
    EXPECT_NE(messageOf(
                  [&] {
                      CDRRRT(si, ws, {0.2, NAN, 0.2});
                  })
                  .find("radius of robot 1"),
              std::string::npos);

    auto plane = std::make_shared<ob::CompoundStateSpace>();
    plane->addSubspace(std::make_shared<ob::RealVectorStateSpace>(2), 1.0);
    const std::string type =
        messageOf([&] { CDRRRT(std::make_shared<ob::SpaceInformation>(plane), skeleton, {0.2}); });
    EXPECT_NE(type.find("CDRRRT"), std::string::npos) << type;
    EXPECT_NE(type.find("SE2/SE3"), std::string::npos) << type;

    auto one = userSetup(1, 0.2)->getSpaceInformation();
    EXPECT_NE(messageOf([&] { DRRRT(one, std::shared_ptr<const ompl_cdr::skeleton::Skeleton>(), 0.2); })
                  .find("DRRRT"),
              std::string::npos);
    const std::string drrrtRadius = messageOf([&] { DRRRT(one, ws, -1.0); });
    EXPECT_NE(drrrtRadius.find("DRRRT"), std::string::npos) << drrrtRadius;
    EXPECT_NE(drrrtRadius.find("robotRadius"), std::string::npos) << drrrtRadius;
    EXPECT_NE(messageOf([&] { DRRRT(si, ws, 0.2); }).find("3 SE2/SE3 subspaces"), std::string::npos);

    CDRRRT planner(si, ws, {0.2, 0.2, 0.2});
    EXPECT_NE(messageOf([&] { planner.setRotationMatters({true}); }).find("1 flags for 3 robots"),
              std::string::npos);
    EXPECT_NE(messageOf([&] { planner.setMapfObjective("fastest"); }).find("mapf_objective"),
              std::string::npos);
}

TEST(Dropin, WorkspaceConstructorBuildsSkeletonAndMotionFilter)
{
    auto si = userSetup(3, 0.2)->getSpaceInformation();
    CDRRRT planner(si, doorway(), {0.2, 0.2, 0.2});
    EXPECT_GT(planner.guideSkeleton().numEdges(), 0u);
    ASSERT_TRUE(planner.collisionChecker());
    EXPECT_EQ(planner.collisionChecker()->robotCount(), 3u);
    EXPECT_TRUE(planner.collisionChecker()->allSpheres());
    // Inside the doorway's wall, not beside it.
    EXPECT_FALSE(planner.collisionChecker()->sweptFree(0, {3.5, 1.0, 0}, {4.5, 1.0, 0}));
    EXPECT_TRUE(planner.collisionChecker()->sweptFree(0, {3.5, 2.0, 0}, {4.5, 2.0, 0}));
    for (bool matters : planner.getRotationMatters())
        EXPECT_TRUE(matters);  // nothing declared: every orientation is planned
    // The one vocabulary: DRRRT's names are CDRRRT's.
    DRRRT single(userSetup(1, 0.2)->getSpaceInformation(), doorway(), 0.2);
    for (const char* name :
         {"range", "goal_bias", "explore", "region_factor", "max_failures", "intermediate_spacing"})
    {
        EXPECT_TRUE(planner.params().hasParam(name)) << name;
        EXPECT_TRUE(single.params().hasParam(name)) << name;
    }
    EXPECT_TRUE(planner.params().hasParam("mapf_objective"));
}

TEST(Dropin, ReachesGoalYawsByDefaultAndReturnsAtOnceWhenSolvedAgain)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const double radius = 0.2;
    auto ss = userSetup(3, radius);
    ob::ScopedState<> start(ss->getStateSpace()), goal(ss->getStateSpace());
    setPose(start, 0, 1.0, 1.0, 0.0);
    setPose(start, 1, 1.0, 2.0, 0.0);
    setPose(start, 2, 1.0, 3.0, 0.0);
    setPose(goal, 0, 7.0, 3.0, 1.5);
    setPose(goal, 1, 7.0, 2.0, -2.0);
    setPose(goal, 2, 7.0, 1.0, 3.0);
    ss->setStartAndGoalStates(start, goal, 0.05);
    auto planner =
        std::make_shared<CDRRRT>(ss->getSpaceInformation(), doorway(), std::vector<double>(3, radius));
    planner->setSeed(3);
    ss->setPlanner(planner);
    ASSERT_EQ(ss->solve(20.0), ob::PlannerStatus::EXACT_SOLUTION);
    const og::PathGeometric path = ss->getSolutionPath();
    const auto* last = path.getState(path.getStateCount() - 1)->as<ob::CompoundState>();
    for (std::size_t i = 0; i < 3; ++i)
    {
        const auto* g = goal->as<ob::CompoundState>()->as<ob::SE2StateSpace::StateType>(i);
        const auto* r = last->as<ob::SE2StateSpace::StateType>(i);
        EXPECT_NEAR(std::remainder(r->getYaw() - g->getYaw(), 2 * M_PI), 0.0, 0.1) << "robot " << i;
    }
    // The user's own checker accepts every state and every motion of the path.
    EXPECT_TRUE(path.check());
    for (std::size_t k = 0; k + 1 < path.getStateCount(); ++k)
        EXPECT_TRUE(ss->getSpaceInformation()->checkMotion(path.getState(k), path.getState(k + 1)));

    // Solved again without clear(): the same solution, no further iteration, well within the limit.
    const auto iterations = planner->iterations();
    const auto t0 = std::chrono::steady_clock::now();
    ASSERT_EQ(planner->ob::Planner::solve(30.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 1.0);
    EXPECT_EQ(planner->iterations(), iterations);
    EXPECT_EQ(ss->getProblemDefinition()->getSolutionPath()->as<og::PathGeometric>()->getStateCount(),
              path.getStateCount());
}
