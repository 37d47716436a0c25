// The only translation unit of ompl_cdr_skeleton_cgal that includes CGAL (Nef booleans, remeshing and
// mean curvature flow take about two minutes to compile). Everything CGAL-free lives in
// CurveGraphToSkeleton.cpp.

// Mean_curvature_flow_skeletonization picks its default sparse solver (Eigen's SimplicialLDLT) only
// when CGAL_EIGEN3_ENABLED is defined; the CGAL::CGAL target alone does not define it.
#ifndef CGAL_EIGEN3_ENABLED
#define CGAL_EIGEN3_ENABLED 1
#endif

#include "ompl_cdr/skeleton/CurvatureSkeleton3D.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Mean_curvature_flow_skeletonization.h>
#include <CGAL/Nef_nary_union_3.h>
#include <CGAL/Nef_polyhedron_3.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Random.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Face_filtered_graph.h>
#include <CGAL/boost/graph/convert_nef_polyhedron_to_polygon_mesh.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "CurvatureSkeletonDetail.h"

namespace ompl_cdr::skeleton
{
namespace
{
using ExactKernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Nef = CGAL::Nef_polyhedron_3<ExactKernel>;
using ExactMesh = CGAL::Surface_mesh<ExactKernel::Point_3>;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using FaceIndex = Mesh::Face_index;
using Mcf = CGAL::Mean_curvature_flow_skeletonization<Mesh>;
}  // namespace
}  // namespace ompl_cdr::skeleton

namespace std
{
/// MCF keeps the edges it will collapse in a std::set ordered, by default, by halfedge address, so the
/// collapse order (and the skeleton) changed from run to run. Halfedge ids are unique while it
/// collapses (it renumbers all halfedges in list order after each round of splits, and collapsing
/// creates none), so ordering by them is stable and deterministic.
template <>
struct less<ompl_cdr::skeleton::Mcf::edge_descriptor>
{
    bool operator()(const ompl_cdr::skeleton::Mcf::edge_descriptor& a,
                    const ompl_cdr::skeleton::Mcf::edge_descriptor& b) const
    {
        return key(a) < key(b);
    }
    static std::size_t key(const ompl_cdr::skeleton::Mcf::edge_descriptor& e)
    {
        return std::min(e.halfedge()->id(), e.halfedge()->opposite()->id());
    }
};
}  // namespace std

