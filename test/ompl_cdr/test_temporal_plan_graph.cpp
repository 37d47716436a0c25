// The temporal plan graph's shortcuts give what the plain computation gives: refinement rounds that keep
// the pieces (and precedences) of moves cut as before build the graph of searching every pair again, pair
// tests and give-ups included; clocks of chains too long for 16 bits schedule as no clocks do; the cheap
// angle wrap is std::remainder bit for bit; pieces cut from a 2D move get the orientation their yaw gives;
// a robot without waypoints is scheduled without any.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "FoundationTestUtil.h"
#include "ompl_cdr/Angles.h"
#include "ompl_cdr/Makespan.h"
#include "ompl_cdr/MultiRobotSpace.h"
#include "ompl_cdr/TemporalPlanGraph.h"

using namespace ompl_cdr;
using namespace ompl_cdr::test;

namespace
{
/// \a n robots (discs, and boxes whose turning takes time) in a \a side x \a side room (2D) or cube (3D),
/// in lockstep through \a steps random poses, some of them waits: robots cross each other's paths at
/// the same times, so rounds refine and align moves.
Scenario randomTeam(std::mt19937& rng, int dimension, int n, double side)
{
    Scenario s = dimension == 2 ? room2(side, side) : room3(side);
    std::uniform_real_distribution<double> radius(0.1, 0.2);
    for (int i = 0; i < n; ++i)
    {
        const double r = radius(rng);
        const RobotGeometry g = dimension == 3 ? sphere(r) : (i % 3 == 2 ? box(r, 0.6 * r) : disc(r));
        s.robots.push_back(robot("r" + std::to_string(i), g, pose2(0, 0), pose2(0, 0), i % 2 ? 1.0 : 0.6));
    }
    return s;
}

Plan randomLockstepPlan(std::mt19937& rng, const Scenario& s, const MakespanMetric& metric, int steps,
                        double side)
{
    std::uniform_real_distribution<double> coordinate(0.3, side - 0.3), yaw(-M_PI, M_PI), unit(0.0, 1.0);
    const std::size_t n = s.robots.size();
    std::vector<std::vector<Pose>> poses(n);
    for (std::size_t i = 0; i < n; ++i)
        for (int k = 0; k < steps; ++k)
        {
            if (k > 0 && unit(rng) < 0.2)
                poses[i].push_back(poses[i].back());  // a wait
            else if (s.dimension == 2)
                poses[i].push_back(pose2(coordinate(rng), coordinate(rng), yaw(rng)));
            else
                poses[i].push_back(pose3(coordinate(rng), coordinate(rng), coordinate(rng),
                                         Eigen::Quaterniond::UnitRandom()));
        }
    std::vector<RobotPlan> robots(n);
    double t = 0.0;
    for (int k = 0; k < steps; ++k)
    {
        double longest = 0.0;
        for (std::size_t i = 0; k > 0 && i < n; ++i)
            longest = std::max(longest, metric.robotDuration(i, poses[i][k - 1], poses[i][k]));
        t += longest;
        for (std::size_t i = 0; i < n; ++i)
        {
            robots[i].name = s.robots[i].name;
            robots[i].waypoints.push_back({t, poses[i][k]});
        }
    }
    return planOf(s, robots);
}

/// The robots of \a s one behind the other round a circle through the room's centre, all advancing by the
/// same random angle per step (chords of the circle): each tails the next closer than a piece is long, so
/// the pairs are ordered piece by piece, after rounds of refinement and alignment.
Plan circlePlan(std::mt19937& rng, const Scenario& s, const MakespanMetric& metric, int steps, double side)
{
    const std::size_t n = s.robots.size();
    double largest = 0.0;
    for (const Robot& r : s.robots)
        largest = std::max(largest, r.geometry.radius);
    const double radius = std::max(1.0, 2.4 * largest * static_cast<double>(n) / (2.0 * M_PI));
    std::uniform_real_distribution<double> advance(0.2, 0.6);
    std::vector<RobotPlan> robots(n);
    double t = 0.0, turned = 0.0;
    for (int k = 0; k < steps; ++k)
    {
        std::vector<Pose> at(n);
        for (std::size_t i = 0; i < n; ++i)
        {
            const double angle = turned + 2.0 * M_PI * static_cast<double>(i) / static_cast<double>(n);
            at[i] = pose2(0.5 * side + radius * std::cos(angle), 0.5 * side + radius * std::sin(angle),
                          std::remainder(angle + 0.5 * M_PI, 2.0 * M_PI));
        }
        double longest = 0.0;
        for (std::size_t i = 0; k > 0 && i < n; ++i)
            longest = std::max(longest, metric.robotDuration(i, robots[i].waypoints.back().pose, at[i]));
        t += longest;
        for (std::size_t i = 0; i < n; ++i)
        {
            robots[i].name = s.robots[i].name;
            robots[i].waypoints.push_back({t, at[i]});
        }
        turned += advance(rng);
    }
    return planOf(s, robots);
}

std::vector<double> radiiOf(const Scenario& s)
{
    std::vector<double> radii;
    for (const Robot& r : s.robots)
        radii.push_back(r.geometry.shape == RobotGeometry::Shape::Box
                            ? r.geometry.halfExtents.head<2>().norm()
                            : r.geometry.radius);
    return radii;
}

bool samePose(const Pose& a, const Pose& b)
{
    return a.position == b.position && a.yaw == b.yaw && a.orientation.coeffs() == b.orientation.coeffs();
}

/// Both plans bit for bit: waypoints (times and poses) and precedences.
void expectSamePlan(const Plan& a, const Plan& b)
{
    ASSERT_EQ(a.robots.size(), b.robots.size());
    EXPECT_EQ(a.makespan, b.makespan);
    for (std::size_t i = 0; i < a.robots.size(); ++i)
    {
        const RobotPlan& x = a.robots[i];
        const RobotPlan& y = b.robots[i];
        ASSERT_EQ(x.waypoints.size(), y.waypoints.size()) << "robot " << i;
        for (std::size_t k = 0; k < x.waypoints.size(); ++k)
        {
            EXPECT_EQ(x.waypoints[k].time, y.waypoints[k].time) << "robot " << i << " waypoint " << k;
            EXPECT_TRUE(samePose(x.waypoints[k].pose, y.waypoints[k].pose))
                << "robot " << i << " waypoint " << k;
        }
        ASSERT_EQ(x.precedences.size(), y.precedences.size()) << "robot " << i;
        for (std::size_t k = 0; k < x.precedences.size(); ++k)
        {
            EXPECT_EQ(x.precedences[k].waypoint, y.precedences[k].waypoint);
            EXPECT_EQ(x.precedences[k].robot, y.precedences[k].robot);
            EXPECT_EQ(x.precedences[k].reached, y.precedences[k].reached);
        }
    }
}
}  // namespace

