#pragma once

#include <Eigen/Core>
#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/datastructures/NearestNeighbors.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/RandomNumbers.h>

#include "ompl_cdr/CollisionChecker.h"
#include "ompl_cdr/Plan.h"
#include "ompl_cdr/mapf/Objective.h"
#include "ompl_cdr/planners/CompositeRegion.h"
#include "ompl_cdr/planners/CompositeSkeleton.h"
#include "ompl_cdr/planners/SkeletonRoadmap.h"
#include "ompl_cdr/skeleton/Skeleton.h"
#include "ompl_cdr/skeleton/Workspace.h"

namespace ompl_cdr
{
class MultiRobotProblem;
class Retimer;
}  // namespace ompl_cdr

namespace ompl_cdr
{
/// \brief Composite Dynamic Region-biased RRT (CDR-RRT): a composite RRT over the team's compound space
/// guided by composite regions that slide along composite skeleton edges; the composite skeleton is built
/// lazily from MAPF solutions (CBS or PBS) on a refined workspace skeleton (SkeletonRoadmap).
///
/// The space must be a CompoundStateSpace of N SE2StateSpace or N SE3StateSpace subspaces (robot i is
/// subspace i), e.g. MultiRobotSpace. Each iteration samples, with probability `explore`, the whole space,
/// with probability `goal_bias` the goal, and otherwise every robot inside its own region ball; extends
/// the nearest tree node so that no robot moves more than `range` metres; and advances the composite
/// region while it contains the new node. Robots already inside their ball (and robots that wait on the
/// composite edge) keep their pose from the nearest node. With a collision checker (built from the
/// workspace by the workspace constructor, or set with setCollisionChecker()), robots whose own motion
/// would hit an obstacle or another robot are held back so that the others still move; every motion added
/// to the tree is checked by the space information's motion validator, so paths are valid whatever the
/// filter does. Orientations are sampled and reached for every robot unless setRotationMatters() declares
/// a robot rotation invariant.
///
/// @anchor gCDRRRT
/// @par External documentation
/// C. McBeth, J. Motes, D. Uwacu, M. Morales and N. M. Amato, Scalable Multi-robot Motion Planning for
/// Congested Environments With Topological Guidance (the CDR-RRT paper; this implementation follows its
/// Algorithms 1-3, deviations in docs/cdrrrt.md).
/// @par
/// J. Denny, R. Sandström, A. Bregger and N. M. Amato, Dynamic Region-biased Rapidly-exploring Random
/// Trees, in Algorithmic Foundations of Robotics XII (WAFR 2016), Springer, 2020.
/// @par
/// Design, parameters (one vocabulary with DRRRT) and measurements: docs/cdrrrt.md.
class CDRRRT : public ompl::base::Planner
{
public:
    /// \brief A planner for the team whose robots have bounding radii \a radii (robot i = subspace i),
    /// guided by \a skeleton (in the frame of the robots' positions). setWorkspace() and
    /// setCollisionChecker() add the per-robot motion filter and the roadmap detour. Throws
    /// ompl::Exception naming the argument for a null skeleton, a radius that is not positive and finite,
    /// or a space that is not a compound of one SE2/SE3 space per radius.
    CDRRRT(const ompl::base::SpaceInformationPtr& si, std::shared_ptr<const skeleton::Skeleton> skeleton,
           std::vector<double> radii);
    /// \brief A planner for the team of bounding radii \a radii in \a workspace (the obstacles the
    /// validity checker also sees): builds the workspace skeleton (2D medial axis, 3D mean-curvature
    /// skeleton) pruned to the smallest robot diameter, and a checker of discs/spheres of these radii for
    /// the per-robot motion filter. Throws ompl::Exception as the skeleton constructor does, and when the
    /// workspace has another dimension than the robots' spaces or no skeleton can be built from it.
    CDRRRT(const ompl::base::SpaceInformationPtr& si, const skeleton::Workspace& workspace,
           std::vector<double> radii);
    ~CDRRRT() override;

