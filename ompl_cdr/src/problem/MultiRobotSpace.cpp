#include "ompl_cdr/MultiRobotSpace.h"

#include <ompl/base/spaces/RealVectorBounds.h>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ob = ompl::base;

namespace ompl_cdr
{
double robotInscribedRadius(const RobotGeometry& geometry, int dimension)
{
    switch (geometry.shape)
    {
        case RobotGeometry::Shape::Disc:
        case RobotGeometry::Shape::Sphere:
            return geometry.radius;
        case RobotGeometry::Shape::Cylinder:
            return dimension == 2 ? geometry.radius : std::min(geometry.radius, 0.5 * geometry.length);
        case RobotGeometry::Shape::Box:
            return dimension == 2 ? geometry.halfExtents.head<2>().minCoeff()
                                  : geometry.halfExtents.minCoeff();
    }
    return 0.0;
}

double rotationAngle(const Pose& a, const Pose& b, int dimension)
{
    if (dimension == 2)
    {
        const double d = std::remainder(b.yaw - a.yaw, 2.0 * M_PI);
        return std::abs(d);
    }
    const double dot = std::abs(a.orientation.normalized().dot(b.orientation.normalized()));
    return 2.0 * std::acos(std::min(1.0, dot));
}

MultiRobotSpace::MultiRobotSpace(const Scenario& scenario)
    : robotCount_(static_cast<unsigned int>(scenario.robots.size())), dimension_(scenario.dimension)
{
    if (dimension_ != 2 && dimension_ != 3)
        throw std::invalid_argument("MultiRobotSpace: dimension must be 2 or 3");
    if (robotCount_ == 0)
        throw std::invalid_argument("MultiRobotSpace: the scenario has no robots");
    setName("MultiRobot" + std::to_string(dimension_) + "D");
    const skeleton::Box& ws = scenario.workspace.bounds;
    for (const Robot& robot : scenario.robots)
    {
        const double shrink = robotInscribedRadius(robot.geometry, dimension_);
        ob::RealVectorBounds bounds(dimension_);
        for (int k = 0; k < dimension_; ++k)
        {
            double lo = ws.min[k] + shrink;
            double hi = ws.max[k] - shrink;
            if (lo >= hi)  // a robot as wide as the workspace: keep a degenerate but usable interval
                lo = hi = 0.5 * (ws.min[k] + ws.max[k]);
            bounds.setLow(k, lo);
            bounds.setHigh(k, hi);
        }
        ob::StateSpacePtr sub;
        if (dimension_ == 2)
        {
            auto se2 = std::make_shared<ob::SE2StateSpace>();
            se2->setBounds(bounds);
            sub = se2;
        }
        else
        {
            auto se3 = std::make_shared<ob::SE3StateSpace>();
            se3->setBounds(bounds);
            sub = se3;
        }
        sub->setName(robot.name);
        addSubspace(sub, 1.0);
    }
    lock();
}

Eigen::Vector3d MultiRobotSpace::position(const ob::State* state, unsigned int robot) const
{
    if (dimension_ == 2)
    {
        const auto* s = se2(state, robot);
        return {s->getX(), s->getY(), 0.0};
    }
    const auto* s = se3(state, robot);
    return {s->getX(), s->getY(), s->getZ()};
}

double MultiRobotSpace::yaw(const ob::State* state, unsigned int robot) const
{
    return se2(state, robot)->getYaw();
}

Eigen::Quaterniond MultiRobotSpace::orientation(const ob::State* state, unsigned int robot) const
{
    if (dimension_ == 2)
        return Eigen::Quaterniond(Eigen::AngleAxisd(se2(state, robot)->getYaw(), Eigen::Vector3d::UnitZ()));
    const auto& r = se3(state, robot)->rotation();
    return Eigen::Quaterniond(r.w, r.x, r.y, r.z);
}

Pose MultiRobotSpace::pose(const ob::State* state, unsigned int robot) const
{
    Pose p;
    p.position = position(state, robot);
    if (dimension_ == 2)
    {
        p.yaw = yaw(state, robot);
        p.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(p.yaw, Eigen::Vector3d::UnitZ()));
    }
    else
        p.orientation = orientation(state, robot);
    return p;
}

Eigen::Isometry3d MultiRobotSpace::transform(const ob::State* state, unsigned int robot) const
{
    Eigen::Isometry3d tf = Eigen::Isometry3d::Identity();
    tf.translation() = position(state, robot);
    tf.linear() = orientation(state, robot).toRotationMatrix();
    return tf;
}

double MultiRobotSpace::translation(const ob::State* a, const ob::State* b, unsigned int robot) const
{
    return (position(a, robot) - position(b, robot)).norm();
}

double MultiRobotSpace::rotation(const ob::State* a, const ob::State* b, unsigned int robot) const
{
    if (dimension_ == 2)
        return std::abs(std::remainder(yaw(b, robot) - yaw(a, robot), 2.0 * M_PI));
    const double dot = std::abs(orientation(a, robot).dot(orientation(b, robot)));
    return 2.0 * std::acos(std::min(1.0, dot));
}

void MultiRobotSpace::setPose(ob::State* state, unsigned int robot, const Pose& pose) const
{
    auto* compound = state->as<StateType>();
    if (dimension_ == 2)
    {
        auto* s = compound->as<ob::SE2StateSpace::StateType>(robot);
        s->setXY(pose.position.x(), pose.position.y());
        s->setYaw(pose.yaw);
        return;
    }
    auto* s = compound->as<ob::SE3StateSpace::StateType>(robot);
    s->setXYZ(pose.position.x(), pose.position.y(), pose.position.z());
    const Eigen::Quaterniond q = pose.orientation.normalized();
    s->rotation().w = q.w();
    s->rotation().x = q.x();
    s->rotation().y = q.y();
    s->rotation().z = q.z();
}

void MultiRobotSpace::setStartState(ob::State* state, const Scenario& scenario) const
{
    for (unsigned int i = 0; i < robotCount_; ++i)
        setPose(state, i, scenario.robots[i].start);
}

void MultiRobotSpace::setGoalState(ob::State* state, const Scenario& scenario) const
{
    for (unsigned int i = 0; i < robotCount_; ++i)
        setPose(state, i, scenario.robots[i].goal);
}
}  // namespace ompl_cdr
