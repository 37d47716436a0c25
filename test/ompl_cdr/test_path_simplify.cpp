// cdr_plan --simplify (tools::simplifyWithin): OMPL's full simplification, whose collapseCloseVertices
// ignores the stop and is cubic in the path's states, runs only when it fits in the time left; otherwise
// the stoppable steps alone shorten the path.

#include <gtest/gtest.h>

#include <ompl/geometric/PathGeometric.h>

#include "../../demos/PathSimplify.h"
#include "FoundationTestUtil.h"
#include "ompl_cdr/ProblemFactory.h"

using namespace ompl_cdr;
using namespace ompl_cdr::test;

namespace
{
/// Two robots crossing an empty room along a zigzag of \a states states: every shortcut is free.
MultiRobotProblemPtr zigzagProblem(std::size_t states)
{
    Scenario s = room2(10, 10);
    s.robots.push_back(robot("a", disc(0.2), pose2(1, 1), pose2(9, 1)));
    s.robots.push_back(robot("b", disc(0.2), pose2(1, 9), pose2(9, 9)));
    auto problem = ProblemFactory::create(s);
    auto& ss = *problem->setup();
    ss.setup();
    const auto& space = *problem->space();
    ompl::geometric::PathGeometric path(ss.getSpaceInformation());
    ompl::base::State* state = space.allocState();
    for (std::size_t k = 0; k < states; ++k)
    {
        const double x = 1.0 + 8.0 * static_cast<double>(k) / static_cast<double>(states - 1);
        const double wiggle = (k % 2 == 0 || k + 1 == states) ? 0.0 : 0.5;
        space.setPose(state, 0, pose2(x, 1.0 + wiggle));
        space.setPose(state, 1, pose2(x, 9.0 - wiggle));
        path.append(state);
    }
    space.freeState(state);
    ss.getProblemDefinition()->addSolutionPath(std::make_shared<ompl::geometric::PathGeometric>(path));
    return problem;
}
}  // namespace

TEST(PathSimplify, TheCollapseBoundGrowsAsTheCube)
{
    EXPECT_DOUBLE_EQ(tools::collapseSecondsBound(200), 8.0 * tools::collapseSecondsBound(100));
    // maze_cross_3d N = 6 under --simplify: 184 states took 1.2 s past the stop.
    EXPECT_GT(tools::collapseSecondsBound(184), 1.2);
}

TEST(PathSimplify, TheFullSimplificationRunsOnlyWhenItFitsInTheTimeLeft)
{
    const ompl::base::PlannerTerminationCondition never([] { return false; });
    const std::size_t states = 150;  // <= cdr_plan's 200: a full simplification before
    {
        auto problem = zigzagProblem(states);
        auto& ss = *problem->setup();
        ASSERT_EQ(ss.getSolutionPath().getStateCount(), states);
        // No time left for collapseCloseVertices (about 1 s on 150 states; the stoppable steps would
        // shorten the path until it fits the time left, here never).
        const auto noTime = [] { return 0.0; };
        EXPECT_FALSE(tools::simplifyWithin(ss, never, noTime, 200));
        EXPECT_LT(ss.getSolutionPath().getStateCount(), states);  // shortened by the stoppable steps
    }
    {
        auto problem = zigzagProblem(states);
        auto& ss = *problem->setup();
        const auto aMinute = [] { return 60.0; };
        EXPECT_TRUE(tools::simplifyWithin(ss, never, aMinute, 200));
        EXPECT_LT(ss.getSolutionPath().getStateCount(), states);
    }
    {
        // Stopped already: no full simplification (OMPL's would still run collapseCloseVertices once).
        auto problem = zigzagProblem(states);
        auto& ss = *problem->setup();
        const ompl::base::PlannerTerminationCondition stopped([] { return true; });
        const auto aMinute = [] { return 60.0; };
        EXPECT_FALSE(tools::simplifyWithin(ss, stopped, aMinute, 200));
    }
}
