#include "ompl_cdr/PlanShortener.h"

#include <algorithm>
#include <limits>
#include <numeric>

#include "ompl_cdr/ProblemFactory.h"

namespace ob = ompl::base;

namespace ompl_cdr
{
namespace
{
/// Seconds a shortcut must save on its robot's own path to be worth a check.
constexpr double kMinGain = 1e-6;
/// Rounds in a row without a shorter schedule after which shortening stops.
constexpr unsigned int kFruitlessRounds = 3;

/// Index of the first waypoint of \a w later than \a t.
std::size_t firstAfter(const std::vector<Waypoint>& w, double t)
{
    return static_cast<std::size_t>(
        std::upper_bound(w.begin(), w.end(), t, [](double x, const Waypoint& p) { return x < p.time; }) -
        w.begin());
}

/// Times of \a r's waypoints strictly inside (t0, t1), appended to \a times.
void appendInnerTimes(const RobotPlan& r, double t0, double t1, std::vector<double>& times)
{
    for (std::size_t k = firstAfter(r.waypoints, t0); k < r.waypoints.size() && r.waypoints[k].time < t1; ++k)
        times.push_back(r.waypoints[k].time);
}

/// The position of \a r at time \a t: RobotPlan::poseAt without interpolating the orientation, which the
/// sphere checks do not use.
Eigen::Vector3d positionAt(const RobotPlan& r, double t)
{
    const auto& w = r.waypoints;
    const std::size_t up = firstAfter(w, t);
    if (up == 0)
        return w.front().pose.position;
    if (up == w.size())
        return w.back().pose.position;
    const Waypoint& a = w[up - 1];
    const Waypoint& b = w[up];
    const double span = b.time - a.time;
    return a.pose.position + (span > 0.0 ? (t - a.time) / span : 1.0) * (b.pose.position - a.pose.position);
}

/// The box around \a r's positions over [t0, t1].
Eigen::AlignedBox3d sweptBox(const RobotPlan& r, double t0, double t1)
{
    Eigen::AlignedBox3d box(positionAt(r, t0));
    box.extend(positionAt(r, t1));
    for (std::size_t k = firstAfter(r.waypoints, t0); k < r.waypoints.size() && r.waypoints[k].time < t1; ++k)
        box.extend(r.waypoints[k].pose.position);
    return box;
}

void sortUnique(std::vector<double>& times)
{
    std::sort(times.begin(), times.end());
    times.erase(std::unique(times.begin(), times.end()), times.end());
}

/// A box around every position of \a r (every sweptBox of it): its waypoints' box, widened by far more
/// than the round-off of positionAt's interpolation. Everything for a robot without waypoints.
Eigen::AlignedBox3d extentOf(const RobotPlan& r)
{
    if (r.waypoints.empty())
        return Eigen::AlignedBox3d(Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity()),
                                   Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()));
    Eigen::AlignedBox3d box(r.waypoints.front().pose.position);
    for (const Waypoint& p : r.waypoints)
        box.extend(p.pose.position);
    const double pad =
        1e-9 * (1.0 + std::max(box.min().cwiseAbs().maxCoeff(), box.max().cwiseAbs().maxCoeff()));
    box.min().array() -= pad;
    box.max().array() += pad;
    return box;
}
}  // namespace

struct PlanShortener::Scratch
{
    /// Per robot of the working plan (exact checks only): extentOf() its trajectory.
    std::vector<Eigen::AlignedBox3d> extents;
    std::vector<double> own, inner, times;
    RobotPlan candidate;
};

PlanShortener::PlanShortener(Retimer retimer, ob::SpaceInformationPtr si, CollisionCheckerPtr checker,
                             Options options)
    : retimer_(std::move(retimer)),
      si_(std::move(si)),
      checker_(std::move(checker)),
      options_(std::move(options))
{
    if (checker_ && !checker_->allSpheres())
        checker_.reset();  // the exact one-robot sweeps need sphere-like robots
    if (checker_ && checker_->robotCount() != retimer_.space()->robotCount())
        throw std::invalid_argument("PlanShortener: the checker has another robot count than the space");
    setStopCondition(options_.stop);
}

PlanShortener PlanShortener::forProblem(const MultiRobotProblem& problem, Options options)
{
    return PlanShortener(Retimer::forProblem(problem), problem.spaceInformation(), problem.checker(),
                         std::move(options));
}

std::optional<Plan> PlanShortener::retimeAndShorten(const MultiRobotProblem& problem, const Plan& plan,
                                                    std::uint32_t seed, std::function<bool()> stop)
{
    Options options;
    options.stop = std::move(stop);
    PlanShortener shortener = forProblem(problem, options);
    const std::uint64_t before = shortener.retimer_.pairTestsLeft();
    auto retimed = shortener.retimer_.retime(plan);
    if (!retimed)
        return std::nullopt;
    shortener.options_.inputGraphPairTests = before - shortener.retimer_.pairTestsLeft();
    ompl::RNG rng(seed);
    Plan shortened = shortener.shorten(*retimed, rng);
    shortened.scenario = plan.scenario;
    return shortened;
}

