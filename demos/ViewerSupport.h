// The HTML viewer as the tools write it: cdr_plan --html and cdr_viewer.
#pragma once

#include <optional>
#include <string>

#include "ompl_cdr/CommandLine.h"
#include "ompl_cdr/PlanHtml.h"
#include "ompl_cdr/WorkspaceSkeleton.h"

namespace ompl_cdr::tools
{
/// \brief Adds the viewer's options: --html FILE and --html-skeleton.
inline void addViewerOptions(CommandLine& cli)
{
    cli.addOption("html", "FILE", "write a self-contained HTML page that plays the plan (docs/viewer.md)");
    cli.addFlag("html-skeleton", "show the workspace skeleton in the HTML page (computes it if not shipped)");
}

/// \brief Writes the viewer if --html was given; returns the file written. Throws on unwritable files, a
/// plan that does not fit the scenario, or a skeleton that cannot be had.
inline std::optional<std::string> writeViewer(const CommandLine& cli, const Scenario& scenario,
                                              const Plan& plan, const std::string& title)
{
    if (!cli.has("html"))
        return std::nullopt;
    PlanHtmlOptions options;
    options.title = title;
    std::optional<skeleton::Skeleton> overlay;
    if (cli.flag("html-skeleton"))
        overlay = workspaceSkeleton(scenario);
    options.skeleton = overlay ? &*overlay : nullptr;
    writePlanHtml(scenario, plan, cli.get("html"), options);
    return cli.get("html");
}
}  // namespace ompl_cdr::tools