    /// \brief The planner for a problem built by ProblemFactory: the scenario's workspace skeleton (pruned
    /// to the smallest robot diameter), the checker's robot radii, the workspace and the checker; robots
    /// checked as discs/spheres are declared rotation invariant.
    static std::shared_ptr<CDRRRT> forProblem(const MultiRobotProblem& problem);

    /// \brief Workspace geometry: region samples are rejected per robot against it (cheap clearance test)
    /// and off-skeleton starts and goals are joined to the roadmap by visible spurs.
    void setWorkspace(const skeleton::Workspace& workspace);
    /// \brief Per-robot motion filtering (used when every robot is a disc or sphere): a robot whose own
    /// swept motion hits an obstacle or another robot stays at the nearest node's pose. Throws
    /// ompl::Exception when its robot count differs from the number of radii.
    void setCollisionChecker(CollisionCheckerPtr checker);
    /// \brief Which robots' orientations are planned (default: all). A robot marked false is declared
    /// rotation invariant: it keeps the nearest node's orientation, also at the goal, so only mark
    /// robots whose orientation neither the validity checker nor the goal looks at.
    void setRotationMatters(std::vector<bool> matters);
    const std::vector<bool>& getRotationMatters() const { return rotationMatters_; }

    /// \brief Seeds the planner's random numbers (its only source of randomness): the same seed on the same
    /// problem gives the same tree and path, also within one process.
    void setSeed(std::uint32_t seed) { rng_.setLocalSeed(seed); }

    using ompl::base::Planner::solve;
    /// \brief Grows the tree until a goal is reached or \a ptc fires. Called again after a success without
    /// clear(), it returns the solution found at once (as OMPL's RRT does).
    ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
    void clear() override;
    void setup() override;
    void getPlannerData(ompl::base::PlannerData& data) const override;

    // Parameters (declared with declareParam; table with units and defaults in docs/cdrrrt.md, shared
    // vocabulary with DRRRT).

