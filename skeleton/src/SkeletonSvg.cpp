#include "ompl_cdr/skeleton/SkeletonSvg.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "ompl_cdr/skeleton/QuerySkeleton.h"

namespace ompl_cdr::skeleton
{
namespace
{
/// The viridis colour scale at t in [0, 1], by linear interpolation between a few of its stops.
std::string viridis(double t)
{
    static const std::array<std::array<double, 3>, 6> stops{
        {{68, 1, 84}, {65, 68, 135}, {42, 120, 142}, {34, 168, 132}, {122, 209, 81}, {253, 231, 37}}};
    t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0) * (stops.size() - 1);
    const std::size_t i = std::min(static_cast<std::size_t>(t), stops.size() - 2);
    const double f = t - static_cast<double>(i);
    char buffer[8];
    std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x",
                  static_cast<int>(std::lround(stops[i][0] * (1 - f) + stops[i + 1][0] * f)),
                  static_cast<int>(std::lround(stops[i][1] * (1 - f) + stops[i + 1][1] * f)),
                  static_cast<int>(std::lround(stops[i][2] * (1 - f) + stops[i + 1][2] * f)));
    return buffer;
}

std::string escape(const std::string& text)
{
    std::string out;
    for (char c : text)
    {
        switch (c)
        {
            case '&':
                out += "&amp;";
                break;
            case '<':
                out += "&lt;";
                break;
            case '>':
                out += "&gt;";
                break;
            case '"':
                out += "&quot;";
                break;
            default:
                out += c;
        }
    }
    return out;
}
}  // namespace