void PlanShortener::setStopCondition(std::function<bool()> stop)
{
    options_.stop = std::move(stop);
    retimer_.setStopCondition(options_.stop);
}

Plan PlanShortener::shorten(const Plan& plan, ompl::RNG& rng) const
{
    const std::size_t perRound = std::max<std::size_t>(1, plan.robots.size() * options_.triesPerRobot);
    const auto rounds = static_cast<unsigned int>(
        std::min<std::size_t>(options_.rounds, std::max<std::size_t>(1, options_.tryBudget / perRound)));
    // Where the first round's graph would not fit (as the loop finds first), the plan as it is, without
    // the working copies (track N = 100: ~3.5e4 waypoints and precedences each).
    if (rounds == 0 ||
        options_.inputGraphPairTests > std::min(retimer_.pairTestsLeft(), options_.pairTestBudget))
        return plan;
    Plan best = plan;
    double bestSoc = best.sumOfCosts();
    Plan work = plan;
    std::vector<std::size_t> order(plan.robots.size());
    Scratch scratch;
    unsigned int fruitless = 0;
    std::uint64_t spent = 0;                                 // pair tests of the rounds' graphs so far
    std::uint64_t lastGraph = options_.inputGraphPairTests;  // pair tests of the last graph (0: not known)
    for (unsigned int round = 0; round < rounds && fruitless < kFruitlessRounds && !stopped(); ++round)
    {
        // A graph that would not fit the budget gives up half-built after the round's tries: both wasted.
        const std::uint64_t left = std::min(
            retimer_.pairTestsLeft(), options_.pairTestBudget - std::min(spent, options_.pairTestBudget));
        if (lastGraph > left)
            break;
        // 1. Shortcuts, the robots that arrive last first: they set the makespan.
        std::iota(order.begin(), order.end(), 0);
        std::stable_sort(order.begin(), order.end(),
                         [&work](std::size_t a, std::size_t b)
                         { return work.arrivalTime(a) > work.arrivalTime(b); });
        if (checker_)
        {
            scratch.extents.resize(work.robots.size());
            for (std::size_t i = 0; i < work.robots.size(); ++i)
                scratch.extents[i] = extentOf(work.robots[i]);
        }
        bool changed = false;
        for (std::size_t i : order)
            for (unsigned int k = 0; k < options_.triesPerRobot && !stopped(); ++k)
                changed = tryShortcut(work, i, rng, scratch) || changed;
        if (!changed)
        {
            ++fruitless;
            continue;
        }
        // 2. A new graph and schedule: the shortened robots and those waiting for them may go earlier.
        const std::uint64_t before = retimer_.pairTestsLeft();
        auto retimed = retimer_.retime(work);
        lastGraph = before - retimer_.pairTestsLeft();
        spent += lastGraph;
        if (!retimed)
            break;  // stopped, or no graph: the best plan so far stands
        work = std::move(*retimed);
        const double soc = work.sumOfCosts();
        if (work.makespan < best.makespan - 1e-9 ||
            (work.makespan <= best.makespan + 1e-9 && soc < bestSoc - 1e-9))
        {
            best = work;
            bestSoc = soc;
            fruitless = 0;
        }
        else
            ++fruitless;
    }
    return best;
}

bool PlanShortener::tryShortcut(Plan& plan, std::size_t robot, ompl::RNG& rng, Scratch& scratch) const
{
    const std::vector<Waypoint>& w = plan.robots[robot].waypoints;
    if (w.size() < 3)
        return false;
    const MakespanMetric& metric = retimer_.metric();
    const int a = rng.uniformInt(0, static_cast<int>(w.size()) - 3);
    const int b = rng.uniformInt(a + 2, static_cast<int>(w.size()) - 1);
    double along = 0.0;
    for (int k = a; k < b; ++k)
        along += metric.robotDuration(robot, w[k].pose, w[k + 1].pose);
    const double direct = metric.robotDuration(robot, w[a].pose, w[b].pose);
    const double t0 = w[a].time, t1 = w[b].time;
    if (direct > along - kMinGain || direct > t1 - t0)
        return false;
    // Two timings that leave every other robot's unchanged: go at once and wait at b, or wait and go.
    // The candidate is built in the scratch's buffers; a kept one swaps places with the robot's old plan.
    RobotPlan& candidate = scratch.candidate;
    for (const bool early : {true, false})
    {
        candidate.name = plan.robots[robot].name;
        candidate.waypoints.assign(w.begin(), w.begin() + a + 1);
        if (t1 - t0 - direct > 1e-9)
            candidate.waypoints.push_back(early ? Waypoint{t0 + direct, w[b].pose}
                                                : Waypoint{t1 - direct, w[a].pose});
        candidate.waypoints.insert(candidate.waypoints.end(), w.begin() + b, w.end());
        if (!windowFree(plan, robot, candidate, t0, t1, scratch))
            continue;
        std::swap(plan.robots[robot], candidate);
        for (RobotPlan& r : plan.robots)
            r.precedences.clear();  // they belonged to the old timing; the next retiming makes new ones
        if (checker_)
            scratch.extents[robot] = extentOf(plan.robots[robot]);
        return true;
    }
    return false;
}