    /// \brief Largest distance (metres) any one robot moves in one extension; a robot whose rotation
    /// matters counts its rotation angle times its radius as distance.
    void setRange(double range) { range_ = range; }
    double getRange() const { return range_; }
    /// \brief Probability of sampling the whole composite space (epsilon).
    void setExplore(double explore) { explore_ = explore; }
    double getExplore() const { return explore_; }
    /// \brief Region ball radius / robot radius.
    void setRegionFactor(double factor) { regionFactor_ = factor; }
    double getRegionFactor() const { return regionFactor_; }
    /// \brief Failed extensions towards a region (tau) after which its composite edge is forbidden.
    void setMaxFailures(unsigned int failures) { maxFailures_ = failures; }
    unsigned int getMaxFailures() const { return maxFailures_; }
    /// \brief Failed edges from one composite vertex before it is forbidden and growth backtracks.
    void setMaxEdges(unsigned int edges) { maxEdges_ = edges; }
    unsigned int getMaxEdges() const { return maxEdges_; }
    /// \brief Arc length (metres) between a region's consecutive stops on its edge; 0 means the mean
    /// robot diameter.
    void setIntermediateSpacing(double spacing) { intermediateSpacing_ = spacing; }
    double getIntermediateSpacing() const { return intermediateSpacing_; }
    /// \brief "CBS" or "PBS" (case-insensitive); the other one is the fallback.
    void setMapf(const std::string& mapf);
    std::string getMapf() const { return mapf_; }
    /// \brief What the MAPF solver minimises on the roadmap: "makespan" or "soc" (sum of costs).
    void setMapfObjective(const std::string& objective);
    std::string getMapfObjective() const;
    /// \brief Probability of sampling the goal.
    void setGoalBias(double bias) { goalBias_ = bias; }
    double getGoalBias() const { return goalBias_; }
    /// \brief Roadmap vertex spacing along skeleton edges (metres); 0 means 1.5 x the largest robot
    /// diameter.
    void setRoadmapSpacing(double spacing) { roadmapSpacing_ = spacing; }
    double getRoadmapSpacing() const { return roadmapSpacing_; }
    /// \brief Low-level expansion budget of one MAPF call, in thousands per robot (deterministic).
    void setMapfBudget(unsigned int kiloExpansions) { mapfBudget_ = kiloExpansions; }
    unsigned int getMapfBudget() const { return mapfBudget_; }
    /// \brief Wall-clock cap of one MAPF solver call, seconds (safety net behind mapf_budget).
    void setMapfTime(double seconds) { mapfTime_ = seconds; }
    double getMapfTime() const { return mapfTime_; }
    /// \brief Probability that a robot already inside its ball is moved to the ball centre.
    void setCentreBias(double bias) { centreBias_ = bias; }
    double getCentreBias() const { return centreBias_; }
    /// \brief Whether region-guided robots blocked by an obstacle detour via a visible roadmap vertex
    /// (needs the collision checker).
    void setDetour(bool detour) { detour_ = detour; }
    bool getDetour() const { return detour_; }
    /// \brief Whether the solution is shortened before it is returned: random shortcuts between points
    /// of two path segments, drawn from the planner's own RNG (so the seed fixes the result; OMPL's
    /// PathSimplifier seeds its own generator), each checked with the motion validator.
    void setShortcut(bool shortcut) { shortcut_ = shortcut; }
    bool getShortcut() const { return shortcut_; }
    /// \brief Whether the solution is retimed along its temporal plan graph (Retimer: robots move
    /// asynchronously, each as early as its precedences allow) and each robot's own path then shortened
    /// where the others' timed motions permit (PlanShortener) before it is returned.
    void setRetime(bool retime) { retime_ = retime; }
    bool getRetime() const { return retime_; }
    /// \brief Whether a retimed solution's robots get their own paths shortened (PlanShortener; on by
    /// default, needs retime).
    void setRobotShortcut(bool shortcut) { robotShortcut_ = shortcut; }
    bool getRobotShortcut() const { return robotShortcut_; }
    /// \brief Anytime makespan improvement after the first solution (MakespanImprover: the robot arriving
    /// last is re-planned alone in space-time among the others, repeatedly, and the plan rescheduled), in
    /// thousands of search expansions in all, shared with the team re-plan after it (setTeamReplan()):
    /// a work limit, so the seed fixes the result; 0: off. Needs retime and the collision checker of
    /// sphere-like robots.
    void setAnytimeBudget(unsigned int kiloExpansions) { anytimeBudget_ = kiloExpansions; }
    unsigned int getAnytimeBudget() const { return anytimeBudget_; }
    /// \brief Whether the anytime step, after the critical-robot re-plans (MakespanImprover, then with at
    /// most half of anytime_budget), re-plans the whole team by prioritized planning in orders taken from
    /// the plan (TeamReplanner) with the rest, and keeps the result (polished by MakespanImprover with
    /// what is left) if it arrives earlier. On by default; needs anytime_budget > 0.
    void setTeamReplan(bool team) { teamReplan_ = team; }
    bool getTeamReplan() const { return teamReplan_; }
    /// \brief The timed plan, with its precedences, whose event times the solution path goes through
    /// (robots named after the subspaces); nothing unless the current solution was retimed.
    const std::optional<Plan>& retimedPlan() const { return retimedPlan_; }
    /// \brief Seconds the current solution's retiming and shortening took (inside solve()).
    double retimeSeconds() const { return retimeSeconds_; }
    /// \brief Seconds the current solution's anytime improvement took (inside solve(), after retiming).
    double anytimeSeconds() const { return anytimeSeconds_; }
    /// \brief Makespan of the current solution's retimed plan before the anytime improvement.
    double firstMakespan() const { return makespanBeforeAnytime_; }
    /// \brief Paper's capacities (several robots share a wide spot) instead of one robot per vertex/edge.
    void setShareWidth(bool share) { shareWidth_ = share; }
    bool getShareWidth() const { return shareWidth_; }

    /// \brief The roadmap MAPF runs on (after the first solve()).
    const std::shared_ptr<const SkeletonRoadmap>& roadmap() const { return roadmap_; }
    /// \brief The composite skeleton (after the first solve()).
    const CompositeSkeleton* compositeSkeleton() const { return composite_.get(); }
    /// \brief The skeleton that guides the planner.
    const skeleton::Skeleton& guideSkeleton() const { return *skeleton_; }
    /// \brief The checker of the per-robot motion filter (null when there is none).
    const CollisionCheckerPtr& collisionChecker() const { return checker_; }

