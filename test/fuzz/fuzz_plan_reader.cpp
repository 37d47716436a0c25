// libFuzzer target: the plan-file reader on arbitrary bytes. Anything but a PlanError or a plan is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "ompl_cdr/PlanIO.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    try
    {
        ompl_cdr::parsePlan(std::string(reinterpret_cast<const char*>(data), size), "fuzz.plan.yaml");
    }
    catch (const ompl_cdr::PlanError&)
    {
    }
    return 0;
}
