// One progress line for long runs: "<program>: 7/40 runs (RRT), 12 s elapsed, ETA 57 s".
#pragma once

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <utility>

namespace ompl_cdr::tools
{
/// \brief Counts finished items and prints done/total, elapsed time and an estimate of the time left to
/// stderr: one line rewritten in place (\\r) on a terminal, one plain line per item otherwise (logs).
class ProgressLine
{
public:
    ProgressLine(std::string program, unsigned int total, std::string unit)
        : program_(std::move(program)),
          unit_(std::move(unit)),
          total_(total),
          terminal_(isatty(STDERR_FILENO) != 0)
    {
    }

    /// \brief One more item done; \a what names it (e.g. the planner).
    void step(const std::string& what)
    {
        ++done_;
        const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
        const double left = elapsed / done_ * (total_ > done_ ? total_ - done_ : 0);
        std::cerr << (terminal_ ? "\r" : "") << program_ << ": " << done_ << "/" << total_ << " " << unit_
                  << " (" << what << "), " << seconds(elapsed) << " elapsed, ETA " << seconds(left)
                  << (terminal_ ? "\033[K" : "\n") << std::flush;
    }

    /// \brief Ends the line on a terminal.
    void finish()
    {
        if (terminal_ && done_ > 0)
            std::cerr << "\n";
    }

private:
    using Clock = std::chrono::steady_clock;

    static std::string seconds(double s)
    {
        const long total = std::lround(s);
        if (total < 120)
            return std::to_string(total) + " s";
        return std::to_string(total / 60) + " min " + std::to_string(total % 60) + " s";
    }

    std::string program_, unit_;
    unsigned int total_, done_{0};
    bool terminal_;
    Clock::time_point start_{Clock::now()};
};
}  // namespace ompl_cdr::tools
