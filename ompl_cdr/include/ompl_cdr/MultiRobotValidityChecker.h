#pragma once

#include <ompl/base/StateValidityChecker.h>

#include "ompl_cdr/CollisionChecker.h"
#include "ompl_cdr/MultiRobotSpace.h"

namespace ompl_cdr
{
/// \brief OMPL state validity for a MultiRobotSpace: the composite CollisionChecker check (every robot in
/// the workspace, off the obstacles and off every other robot). Thread safe.
class MultiRobotValidityChecker : public ompl::base::StateValidityChecker
{
public:
    MultiRobotValidityChecker(const ompl::base::SpaceInformationPtr& si, MultiRobotSpacePtr space,
                              CollisionCheckerPtr checker);

    bool isValid(const ompl::base::State* state) const override;

    /// \brief Fills \a poses (resized to the robot count) with the robots' transforms in \a state.
    static void readPoses(const MultiRobotSpace& space, const ompl::base::State* state,
                          std::vector<Eigen::Isometry3d>& poses);

    const CollisionCheckerPtr& checker() const { return checker_; }

private:
    MultiRobotSpacePtr space_;
    CollisionCheckerPtr checker_;
};
}  // namespace ompl_cdr
