#pragma once

#include <ompl/base/StateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <Eigen/Geometry>
#include <cstddef>
#include <memory>

#include "ompl_cdr/Scenario.h"

namespace ompl_cdr
{
/// \brief The composite configuration space of a team: one named SE2 (2D) or SE3 (3D) subspace per robot,
/// in the scenario's robot order, each bounded by the workspace.
///
/// Distances are OMPL's compound distance (the weighted sum over robots); interpolation moves every robot
/// at once and linearly. Per-robot accessors read and write one robot's pose in a composite state.
class MultiRobotSpace : public ompl::base::CompoundStateSpace
{
public:
    /// \brief One subspace per robot of \a scenario, named after the robot. A robot's position bounds are the
    /// workspace bounds shrunk by the smallest half-size of its body (its radius for a disc or sphere), so
    /// no sample puts the body across a wall on the robot's narrowest side.
    explicit MultiRobotSpace(const Scenario& scenario);
    ~MultiRobotSpace() override;

    /// \brief Number of robots (subspaces).
    unsigned int robotCount() const { return robotCount_; }

    /// \brief 2 (SE2 subspaces) or 3 (SE3 subspaces).
    int dimension() const { return dimension_; }

    /// \brief The subspace of robot \a robot.
    const ompl::base::StateSpacePtr& robotSpace(unsigned int robot) const { return getSubspace(robot); }

    /// \brief The box robot \a robot's position is bounded to (2D: z = 0 at both ends).
    Eigen::AlignedBox3d positionBounds(unsigned int robot) const;

    /// \brief Position of robot \a robot in \a state (2D: z = 0).
    Eigen::Vector3d position(const ompl::base::State* state, unsigned int robot) const;

    /// \brief Yaw of robot \a robot (2D only).
    double yaw(const ompl::base::State* state, unsigned int robot) const;

    /// \brief Orientation of robot \a robot (2D: rotation by yaw about z).
    Eigen::Quaterniond orientation(const ompl::base::State* state, unsigned int robot) const;

    /// \brief Pose of robot \a robot (2D: position and yaw; 3D: position and orientation).
    Pose pose(const ompl::base::State* state, unsigned int robot) const;

    /// \brief Rigid transform body -> world of robot \a robot.
    Eigen::Isometry3d transform(const ompl::base::State* state, unsigned int robot) const;

    /// \brief Distance robot \a robot's position moves from \a a to \a b (metres).
    double translation(const ompl::base::State* a, const ompl::base::State* b, unsigned int robot) const;
    /// \brief Angle robot \a robot turns from \a a to \a b along OMPL's (shortest) interpolation, radians.
    double rotation(const ompl::base::State* a, const ompl::base::State* b, unsigned int robot) const;

    /// \brief Writes \a pose into robot \a robot's component of \a state.
    void setPose(ompl::base::State* state, unsigned int robot, const Pose& pose) const;

    /// \brief Robot \a robot's component of \a state, as an SE2 state (2D only).
    const ompl::base::SE2StateSpace::StateType* se2(const ompl::base::State* state, unsigned int robot) const
    {
        return state->as<StateType>()->as<ompl::base::SE2StateSpace::StateType>(robot);
    }
    /// \brief Robot \a robot's component of \a state, as an SE3 state (3D only).
    const ompl::base::SE3StateSpace::StateType* se3(const ompl::base::State* state, unsigned int robot) const
    {
        return state->as<StateType>()->as<ompl::base::SE3StateSpace::StateType>(robot);
    }

    /// \brief A composite state in one heap block: the compound state, its component array and every robot's
    /// SE2/SE3 state with its own component array, RealVector state, values array and SO2/SO3 state, laid out
    /// and constructed as OMPL's CompoundStateSpace::allocState builds them one allocation each.
    ///
    /// A robot's component therefore cannot be freed (or swapped into another state) on its own; every
    /// ompl_cdr use copies into components and frees whole composite states. The blocks come from the space's
    /// own pool (thread-safe): chunks of transparent huge pages where Linux grants them, freed blocks reused,
    /// all returned when the space is destroyed (not under AddressSanitizer, which then sees each block).
    /// A state must therefore be freed by the space that allocated it (not by another MultiRobotSpace,
    /// even one of the same robots) and before that space is destroyed.
    ompl::base::State* allocState() const override;
    /// \brief Frees a state of this space's allocState() (one block, kept for the next allocState());
    /// allocates nothing and does not throw.
    void freeState(ompl::base::State* state) const override;

    /// \brief Writes every robot's start (or goal) pose of the scenario into \a state.
    void setStartState(ompl::base::State* state, const Scenario& scenario) const;
    /// \copydoc setStartState
    void setGoalState(ompl::base::State* state, const Scenario& scenario) const;

private:
    class StatePool;
    unsigned int robotCount_;
    int dimension_;
    /// Where allocState()'s blocks come from: a composite path of a 100-robot plan has ~1e4 states of ~9 kB,
    /// whose fresh 4 kB pages' faults made most of Retimer::toPath's time.
    std::unique_ptr<StatePool> pool_;
};

using MultiRobotSpacePtr = std::shared_ptr<MultiRobotSpace>;

/// \brief Angle of the shortest rotation between two poses (2D: yaw difference wrapped to [0, pi]).
double rotationAngle(const Pose& a, const Pose& b, int dimension);

/// \brief The smallest half-size of a robot's body: how close its centre may get to a wall on its
/// narrowest side (disc/sphere: radius; box: smallest half extent; 3D cylinder: min(radius, length/2)).
double robotInscribedRadius(const RobotGeometry& geometry, int dimension);
}  // namespace ompl_cdr
