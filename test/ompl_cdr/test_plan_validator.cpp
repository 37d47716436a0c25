// The independent validator accepts a good plan and rejects each kind of crafted bad plan, reporting the
// first violation (kind, robots, time).

#include <gtest/gtest.h>

#include "FoundationTestUtil.h"
#include "ompl_cdr/PlanValidator.h"

using namespace ompl_cdr;
using namespace ompl_cdr::test;
using Kind = PlanViolation::Kind;

namespace
{
/// 10 x 10 room with a box [4,6]^2; A: (1,1) -> (9,1), B: (1,9) -> (9,9); discs r = 0.2 at 1 m/s.
Scenario roomWithBox()
{
    Scenario s = room2(10, 10);
    s.workspace.boxes.push_back(aabb({4, 4, 0}, {6, 6, 0}));
    s.robots.push_back(robot("A", disc(0.2), pose2(1, 1), pose2(9, 1)));
    s.robots.push_back(robot("B", disc(0.2), pose2(1, 9), pose2(9, 9)));
    return s;
}

Plan goodPlan(const Scenario& s)
{
    return planOf(s,
                  {trajectory("A", {pose2(1, 1), pose2(9, 1)}), trajectory("B", {pose2(1, 9), pose2(9, 9)})});
}

PlanViolation expectViolation(const PlanValidator& v, const Plan& p, Kind kind)
{
    const auto violation = v.firstViolation(p);
    EXPECT_TRUE(violation.has_value());
    if (!violation)
        return {};
    EXPECT_EQ(violation->kind, kind) << violation->describe();
    return *violation;
}
}  // namespace

TEST(FoundationPlanValidator, AcceptsAGoodPlan)
{
    const Scenario s = roomWithBox();
    PlanValidator v(s);
    const auto violation = v.firstViolation(goodPlan(s));
    EXPECT_FALSE(violation) << violation->describe();
    // waiting at the goal after arriving is fine, so is stopping within the goal tolerance
    Plan p = goodPlan(s);
    p.robots[1].waypoints.push_back({12.0, pose2(9.04, 9)});
    p.makespan = 12.0;
    EXPECT_TRUE(v.isValid(p));
}

TEST(FoundationPlanValidator, RejectsLeavingTheWorkspace)
{
    const Scenario s = roomWithBox();
    PlanValidator v(s);
    Plan p = goodPlan(s);
    p.robots[0] = trajectory("A", {pose2(1, 1), pose2(5, 0.1), pose2(9, 1)});
    p.makespan = p.robots[0].waypoints.back().time;
    const auto violation = expectViolation(v, p, Kind::OutOfBounds);
    EXPECT_EQ(violation.robots, std::vector<std::string>{"A"});
    // y = 1 - 0.9 s reaches the radius 0.2 at s = 8/9 of the first 4.1 s segment
    EXPECT_NEAR(violation.time, std::hypot(4.0, 0.9) * 8.0 / 9.0, 1e-6);
}

TEST(FoundationPlanValidator, RejectsWrongStartAndGoal)
{
    const Scenario s = roomWithBox();
    PlanValidator v(s);
    Plan start = goodPlan(s);
    start.robots[1] = trajectory("B", {pose2(1.5, 9), pose2(9, 9)});
    start.makespan = 8.0;
    auto violation = expectViolation(v, start, Kind::WrongStart);
    EXPECT_EQ(violation.robots, std::vector<std::string>{"B"});
    EXPECT_EQ(violation.time, 0.0);

    Plan goal = goodPlan(s);
    goal.robots[0] = trajectory("A", {pose2(1, 1), pose2(8.9, 1)});
    violation = expectViolation(v, goal, Kind::WrongGoal);
    EXPECT_EQ(violation.robots, std::vector<std::string>{"A"});
}

TEST(FoundationPlanValidator, RejectsObstacleContactMidSegment)
{
    const Scenario s = roomWithBox();
    PlanValidator v(s);
    Plan p = goodPlan(s);
    // every waypoint is free, but the middle segment runs through the box
    p.robots[0] = trajectory("A", {pose2(1, 1), pose2(1, 5), pose2(9, 5), pose2(9, 1)});
    p.makespan = p.robots[0].waypoints.back().time;
    const auto violation = expectViolation(v, p, Kind::ObstacleContact);
    EXPECT_EQ(violation.robots, std::vector<std::string>{"A"});
    EXPECT_NEAR(violation.time, 4.0 + 2.8, 1e-6);
}

