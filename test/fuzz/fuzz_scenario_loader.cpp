// libFuzzer target: the scenario loader on arbitrary bytes. Any outcome but a ScenarioError or a scenario
// is a bug: a crash, a sanitizer report, an escaping exception, a hang or runaway memory (scripts/fuzz.sh).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "ompl_cdr/ScenarioLoader.h"

namespace fs = std::filesystem;

namespace
{
fs::path inputFile;
}

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
    // The loader reads paths; URDF files are resolved next to the scenario, so the shipped robots are
    // linked into the scratch directory.
    const fs::path dir = fs::temp_directory_path() / ("ompl_cdr_fuzz_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    std::error_code ignored;
    fs::create_directory_symlink(fs::path(OMPL_CDR_SOURCE_DIR) / "scenarios" / "robots", dir / "robots",
                                 ignored);
    inputFile = dir / "input.yaml";
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    {
        std::ofstream out(inputFile, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    }
    try
    {
        ompl_cdr::scenarioTeamSizes(inputFile.string());
        ompl_cdr::loadScenario(inputFile.string());
    }
    catch (const ompl_cdr::ScenarioError&)
    {
    }
    return 0;
}
