#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "ompl_cdr/HugePageAllocator.h"
#include "ompl_cdr/Makespan.h"
#include "ompl_cdr/Plan.h"

namespace ompl_cdr
{
/// \brief A temporal plan graph (after MAPF-POST and the Action Dependency Graph) for a timed plan.
///
/// Every robot's own straight moves (waits left out, collinear runs at one velocity merged) are cut into
/// pieces of at most maxStep, each keeping the time span it had in the plan. The pieces of one robot follow
/// each other; two pieces of different robots whose swept bodies (bounding discs or balls around their
/// straight moves) come within collision distance get a precedence edge oriented as in the plan's timing:
/// the earlier one ends before the later one starts. Two such pieces that overlapped in time are ordered so
/// that the one waiting stands clear of the other's sweep; where that is impossible, or where one would
/// trail the other by a long piece, both moves are cut finer, and an unorderable pair's moves also at each
/// other's piece times (a robot tailing another closely is orderable only piece by piece in step). Any
/// execution that respects the edges is collision-free, whatever the delays: at any instant two robots are
/// either on pieces that never come close, or in a pair of poses that the original plan already had at one
/// time.
class TemporalPlanGraph
{
public:
    struct Options
    {
        double maxStep{0.0};     ///< metres a robot moves per piece at most (<= 0: twice the smallest radius)
        int refinements{6};      ///< times a move with an unorderable pair may be cut in two
        double clearance{1e-4};  ///< metres added to the collision distance (covers the planner's margin)
        /// When it returns true the build gives up (nothing), e.g. at the planner's time limit.
        std::function<bool()> stop;
        /// Pair tests left for this and every build sharing the pointer (one per candidate pair of pieces
        /// examined, and per robot run of a cell the sequential search looks at, whether or not its
        /// distance is computed): the build gives up (nothing) when they run out. The work grows with how
        /// often robots pass the same places, which large teams on long plans make slow; counting it
        /// instead of seconds keeps a seed's result independent of the machine's load. Null: unlimited.
        std::shared_ptr<std::uint64_t> pairTestsLeft;
        /// Vector-clock entries (pieces x robots) a build may keep: with them, a precedence that earlier
        /// ones already imply is neither searched nor kept (same schedule, far fewer precedences and pair
        /// tests when robots pass the same places many times). 0: no clocks kept; each piece knows only what
        /// its own robot's earlier pieces waited for, and is linked to the latest conflicting piece of every
        /// other robot that this does not cover (that robot's own order implies the earlier ones).
        std::size_t clockEntries{std::size_t{1} << 24};
        /// A refinement round keeps the precedences between pieces whose moves it cuts as the last round did,
        /// and searches only the pairs with a piece cut anew (the same graph and pair-test count as cutting
        /// every move and searching every pair again, which false does).
        bool reuseRounds{true};
        /// Which of two pieces that moved at the same time goes first where either could: false, the one
        /// of the lower robot; true, the one that started first in the plan. With true every such
        /// precedence runs forward in the plan's start times, as the robots' own orders and the sequential
        /// precedences do, so only pairs that can be ordered one way only can close a cycle. build() with
        /// false retries with true when the pairs' orders close a cycle.
        bool pairsByStart{false};
    };

    /// \brief The graph of \a plan for robots of bounding radii \a radii moving at the speeds of \a metric.
    /// Nothing if some simultaneous pair stays unorderable after all refinements, if the pairs' orders
    /// and the robots' own orders form a cycle (also with Options::pairsByStart), or if a robot's waypoint
    /// times decrease (or are NaN).
    static std::optional<TemporalPlanGraph> build(const Plan& plan, const std::vector<double>& radii,
                                                  const MakespanMetric& metric, const Options& options);
    static std::optional<TemporalPlanGraph> build(const Plan& plan, const std::vector<double>& radii,
                                                  const MakespanMetric& metric)
    {
        return build(plan, radii, metric, Options{});
    }

    /// \brief Every piece as early as the edges allow, each robot at its top speed: a timed plan whose
    /// robots carry the precedences (RobotPlan::precedences), so it can be executed with delays.
    Plan schedule() const;

    std::size_t pieceCount() const { return pieces_.size(); }
    std::size_t edgeCount() const { return after_.size(); }

private:
    class Builder;
    /// schedule()'s and acyclic()'s per-piece arrays.
    struct OrderScratch;
    /// True when the precedence edges and each robot's own order admit a schedule (no cycle).
    bool acyclic() const;
    /// Kahn's order over each robot's own order and the precedence edges, in the arrays of \a s: \a
    /// reached(p) once every predecessor of p was, then \a passOn(p, q) for each successor q. The number of
    /// pieces reached (fewer than all: a cycle).
    template <class Reached, class PassOn>
    std::size_t topologicalOrder(OrderScratch& s, Reached&& reached, PassOn&& passOn) const;
    template <class T>
    using Buffer = std::vector<T, HugePageAllocator<T>>;
    struct Piece
    {
        std::size_t robot{0};
        double t0{0.0}, t1{0.0};  ///< when the plan had it move
        Pose from, to;
        double duration{0.0};
        std::size_t interval{0};  ///< the plan interval it came from (pieces of one are collinear)
        bool released{false};     ///< some piece of another robot waits for this one's end
        /// 2D, \a to cut from a move: its orientation is left unset (what the yaw gives, set where a waypoint
        /// is written; the build only needs the yaw).
        bool yawOnly{false};
    };

    Plan source_;  ///< the plan built from: its robots' names and their first and last waypoints
    Buffer<Piece> pieces_;
    /// The pieces of other robots that must end before piece p starts: after_[afterStart_[p]] up to
    /// after_[afterStart_[p + 1]] (one array for all, not a vector per piece).
    Buffer<std::size_t> afterStart_, after_;
    std::vector<std::vector<std::size_t>> byRobot_;  ///< piece indices in order, per robot
};
}  // namespace ompl_cdr