TEST(FoundationPlanValidator, RejectsGrazingAnObstacleCornerBetweenSamples)
{
    // The disc passes the box corner 0.1999 m away (radius 0.2): 0.1 mm deep over 12.6 mm of travel.
    const Scenario s = roomWithBox();
    PlanValidator v(s);
    const double off = 0.1999 * std::sqrt(2.0);
    Plan p = goodPlan(s);
    p.robots[0] = trajectory("A", {pose2(1, 1), pose2(3.5, 4.5 - off), pose2(4.5 - off, 3.5), pose2(9, 1)});
    p.makespan = p.robots[0].waypoints.back().time;
    expectViolation(v, p, Kind::ObstacleContact);
    // 0.2001 m away is fine
    const double clear = 0.2001 * std::sqrt(2.0);
    p.robots[0] =
        trajectory("A", {pose2(1, 1), pose2(3.5, 4.5 - clear), pose2(4.5 - clear, 3.5), pose2(9, 1)});
    p.makespan = p.robots[0].waypoints.back().time;
    EXPECT_TRUE(v.isValid(p));
}

TEST(FoundationPlanValidator, RejectsRobotContactMidSegment)
{
    // A and B swap along parallel lines 0.3 apart (radii 0.2 + 0.2): their ends are far, the middle is not.
    Scenario s = room2(10, 10);
    s.robots.push_back(robot("A", disc(0.2), pose2(1, 2), pose2(9, 2)));
    s.robots.push_back(robot("B", disc(0.2), pose2(9, 2.3), pose2(1, 2.3)));
    PlanValidator v(s);
    Plan p = planOf(
        s, {trajectory("A", {pose2(1, 2), pose2(9, 2)}), trajectory("B", {pose2(9, 2.3), pose2(1, 2.3)})});
    const auto violation = expectViolation(v, p, Kind::RobotContact);
    EXPECT_EQ(violation.robots, (std::vector<std::string>{"A", "B"}));
    EXPECT_NEAR(violation.time, (8.0 - std::sqrt(0.4 * 0.4 - 0.3 * 0.3)) / 2.0, 1e-9);
    // B waiting for A to pass: B detours up and back down, no contact
    Plan detour = planOf(s, {trajectory("A", {pose2(1, 2), pose2(9, 2)}),
                             trajectory("B", {pose2(9, 2.3), pose2(9, 3), pose2(1, 3), pose2(1, 2.3)})});
    EXPECT_TRUE(v.isValid(detour)) << v.firstViolation(detour)->describe();
    // ...but a parked robot is still an obstacle: A waits at (1, 2.6), right where B comes down at t = 8.7
    Plan parked = detour;
    parked.robots[0] = RobotPlan{"A",
                                 {{0.0, pose2(1, 2)},
                                  {0.6, pose2(1, 2.6)},
                                  {20.0, pose2(1, 2.6)},
                                  {20.6, pose2(1, 2)},
                                  {28.6, pose2(9, 2)}}};
    parked.makespan = 28.6;
    const auto contact = expectViolation(v, parked, Kind::RobotContact);
    EXPECT_NEAR(contact.time, 8.7, 1e-6);
}

TEST(FoundationPlanValidator, RejectsMovingTooFast)
{
    const Scenario s = roomWithBox();
    PlanValidator v(s);
    Plan p = goodPlan(s);
    p.robots[0] = trajectory("A", {pose2(1, 1), pose2(9, 1)}, 2.0);  // 2 m/s, limit 1
    p.makespan = 8.0;
    auto violation = expectViolation(v, p, Kind::TooFast);
    EXPECT_EQ(violation.robots, std::vector<std::string>{"A"});
    EXPECT_EQ(violation.time, 0.0);
    // a jump: two waypoints at the same time, far apart
    Plan jump = goodPlan(s);
    jump.robots[1].waypoints.insert(jump.robots[1].waypoints.begin() + 1, {4.0, pose2(5, 9)});
    jump.robots[1].waypoints.insert(jump.robots[1].waypoints.begin() + 2, {4.0, pose2(6, 9)});
    violation = expectViolation(v, jump, Kind::TooFast);
    EXPECT_EQ(violation.robots, std::vector<std::string>{"B"});
    EXPECT_EQ(violation.time, 4.0);
    // exactly at the limit is fine
    EXPECT_TRUE(v.isValid(goodPlan(s)));
}

