// cdr_skeleton: computes (or loads) a scenario's workspace skeleton and reports, draws and saves it.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>

#include "ompl_cdr/ScenarioLoader.h"
#include "ompl_cdr/WorkspaceSkeleton.h"
#include "ompl_cdr/skeleton/SkeletonIO.h"
#include "ompl_cdr/skeleton/SkeletonSvg.h"

namespace
{
const char* kUsage =
    "Usage: cdr_skeleton --scenario FILE [--robots N] [--svg FILE] [--out FILE] [--min-width W]\n"
    "                    [--compute] [--json]\n"
    "Computes the workspace skeleton of a scenario (2D medial axis, or 3D mean-curvature skeleton in a\n"
    "build with CGAL), or loads the scenario's precomputed skeleton file.\n"
    "  --scenario FILE  scenario YAML (required)\n"
    "  --robots N       team size for a scenario family (the family's default otherwise)\n"
    "  --svg FILE       draw the workspace, the robots and the skeleton coloured by width\n"
    "  --out FILE       save the skeleton in the text format of docs/skeleton.md\n"
    "  --min-width W    remove the parts of edges narrower than W metres\n"
    "  --compute        compute even if the scenario ships a skeleton file\n"
    "  --json           print one JSON object as the last line\n"
    "Exit codes: 0 ok, 2 bad input.\n";

std::string jsonString(const std::string& s)
{
    std::string out = "\"";
    for (char c : s)
    {
        if (c == '"' || c == '\\')
            out += '\\', out += c;
        else if (static_cast<unsigned char>(c) < 0x20)
        {
            char buffer[8];
            std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
            out += buffer;
        }
        else
            out += c;
    }
    return out + "\"";
}

std::string number(double v)
{
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", v);
    return buffer;
}

int badInput(const std::string& message)
{
    std::cerr << "cdr_skeleton: " << message << "\n";
    return 2;
}
}  // namespace

int main(int argc, char** argv)
{
    std::string scenarioFile, svgFile, outFile;
    std::optional<int> robots;
    bool json = false;
    ompl_cdr::WorkspaceSkeletonOptions options;
    for (int i = 1; i < argc; ++i)
    {
        const std::string arg = argv[i];
        auto value = [&]() -> std::optional<std::string>
        {
            if (i + 1 >= argc)
                return std::nullopt;
            return std::string(argv[++i]);
        };
        if (arg == "--help" || arg == "-h")
        {
            std::cout << kUsage;
            return 0;
        }
        else if (arg == "--json")
            json = true;
        else if (arg == "--compute")
            options.usePrecomputed = false;
        else if (arg == "--scenario" || arg == "--svg" || arg == "--out" || arg == "--robots" ||
                 arg == "--min-width")
        {
            const auto v = value();
            if (!v)
                return badInput(arg + " needs a value\n" + kUsage);
            if (arg == "--scenario")
                scenarioFile = *v;
            else if (arg == "--svg")
                svgFile = *v;
            else if (arg == "--out")
                outFile = *v;
            else
            {
                char* end = nullptr;
                const double x = std::strtod(v->c_str(), &end);
                if (end == v->c_str() || *end != '\0')
                    return badInput(arg + ": '" + *v + "' is not a number");
                if (arg == "--robots")
                {
                    if (x < 1 || x != static_cast<int>(x))
                        return badInput("--robots: '" + *v + "' is not a positive integer");
                    robots = static_cast<int>(x);
                }
                else
                {
                    if (!(x >= 0.0))
                        return badInput("--min-width: must not be negative");
                    options.minWidth = x;
                }
            }
        }
        else
            return badInput("unknown argument '" + arg + "'\n" + kUsage);
    }
    if (scenarioFile.empty())
        return badInput(std::string("--scenario is required\n") + kUsage);

    ompl_cdr::Scenario scenario;
    ompl_cdr::WorkspaceSkeletonInfo info;
    ompl_cdr::skeleton::Skeleton skeleton;
    try
    {
        scenario = ompl_cdr::loadScenario(scenarioFile, robots);
        skeleton = ompl_cdr::workspaceSkeleton(scenario, options, &info);
    }
    catch (const ompl_cdr::ScenarioError& e)
    {
        return badInput(e.what());
    }
    catch (const std::exception& e)
    {
        return badInput(scenarioFile + ": " + e.what());
    }

    try
    {
        if (!outFile.empty())
            ompl_cdr::skeleton::saveSkeleton(skeleton, outFile);
        if (!svgFile.empty())
        {
            ompl_cdr::skeleton::SkeletonSvgOptions svg;
            svg.title = scenario.name + " skeleton";
            double diameter = 0.0;
            for (const ompl_cdr::Robot& r : scenario.robots)
            {
                const double radius = r.geometry.boundingRadius(scenario.dimension);
                diameter = std::max(diameter, 2 * radius);
                svg.markers.push_back({r.start.position, radius, "#1f77b4", true, ""});
                svg.markers.push_back({r.goal.position, radius, "#d62728", false, ""});
            }
            svg.highlightNarrowerThan = diameter;
            ompl_cdr::skeleton::writeSkeletonSvg(svgFile, scenario.workspace, skeleton, svg);
        }
    }
    catch (const std::exception& e)
    {
        return badInput(e.what());
    }

    std::cout << "scenario " << scenario.name << " (" << scenario.file << "), " << scenario.robots.size()
              << " robots, " << scenario.dimension << "D\n";
    std::cout << "skeleton from " << ompl_cdr::toString(info.source)
              << (info.file.empty() ? "" : " " + info.file) << " in " << number(info.seconds)
              << " s: " << skeleton.numVertices() << " vertices, " << skeleton.numEdges() << " edges, "
              << skeleton.numComponents() << " components, cycle rank " << skeleton.cycleRank() << ", width "
              << number(skeleton.minWidth()) << " .. " << number(skeleton.maxWidth()) << " m, length "
              << number(skeleton.totalLength()) << " m\n";
    if (!outFile.empty())
        std::cout << "saved " << outFile << "\n";
    if (!svgFile.empty())
        std::cout << "drew " << svgFile << "\n";
    if (json)
    {
        std::ostringstream j;
        j << "{\"scenario\":" << jsonString(scenario.name) << ",\"file\":" << jsonString(scenario.file)
          << ",\"robots\":" << scenario.robots.size() << ",\"dimension\":" << scenario.dimension
          << ",\"source\":" << jsonString(ompl_cdr::toString(info.source))
          << ",\"vertices\":" << skeleton.numVertices() << ",\"edges\":" << skeleton.numEdges()
          << ",\"components\":" << skeleton.numComponents() << ",\"cycle_rank\":" << skeleton.cycleRank()
          << ",\"min_width\":" << number(skeleton.minWidth())
          << ",\"max_width\":" << number(skeleton.maxWidth())
          << ",\"total_length\":" << number(skeleton.totalLength())
          << ",\"build_time_s\":" << number(info.seconds) << "}";
        std::cout << j.str() << std::endl;
    }
    return 0;
}