    // Statistics of the current run (since clear()).
    std::uint64_t iterations() const { return iterations_; }
    std::uint64_t regionSamples() const { return regionSamples_; }
    std::uint64_t compositeEdgesCreated() const { return composite_ ? composite_->edgesCreated() : 0; }
    std::uint64_t failedEdges() const { return composite_ ? composite_->failedEdges() : 0; }
    std::uint64_t backtracks() const { return composite_ ? composite_->backtracks() : 0; }
    std::uint64_t mapfCalls() const { return composite_ ? composite_->mapfCalls() : 0; }
    double mapfSeconds() const { return composite_ ? composite_->mapfSeconds() : 0.0; }
    std::uint64_t edgesTraversed() const { return edgesTraversed_; }

private:
    struct Motion
    {
        ompl::base::State* state{nullptr};
        Motion* parent{nullptr};
    };
    enum class Phase
    {
        None,   ///< no guidance (MAPF found nothing): plain composite RRT with goal bias
        Start,  ///< moving from the start configuration onto the start roadmap vertices
        Edge,   ///< along the front composite edge
        Goal,   ///< from the goal roadmap vertices to the goal configuration
        Done    ///< guidance used up: goal-biased sampling
    };
    /// What one iteration samples.
    enum class Mode
    {
        Explore,  ///< the whole space
        Goal,     ///< the goal
        Region    ///< every robot in its region ball
    };

    void checkArguments();
    void declareParameters();
    void freeMemory();
    bool initGuidance(const ompl::base::PlannerTerminationCondition& ptc);
    void startPhase(Phase phase);
    void applyGrowStatus(CompositeSkeleton::GrowStatus status);
    void nextRegion();
    /// Advances the composite region (and on to the next ones) while it contains \a p.
    void advanceRegion(const std::vector<Eigen::Vector3d>& p);
    void regionFailed(const ompl::base::PlannerTerminationCondition& ptc);
    /// The robots the tree has not brought into their ball of the current region (the node nearest to
    /// the ball centres counts).
    std::vector<std::size_t> robotsShortOfRegion();

    /// Result of growing a tree towards a state (as in RRTConnect).
    enum class Extension
    {
        Trapped,
        Advanced,
        Reached
    };
    /// Extends \a tree from its node nearest to \a target by at most range_ in the space's metric (all
    /// robots move or none, as RRTConnect); \a added is the new node (or the node equal to \a target).
    Extension extendTree(ompl::NearestNeighbors<Motion*>& tree, const ompl::base::State* target,
                         ompl::base::State* scratch, Motion*& added);
    /// One bidirectional step without guidance: extend one tree towards a uniform sample, then connect
    /// the other tree to the new node, alternating the trees (the reference behaviour of OMPL's
    /// RRTConnect). Returns true with the joined nodes of the start tree and of the goal tree.
    bool growBidirectional(ompl::base::State* sample, ompl::base::State* scratch,
                           ompl::base::GoalSampleableRegion& goal, Motion*& startSide, Motion*& goalSide);
    /// Largest per-robot travel (metres, a rotation counts by its arc at the bounding radius).
    double longestTravel(const ompl::base::State* a, const ompl::base::State* b) const;
    /// Warns when roadmap vertices are invalid for the space information's validity checker (skeleton
    /// and checker describe different worlds); stops when \a ptc holds.
    void checkRoadmapAgainstValidity(const ompl::base::PlannerTerminationCondition& ptc) const;

