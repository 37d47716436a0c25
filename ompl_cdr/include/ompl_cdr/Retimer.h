#pragma once

#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>
#include <cstdint>
#include <optional>
#include <vector>

#include "ompl_cdr/Makespan.h"
#include "ompl_cdr/MultiRobotSpace.h"
#include "ompl_cdr/Plan.h"
#include "ompl_cdr/TemporalPlanGraph.h"

namespace ompl_cdr
{
class MultiRobotProblem;

/// \brief Asynchronous retiming of composite solution paths along a temporal plan graph.
///
/// A composite path moves the team in lockstep (MakespanMetric). The retimer builds the path's
/// TemporalPlanGraph and schedules every robot as early as its precedences allow, at its top speed; the
/// result is a timed plan with precedences, and a composite path with a state at every event time on
/// which the lockstep timing reproduces that schedule (in each interval every robot either waits or moves
/// at its top speed), so Benchmark and SimpleSetup keep working with it.
class Retimer
{
public:
    /// \brief For robots of bounding radii \a radii in \a space, timed by \a metric.
    Retimer(MultiRobotSpacePtr space, MakespanMetric metric, std::vector<double> radii,
            TemporalPlanGraph::Options options = {});
    /// \brief The retimer of \a problem's robots (bounding radii of its collision checker).
    static Retimer forProblem(const MultiRobotProblem& problem);

    /// \brief Pair tests one retimer (and its copies) may spend in all its graph builds
    /// (TemporalPlanGraph::Options::pairTestsLeft: every candidate pair or robot run examined): bounds the
    /// retiming and the shortening rounds of large teams on long plans (track N = 100: the first graph
    /// about 9e6, each shortening round about as much), which then keep the best plan so far. A count, not
    /// seconds, so that the same seed gives the same plan on a busy machine.
    static constexpr std::uint64_t kPairTestBudget = 30'000'000;
    /// \brief Retiming gives up (retime() returns nothing) once \a stop returns true (e.g. at a time
    /// limit) or the retimer's kPairTestBudget is spent.
    void setStopCondition(std::function<bool()> stop) { options_.stop = std::move(stop); }
    /// \brief The lockstep plan of \a path (as Plan::fromPath, robots named after the subspaces).
    Plan lockstepPlan(const ompl::geometric::PathGeometric& path) const;
    /// \brief The retimed plan of \a plan, with precedences; nothing if no graph could be built or (unless
    /// \a orLonger) the schedule would be longer than \a plan. A longer schedule (pairs that moved together
    /// take turns) still carries the precedences that keep the plan collision-free with delays.
    std::optional<Plan> retime(const Plan& plan, bool orLonger = false) const;
    /// \brief retime(lockstepPlan(path), orLonger).
    std::optional<Plan> retime(const ompl::geometric::PathGeometric& path, bool orLonger = false) const;
    /// \brief The composite path through every time at which some robot of \a plan changes its velocity
    /// (starts, stops, turns): on it the lockstep timing reproduces \a plan.
    ompl::geometric::PathGeometric toPath(const Plan& plan, const ompl::base::SpaceInformationPtr& si) const;
    /// \brief Makes \a path (a path of this space) toPath(plan, ...) in place: its states are overwritten,
    /// only those it lacks allocated (no copy of a path of many states).
    void toPath(const Plan& plan, ompl::geometric::PathGeometric& path) const;

    const MultiRobotSpacePtr& space() const { return space_; }
    const MakespanMetric& metric() const { return metric_; }
    const std::vector<double>& radii() const { return radii_; }
    /// \brief Pair tests this retimer and its copies may still spend (see kPairTestBudget).
    std::uint64_t pairTestsLeft() const { return *options_.pairTestsLeft; }

private:
    MultiRobotSpacePtr space_;
    MakespanMetric metric_;
    std::vector<double> radii_;
    TemporalPlanGraph::Options options_;
};
}  // namespace ompl_cdr
