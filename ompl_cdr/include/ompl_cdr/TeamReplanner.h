#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "ompl_cdr/CollisionChecker.h"
#include "ompl_cdr/Plan.h"
#include "ompl_cdr/Retimer.h"

namespace ompl_cdr
{
class FreeSpaceGraph;
class MultiRobotProblem;

/// \brief Anytime step that re-plans the whole team of a timed plan by prioritized planning in
/// space-time (Silver 2005), in orders taken from the plan itself.
///
/// Each robot in turn is re-planned as early as possible (RobotReplanner) among only the robots
/// re-planned before it: the first ones go as a train, unhindered by those that come later, and each later
/// robot fits round all earlier ones, e.g. it enters a corridor early and waits by a wall where the train
/// can pass it. One robot re-planned against another that is not, would keep the other's waiting (a pass
/// needs both to move), which is why MakespanImprover's one-robot step cannot find such plans. The orders
/// tried: by arrival time in the plan; then the robots that travel like the first to arrive (direction
/// from start to goal) by arrival, before the others; then those others first; robots that end where they
/// start last in each (then they step aside for the others rather than block them). Their graph is a
/// FreeSpaceGraph per order (its lattice through the start of the order's first robot; orders with the
/// same first robot share it) with extra
/// vertices by the walls: from every guide point (corridor skeleton) slid along
/// each axis in turn, in every direction of signs, as far as the robot fits, so that a corridor's corner
/// cells get their outer corners (where one robot can wait) and their far sides (where another can pass).
/// A complete team (every robot re-planned, each checked exactly against all earlier ones, obstacles by
/// the graph's swept edges) is retimed (Retimer) and returned only if it arrives earlier than the input.
/// Works on plans of sphere-like robots whose rotation takes no time.
class TeamReplanner
{
public:
    struct Options
    {
        std::uint64_t expansions{1000000};  ///< space-time search expansions in all (every order)
        double spacing{0.0};                ///< lattice spacing, metres; <= 0: the robot's diameter
        std::size_t maxLattice{40000};      ///< lattice points per graph at most (coarser beyond)
        unsigned int maxOrders{3};          ///< orders tried at most
        /// A team counts only if it arrives at least this fraction of the input's makespan earlier: an
        /// order is skipped at once when some robot cannot get there in time even alone.
        double minRelativeGain{0.01};
        std::function<bool()> stop;  ///< gives up (nothing) once it returns true
    };

    /// \brief What replan() did.
    struct Report
    {
        double makespanBefore{0.0};
        double makespanAfter{0.0};  ///< of the returned plan, else makespanBefore
        unsigned int orders{0};     ///< orders tried
        unsigned int complete{0};   ///< of those, every robot re-planned in time
        int accepted{-1};           ///< the order whose team was returned (0-based), or -1
        double teamMakespan{0.0};   ///< the best complete team's makespan before retiming (0: none)
        std::uint64_t expansions{0};
        std::size_t wallVertices{0};  ///< extra graph vertices by the walls (first graph)
        /// Per order tried, where its first graph's lattice is anchored: the start of its first robot.
        std::vector<Eigen::Vector3d> anchors;
    };

    /// \brief Re-plans plans of \a retimer's robots, checked with \a checker; \a guides are the points the
    /// wall vertices are slid from (and extra graph vertices, e.g. the skeleton roadmap's points).
    TeamReplanner(Retimer retimer, CollisionCheckerPtr checker, std::vector<Eigen::Vector3d> guides,
                  Options options);

    /// \brief The re-planner of \a problem's robots (its checker), sliding from \a guides.
    static TeamReplanner forProblem(const MultiRobotProblem& problem, std::vector<Eigen::Vector3d> guides,
                                    Options options);

    /// \brief A retimed plan (with precedences) of the same robots, starts and goals that arrives earlier
    /// than \a plan (valid and timed), or nothing; \a report says how it went.
    std::optional<Plan> replan(const Plan& plan, Report& report) const;

    /// \brief The points by the walls slid from \a guides for robot \a robot of \a checker, in
    /// \a dimension (2 or 3) dimensions, at most \a reach metres per axis from the guide; those found
    /// until \a stop (if given) returns true.
    static std::vector<Eigen::Vector3d> wallPoints(const CollisionChecker& checker, std::size_t robot,
                                                   const std::vector<Eigen::Vector3d>& guides, int dimension,
                                                   double reach, const std::function<bool()>& stop = {});

private:
    bool stopped() const { return options_.stop && options_.stop(); }
    /// The orders to try (distinct, at most maxOrders).
    std::vector<std::vector<std::size_t>> orders(const Plan& plan) const;

    Retimer retimer_;
    CollisionCheckerPtr checker_;
    std::vector<Eigen::Vector3d> guides_;
    Options options_;
};
}  // namespace ompl_cdr