TEST(TemporalPlanGraph, WrapToPiIsStdRemainderBitForBit)
{
    const auto same = [](double x)
    {
        const double expected = std::remainder(x, 2.0 * M_PI), got = wrapToPi(x);
        return std::isnan(expected) ? std::isnan(got)
                                    : got == expected && std::signbit(got) == std::signbit(expected);
    };
    // Odd multiples of pi (ties), their neighbours, the ends of the quick ranges, signed zeros, huge and
    // not finite values.
    for (double m : {1.0, 3.0, 5.0, 2.0, 4.0})
        for (double sign : {1.0, -1.0})
        {
            double x = sign * m * M_PI;
            for (int k = 0; k < 4; ++k)
                x = std::nextafter(x, 0.0);
            for (int k = 0; k < 9; ++k, x = std::nextafter(x, sign * 100.0))
                EXPECT_TRUE(same(x)) << x;
        }
    for (double x : {0.0, -0.0, 1e-300, -1e-300, 1e300, -1e300, std::numeric_limits<double>::infinity(),
                     -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN()})
        EXPECT_TRUE(same(x)) << x;
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> wide(-5.0 * M_PI, 5.0 * M_PI);
    int differ = 0;
    for (int k = 0; k < 1000000; ++k)
        differ += same(wide(rng)) ? 0 : 1;
    EXPECT_EQ(differ, 0);
}