    // The steps of one solve() iteration.
    bool guided() const { return region_ && phase_ != Phase::None && phase_ != Phase::Done; }
    Mode chooseMode();
    void sampleTarget(Mode mode, const ompl::base::GoalSampleableRegion& goal, ompl::base::State* target);
    /// Robots whose move would be pointless keep \a nearest's pose in \a target: those already inside
    /// their ball (region sampling), and the rotation of rotation-invariant robots.
    void keepSettledRobots(Mode mode, const ompl::base::State* nearest, ompl::base::State* target);
    /// Whether \a robot at \a p (inside its ball) would touch one of the robots \a outside their balls if
    /// that robot stood at its ball centre; such a robot is not kept (keepSettledRobots).
    bool crowdsOutsideRobot(std::size_t robot, const Eigen::Vector3d& p,
                            const std::vector<std::size_t>& outside) const;
    /// \a target, or the point of the way there (in \a scratch) where the farthest robot has moved range.
    ompl::base::State* limitToRange(const ompl::base::State* from, ompl::base::State* target,
                                    ompl::base::State* scratch) const;
    /// Adds the motion from \a nearest to \a target to the tree when it is valid (after the filter).
    Motion* extend(Motion* nearest, ompl::base::State* target, Mode mode);
    /// Books the extension's outcome on the region and moves guidance on.
    void updateRegion(Mode mode, const Motion* added, const ompl::base::PlannerTerminationCondition& ptc);
    /// Adds the path to \a solution (joined to the goal tree at \a goalSide, if any; shortened and retimed
    /// as the parameters say) to the problem definition.
    ompl::base::PlannerStatus reportSolution(Motion* solution, Motion* goalSide,
                                             const ompl::base::PlannerTerminationCondition& ptc);
    /// The tree path from the start to \a solution, on along the goal tree from \a goalSide if not null.
    std::shared_ptr<ompl::geometric::PathGeometric> treePath(const Motion* solution,
                                                             const Motion* goalSide) const;

    Eigen::Vector3d position(const ompl::base::State* state, std::size_t robot) const;
    void setPosition(ompl::base::State* state, std::size_t robot, const Eigen::Vector3d& p) const;
    void copyRobot(ompl::base::State* to, const ompl::base::State* from, std::size_t robot) const;
    void copyRotation(ompl::base::State* to, const ompl::base::State* from, std::size_t robot) const;
    std::vector<Eigen::Vector3d> positions(const ompl::base::State* state) const;
    /// Rotation angle of robot \a robot between two states.
    double rotation(const ompl::base::State* a, const ompl::base::State* b, std::size_t robot) const;
    /// Shortens \a path by random shortcuts between points of two of its segments (see shortcut_), until
    /// the tries are used up or \a ptc holds.
    void shortenPath(ompl::geometric::PathGeometric& path,
                     const ompl::base::PlannerTerminationCondition& ptc);
    /// The retimer of the robots, stopped by \a ptc; nothing unless the space is a MultiRobotSpace and the
    /// objective a MakespanObjective.
    std::optional<Retimer> makeRetimer(const ompl::base::PlannerTerminationCondition& ptc) const;
    /// Retimes solutionPath_ into retimedPlan_ (retimePath()), improves its makespan (improveMakespan(),
    /// replanTeam()) and makes solutionPath_ go through the final plan's event times (Retimer::toPath).
    void retimeSolution(const ompl::base::PlannerTerminationCondition& ptc);
    /// Retimes, then shortens the plan of \a path into retimedPlan_ if that shortens its makespan.
    void retimePath(const Retimer& retimer, const ompl::geometric::PathGeometric& path,
                    const ompl::base::PlannerTerminationCondition& ptc);
    /// Improves retimedPlan_'s makespan (see setAnytimeBudget()) within \a expansions and sets
    /// anytimeExpansions_ to what it spent.
    void improveMakespan(const Retimer& retimer, const ompl::base::PlannerTerminationCondition& ptc,
                         std::uint64_t expansions);
    /// Re-plans retimedPlan_'s whole team (TeamReplanner, see setTeamReplan()) with the anytime budget
    /// not spent yet (anytimeExpansions_, which it adds to), polishes a result with the critical-robot
    /// step and keeps it if that arrives earlier.
    void replanTeam(const Retimer& retimer, const ompl::base::PlannerTerminationCondition& ptc);
    /// Samples robot \a robot in its region ball (rejection against the workspace when known).
    Eigen::Vector3d sampleInRegion(std::size_t robot);
    /// Robot \a robot's pose uniformly within its subspace's bounds.
    void sampleUniform(ompl::base::State* state, std::size_t robot);
    /// Holds back robots whose own motion collides; returns false when nothing moves. With \a detour a
    /// robot whose straight motion hits an obstacle first tries roadmapDetour().
    bool filterMotion(const ompl::base::State* from, ompl::base::State* to, bool detour) const;
    /// For a robot that cannot move straight from \a from to \a to: the roadmap point (vertex or polyline
    /// point) it can reach straight from \a from that is closest to \a to and closer to it than \a from
    /// (corners of narrow corridors, where a robot left behind by the tree could otherwise never catch up
    /// with its region).
    std::optional<Eigen::Vector3d> roadmapDetour(std::size_t robot, const Eigen::Vector3d& from,
                                                 const Eigen::Vector3d& to) const;

