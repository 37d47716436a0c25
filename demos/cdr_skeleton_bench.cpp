// cdr_skeleton_bench: times the 2D medial-axis skeleton of scenarios (compute only, after loading).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "ompl_cdr/ScenarioLoader.h"
#include "ompl_cdr/skeleton/MedialAxis2D.h"

namespace
{
const char* kUsage =
    "Usage: cdr_skeleton_bench --scenario FILE [--robots N[,N...]] [--repeat K] [--json]\n"
    "Times MedialAxis2D on the scenario's workspace (2D only), K runs per team size after one warm-up run,\n"
    "and reports the median, minimum and maximum wall time with the split into obstacle union, Voronoi\n"
    "construction and graph work (of the median run), and the median process CPU time.\n"
    "  --scenario FILE   scenario YAML (required)\n"
    "  --robots LIST     comma-separated team sizes (the family's default otherwise)\n"
    "  --repeat K        timed runs per team size (default 20)\n"
    "  --json            print one JSON object as the last line\n"
    "Exit codes: 0 ok, 2 bad input.\n";

int badInput(const std::string& message)
{
    std::cerr << "cdr_skeleton_bench: " << message << "\n";
    return 2;
}

std::string number(double v)
{
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", v);
    return buffer;
}

bool parsePositive(const std::string& text, int& value)
{
    char* end = nullptr;
    const long v = std::strtol(text.c_str(), &end, 10);
    if (end == text.c_str() || *end != '\0' || v < 1 || v > 1000000)
        return false;
    value = static_cast<int>(v);
    return true;
}
}  // namespace

int main(int argc, char** argv)
{
    std::string scenarioFile;
    std::vector<std::optional<int>> teams;
    int repeat = 20;
    bool json = false;
    for (int i = 1; i < argc; ++i)
    {
        const std::string arg = argv[i];
        if (arg == "--help" || arg == "-h")
        {
            std::cout << kUsage;
            return 0;
        }
        if (arg == "--json")
        {
            json = true;
            continue;
        }
        if (arg != "--scenario" && arg != "--robots" && arg != "--repeat")
            return badInput("unknown argument '" + arg + "'\n" + kUsage);
        if (i + 1 >= argc)
            return badInput(arg + " needs a value");
        const std::string value = argv[++i];
        if (arg == "--scenario")
            scenarioFile = value;
        else if (arg == "--repeat")
        {
            if (!parsePositive(value, repeat))
                return badInput("--repeat: '" + value + "' is not a positive integer");
        }
        else
        {
            std::stringstream list(value);
            for (std::string item; std::getline(list, item, ',');)
            {
                int n = 0;
                if (!parsePositive(item, n))
                    return badInput("--robots: '" + item + "' is not a positive integer");
                teams.push_back(n);
            }
        }
    }
    if (scenarioFile.empty())
        return badInput(std::string("--scenario is required\n") + kUsage);
    if (teams.empty())
        teams.push_back(std::nullopt);

    std::ostringstream runs;
    for (std::size_t t = 0; t < teams.size(); ++t)
    {
        ompl_cdr::Scenario scenario;
        try
        {
            scenario = ompl_cdr::loadScenario(scenarioFile, teams[t]);
        }
        catch (const std::exception& e)
        {
            return badInput(e.what());
        }
        if (scenario.dimension != 2)
            return badInput(scenarioFile + ": dimension: the benchmark times the 2D medial axis only");
        const ompl_cdr::skeleton::MedialAxis2D medialAxis;
        std::vector<std::pair<double, ompl_cdr::skeleton::MedialAxis2DStats>> samples;
        std::vector<double> cpu;  // process CPU time: less disturbed than wall time on a shared machine
        ompl_cdr::skeleton::Skeleton skeleton;
        try
        {
            skeleton = medialAxis.compute(scenario.workspace);  // warm-up
            for (int k = 0; k < repeat; ++k)
            {
                ompl_cdr::skeleton::MedialAxis2DStats stats;
                const std::clock_t cpuStart = std::clock();
                const auto start = std::chrono::steady_clock::now();
                skeleton = medialAxis.compute(scenario.workspace, &stats);
                samples.emplace_back(
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), stats);
                cpu.push_back(static_cast<double>(std::clock() - cpuStart) / CLOCKS_PER_SEC);
            }
        }
        catch (const std::exception& e)
        {
            return badInput(scenarioFile + ": workspace: " + e.what());
        }
        std::sort(samples.begin(), samples.end(),
                  [](const auto& a, const auto& b) { return a.first < b.first; });
        const auto& median = samples[samples.size() / 2];
        std::sort(cpu.begin(), cpu.end());
        const double cpuMedian = cpu[cpu.size() / 2];
        std::cout << scenario.name << " robots " << scenario.robots.size() << ": obstacles "
                  << scenario.workspace.boxes.size() + scenario.workspace.polygons.size() << ", segments "
                  << median.second.inputSegments << ", skeleton " << skeleton.numVertices() << " vertices "
                  << skeleton.numEdges() << " edges cycle rank " << skeleton.cycleRank() << "; time median "
                  << number(median.first * 1e3) << " ms (min " << number(samples.front().first * 1e3)
                  << ", max " << number(samples.back().first * 1e3) << "; union "
                  << number(median.second.unionSeconds * 1e3) << ", voronoi "
                  << number(median.second.voronoiSeconds * 1e3) << ", graph "
                  << number(median.second.graphSeconds * 1e3) << "), CPU time median "
                  << number(cpuMedian * 1e3) << " ms, over " << repeat << " runs\n";
        runs << (t ? "," : "") << "{\"robots\":" << scenario.robots.size()
             << ",\"obstacles\":" << scenario.workspace.boxes.size() + scenario.workspace.polygons.size()
             << ",\"segments\":" << median.second.inputSegments << ",\"vertices\":" << skeleton.numVertices()
             << ",\"edges\":" << skeleton.numEdges() << ",\"cycle_rank\":" << skeleton.cycleRank()
             << ",\"median_s\":" << number(median.first) << ",\"min_s\":" << number(samples.front().first)
             << ",\"max_s\":" << number(samples.back().first) << ",\"cpu_median_s\":" << number(cpuMedian)
             << ",\"union_s\":" << number(median.second.unionSeconds)
             << ",\"voronoi_s\":" << number(median.second.voronoiSeconds)
             << ",\"graph_s\":" << number(median.second.graphSeconds) << "}";
    }
    if (json)
        std::cout << "{\"scenario\":\"" << scenarioFile << "\",\"repeat\":" << repeat << ",\"runs\":["
                  << runs.str() << "]}" << std::endl;
    return 0;
}