TEST(TemporalPlanGraph, RoundsReusingKeptPiecesBuildTheGraphOfSearchingEveryPair)
{
    std::mt19937 rng(11);
    int built = 0, refined = 0;
    // Both ways on \a plan, unlimited and then with half the pair tests it needed (both give up and spend
    // all); the schedule, if it has one.
    const auto compare = [&](const Plan& plan, const std::vector<double>& radii, const MakespanMetric& metric,
                             int refinements, const std::string& what) -> std::optional<Plan>
    {
        std::optional<Plan> scheduled;
        std::uint64_t needed = 0;
        for (int budgetRun = 0; budgetRun < 2; ++budgetRun)
        {
            const std::uint64_t budget =
                budgetRun == 0 ? std::numeric_limits<std::uint64_t>::max() : needed / 2;
            TemporalPlanGraph::Options reuse, full;
            full.reuseRounds = false;
            reuse.refinements = full.refinements = refinements;
            reuse.pairTestsLeft = std::make_shared<std::uint64_t>(budget);
            full.pairTestsLeft = std::make_shared<std::uint64_t>(budget);
            const auto a = TemporalPlanGraph::build(plan, radii, metric, reuse);
            const auto b = TemporalPlanGraph::build(plan, radii, metric, full);
            EXPECT_EQ(a.has_value(), b.has_value()) << what << ", budget " << budget;
            EXPECT_EQ(*reuse.pairTestsLeft, *full.pairTestsLeft) << what;
            if (budgetRun == 1)
            {
                EXPECT_FALSE(a) << what;
                continue;
            }
            needed = budget - *full.pairTestsLeft;
            if (!a || !b)
                return std::nullopt;
            ++built;
            EXPECT_EQ(a->pieceCount(), b->pieceCount()) << what;
            EXPECT_EQ(a->edgeCount(), b->edgeCount()) << what;
            scheduled = a->schedule();
            expectSamePlan(*scheduled, b->schedule());
            // Rounds cut some move finer than its first cut (pieces of at most twice the smallest radius).
            const double maxStep = 2.0 * *std::min_element(radii.begin(), radii.end());
            std::size_t firstCut = 0;
            for (std::size_t i = 0; i < plan.robots.size(); ++i)
            {
                const auto& w = plan.robots[i].waypoints;
                for (std::size_t k = 0; k + 1 < w.size(); ++k)
                {
                    double travel = (w[k + 1].pose.position - w[k].pose.position).norm();
                    if (metric.countsRotation(i))
                        travel += rotationAngle(w[k].pose, w[k + 1].pose, plan.dimension) * radii[i];
                    if (travel > 0.0)
                        firstCut +=
                            std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(travel / maxStep)));
                }
            }
            refined += a->pieceCount() > firstCut ? 1 : 0;
            // 2D pieces cut from a move carry the orientation of their yaw (as RobotPlan::interpolate).
            if (plan.dimension == 2)
                for (const RobotPlan& r : scheduled->robots)
                    for (const Waypoint& w : r.waypoints)
                    {
                        EXPECT_EQ(w.pose.orientation.coeffs(),
                                  Eigen::Quaterniond(Eigen::AngleAxisd(w.pose.yaw, Eigen::Vector3d::UnitZ()))
                                      .coeffs());
                        EXPECT_LE(std::abs(w.pose.yaw), M_PI);
                    }
        }
        return scheduled;
    };
    for (int trial = 0; trial < 60; ++trial)
    {
        const int dimension = trial % 4 == 3 ? 3 : 2;
        const double side = 6.0 + 0.2 * (trial % 10);
        const Scenario s = randomTeam(rng, dimension, 3 + trial % 4, side);
        const MakespanMetric metric(s);
        std::optional<Plan> plan = trial % 2 && dimension == 2
                                       ? circlePlan(rng, s, metric, 4 + trial % 5, side)
                                       : randomLockstepPlan(rng, s, metric, 4 + trial % 4, side);
        // One refinement leaves coarse ordered pairs to the aligning rounds, which keep them.
        const int refinements = trial % 3 == 0 ? 1 : 6;
        // The plan, then its schedule and that one's, as the shortening rounds rebuild them (many short
        // moves at their own times).
        for (int again = 0; again < 3 && plan; ++again)
            plan = compare(*plan, radiiOf(s), metric, refinements,
                           "trial " + std::to_string(trial) + " schedule " + std::to_string(again));
    }
    // The comparison is not empty: many plans get a graph, some after refinement rounds.
    EXPECT_GE(built, 50);  // 102, 12 of them refined (seed 11)
    EXPECT_GE(refined, 8);
}

