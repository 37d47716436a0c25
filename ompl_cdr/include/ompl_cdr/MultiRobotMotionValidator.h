#pragma once

#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <optional>

#include "ompl_cdr/CollisionChecker.h"
#include "ompl_cdr/MultiRobotSpace.h"

namespace ompl_cdr
{
/// \brief Checks composite motions so that "valid" means valid along the whole continuous motion.
///
/// - Exact mode (every robot sphere-like: disc, sphere, 2D cylinder): rotation cannot change what such a
///   robot occupies, so only translations matter; each robot's swept capsule is checked against the
///   obstacles with FCL and every nearby pair's closest approach is computed in closed form. No
///   resolution is involved.
/// - Discrete mode (any other team): states are checked so that no point of any robot moves more than
///   \a resolution metres between two checks (translation + rotation angle x bounding radius), against
///   robots grown by the bound on what discrete checking can miss: resolution^2 / (8 r) for a disc or
///   sphere of radius r, resolution / 2 for any other shape. The resolution shrinks by the state space's
///   valid-segment-count factor (Benchmark's "strict" re-check raises it).
///
/// A stop condition (setStopCondition, ScopedStop) ends checks early with "invalid", never "valid".
class MultiRobotMotionValidator : public ompl::base::MotionValidator
{
public:
    enum class Mode
    {
        Auto,     ///< exact when every robot is sphere-like, discrete otherwise
        Discrete  ///< always discrete (inflated) checking
    };

    MultiRobotMotionValidator(const ompl::base::SpaceInformationPtr& si, MultiRobotSpacePtr space,
                              CollisionCheckerPtr checker, double resolution = 0.05, Mode mode = Mode::Auto);

    bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
    bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                     std::pair<ompl::base::State*, double>& lastValid) const override;

    /// \brief True if motions are checked exactly (no discretisation).
    bool exact() const { return exact_; }
    /// \brief Metres per robot between checked states (discrete mode; also the step of the lastValid search).
    double resolution() const { return resolution_; }
    /// \brief The grown checker used by discrete mode (null in exact mode).
    const CollisionCheckerPtr& inflatedChecker() const { return inflated_; }

    /// \brief How far any point of robot \a robot moves from \a s1 to \a s2 (translation plus, for robots
    /// that are not sphere-like, rotation angle times bounding radius).
    double robotTravel(const ompl::base::State* s1, const ompl::base::State* s2, unsigned int robot) const;

    /// \brief Once \a stop is true, every motion check (also one under way) ends and reports the motion
    /// invalid, which is conservative. A stock OMPL planner asks its termination condition only between
    /// iterations, and one iteration (RRTConnect's connect loop, PRM's neighbour connections) may check
    /// kilometres of motion; with the planner's condition here it returns on time. std::nullopt: never stop.
    void setStopCondition(std::optional<ompl::base::PlannerTerminationCondition> stop);

    /// \brief For its lifetime, the motion checks of \a si (if its validator is a MultiRobotMotionValidator)
    /// stop at \a stop; the previous condition is restored afterwards. Install it around a solve().
    class ScopedStop
    {
    public:
        ScopedStop(const ompl::base::SpaceInformationPtr& si,
                   const ompl::base::PlannerTerminationCondition& stop);
        ~ScopedStop();
        ScopedStop(const ScopedStop&) = delete;
        ScopedStop& operator=(const ScopedStop&) = delete;

    private:
        MultiRobotMotionValidator* validator_;
        std::optional<ompl::base::PlannerTerminationCondition> previous_;
    };

    /// \brief True when a stop condition is installed and holds (the baselines' single-robot roadmap checks
    /// stop with it too).
    bool stopRequested() const { return stop_ && (*stop_)(); }

private:
    double effectiveResolution() const;
    unsigned int stepCount(const ompl::base::State* s1, const ompl::base::State* s2) const;
    bool discreteStateValid(const ompl::base::State* state) const;
    bool exactSegmentValid(const ompl::base::State* s1, const ompl::base::State* s2, double t0,
                           double t1) const;

    MultiRobotSpacePtr space_;
    CollisionCheckerPtr checker_;
    CollisionCheckerPtr inflated_;
    double resolution_;
    bool exact_;
    std::optional<ompl::base::PlannerTerminationCondition> stop_;
};
}  // namespace ompl_cdr
