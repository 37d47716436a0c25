#include "ompl_cdr/WorkspaceSkeleton.h"

#include <chrono>
#include <filesystem>
#include <stdexcept>

#include "ompl_cdr/skeleton/SkeletonIO.h"

#ifdef OMPL_CDR_WITH_CGAL
#include "ompl_cdr/skeleton/CurvatureSkeleton3D.h"
#endif

namespace ompl_cdr
{
namespace
{
namespace fs = std::filesystem;

/// A relative skeleton path is taken relative to the scenario file when it does not exist as given.
std::string resolve(const Scenario& scenario, const std::string& file)
{
    const fs::path p(file);
    if (p.is_absolute() || fs::exists(p) || scenario.file.empty())
        return file;
    return (fs::path(scenario.file).parent_path() / p).string();
}

std::string where(const Scenario& scenario)
{
    return scenario.file.empty() ? scenario.name : scenario.file;
}
}  // namespace

std::string toString(SkeletonSource source)
{
    switch (source)
    {
        case SkeletonSource::File:
            return "file";
        case SkeletonSource::MedialAxis2D:
            return "medial_axis_2d";
        case SkeletonSource::CurvatureSkeleton3D:
            return "curvature_skeleton_3d";
    }
    return "unknown";
}

skeleton::Skeleton computeWorkspaceSkeleton(const skeleton::Workspace& workspace, double minWidth)
{
    skeleton::Skeleton result(workspace.dimension);
    if (workspace.dimension == 2)
        result = skeleton::computeMedialAxis2D(workspace);
    else
#ifdef OMPL_CDR_WITH_CGAL
        result = skeleton::computeCurvatureSkeleton3D(workspace);
#else
        throw std::invalid_argument(
            "a 3D workspace needs the mean-curvature skeleton, and this build has no "
            "CGAL (configure with -DOMPL_CDR_WITH_CGAL=ON)");
#endif
    return minWidth > 0.0 ? result.pruned(minWidth) : result;
}

skeleton::Skeleton workspaceSkeleton(const Scenario& scenario, const WorkspaceSkeletonOptions& options,
                                     WorkspaceSkeletonInfo* info)
{
    const auto start = std::chrono::steady_clock::now();
    WorkspaceSkeletonInfo local;
    WorkspaceSkeletonInfo& out = info ? *info : local;
    out = WorkspaceSkeletonInfo{};
    skeleton::Skeleton result;

    if (options.usePrecomputed && scenario.skeletonFile)
    {
        out.source = SkeletonSource::File;
        out.file = resolve(scenario, *scenario.skeletonFile);
        try
        {
            result = skeleton::loadSkeleton(out.file);
        }
        catch (const skeleton::SkeletonIOError& e)
        {
            throw ScenarioError(where(scenario) + ": skeleton: " + e.what());
        }
        if (result.dimension() != scenario.dimension)
            throw ScenarioError(where(scenario) + ": skeleton: " + out.file + " is a " +
                                std::to_string(result.dimension()) + "D skeleton, the scenario is " +
                                std::to_string(scenario.dimension) + "D");
    }
    else if (scenario.dimension == 2)
    {
        out.source = SkeletonSource::MedialAxis2D;
        skeleton::MedialAxis2DOptions medialAxis = options.medialAxis;
        medialAxis.minWidth = 0.0;  // applied below, the same way as for a loaded skeleton
        if (options.terminate)
            medialAxis.terminate = options.terminate;
        try
        {
            result = skeleton::MedialAxis2D(medialAxis).compute(scenario.workspace);
        }
        catch (const std::invalid_argument& e)
        {
            throw ScenarioError(where(scenario) + ": workspace: " + e.what());
        }
    }
    else
    {
        out.source = SkeletonSource::CurvatureSkeleton3D;
#ifdef OMPL_CDR_WITH_CGAL
        try
        {
            skeleton::CurvatureSkeletonOptions curvature;
            curvature.terminate = options.terminate;
            result = skeleton::computeCurvatureSkeleton3D(scenario.workspace, curvature);
        }
        catch (const skeleton::CurvatureSkeletonError& e)
        {
            throw ScenarioError(where(scenario) + ": workspace: 3D skeleton: " + e.what());
        }
        catch (const std::invalid_argument& e)
        {
            throw ScenarioError(where(scenario) + ": workspace: " + e.what());
        }
#else
        throw ScenarioError(where(scenario) +
                            ": a 3D scenario needs the mean-curvature skeleton, and this build has no CGAL "
                            "(configure with -DOMPL_CDR_WITH_CGAL=ON), or give the scenario a precomputed "
                            "'skeleton' file");
#endif
    }
    if (options.minWidth > 0.0)
        result = result.pruned(options.minWidth);
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
}
}  // namespace ompl_cdr