namespace
{
/// Random plans of teams of 3 to 6 (2D and 3D), each with its radii and metric.
struct Case
{
    Scenario scenario;
    MakespanMetric metric;
    Plan plan;
};
std::vector<Case> randomCases(unsigned seed, int count)
{
    std::mt19937 rng(seed);
    std::vector<Case> cases;
    for (int trial = 0; trial < count; ++trial)
    {
        const int dimension = trial % 4 == 3 ? 3 : 2;
        const double side = 6.0 + 0.2 * (trial % 10);
        Scenario s = randomTeam(rng, dimension, 3 + trial % 4, side);
        MakespanMetric metric(s);
        Plan plan = trial % 2 && dimension == 2 ? circlePlan(rng, s, metric, 4 + trial % 5, side)
                                                : randomLockstepPlan(rng, s, metric, 4 + trial % 4, side);
        cases.push_back({std::move(s), std::move(metric), std::move(plan)});
    }
    return cases;
}

/// The schedule of \a c's graph (nothing if it has none).
std::optional<Plan> scheduleOf(const Case& c, const TemporalPlanGraph::Options& options = {})
{
    const auto graph = TemporalPlanGraph::build(c.plan, radiiOf(c.scenario), c.metric, options);
    return graph ? std::optional<Plan>(graph->schedule()) : std::nullopt;
}

void expectSameSchedule(const std::optional<Plan>& a, const std::optional<Plan>& b, const std::string& what)
{
    ASSERT_EQ(a.has_value(), b.has_value()) << what;
    if (a)
    {
        SCOPED_TRACE(what);
        expectSamePlan(*a, *b);
    }
}
}  // namespace

TEST(TemporalPlanGraph, BuildsOnTheThreadsKeptBuffersGiveWhatAFreshThreadGives)
{
    // The builds and schedules keep their arrays per thread from call to call. Each plan's schedule, built
    // after all the others on one thread (in turn, twice, so buffers left by larger and smaller plans),
    // and on two threads at once, is the one a thread of its own gives.
    const std::vector<Case> cases = randomCases(5, 24);
    std::vector<std::optional<Plan>> fresh(cases.size());
    for (std::size_t k = 0; k < cases.size(); ++k)
        std::thread([&, k] { fresh[k] = scheduleOf(cases[k]); }).join();
    int scheduled = 0;
    for (const auto& f : fresh)
        scheduled += f ? 1 : 0;
    EXPECT_GE(scheduled, 12);  // 15 (seed 5)
    for (int pass = 0; pass < 2; ++pass)
        for (std::size_t k = 0; k < cases.size(); ++k)
            expectSameSchedule(scheduleOf(cases[k]), fresh[k], "case " + std::to_string(k));
    std::vector<std::optional<Plan>> first(cases.size()), second(cases.size());
    std::thread a(
        [&]
        {
            for (std::size_t k = 0; k < cases.size(); ++k)
                first[k] = scheduleOf(cases[k]);
        });
    std::thread b(
        [&]
        {
            for (std::size_t k = cases.size(); k-- > 0;)
                second[k] = scheduleOf(cases[k]);
        });
    a.join();
    b.join();
    for (std::size_t k = 0; k < cases.size(); ++k)
    {
        expectSameSchedule(first[k], fresh[k], "thread 1, case " + std::to_string(k));
        expectSameSchedule(second[k], fresh[k], "thread 2, case " + std::to_string(k));
    }
}

