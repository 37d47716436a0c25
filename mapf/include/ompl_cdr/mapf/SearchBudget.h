#pragma once

#include <chrono>
#include <cstdint>

#include "ompl_cdr/mapf/Limits.h"
#include "ompl_cdr/mapf/Result.h"

namespace ompl_cdr::mapf
{
/// \brief Tracks one solve's use of its Limits. Both search levels charge it; once any limit is hit every
/// charge fails, and reason() says which limit it was.
class SearchBudget
{
public:
    explicit SearchBudget(const Limits& limits);

    /// \brief Counts one high-level expansion; false when a limit has been hit.
    bool chargeHighLevel();
    /// \brief Counts one low-level expansion; false when a limit has been hit. The clock and the
    /// termination callback are consulted every 256 low-level charges.
    bool chargeLowLevel();
    /// \brief Consults the clock and the callback now; false when a limit has been hit.
    bool check();

    bool exhausted() const { return reason_ != StopReason::None; }
    StopReason reason() const { return reason_; }
    double elapsedSeconds() const;
    std::uint64_t highLevelExpanded() const { return highLevel_; }
    std::uint64_t lowLevelExpanded() const { return lowLevel_; }

private:
    const Limits& limits_;
    std::chrono::steady_clock::time_point start_;
    std::uint64_t highLevel_{0};
    std::uint64_t lowLevel_{0};
    std::uint32_t sinceCheck_{0};
    StopReason reason_{StopReason::None};
};
}  // namespace ompl_cdr::mapf