namespace ompl_cdr::skeleton
{
namespace
{
using Clock = std::chrono::steady_clock;
namespace PMP = CGAL::Polygon_mesh_processing;

double secondsSince(Clock::time_point start)
{
    return std::chrono::duration<double>(Clock::now() - start).count();
}

Eigen::Vector3d toEigen(const Point& p)
{
    return {p.x(), p.y(), p.z()};
}

Nef boxNef(const Box& b)
{
    ExactMesh mesh;
    std::array<ExactMesh::Vertex_index, 8> v;
    // Corner i has bit 0 = x, bit 1 = y, bit 2 = z at the max side.
    for (int i = 0; i < 8; ++i)
        v[i] = mesh.add_vertex(ExactKernel::Point_3((i & 1) ? b.max.x() : b.min.x(),
                                                    (i & 2) ? b.max.y() : b.min.y(),
                                                    (i & 4) ? b.max.z() : b.min.z()));
    // Counter-clockwise seen from outside: -x, +x, -y, +y, -z, +z.
    static const int faces[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                    {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
    for (const auto& f : faces)
        mesh.add_face(v[f[0]], v[f[1]], v[f[2]], v[f[3]]);
    return Nef(mesh);
}

/// Bounds minus the union of the obstacles, exactly.
Nef freeSpaceNef(const Workspace& workspace, const std::vector<Box>& obstacles)
{
    Nef space = boxNef(workspace.bounds);
    if (obstacles.empty())
        return space;
    CGAL::Nef_nary_union_3<Nef> occupied;
    for (const Box& b : obstacles)
        occupied.add_polyhedron(boxNef(b));
    return space - occupied.get_union();
}

double signedVolume(const Mesh& mesh, const std::vector<FaceIndex>& faces)
{
    double volume = 0.0;
    for (FaceIndex f : faces)
    {
        const auto h = mesh.halfedge(f);
        const Eigen::Vector3d a = toEigen(mesh.point(mesh.source(h)));
        const Eigen::Vector3d b = toEigen(mesh.point(mesh.target(h)));
        const Eigen::Vector3d c = toEigen(mesh.point(mesh.target(mesh.next(h))));
        volume += a.dot(b.cross(c)) / 6.0;
    }
    return volume;
}

/// +1 if the face's normal points out of free space, -1 if into it, 0 if the test is ambiguous.
int faceOrientation(const Workspace& workspace, const Mesh& mesh, FaceIndex f, double maxOffset)
{
    const auto h = mesh.halfedge(f);
    const Eigen::Vector3d a = toEigen(mesh.point(mesh.source(h)));
    const Eigen::Vector3d b = toEigen(mesh.point(mesh.target(h)));
    const Eigen::Vector3d c = toEigen(mesh.point(mesh.target(mesh.next(h))));
    const Eigen::Vector3d n = (b - a).cross(c - a);
    const double area2 = n.norm();
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    if (area2 <= 0.0 || longest <= 0.0)
        return 0;
    // A tenth of the centroid's distance to the nearest edge (smallest height / 3) keeps the probes
    // off the neighbouring faces.
    const double offset = std::min(0.1 * area2 / (3.0 * longest), maxOffset);
    const Eigen::Vector3d centroid = (a + b + c) / 3.0;
    const bool freeAhead = workspace.isFree(centroid + offset * n / area2);
    const bool freeBehind = workspace.isFree(centroid - offset * n / area2);
    if (freeBehind && !freeAhead)
        return 1;
    if (freeAhead && !freeBehind)
        return -1;
    return 0;
}

struct SurfaceComponent
{
    std::vector<FaceIndex> faces;
    double volume{0.0};
};

std::string describeBoxes(const Workspace& workspace, const std::vector<std::size_t>& indices)
{
    std::ostringstream out;
    for (std::size_t i = 0; i < indices.size() && i < 5; ++i)
    {
        const Box& b = workspace.boxes[indices[i]];
        out << (i ? ", " : "") << "boxes[" << indices[i] << "] [" << b.min.x() << ' ' << b.min.y() << ' '
            << b.min.z() << " .. " << b.max.x() << ' ' << b.max.y() << ' ' << b.max.z() << ']';
    }
    if (indices.size() > 5)
        out << " and " << indices.size() - 5 << " more";
    return out.str();
}

/// The closed, outward-oriented surface of the free space split into its components; throws for inner
/// voids, for several components (unless allowed) and for an empty free space.
std::vector<Mesh> freeSpaceSurfaces(const Workspace& workspace, const CurvatureSkeletonOptions& options)
{
    std::vector<std::size_t> original;
    const std::vector<Box> obstacles = detail::clippedObstacles(workspace, &original);
    const Nef space = freeSpaceNef(workspace, obstacles);
    if (space.is_empty())
        throw CurvatureSkeletonError(
            "computeCurvatureSkeleton3D: the free space is empty (the obstacles cover "
            "the whole workspace)");

    std::vector<Point> points;
    std::vector<std::vector<std::size_t>> polygons;
    CGAL::convert_nef_polyhedron_to_polygon_soup(space, points, polygons, true);
    // Obstacles meeting along an edge or at a corner give a non-manifold surface; orienting the soup
    // duplicates the shared points, which is right: a robot cannot pass through an edge.
    if (!PMP::is_polygon_soup_a_polygon_mesh(polygons))
        PMP::orient_polygon_soup(points, polygons);
    Mesh mesh;
    PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
    if (mesh.is_empty() || !CGAL::is_closed(mesh) || !CGAL::is_triangle_mesh(mesh))
        throw CurvatureSkeletonError(
            "computeCurvatureSkeleton3D: could not build a closed triangle surface "
            "of the free space");

    auto componentOf = mesh.add_property_map<FaceIndex, std::size_t>("f:component", 0).first;
    const std::size_t count = PMP::connected_components(mesh, componentOf);
    std::vector<SurfaceComponent> components(count);
    for (FaceIndex f : mesh.faces())
        components[componentOf[f]].faces.push_back(f);

    const CGAL::Bbox_3 box = PMP::bbox(mesh);
    const double diagonal =
        std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                  CGAL::square(box.zmax() - box.zmin()));
    std::size_t outer = 0;
    std::size_t voids = 0;
    for (SurfaceComponent& component : components)
    {
        // Orient every component so its normals leave the free space, judged by the workspace itself.
        int orientation = 0;
        std::vector<std::pair<double, std::size_t>> bySize;
        for (std::size_t i = 0; i < component.faces.size(); ++i)
            bySize.emplace_back(-PMP::face_area(component.faces[i], mesh), i);
        std::sort(bySize.begin(), bySize.end());
        for (std::size_t i = 0; i < bySize.size() && i < 16 && orientation == 0; ++i)
            orientation =
                faceOrientation(workspace, mesh, component.faces[bySize[i].second], 1e-4 * diagonal);
        if (orientation == 0)
            throw CurvatureSkeletonError(
                "computeCurvatureSkeleton3D: cannot tell the inside of a free-space "
                "surface component from its outside");
        if (orientation < 0)
            PMP::reverse_face_orientations(component.faces, mesh);
        component.volume = signedVolume(mesh, component.faces);
        (component.volume > 0.0 ? outer : voids)++;
    }

    if (voids > 0)
    {
        const std::vector<std::size_t> floating = detail::floatingObstacles(workspace, obstacles);
        std::vector<std::size_t> named;
        for (std::size_t i : floating)
            named.push_back(original[i]);
        std::ostringstream message;
        message << "computeCurvatureSkeleton3D: the free space has an inner void (" << voids
                << " closed surface(s) inside it): an obstacle floats in free space";
        if (!named.empty())
            message << " (" << describeBoxes(workspace, named) << ")";
        else
            message << " (obstacles touching the rest only along an edge or at a corner)";
        message << "; mean curvature flow needs a free-space surface of one piece. Make every obstacle "
                   "touch the workspace bounds or an obstacle that does";
        throw CurvatureSkeletonError(message.str());
    }
    if (outer > 1 && !options.allowDisconnected)
        throw CurvatureSkeletonError("computeCurvatureSkeleton3D: the free space has " +
                                     std::to_string(outer) +
                                     " separate components; mean curvature flow takes one (set "
                                     "CurvatureSkeletonOptions::allowDisconnected to skeletonize each)");

    std::vector<Mesh> surfaces;
    if (count == 1)
    {
        mesh.remove_property_map(componentOf);
        surfaces.push_back(std::move(mesh));
        return surfaces;
    }
    for (std::size_t c = 0; c < count; ++c)
    {
        CGAL::Face_filtered_graph<Mesh> part(mesh, c, componentOf);
        Mesh copy;
        CGAL::copy_face_graph(part, copy);
        surfaces.push_back(std::move(copy));
    }
    return surfaces;
}

double budgetEdgeLength(const std::vector<Mesh>& surfaces, const CurvatureSkeletonOptions& options)
{
    double area = 0.0;
    for (const Mesh& m : surfaces)
        area += PMP::area(m);
    // A closed mesh of near-equilateral triangles of side L has about area / (0.866 L^2) vertices.
    return std::sqrt(area /
                     (0.866 * static_cast<double>(std::max<std::size_t>(options.targetVertices, 100))));
}

void remeshFaces(Mesh& mesh, const std::vector<FaceIndex>& faces, double edgeLength,
                 const CurvatureSkeletonOptions& options)
{
    // The box edges and corners stay sharp: they are where the free space really is.
    auto sharp = mesh.add_property_map<Mesh::Edge_index, bool>("e:sharp", false).first;
    PMP::detect_sharp_edges(mesh, options.sharpEdgeAngle, sharp);
    PMP::isotropic_remeshing(faces, edgeLength, mesh,
                             CGAL::parameters::number_of_iterations(options.remeshIterations)
                                 .edge_is_constrained_map(sharp)
                                 .protect_constraints(false));
    mesh.remove_property_map(sharp);
    mesh.collect_garbage();
}

/// Uniform remeshing at \a edgeLength, then the faces of narrow passages again, finer. Returns the
/// finer length (0 if nothing was refined) and counts the refined faces in \a narrowFaces.
double remesh(const Workspace& workspace, Mesh& mesh, double edgeLength,
              const CurvatureSkeletonOptions& options, std::size_t& narrowFaces)
{
    remeshFaces(mesh, std::vector<FaceIndex>(mesh.faces().begin(), mesh.faces().end()), edgeLength, options);
    if (options.narrowEdgeToWidth <= 0.0)
        return 0.0;

    // A face's passage width: straight across the free space from its centroid (normals leave it).
    std::vector<FaceIndex> narrow;
    double narrowest = std::numeric_limits<double>::infinity();
    for (FaceIndex f : mesh.faces())
    {
        const auto h = mesh.halfedge(f);
        const Eigen::Vector3d a = toEigen(mesh.point(mesh.source(h)));
        const Eigen::Vector3d b = toEigen(mesh.point(mesh.target(h)));
        const Eigen::Vector3d c = toEigen(mesh.point(mesh.target(mesh.next(h))));
        const Eigen::Vector3d normal = (b - a).cross(c - a);
        if (normal.norm() <= 0.0)
            continue;
        const double width = detail::freeRayLength(workspace, (a + b + c) / 3.0, -normal.normalized());
        if (options.narrowEdgeToWidth * width < edgeLength)
        {
            narrow.push_back(f);
            narrowest = std::min(narrowest, width);
        }
    }
    narrowFaces = narrow.size();
    if (narrow.empty())
        return 0.0;
    const double fine = std::max(options.narrowEdgeToWidth * narrowest, 0.25 * edgeLength);
    remeshFaces(mesh, narrow, fine, options);
    return fine;
}

/// Runs the flow to convergence (CGAL's contract_until_convergence, counting iterations) and appends
/// the curve skeleton to \a graph.
std::size_t skeletonize(const Mesh& mesh, const CurvatureSkeletonOptions& options, CurveGraph& graph)
{
    // The Delaunay triangulation behind the Voronoi poles shuffles its input with CGAL's default
    // random generator, which is seeded from the clock; co-spherical points (every flat patch of a
    // box-shaped free space) then get different poles on every run. A fixed seed keeps runs identical.
    CGAL::get_default_random() = CGAL::Random(0);
    Mcf mcf(mesh);
    mcf.set_quality_speed_tradeoff(options.qualitySpeedTradeoff);
    mcf.set_is_medially_centered(options.mediallyCentered);
    mcf.set_medially_centered_speed_tradeoff(options.mediallyCenteredSpeedTradeoff);
    mcf.set_max_triangle_angle(options.maxTriangleAngle * CGAL_PI / 180.0);
    mcf.set_area_variation_factor(options.areaVariationFactor);
    mcf.set_max_iterations(options.maxIterations);
    if (options.minEdgeLength > 0.0)
        mcf.set_min_edge_length(options.minEdgeLength);

    const double originalArea = PMP::area(mesh);
    double lastArea = 0.0;
    std::size_t iterations = 0;
    while (iterations < options.maxIterations)
    {
        mcf.contract();
        ++iterations;
        checkTermination(options.terminate, "the mean-curvature flow");
        const double area = PMP::area(mcf.meso_skeleton());
        if (std::fabs(lastArea - area) / originalArea < options.areaVariationFactor)
            break;
        lastArea = area;
    }

    Mcf::Skeleton curve;
    mcf.convert_to_skeleton(curve);
    const std::size_t offset = graph.points.size();
    for (auto v : CGAL::make_range(vertices(curve)))
        graph.points.push_back(toEigen(curve[v].point));
    for (auto e : CGAL::make_range(edges(curve)))
        graph.segments.emplace_back(offset + source(e, curve), offset + target(e, curve));
    return iterations;
}
}  // namespace

Skeleton computeCurvatureSkeleton3D(const Workspace& workspace, const CurvatureSkeletonOptions& options,
                                    CurvatureSkeletonStats* stats)
{
    if (workspace.dimension != 3)
        throw std::invalid_argument("computeCurvatureSkeleton3D: the workspace is not 3D");
    for (int i = 0; i < 3; ++i)
        if (!(workspace.bounds.max[i] > workspace.bounds.min[i]))
            throw std::invalid_argument("computeCurvatureSkeleton3D: the workspace bounds are empty");

    CurvatureSkeletonStats local;
    CurvatureSkeletonStats& s = stats ? *stats : local;
    s = CurvatureSkeletonStats{};

    auto start = Clock::now();
    const std::vector<Mesh> freeSurfaces = freeSpaceSurfaces(workspace, options);
    s.freeComponents = freeSurfaces.size();
    s.booleanSeconds = secondsSince(start);
    checkTermination(options.terminate, "the free-space boolean");

    double edgeLength =
        options.targetEdgeLength > 0.0 ? options.targetEdgeLength : budgetEdgeLength(freeSurfaces, options);
    for (std::size_t attempt = 1;; ++attempt)
    {
        // A mesh too coarse for some passage can make the flow cut through an obstacle; a finer one
        // is tried before giving up.
        s.attempts = attempt;
        s.edgeLength = edgeLength;
        s.narrowEdgeLength = 0.0;
        s.narrowFaces = s.surfaceVertices = s.surfaceFaces = 0;
        start = Clock::now();
        std::vector<Mesh> surfaces = freeSurfaces;
        for (Mesh& surface : surfaces)
        {
            std::size_t narrowFaces = 0;
            const double fine = remesh(workspace, surface, edgeLength, options, narrowFaces);
            if (fine > 0.0)
                s.narrowEdgeLength = s.narrowEdgeLength > 0.0 ? std::min(s.narrowEdgeLength, fine) : fine;
            s.narrowFaces += narrowFaces;
            s.surfaceVertices += surface.number_of_vertices();
            s.surfaceFaces += surface.number_of_faces();
        }
        s.remeshSeconds += secondsSince(start);
        checkTermination(options.terminate, "the surface remeshing");

        start = Clock::now();
        CurveGraph graph;
        s.mcfIterations = 0;
        for (const Mesh& surface : surfaces)
            s.mcfIterations = std::max(s.mcfIterations, skeletonize(surface, options, graph));
        s.curvePoints = graph.points.size();
        s.mcfSeconds += secondsSince(start);

        start = Clock::now();
        CurvatureSkeletonOptions resolved = options;
        if (resolved.sampleSpacing <= 0.0)
            resolved.sampleSpacing = 0.5 * (s.narrowEdgeLength > 0.0 ? s.narrowEdgeLength : edgeLength);
        try
        {
            Skeleton skeleton = curveGraphToSkeleton(workspace, graph, resolved);
            if (skeleton.numComponents() != surfaces.size())
                throw CurvatureSkeletonError("computeCurvatureSkeleton3D: the mean-curvature skeleton has " +
                                             std::to_string(skeleton.numComponents()) +
                                             " components but the free space " +
                                             std::to_string(surfaces.size()) + "; refusing a wrong skeleton");
            s.graphSeconds += secondsSince(start);
            return skeleton;
        }
        catch (const CurvatureSkeletonError& e)
        {
            s.graphSeconds += secondsSince(start);
            if (attempt >= std::max<std::size_t>(options.maxAttempts, 1))
            {
                std::ostringstream message;
                message << e.what() << " (" << attempt << " attempt(s), finest surface edge length "
                        << (s.narrowEdgeLength > 0.0 ? s.narrowEdgeLength : edgeLength)
                        << "; try a smaller targetEdgeLength)";
                throw CurvatureSkeletonError(message.str());
            }
            edgeLength *= options.retryEdgeFactor;
        }
    }
}
}  // namespace ompl_cdr::skeleton