    std::shared_ptr<const skeleton::Skeleton> skeleton_;
    std::vector<double> radii_;
    std::vector<bool> rotationMatters_;
    /// keepSettledRobots' per-iteration lists, kept from iteration to iteration (no allocation per sample).
    std::vector<char> settled_;
    std::vector<std::size_t> outside_;
    std::optional<skeleton::Workspace> workspace_;
    CollisionCheckerPtr checker_;
    int dimension_{2};

    double range_{4.0};
    double explore_{0.05};
    double regionFactor_{2.0};
    unsigned int maxFailures_{20};
    unsigned int maxEdges_{10};
    double intermediateSpacing_{0.0};
    std::string mapf_{"CBS"};
    mapf::Objective mapfObjective_{mapf::Objective::Makespan};
    double goalBias_{0.05};
    double roadmapSpacing_{0.0};
    unsigned int mapfBudget_{10};
    double mapfTime_{5.0};
    bool shareWidth_{false};
    double centreBias_{0.0};
    bool detour_{true};
    bool shortcut_{true};
    bool retime_{true};
    bool robotShortcut_{true};
    std::optional<Plan> retimedPlan_;
    double retimeSeconds_{0.0};
    // 1000, not 20: one re-plan of maze_cross_3d N = 6's critical robot through the 3D tunnel's space-time
    // lattice takes over 100k expansions, so 20k gave up on the first; where the improver converges sooner
    // (paper 2D families, N = 100) it stops by itself with the same plan (docs/results.md, issue 13).
    unsigned int anytimeBudget_{1000};
    double anytimeSeconds_{0.0};
    double makespanBeforeAnytime_{0.0};
    unsigned int anytimeReplans_{0};
    unsigned int anytimeAccepted_{0};
    std::uint64_t anytimeExpansions_{0};  ///< spent by the anytime steps on the current solution
    bool teamReplan_{true};
    bool teamAccepted_{false};

    std::shared_ptr<ompl::NearestNeighbors<Motion*>> nn_;
    /// The goal tree of the bidirectional growth (rooted at goal samples; parents point towards the goal).
    std::shared_ptr<ompl::NearestNeighbors<Motion*>> goalTree_;
    Motion* startRoot_{nullptr};
    Motion* goalRoot_{nullptr};
    bool startTreeTurn_{true};
    /// Failed start/goal connection regions of the current guidance (after max_edges it is abandoned).
    unsigned int connectionFailures_{0};
    ompl::RNG rng_;

    std::shared_ptr<const SkeletonRoadmap> roadmap_;
    /// Every roadmap polyline point, sorted by x: the candidates of roadmapDetour().
    std::vector<Eigen::Vector3d> detourPoints_;
    std::unique_ptr<CompositeSkeleton> composite_;
    std::optional<CompositeRegion> region_;
    Phase phase_{Phase::None};
    bool pendingGrow_{false};
    std::vector<Eigen::Vector3d> startPositions_;
    std::vector<Eigen::Vector3d> goalPositions_;
    Motion* lastGoalMotion_{nullptr};
    /// The goal-tree node joined to lastGoalMotion_ (nullptr when the start tree reached the goal).
    Motion* lastGoalSide_{nullptr};
    /// The path returned for lastGoalMotion_ (a repeated solve() returns it again).
    std::shared_ptr<ompl::geometric::PathGeometric> solutionPath_;

    std::atomic<std::uint64_t> iterations_{0};
    std::atomic<std::uint64_t> edgesTraversed_{0};
    std::uint64_t regionSamples_{0};
};
}  // namespace ompl_cdr