TEST(FoundationPlanValidator, RejectsMalformedPlans)
{
    const Scenario s = roomWithBox();
    PlanValidator v(s);
    Plan missing = goodPlan(s);
    missing.robots.pop_back();
    EXPECT_EQ(expectViolation(v, missing, Kind::Malformed).robots, std::vector<std::string>{"B"});
    Plan extra = goodPlan(s);
    extra.robots.push_back(trajectory("C", {pose2(5, 8)}));
    expectViolation(v, extra, Kind::Malformed);
    Plan makespan = goodPlan(s);
    makespan.makespan = 7.0;
    expectViolation(v, makespan, Kind::Malformed);
    Plan late = goodPlan(s);
    for (auto& w : late.robots[0].waypoints)
        w.time += 1.0;
    late.makespan = 9.0;
    expectViolation(v, late, Kind::Malformed);
    Plan backwards = goodPlan(s);
    backwards.robots[0].waypoints.push_back({7.0, pose2(9, 1)});
    expectViolation(v, backwards, Kind::Malformed);
    Plan dim = goodPlan(s);
    dim.dimension = 3;
    expectViolation(v, dim, Kind::Malformed);
}

TEST(FoundationPlanValidator, ReportsTheEarliestViolation)
{
    const Scenario s = roomWithBox();
    PlanValidator v(s);
    Plan p = goodPlan(s);
    // A hits the box at t = 6.8; B moves too fast from t = 7 on
    p.robots[0] = trajectory("A", {pose2(1, 1), pose2(1, 5), pose2(9, 5), pose2(9, 1)});
    p.robots[1] = trajectory("B", {pose2(1, 9), pose2(2, 9), pose2(9, 9)});
    p.robots[1].waypoints[1].time = 7.0;
    p.robots[1].waypoints[2].time = 8.0;
    p.makespan = p.robots[0].waypoints.back().time;
    auto violation = expectViolation(v, p, Kind::ObstacleContact);
    EXPECT_NEAR(violation.time, 6.8, 1e-6);
    p.robots[1].waypoints[1].time = 5.0;
    p.robots[1].waypoints[2].time = 6.0;
    violation = expectViolation(v, p, Kind::TooFast);
    EXPECT_EQ(violation.time, 5.0);
}

TEST(FoundationPlanValidator, BoxRobotsAreSampledWhileTurning)
{
    // A 1.0 x 0.2 box turning a quarter turn next to a wall at x = 5.3 (see the checker test).
    Scenario s = room2(10, 10);
    s.workspace.boxes.push_back(aabb({5.3, 0, 0}, {6, 10, 0}));
    s.robots.push_back(robot("box", box(0.5, 0.1), pose2(5.15, 5, M_PI / 2), pose2(4.75, 5, 0.0)));
    PlanValidator::Options o;
    o.angularSpeed = 1.0;
    PlanValidator v(s, o);
    Plan p = planOf(s, {{"box", {{0.0, pose2(5.15, 5, M_PI / 2)}, {M_PI / 2, pose2(4.75, 5, 0.0)}}}});
    const auto violation = expectViolation(v, p, Kind::ObstacleContact);
    EXPECT_GT(violation.time, 0.0);
    EXPECT_LT(violation.time, M_PI / 2);
    // turning faster than 1 rad/s
    Plan fast = planOf(s, {{"box", {{0.0, pose2(5.15, 5, M_PI / 2)}, {1.0, pose2(4.75, 5, 0.0)}}}});
    expectViolation(v, fast, Kind::TooFast);
    // the same turn further from the wall is fine
    Scenario clear = s;
    clear.robots[0].start = pose2(4.9, 5, M_PI / 2);
    clear.robots[0].goal = pose2(4.6, 5, 0.0);
    PlanValidator vc(clear, o);
    Plan ok = planOf(clear, {{"box", {{0.0, pose2(4.9, 5, M_PI / 2)}, {M_PI / 2, pose2(4.6, 5, 0.0)}}}});
    EXPECT_TRUE(vc.isValid(ok)) << vc.firstViolation(ok)->describe();
    // the box's goal orientation matters: ending turned by 0.5 rad is a wrong goal
    Plan turned = planOf(clear, {{"box", {{0.0, pose2(4.9, 5, M_PI / 2)}, {M_PI / 2, pose2(4.6, 5, 0.5)}}}});
    expectViolation(vc, turned, Kind::WrongGoal);
}