TEST(TemporalPlanGraph, ABuildLeftByAnExceptionOrStartedInsideAnotherChangesNoOtherBuild)
{
    const std::vector<Case> cases = randomCases(9, 12);
    std::vector<std::optional<Plan>> fresh(cases.size());
    for (std::size_t k = 0; k < cases.size(); ++k)
        std::thread([&, k] { fresh[k] = scheduleOf(cases[k]); }).join();
    struct Stop
    {
    };
    int thrown = 0, nested = 0;
    for (std::size_t k = 0; k < cases.size(); ++k)
    {
        // The stop condition throws on its third call: somewhere inside the rounds.
        TemporalPlanGraph::Options throwing;
        int calls = 0;
        throwing.stop = [&calls]
        {
            if (++calls == 3)
                throw Stop{};
            return false;
        };
        try
        {
            scheduleOf(cases[k], throwing);
        }
        catch (const Stop&)
        {
            ++thrown;
        }
        expectSameSchedule(scheduleOf(cases[k]), fresh[k], "after a throw, case " + std::to_string(k));
        // A stop condition that builds another plan's graph (on the thread, while this build holds the
        // thread's buffers): both come out as alone.
        const Case& other = cases[(k + 1) % cases.size()];
        std::optional<Plan> inner;
        bool innerBuilt = false;
        TemporalPlanGraph::Options building;
        building.stop = [&]
        {
            if (!innerBuilt)
            {
                inner = scheduleOf(other);
                innerBuilt = true;
                ++nested;
            }
            return false;
        };
        expectSameSchedule(scheduleOf(cases[k], building), fresh[k], "outer, case " + std::to_string(k));
        EXPECT_TRUE(innerBuilt);
        expectSameSchedule(inner, fresh[(k + 1) % cases.size()], "inner, case " + std::to_string(k));
    }
    EXPECT_GE(thrown, 6) << thrown;
    EXPECT_EQ(nested, static_cast<int>(cases.size()));
}

TEST(TemporalPlanGraph, ChainsTooLongForShortClocksScheduleAsWithoutClocks)
{
    // Three discs one behind the other along a line, moving one after the other in the plan, cut into more
    // than 2^16 pieces each: the clocks are kept in 32 bits. The schedule must be the one built without
    // kept clocks, with fewer precedences (the last robot's waits for the first are implied through the
    // middle one), and each robot must trail the one ahead instead of waiting for its whole move.
    Scenario s = room2(40.0, 2.0);
    std::vector<RobotPlan> robots(3);
    for (int i = 0; i < 3; ++i)
    {
        const double x = 1.5 - 0.5 * i;
        robots[i].name = "r" + std::to_string(i);
        s.robots.push_back(robot(robots[i].name, disc(0.15), pose2(x, 1.0), pose2(x + 30.0, 1.0), 1.0));
        robots[i].waypoints = {{0.0, pose2(x, 1.0)}};
        if (i > 0)
            robots[i].waypoints.push_back({30.0 * i, pose2(x, 1.0)});
        robots[i].waypoints.push_back({30.0 * (i + 1), pose2(x + 30.0, 1.0)});
        if (i < 2)
            robots[i].waypoints.push_back({90.0, pose2(x + 30.0, 1.0)});
    }
    const Plan plan = planOf(s, robots);
    const MakespanMetric metric(s);
    TemporalPlanGraph::Options clocks, none;
    clocks.maxStep = none.maxStep = 30.0 / 70000.0;
    none.clockEntries = 0;
    const auto kept = TemporalPlanGraph::build(plan, radiiOf(s), metric, clocks);
    const auto plain = TemporalPlanGraph::build(plan, radiiOf(s), metric, none);
    ASSERT_TRUE(kept && plain);
    ASSERT_GT(kept->pieceCount(), 3u * 65535u);
    const Plan a = kept->schedule(), b = plain->schedule();
    for (std::size_t i = 0; i < 3; ++i)
    {
        EXPECT_EQ(a.arrivalTime(i), b.arrivalTime(i)) << "robot " << i;
        EXPECT_NEAR(a.arrivalTime(i), 30.0, 1e-6) << "robot " << i;
    }
    EXPECT_LT(kept->edgeCount(), plain->edgeCount());
}

