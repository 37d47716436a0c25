#include "ompl_cdr/MultiRobotValidityChecker.h"

#include <cmath>

namespace ob = ompl::base;

namespace ompl_cdr
{
MultiRobotValidityChecker::MultiRobotValidityChecker(const ob::SpaceInformationPtr& si,
                                                     MultiRobotSpacePtr space, CollisionCheckerPtr checker)
    : ob::StateValidityChecker(si), space_(std::move(space)), checker_(std::move(checker))
{
}

void MultiRobotValidityChecker::readPoses(const MultiRobotSpace& space, const ob::State* state,
                                          std::vector<Eigen::Isometry3d>& poses)
{
    const unsigned int n = space.robotCount();
    poses.resize(n);
    if (space.dimension() == 2)
    {
        for (unsigned int i = 0; i < n; ++i)
        {
            const auto* s = space.se2(state, i);
            const double c = std::cos(s->getYaw()), sn = std::sin(s->getYaw());
            Eigen::Isometry3d& p = poses[i];
            p.setIdentity();
            p.linear().topLeftCorner<2, 2>() << c, -sn, sn, c;
            p.translation() << s->getX(), s->getY(), 0.0;
        }
        return;
    }
    for (unsigned int i = 0; i < n; ++i)
    {
        const auto* s = space.se3(state, i);
        const auto& r = s->rotation();
        Eigen::Isometry3d& p = poses[i];
        p.setIdentity();
        p.linear() = Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
        p.translation() << s->getX(), s->getY(), s->getZ();
    }
}

bool MultiRobotValidityChecker::isValid(const ob::State* state) const
{
    thread_local std::vector<Eigen::Isometry3d> poses;
    readPoses(*space_, state, poses);
    return checker_->isValid(poses);
}
}  // namespace ompl_cdr