TEST(FoundationPlanValidator, ThreeDimensionalContacts)
{
    Scenario s = room3(10);
    s.workspace.boxes.push_back(aabb({4, 4, 4}, {6, 6, 6}));
    s.robots.push_back(robot("s", sphere(0.3), pose3(1, 5, 5), pose3(9, 5, 5)));
    s.robots.push_back(robot("b", box(0.5, 0.2, 0.2), pose3(5, 1, 1), pose3(5, 9, 1)));
    PlanValidator v(s);
    // the sphere straight through the box: contact when x + 0.3 = 4
    Plan through = planOf(s, {trajectory("s", {pose3(1, 5, 5), pose3(9, 5, 5)}),
                              trajectory("b", {pose3(5, 1, 1), pose3(5, 9, 1)})});
    auto violation = expectViolation(v, through, Kind::ObstacleContact);
    EXPECT_EQ(violation.robots, std::vector<std::string>{"s"});
    EXPECT_NEAR(violation.time, 2.7, 1e-6);
    // over the box: fine
    Plan over =
        planOf(s, {trajectory("s", {pose3(1, 5, 5), pose3(1, 5, 6.5), pose3(9, 5, 6.5), pose3(9, 5, 5)}),
                   trajectory("b", {pose3(5, 1, 1), pose3(5, 9, 1)})});
    EXPECT_TRUE(v.isValid(over)) << v.firstViolation(over)->describe();
    // the sphere dives under the box into the box robot's way
    // (s reaches (5, 5, 1.2) at t = 7.8; b waits until t = 3.8 so that it is there too)
    Plan crash =
        planOf(s, {trajectory("s", {pose3(1, 5, 5), pose3(1, 5, 1.2), pose3(9, 5, 1.2), pose3(9, 5, 5)}),
                   RobotPlan{"b", {{0.0, pose3(5, 1, 1)}, {3.8, pose3(5, 1, 1)}, {11.8, pose3(5, 9, 1)}}}});
    violation = expectViolation(v, crash, Kind::RobotContact);
    EXPECT_EQ(violation.robots, (std::vector<std::string>{"s", "b"}));
    EXPECT_GT(violation.time, 6.5);
    EXPECT_LT(violation.time, 7.8);
}

TEST(FoundationPlanValidator, AStopConditionEndsTheCheckWithoutAVerdict)
{
    const Scenario s = roomWithBox();
    PlanValidator v(s);
    const Plan good = goodPlan(s);
    EXPECT_FALSE(v.firstViolation(good, [] { return false; }));
    EXPECT_THROW(v.firstViolation(good, [] { return true; }), PlanValidator::Stopped);
    // Asked again and again during the continuous check: stopped at the third question.
    int asked = 0;
    EXPECT_THROW(v.firstViolation(good, [&asked] { return ++asked == 3; }), PlanValidator::Stopped);
    EXPECT_EQ(asked, 3);
    // A long sampled move (a box robot, 80 000 instants) is stopped within it, not only between moves.
    Scenario wide = room2(1000, 10);
    wide.robots.push_back(robot("box", box(0.5, 0.1), pose2(1, 5), pose2(999, 5)));
    PlanValidator vw(wide);
    const Plan crossing = planOf(wide, {trajectory("box", {pose2(1, 5), pose2(999, 5)})});
    asked = 0;
    EXPECT_THROW(vw.firstViolation(crossing, [&asked] { return ++asked == 10; }), PlanValidator::Stopped);
    EXPECT_FALSE(vw.firstViolation(crossing, [] { return false; }));
    // What is found before the continuous check (here: a robot missing) is still reported.
    Plan missing = good;
    missing.robots.pop_back();
    const auto violation = v.firstViolation(missing, [] { return true; });
    ASSERT_TRUE(violation);
    EXPECT_EQ(violation->kind, Kind::Malformed);
}
