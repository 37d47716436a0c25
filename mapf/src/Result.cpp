#include "ompl_cdr/mapf/Result.h"

namespace ompl_cdr::mapf
{
std::string toString(Status status)
{
    switch (status)
    {
        case Status::Solved:
            return "solved";
        case Status::NoSolution:
            return "no_solution";
        case Status::GaveUp:
            return "gave_up";
    }
    return "unknown";
}

std::string toString(StopReason reason)
{
    switch (reason)
    {
        case StopReason::None:
            return "none";
        case StopReason::TimeLimit:
            return "time_limit";
        case StopReason::HighLevelLimit:
            return "high_level_limit";
        case StopReason::LowLevelLimit:
            return "low_level_limit";
        case StopReason::Terminated:
            return "terminated";
        case StopReason::SearchExhausted:
            return "search_exhausted";
    }
    return "unknown";
}
}  // namespace ompl_cdr::mapf