bool PlanShortener::windowFree(const Plan& plan, std::size_t robot, const RobotPlan& candidate, double t0,
                               double t1, Scratch& scratch) const
{
    return checker_ ? windowFreeExact(plan, robot, candidate, t0, t1, scratch)
                    : windowFreeComposite(plan, robot, candidate, t0, t1);
}

bool PlanShortener::windowFreeExact(const Plan& plan, std::size_t robot, const RobotPlan& candidate,
                                    double t0, double t1, Scratch& scratch) const
{
    std::vector<double>& own = scratch.own;
    own.assign({t0, t1});
    appendInnerTimes(candidate, t0, t1, own);
    sortUnique(own);
    const Eigen::AlignedBox3d mine = sweptBox(candidate, t0, t1);
    // The other robots before the obstacles: a pair test is far cheaper than an obstacle sweep, and more
    // candidates meet a robot than a wall (warehouse_1m N = 100). Both must pass, so the order changes no
    // answer.
    std::vector<double>& inner = scratch.inner;
    std::vector<double>& times = scratch.times;
    for (std::size_t j = 0; j < plan.robots.size(); ++j)
    {
        if (j == robot)
            continue;
        const RobotPlan& other = plan.robots[j];
        const double reach = checker_->boundingRadius(robot) + checker_->boundingRadius(j);
        // Most robots are nowhere near the window: the box of their whole trajectory, which holds the
        // window's, says so without searching their waypoints.
        Eigen::AlignedBox3d near = scratch.extents[j];
        near.min().array() -= reach;
        near.max().array() += reach;
        if (!near.intersects(mine))
            continue;
        Eigen::AlignedBox3d theirs = sweptBox(other, t0, t1);
        theirs.min().array() -= reach;
        theirs.max().array() += reach;
        if (!theirs.intersects(mine))
            continue;
        // Both time lists are sorted: merged, they are the sorted union.
        inner.clear();
        appendInnerTimes(other, t0, t1, inner);
        times.resize(own.size() + inner.size());
        std::merge(own.begin(), own.end(), inner.begin(), inner.end(), times.begin());
        times.erase(std::unique(times.begin(), times.end()), times.end());
        // Between consecutive event times both move linearly: the closest approach is exact.
        for (std::size_t k = 0; k + 1 < times.size(); ++k)
            if (!checker_->sweptPairFree(robot, positionAt(candidate, times[k]),
                                         positionAt(candidate, times[k + 1]), j, positionAt(other, times[k]),
                                         positionAt(other, times[k + 1])))
                return false;
    }
    for (std::size_t k = 0; k + 1 < own.size(); ++k)
        if (!checker_->sweptFree(robot, positionAt(candidate, own[k]), positionAt(candidate, own[k + 1])))
            return false;
    return true;
}

bool PlanShortener::windowFreeComposite(const Plan& plan, std::size_t robot, const RobotPlan& candidate,
                                        double t0, double t1) const
{
    const int dim = plan.dimension;
    const MultiRobotSpace& space = *retimer_.space();
    std::vector<double> times{t0, t1};
    appendInnerTimes(candidate, t0, t1, times);
    for (const RobotPlan& r : plan.robots)
        appendInnerTimes(r, t0, t1, times);
    sortUnique(times);
    ob::State* previous = si_->allocState();
    ob::State* next = si_->allocState();
    auto fill = [&](ob::State* state, double t)
    {
        for (std::size_t i = 0; i < plan.robots.size(); ++i)
            space.setPose(state, static_cast<unsigned int>(i),
                          (i == robot ? candidate : plan.robots[i]).poseAt(t, dim));
    };
    fill(previous, times.front());
    bool free = true;
    for (std::size_t k = 1; k < times.size() && free; ++k)
    {
        fill(next, times[k]);
        free = si_->checkMotion(previous, next);
        std::swap(previous, next);
    }
    si_->freeState(previous);
    si_->freeState(next);
    return free;
}
}  // namespace ompl_cdr
