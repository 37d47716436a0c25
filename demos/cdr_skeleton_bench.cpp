// cdr_skeleton_bench: times the 2D medial-axis skeleton of scenarios (compute only, after loading).
#include <algorithm>
#include <chrono>
#include <ctime>
#include <exception>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "ompl_cdr/CommandLine.h"
#include "ompl_cdr/JsonObject.h"
#include "ompl_cdr/ScenarioLoader.h"
#include "ompl_cdr/skeleton/MedialAxis2D.h"

int main(int argc, char** argv)
{
    using namespace ompl_cdr;
    CommandLine cli(
        "cdr_skeleton_bench",
        "Times MedialAxis2D on the scenario's workspace (2D only), K runs per team size after one "
        "warm-up run, and reports the median, minimum and maximum wall time with the split into "
        "obstacle union, Voronoi construction and graph work (of the median run), and the median "
        "process CPU time.\nExit code: 0 ok, 2 bad input.");
    cli.addOption("scenario", "FILE", "scenario YAML file", std::nullopt, true);
    cli.addOption("robots", "N,N,...", "team sizes (default: the family's default)");
    cli.addOption("repeat", "K", "timed runs per team size", "20");
    cli.addFlag("json", "print one JSON object as the last line of stdout");
    std::vector<std::optional<int>> teams;
    int repeat = 0;
    const auto readOptions = [&]
    {
        if (cli.given("robots"))
            for (long long n : cli.getIntList("robots", 1, 100000))
                teams.push_back(static_cast<int>(n));
        repeat = static_cast<int>(cli.getInt("repeat", 1, 1000000));
    };
    if (const auto exitCode = cli.parseOrExit(argc, argv, readOptions))
        return *exitCode;
    const std::string scenarioFile = cli.get("scenario");
    const auto badInput = [](const std::string& message)
    {
        std::cerr << "cdr_skeleton_bench: " << message << "\n";
        return 2;
    };
    if (teams.empty())
        teams.push_back(std::nullopt);

    std::vector<JsonObject> runs;
    for (const std::optional<int>& team : teams)
    {
        Scenario scenario;
        try
        {
            scenario = loadScenario(scenarioFile, team);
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
        const std::size_t obstacles = scenario.workspace.boxes.size() + scenario.workspace.polygons.size();
        // The stream's default 6 significant digits; --json has them all.
        std::cout << scenario.name << " robots " << scenario.robots.size() << ": obstacles " << obstacles
                  << ", segments " << median.second.inputSegments << ", skeleton " << skeleton.numVertices()
                  << " vertices " << skeleton.numEdges() << " edges cycle rank " << skeleton.cycleRank()
                  << "; time median " << median.first * 1e3 << " ms (min " << samples.front().first * 1e3
                  << ", max " << samples.back().first * 1e3 << "; union " << median.second.unionSeconds * 1e3
                  << ", voronoi " << median.second.voronoiSeconds * 1e3 << ", graph "
                  << median.second.graphSeconds * 1e3 << "), CPU time median " << cpuMedian * 1e3
                  << " ms, over " << repeat << " runs\n";
        JsonObject run;
        run.add("robots", scenario.robots.size()).add("obstacles", obstacles);
        run.add("segments", median.second.inputSegments)
            .add("vertices", skeleton.numVertices())
            .add("edges", skeleton.numEdges())
            .add("cycle_rank", static_cast<long long>(skeleton.cycleRank()));
        run.add("median_s", median.first)
            .add("min_s", samples.front().first)
            .add("max_s", samples.back().first)
            .add("cpu_median_s", cpuMedian);
        run.add("union_s", median.second.unionSeconds)
            .add("voronoi_s", median.second.voronoiSeconds)
            .add("graph_s", median.second.graphSeconds);
        runs.push_back(run);
    }
    if (cli.flag("json"))
    {
        JsonObject out;
        out.add("scenario", scenarioFile).add("repeat", repeat).add("runs", runs);
        std::cout << out.str() << std::endl;
    }
    return 0;
}