std::string skeletonSvg(const Workspace& workspace, const Skeleton& skeleton,
                        const SkeletonSvgOptions& options)
{
    const Box& b = workspace.bounds;
    const double width = std::max(b.max.x() - b.min.x(), 1e-9),
                 height = std::max(b.max.y() - b.min.y(), 1e-9);
    const double scale = options.pixelsPerMetre > 0.0 ? options.pixelsPerMetre : 1000.0 / width;
    const double margin = 20.0, legendHeight = 50.0;
    const double pxWidth = width * scale + 2 * margin, pxHeight = height * scale + 2 * margin + legendHeight;
    // SVG's y axis points down: flip so the picture looks like the workspace seen from above.
    auto X = [&](double x) { return margin + (x - b.min.x()) * scale; };
    auto Y = [&](double y) { return margin + (b.max.y() - y) * scale; };

    std::ostringstream s;
    s.setf(std::ios::fixed);
    s.precision(2);
    s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << pxWidth << "\" height=\"" << pxHeight
      << "\" viewBox=\"0 0 " << pxWidth << ' ' << pxHeight << "\">\n";
    if (!options.title.empty())
        s << "<title>" << escape(options.title) << "</title>\n";
    s << "<defs><marker id=\"arrow\" viewBox=\"0 0 10 10\" refX=\"5\" refY=\"5\" markerWidth=\"4\" "
         "markerHeight=\"4\" "
         "orient=\"auto-start-reverse\"><path d=\"M 0 0 L 10 5 L 0 10 z\" "
         "fill=\"#d62728\"/></marker></defs>\n";
    s << "<rect x=\"0\" y=\"0\" width=\"" << pxWidth << "\" height=\"" << pxHeight << "\" fill=\"white\"/>\n";
    s << "<rect class=\"bounds\" x=\"" << X(b.min.x()) << "\" y=\"" << Y(b.max.y()) << "\" width=\""
      << width * scale << "\" height=\"" << height * scale
      << "\" fill=\"#f7f7f7\" stroke=\"black\" stroke-width=\"2\"/>\n";

    // Obstacles; 3D boxes seen from above are drawn translucent so stacked ones show.
    const char* obstacleFill =
        workspace.dimension == 3 ? "fill=\"#606060\" fill-opacity=\"0.35\"" : "fill=\"#808080\"";
    // Obstacles may reach beyond the bounds: show only what lies inside.
    s << "<clipPath id=\"boundsClip\"><rect x=\"" << X(b.min.x()) << "\" y=\"" << Y(b.max.y())
      << "\" width=\"" << width * scale << "\" height=\"" << height * scale
      << "\"/></clipPath>\n<g clip-path=\"url(#boundsClip)\">\n";
    for (const Box& box : workspace.boxes)
        s << "<rect class=\"obstacle\" x=\"" << X(box.min.x()) << "\" y=\"" << Y(box.max.y()) << "\" width=\""
          << (box.max.x() - box.min.x()) * scale << "\" height=\"" << (box.max.y() - box.min.y()) * scale
          << "\" " << obstacleFill << "/>\n";
    for (const Polygon& polygon : workspace.polygons)
    {
        s << "<polygon class=\"obstacle\" points=\"";
        for (const Eigen::Vector2d& v : polygon.vertices)
            s << X(v.x()) << ',' << Y(v.y()) << ' ';
        s << "\" " << obstacleFill << "/>\n";
    }
    s << "</g>\n";

    // Skeleton edges coloured by width.
    const double wMin = skeleton.minWidth(), wMax = skeleton.maxWidth();
    auto colorOf = [&](double w) { return viridis(wMax > wMin ? (w - wMin) / (wMax - wMin) : 0.5); };
    for (std::size_t e = 0; e < skeleton.numEdges(); ++e)
    {
        const SkeletonEdge& edge = skeleton.edge(e);
        const bool narrow =
            options.highlightNarrowerThan > 0.0 && edge.width() < options.highlightNarrowerThan;
        s << "<polyline class=\"edge\" data-edge=\"" << e << "\" data-width=\"" << edge.width()
          << "\" points=\"";
        for (const Eigen::Vector3d& p : edge.points)
            s << X(p.x()) << ',' << Y(p.y()) << ' ';
        s << "\" fill=\"none\" stroke=\"" << (narrow ? std::string("#d62728") : colorOf(edge.width()))
          << "\" stroke-width=\"" << options.strokePixels
          << "\" stroke-linecap=\"round\" stroke-linejoin=\"round\""
          << (narrow ? " stroke-dasharray=\"6 4\"" : "") << "><title>edge " << e << ": width " << edge.width()
          << " m, length " << edge.length() << " m</title></polyline>\n";
    }
    if (options.query)
    {
        const Skeleton& qs = options.query->skeleton();
        for (const DirectedEdge& d : options.query->edges())
        {
            // An arrow at the middle of each directed edge shows which way it runs.
            const double len = qs.edge(d.edge).length();
            const Eigen::Vector3d a = qs.pointAt(d, 0.45 * len), c = qs.pointAt(d, 0.55 * len);
            s << "<line class=\"query\" x1=\"" << X(a.x()) << "\" y1=\"" << Y(a.y()) << "\" x2=\"" << X(c.x())
              << "\" y2=\"" << Y(c.y())
              << "\" stroke=\"#d62728\" stroke-width=\"2\" marker-end=\"url(#arrow)\"/>\n";
        }
    }
    if (options.drawVertices)
    {
        for (std::size_t v = 0; v < skeleton.numVertices(); ++v)
        {
            const Eigen::Vector3d& p = skeleton.vertex(v).position;
            const bool deadEnd = skeleton.degree(v) <= 1;
            s << "<circle class=\"vertex\" cx=\"" << X(p.x()) << "\" cy=\"" << Y(p.y()) << "\" r=\""
              << (deadEnd ? 3.0 : 4.5) << "\" fill=\"" << (deadEnd ? "white" : "black")
              << "\" stroke=\"black\" stroke-width=\"1.5\"><title>vertex " << v << ": clearance "
              << skeleton.vertex(v).clearance << " m</title></circle>\n";
        }
    }
    for (const SvgMarker& m : options.markers)
    {
        s << "<circle class=\"marker\" cx=\"" << X(m.position.x()) << "\" cy=\"" << Y(m.position.y())
          << "\" r=\"" << std::max(m.radius * scale, 1.5) << "\" fill=\""
          << (m.filled ? escape(m.color) : "none") << "\" stroke=\"" << escape(m.color)
          << "\" stroke-width=\"1.5\" fill-opacity=\"0.6\"/>\n";
        if (!m.label.empty())
            s << "<text x=\"" << X(m.position.x()) + m.radius * scale + 2 << "\" y=\""
              << Y(m.position.y()) - 2 << "\" font-family=\"sans-serif\" font-size=\"11\">" << escape(m.label)
              << "</text>\n";
    }

    // Legend: the colour scale from the narrowest to the widest edge.
    const double ly = pxHeight - legendHeight + 10, lx = margin,
                 lw = std::min(300.0, pxWidth - 2 * margin - 200);
    s << "<defs><linearGradient id=\"widthScale\">";
    for (int k = 0; k <= 10; ++k)
        s << "<stop offset=\"" << k * 10 << "%\" stop-color=\"" << viridis(k / 10.0) << "\"/>";
    s << "</linearGradient></defs>\n";
    s << "<rect x=\"" << lx << "\" y=\"" << ly << "\" width=\"" << std::max(lw, 50.0)
      << "\" height=\"12\" fill=\"url(#widthScale)\" stroke=\"black\" stroke-width=\"0.5\"/>\n";
    s << "<text x=\"" << lx << "\" y=\"" << ly + 28
      << "\" font-family=\"sans-serif\" font-size=\"12\">edge width " << std::setprecision(3) << wMin
      << " m</text>\n";
    s << "<text x=\"" << lx + std::max(lw, 50.0) << "\" y=\"" << ly + 28
      << "\" font-family=\"sans-serif\" font-size=\"12\" text-anchor=\"end\">" << wMax << " m</text>\n";
    s << "<text x=\"" << lx + std::max(lw, 50.0) + 15 << "\" y=\"" << ly + 11
      << "\" font-family=\"sans-serif\" font-size=\"12\">" << skeleton.numVertices() << " vertices, "
      << skeleton.numEdges() << " edges, cycle rank " << skeleton.cycleRank() << "</text>\n";
    s << "</svg>\n";
    return s.str();
}

void writeSkeletonSvg(const std::string& path, const Workspace& workspace, const Skeleton& skeleton,
                      const SkeletonSvgOptions& options)
{
    std::ofstream out(path);
    if (!out)
        throw std::runtime_error(path + ": cannot open for writing");
    out << skeletonSvg(workspace, skeleton, options);
    out.close();
    if (!out)
        throw std::runtime_error(path + ": write failed");
}
}  // namespace ompl_cdr::skeleton