TEST(TemporalPlanGraph, ARobotWithoutWaypointsIsScheduledWithoutWaypoints)
{
    // A malformed plan (the validator rejects it) still schedules: the robot without waypoints keeps none,
    // the others are scheduled as usual (schedule() read the first waypoint of every robot).
    Scenario s = room2(4.0, 4.0);
    s.robots.push_back(robot("a", disc(0.15), pose2(1, 1), pose2(3, 1), 1.0));
    s.robots.push_back(robot("b", disc(0.15), pose2(1, 3), pose2(1, 3), 1.0));
    std::vector<RobotPlan> robots(2);
    robots[0].name = "a";
    robots[0].waypoints = {{0.0, pose2(1, 1)}, {2.0, pose2(3, 1)}};
    robots[1].name = "b";
    const Plan plan = planOf(s, robots);
    ASSERT_NEAR(plan.makespan, 2.0, 1e-12);
    const MakespanMetric metric(s);
    const auto graph = TemporalPlanGraph::build(plan, radiiOf(s), metric);
    ASSERT_TRUE(graph);
    const Plan out = graph->schedule();
    ASSERT_EQ(out.robots.size(), 2u);
    EXPECT_EQ(out.robots[1].name, "b");
    EXPECT_TRUE(out.robots[1].waypoints.empty());
    ASSERT_EQ(out.robots[0].waypoints.size(), 2u);
    EXPECT_NEAR(out.makespan, 2.0, 1e-9);
}

TEST(TemporalPlanGraph, APlanWhoseTimesGoBackGetsNoGraph)
{
    // Two discs crossing; a copy of the plan in which one robot's third waypoint is earlier than its second
    // (or not a number) is not retimed: its pieces would not be visited in the robot's own order.
    Scenario s = room2(4.0, 4.0);
    s.robots.push_back(robot("a", disc(0.2), pose2(0.5, 2.0), pose2(3.5, 2.0), 1.0));
    s.robots.push_back(robot("b", disc(0.2), pose2(2.0, 0.5), pose2(2.0, 3.5), 1.0));
    std::vector<RobotPlan> robots(2);
    robots[0].name = "a";
    robots[0].waypoints = {
        {0.0, pose2(0.5, 2.0)}, {1.5, pose2(2.0, 2.0)}, {3.0, pose2(3.5, 2.0)}, {6.0, pose2(3.5, 2.0)}};
    robots[1].name = "b";
    robots[1].waypoints = {{0.0, pose2(2.0, 0.5)}, {3.0, pose2(2.0, 0.5)}, {6.0, pose2(2.0, 3.5)}};
    const MakespanMetric metric(s);
    const Plan plan = planOf(s, robots);
    EXPECT_TRUE(TemporalPlanGraph::build(plan, radiiOf(s), metric, {}));
    for (const double bad : {1.0, std::numeric_limits<double>::quiet_NaN()})
    {
        Plan back = plan;
        back.robots[0].waypoints[2].time = bad;
        EXPECT_FALSE(TemporalPlanGraph::build(back, radiiOf(s), metric, {})) << bad;
    }
}
