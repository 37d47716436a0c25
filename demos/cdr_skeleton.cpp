// cdr_skeleton: computes (or loads) a scenario's workspace skeleton and reports, draws and saves it.
#include <algorithm>
#include <exception>
#include <iostream>
#include <optional>
#include <string>

#include "ToolSupport.h"
#include "ompl_cdr/CommandLine.h"
#include "ompl_cdr/JsonObject.h"
#include "ompl_cdr/ScenarioLoader.h"
#include "ompl_cdr/WorkspaceSkeleton.h"
#include "ompl_cdr/planners/SkeletonRoadmap.h"
#include "ompl_cdr/skeleton/SkeletonIO.h"
#include "ompl_cdr/skeleton/SkeletonSvg.h"

using namespace ompl_cdr;

namespace
{
/// CDR-RRT's roadmap (SkeletonRoadmap) as a skeleton, built as CDRRRT::forProblem and the planner do.
skeleton::Skeleton roadmapSkeleton(const Scenario& scenario, WorkspaceSkeletonOptions options,
                                   WorkspaceSkeletonInfo& info)
{
    std::vector<Eigen::Vector3d> starts, goals;
    std::vector<double> radii;
    if (scenario.robots.empty())
        throw std::invalid_argument(
            "--roadmap needs robots (the roadmap is split at their starts and goals)");
    for (const Robot& r : scenario.robots)
    {
        starts.push_back(r.start.position);
        goals.push_back(r.goal.position);
        radii.push_back(r.geometry.boundingRadius(scenario.dimension));
    }
    if (options.minWidth <= 0.0)
        options.minWidth = 2.0 * *std::min_element(radii.begin(), radii.end());
    const skeleton::Skeleton skel = workspaceSkeleton(scenario, options, &info);
    const SkeletonRoadmap roadmap(skel, starts, goals, radii,
                                  SkeletonRoadmapOptions::forWorkspace(scenario.workspace));
    std::cout << "roadmap: " << roadmap.numVertices() << " vertices (" << roadmap.numWaitingVertices()
              << " waiting), " << roadmap.numEdges() << " edges\n";
    return roadmap.asSkeleton();
}
}  // namespace

int main(int argc, char** argv)
{
    CommandLine cli("cdr_skeleton",
                    "Computes the workspace skeleton of a scenario (2D medial axis, or 3D mean-curvature "
                    "skeleton in a build with CGAL), or loads the scenario's precomputed skeleton file.\n"
                    "Exit code: 0 ok, 1 stopped at the time limit, 2 bad input.");
    tools::addScenarioOptions(cli);
    cli.addOption("svg", "FILE", "draw the workspace, the robots and the skeleton coloured by width");
    cli.addOption("out", "FILE", "save the skeleton in the text format of docs/skeleton.md");
    cli.addOption("min-width", "METRES", "remove the parts of edges narrower than this", "0");
    cli.addFlag("compute", "compute even if the scenario ships a skeleton file");
    cli.addFlag("roadmap",
                "report, draw and save CDR-RRT's MAPF roadmap for the scenario's robots instead (skeleton "
                "pruned to the smallest robot diameter, split at starts and goals, waiting vertices)");
    cli.addOption("time", "SECONDS", "time limit for loading and computing", "60");
    cli.addFlag("json", "print one JSON object as the last line of stdout");

    WorkspaceSkeletonOptions options;
    const auto readOptions = [&]
    {
        tools::checkScenarioOptions(cli);
        options.minWidth = cli.getDouble("min-width", 0.0, 1e6);
        options.usePrecomputed = !cli.flag("compute");
        options.terminate =
            tools::deadline(std::chrono::steady_clock::now(), cli.getDouble("time", 0.0, 1e7));
    };
    if (const auto exitCode = cli.parseOrExit(argc, argv, readOptions))
        return *exitCode;
    const std::string scenarioFile = tools::scenarioSource(cli);
    const std::string svgFile = cli.has("svg") ? cli.get("svg") : "";
    const std::string outFile = cli.has("out") ? cli.get("out") : "";

    Scenario scenario;
    WorkspaceSkeletonInfo info;
    ompl_cdr::skeleton::Skeleton skeleton;
    try
    {
        scenario = tools::loadScenario(cli, /*allowNoRobots=*/true);
        if (cli.flag("roadmap"))
            skeleton = roadmapSkeleton(scenario, options, info);
        else
            skeleton = workspaceSkeleton(scenario, options, &info);
    }
    catch (const ScenarioError& e)  // already names the file and field
    {
        std::cerr << "cdr_skeleton: " << e.what() << "\n";
        return 2;
    }
    catch (const skeleton::SkeletonTerminated& e)
    {
        std::cerr << "cdr_skeleton: " << scenarioFile << ": " << e.what() << "\n";
        return 1;
    }
    catch (const std::exception& e)
    {
        std::cerr << "cdr_skeleton: " << scenarioFile << ": " << e.what() << "\n";
        return 2;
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
            for (const Robot& r : scenario.robots)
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
        std::cerr << "cdr_skeleton: " << e.what() << "\n";
        return 2;
    }

    std::cout << "scenario " << scenario.name << " (" << scenario.file << "), " << scenario.robots.size()
              << " robots, " << scenario.dimension << "D\n";
    // The stream's default 6 significant digits are what a reader wants here; --json has them all.
    std::cout << "skeleton from " << toString(info.source) << (info.file.empty() ? "" : " " + info.file)
              << " in " << info.seconds << " s: " << skeleton.numVertices() << " vertices, "
              << skeleton.numEdges() << " edges, " << skeleton.numComponents() << " components, cycle rank "
              << skeleton.cycleRank() << ", width " << skeleton.minWidth() << " .. " << skeleton.maxWidth()
              << " m, length " << skeleton.totalLength() << " m\n";
    if (!outFile.empty())
        std::cout << "saved " << outFile << "\n";
    if (!svgFile.empty())
        std::cout << "drew " << svgFile << "\n";
    if (cli.flag("json"))
    {
        JsonObject out;
        out.add("scenario", scenario.name).add("file", scenario.file);
        out.add("robots", scenario.robots.size()).add("dimension", scenario.dimension);
        out.add("source", toString(info.source));
        out.add("vertices", skeleton.numVertices())
            .add("edges", skeleton.numEdges())
            .add("components", skeleton.numComponents())
            .add("cycle_rank", static_cast<long long>(skeleton.cycleRank()));
        out.add("min_width", skeleton.minWidth())
            .add("max_width", skeleton.maxWidth())
            .add("total_length", skeleton.totalLength())
            .add("build_time_s", info.seconds);
        std::cout << out.str() << std::endl;
    }
    return 0;
}
