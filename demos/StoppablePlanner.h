#pragma once

#include <utility>

#include <ompl/base/Planner.h>

#include "ompl_cdr/MultiRobotMotionValidator.h"

namespace ompl_cdr::tools
{
/// \brief What Benchmark runs in place of a planner whose remaining runs may be skipped
/// (cdr_benchmark --stop-after): solve() forwards to the wrapped planner until stop(), then returns TIMEOUT
/// at once. Name, specs, parameters and progress properties are the wrapped planner's, so the log reads as
/// if Benchmark ran that planner. The motion checks stop at Benchmark's time limit too
/// (MultiRobotMotionValidator::ScopedStop), so that stock planners return on time.
class StoppablePlanner : public ompl::base::Planner
{
public:
    explicit StoppablePlanner(ompl::base::PlannerPtr planner)
        : Planner(planner->getSpaceInformation(), planner->getName()), planner_(std::move(planner))
    {
        specs_ = planner_->getSpecs();
        for (const auto& param : planner_->params().getParams())
            params_.add(param.second);
        plannerProgressProperties_ = planner_->getPlannerProgressProperties();
    }

    void setProblemDefinition(const ompl::base::ProblemDefinitionPtr& pdef) override
    {
        Planner::setProblemDefinition(pdef);
        planner_->setProblemDefinition(pdef);
    }
    void setup() override
    {
        Planner::setup();
        planner_->setup();
    }
    void clear() override
    {
        Planner::clear();
        planner_->clear();
    }
    void getPlannerData(ompl::base::PlannerData& data) const override { planner_->getPlannerData(data); }
    ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override
    {
        skipped_ = stopped_;
        if (stopped_)
            return ompl::base::PlannerStatus::TIMEOUT;
        const MultiRobotMotionValidator::ScopedStop stopChecks(planner_->getSpaceInformation(), ptc);
        return planner_->solve(ptc);
    }

    /// \brief Every later solve() returns TIMEOUT without planning.
    void stop() { stopped_ = true; }
    /// \brief True if the last solve() did not run the planner.
    bool skippedLastRun() const { return skipped_; }

private:
    ompl::base::PlannerPtr planner_;
    bool stopped_{false};
    bool skipped_{false};
};
}  // namespace ompl_cdr::tools
