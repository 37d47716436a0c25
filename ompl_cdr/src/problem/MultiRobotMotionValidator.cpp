#include "ompl_cdr/MultiRobotMotionValidator.h"

#include <ompl/base/SpaceInformation.h>
#include <algorithm>
#include <cmath>
#include <queue>
#include <stdexcept>

#include "ompl_cdr/MultiRobotValidityChecker.h"

namespace ob = ompl::base;

namespace ompl_cdr
{
namespace
{
/// States (or exact segments) checked between two looks at the stop condition: a look costs a clock read,
/// a state n collision queries.
constexpr unsigned int kStopCheckInterval = 16;
}  // namespace

MultiRobotMotionValidator::MultiRobotMotionValidator(const ob::SpaceInformationPtr& si,
                                                     MultiRobotSpacePtr space, CollisionCheckerPtr checker,
                                                     double resolution, Mode mode)
    : ob::MotionValidator(si), space_(std::move(space)), checker_(std::move(checker)), resolution_(resolution)
{
    if (!(resolution_ > 0.0) || !std::isfinite(resolution_))
        throw std::invalid_argument("MultiRobotMotionValidator: resolution must be positive");
    exact_ = mode == Mode::Auto && checker_->allSpheres();
    if (exact_)
        return;
    // What discrete checking at this resolution can miss between two checked states (see the class doc):
    // a disc or sphere moving d sweeps a capsule covered by its end copies grown by d^2 / (8 r); any other
    // body (or any pair involving one) needs d / 2, since every point is within d / 2 of an end position.
    const unsigned int n = space_->robotCount();
    std::vector<double> extra(n);
    for (unsigned int i = 0; i < n; ++i)
    {
        const double r = checker_->boundingRadius(i) - checker_->growth(i);  // the true radius of a sphere
        extra[i] = checker_->allSpheres() ? resolution_ * resolution_ / (8.0 * r) : 0.5 * resolution_;
    }
    inflated_ = checker_->inflated(extra);
}

double MultiRobotMotionValidator::effectiveResolution() const
{
    return resolution_ / std::max(1u, si_->getStateSpace()->getValidSegmentCountFactor());
}

double MultiRobotMotionValidator::robotTravel(const ob::State* s1, const ob::State* s2,
                                              unsigned int robot) const
{
    double travel = space_->translation(s1, s2, robot);
    if (!checker_->isSphere(robot))
    {
        const double reach = inflated_ ? inflated_->boundingRadius(robot) : checker_->boundingRadius(robot);
        travel += space_->rotation(s1, s2, robot) * reach;
    }
    return travel;
}

unsigned int MultiRobotMotionValidator::stepCount(const ob::State* s1, const ob::State* s2) const
{
    double longest = 0.0;
    for (unsigned int i = 0; i < space_->robotCount(); ++i)
        longest = std::max(longest, robotTravel(s1, s2, i));
    return std::max(1u, static_cast<unsigned int>(std::ceil(longest / effectiveResolution())));
}

bool MultiRobotMotionValidator::discreteStateValid(const ob::State* state) const
{
    thread_local std::vector<Eigen::Isometry3d> poses;
    MultiRobotValidityChecker::readPoses(*space_, state, poses);
    return inflated_->isValid(poses);
}

bool MultiRobotMotionValidator::exactSegmentValid(const ob::State* s1, const ob::State* s2, double t0,
                                                  double t1) const
{
    thread_local std::vector<Eigen::Vector3d> from, to;
    const unsigned int n = space_->robotCount();
    from.resize(n);
    to.resize(n);
    for (unsigned int i = 0; i < n; ++i)
    {
        // OMPL interpolates positions linearly, so sub-segments of the motion are straight too.
        const Eigen::Vector3d a = space_->position(s1, i), b = space_->position(s2, i);
        from[i] = a + t0 * (b - a);
        to[i] = a + t1 * (b - a);
    }
    return checker_->isMotionValid(from, to);
}

void MultiRobotMotionValidator::setStopCondition(std::optional<ob::PlannerTerminationCondition> stop)
{
    stop_ = std::move(stop);
}

MultiRobotMotionValidator::ScopedStop::ScopedStop(const ob::SpaceInformationPtr& si,
                                                  const ob::PlannerTerminationCondition& stop)
    : validator_(dynamic_cast<MultiRobotMotionValidator*>(si->getMotionValidator().get()))
{
    if (validator_ == nullptr)
        return;
    previous_ = validator_->stop_;
    validator_->setStopCondition(stop);
}

MultiRobotMotionValidator::ScopedStop::~ScopedStop()
{
    if (validator_ != nullptr)
        validator_->setStopCondition(previous_);
}

bool MultiRobotMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const
{
    bool ok;
    if (stopRequested())
        ok = false;
    else if (exact_)
        ok = exactSegmentValid(s1, s2, 0.0, 1.0);
    else
    {
        ok = discreteStateValid(s2);
        const unsigned int steps = stepCount(s1, s2);
        if (ok && steps > 1)
        {
            // Bisection order finds a collision in the middle of a long motion early.
            ob::State* work = si_->allocState();
            std::queue<std::pair<unsigned int, unsigned int>> pending;
            pending.emplace(1, steps - 1);
            for (unsigned int checked = 1; ok && !pending.empty(); ++checked)
            {
                if (checked % kStopCheckInterval == 0 && stopRequested())
                {
                    ok = false;
                    break;
                }
                const auto [lo, hi] = pending.front();
                pending.pop();
                const unsigned int mid = (lo + hi) / 2;
                space_->interpolate(s1, s2, static_cast<double>(mid) / steps, work);
                ok = discreteStateValid(work);
                if (lo < mid)
                    pending.emplace(lo, mid - 1);
                if (mid < hi)
                    pending.emplace(mid + 1, hi);
            }
            si_->freeState(work);
        }
    }
    if (ok)
        ++valid_;
    else
        ++invalid_;
    return ok;
}

bool MultiRobotMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2,
                                            std::pair<ob::State*, double>& lastValid) const
{
    unsigned int steps;
    if (exact_)
    {
        double longest = 0.0;
        for (unsigned int i = 0; i < space_->robotCount(); ++i)
            longest = std::max(longest, space_->translation(s1, s2, i));
        steps = std::max(1u, static_cast<unsigned int>(std::ceil(longest / effectiveResolution())));
    }
    else
        steps = stepCount(s1, s2);
    ob::State* work = exact_ ? nullptr : si_->allocState();
    unsigned int failed = 0;  // first failing (or, once stopped, first unchecked) step, 0 = none
    for (unsigned int k = 1; k <= steps && failed == 0; ++k)
    {
        bool ok;
        if (k % kStopCheckInterval == 1 && stopRequested())
            ok = false;
        else if (exact_)
            ok =
                exactSegmentValid(s1, s2, static_cast<double>(k - 1) / steps, static_cast<double>(k) / steps);
        else
        {
            space_->interpolate(s1, s2, static_cast<double>(k) / steps, work);
            ok = discreteStateValid(work);
        }
        if (!ok)
            failed = k;
    }
    if (work != nullptr)
        si_->freeState(work);
    if (failed == 0)
    {
        ++valid_;
        return true;
    }
    lastValid.second = static_cast<double>(failed - 1) / steps;
    if (lastValid.first != nullptr)
        space_->interpolate(s1, s2, lastValid.second, lastValid.first);
    ++invalid_;
    return false;
}
}  // namespace ompl_cdr
