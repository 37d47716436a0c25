#include "ompl_cdr/mapf/SearchBudget.h"

namespace ompl_cdr::mapf
{
SearchBudget::SearchBudget(const Limits& limits) : limits_(limits), start_(std::chrono::steady_clock::now())
{
}

double SearchBudget::elapsedSeconds() const
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

bool SearchBudget::check()
{
    if (reason_ != StopReason::None)
        return false;
    if (limits_.terminate && limits_.terminate())
        reason_ = StopReason::Terminated;
    else if (elapsedSeconds() > limits_.timeSeconds)
        reason_ = StopReason::TimeLimit;
    return reason_ == StopReason::None;
}

bool SearchBudget::chargeHighLevel()
{
    if (reason_ != StopReason::None)
        return false;
    if (highLevel_ >= limits_.maxHighLevelExpansions)
    {
        reason_ = StopReason::HighLevelLimit;
        return false;
    }
    ++highLevel_;
    return check();
}

bool SearchBudget::chargeLowLevel()
{
    if (reason_ != StopReason::None)
        return false;
    if (lowLevel_ >= limits_.maxLowLevelExpansions)
    {
        reason_ = StopReason::LowLevelLimit;
        return false;
    }
    ++lowLevel_;
    if (++sinceCheck_ >= 256)
    {
        sinceCheck_ = 0;
        return check();
    }
    return true;
}
}  // namespace ompl_cdr::mapf
