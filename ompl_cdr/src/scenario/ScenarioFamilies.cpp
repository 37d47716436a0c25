#include "ompl_cdr/ScenarioFamilies.h"

#include <array>
#include <cmath>
#include <sstream>

#include "ompl_cdr/ScenarioLimits.h"

namespace ompl_cdr
{
namespace
{
std::string number(double v)
{
    std::ostringstream out;
    out.precision(6);
    out << v;
    return out.str();
}

/// The given parameters completed by the type's defaults, each checked: finite, positive, whole if integer.
class Parameters
{
public:
    Parameters(const FamilyType& type, const FamilySpec& spec)
    {
        for (const auto& [name, value] : spec.parameters)
        {
            const FamilyParameter* known = nullptr;
            for (const FamilyParameter& p : type.parameters)
                if (p.name == name)
                    known = &p;
            if (!known)
            {
                std::string names;
                for (const FamilyParameter& p : type.parameters)
                    names += (names.empty() ? "" : ", ") + p.name;
                throw FamilyError(name, "unknown parameter '" + name + "' for family type '" + type.name +
                                            "' (known: " + names + ")");
            }
            if (!std::isfinite(value) || value <= 0.0)
                throw FamilyError(name, "must be a positive finite number, got " + number(value));
            if (known->integer && value != std::floor(value))
                throw FamilyError(name, "must be a whole number, got " + number(value));
            const std::string problem =
                limitProblem(value, known->integer ? limits::familyCount : limits::familyLength);
            if (!problem.empty())
                throw FamilyError(name, problem);
        }
        for (const FamilyParameter& p : type.parameters)
        {
            const auto it = spec.parameters.find(p.name);
            values_[p.name] = it == spec.parameters.end() ? p.defaultValue : it->second;
        }
    }

    double operator()(const std::string& name) const { return values_.at(name); }

private:
    std::map<std::string, double> values_;
};

Pose planarPose(double x, double y)
{
    Pose pose;
    pose.position = Eigen::Vector3d(x, y, 0.0);
    return pose;
}

Pose spatialPose(double x, double y, double z)
{
    Pose pose;
    pose.position = Eigen::Vector3d(x, y, z);
    return pose;
}

Robot member(const RobotTemplate& robot, const std::string& name, const Pose& start, const Pose& goal)
{
    return Robot{name, robot.geometry, robot.maxSpeed, start, goal};
}

skeleton::Box planarBox(double x0, double y0, double x1, double y1)
{
    return skeleton::Box{Eigen::Vector3d(x0, y0, 0.0), Eigen::Vector3d(x1, y1, 0.0)};
}

/// Sets the bounds, first checking them against the world limits, so that no obstacle or robot of an
/// oversized instance is ever generated.
void setBounds(Scenario& s, const skeleton::Box& bounds)
{
    std::string size;
    bool within = true;
    for (int a = 0; a < s.dimension; ++a)
    {
        const double side = bounds.max[a] - bounds.min[a];
        size += (a == 0 ? "" : " x ") + number(side);
        within = within && limitProblem(side, limits::worldSide).empty() &&
                 limitProblem(bounds.min[a], limits::coordinate).empty() &&
                 limitProblem(bounds.max[a], limits::coordinate).empty();
    }
    if (!within)
        throw FamilyError("", "the generated workspace would be " + size + " m, beyond the world limits (" +
                                  limits::worldSide.what + ", " + limits::coordinate.what +
                                  "); check the parameters");
    s.workspace.bounds = bounds;
}

/// Offset of member i of a row of m robots spaced \a spacing, centred on 0.
double centred(int i, int m, double spacing)
{
    return (i - 0.5 * (m - 1)) * spacing;
}

void hallway(const Parameters& p, const RobotTemplate& robot, int n, bool cross, Scenario& s)
{
    const double length = p("hallway_length");
    const double width = p("hallway_width");
    const double spacing = p("robot_spacing");
    const int rows = static_cast<int>(p("bay_rows"));
    const int group = cross ? n / 2 : n;
    const int columns = (group + rows - 1) / rows;
    const double bayDepth = (2 * columns + 1) * spacing;
    const double bayHeight = (rows + 1) * spacing;
    if (width >= bayHeight)
        throw FamilyError(
            "hallway_width",
            "must be less than the bay height (bay_rows + 1) * robot_spacing = " + number(bayHeight));
    const double halfLength = 0.5 * length;
    setBounds(s, planarBox(-halfLength - bayDepth, -0.5 * bayHeight, halfLength + bayDepth, 0.5 * bayHeight));
    s.workspace.boxes = {planarBox(-halfLength, 0.5 * width, halfLength, 0.5 * bayHeight),
                         planarBox(-halfLength, -0.5 * bayHeight, halfLength, -0.5 * width)};

    // Slots fill columns from the bay's far wall towards the hallway; side -1 is left, +1 right.
    auto slot = [&](int q, int side)
    {
        const int column = q / rows;
        const int inColumn = std::min(rows, group - column * rows);
        const double x = side * (halfLength + bayDepth - spacing * (column + 1));
        return planarPose(x, centred(q % rows, inColumn, spacing));
    };
    for (int q = 0; q < group; ++q)
        s.robots.push_back(
            member(robot, (cross ? "left_" : "robot_") + std::to_string(q), slot(q, -1), slot(q, +1)));
    if (cross)
        for (int q = 0; q < group; ++q)
            s.robots.push_back(member(robot, "right_" + std::to_string(q), slot(q, +1), slot(q, -1)));
}

void track(const Parameters& p, const RobotTemplate& robot, int n, Scenario& s)
{
    const double corridor = p("corridor_width");
    const double spacing = p("robot_spacing");
    const double centreHeight = p("center_height");
    const int group = n / 2;
    const double halfLength = 0.5 * (group + 1) * spacing;
    const double halfHeight = 0.5 * centreHeight;
    setBounds(s, planarBox(-halfLength - corridor, -halfHeight - corridor, halfLength + corridor,
                           halfHeight + corridor));
    s.workspace.boxes = {planarBox(-halfLength, -halfHeight, halfLength, halfHeight)};
    const double lane = halfHeight + 0.5 * corridor;
    // Goals are the starts reflected through the ring's centre: a half-turn of the whole team, which
    // keeps the robots' cyclic order, so it is feasible in a ring too narrow for overtaking.
    for (int i = 0; i < group; ++i)
    {
        const double x = centred(i, group, spacing);
        s.robots.push_back(
            member(robot, "top_" + std::to_string(i), planarPose(x, lane), planarPose(-x, -lane)));
    }
    for (int i = 0; i < group; ++i)
    {
        const double x = centred(i, group, spacing);
        s.robots.push_back(
            member(robot, "bottom_" + std::to_string(i), planarPose(x, -lane), planarPose(-x, lane)));
    }
}

void warehouse(const Parameters& p, const RobotTemplate& robot, int n, Scenario& s)
{
    const double aisle = p("aisle_width");
    const double shelf = p("shelf_width");
    const double shelfLength = p("shelf_length");
    const double crossAisle = p("cross_aisle_width");
    const double endCorridor = p("end_corridor_width");
    const int aisles = n / 2;
    const double width = (aisles + 1) * shelf + aisles * aisle;
    const double x0 = -0.5 * width;
    const double halfHeight = endCorridor + shelfLength + 0.5 * crossAisle;
    setBounds(s, planarBox(x0, -halfHeight, -x0, halfHeight));
    for (int j = 0; j <= aisles; ++j)
    {
        const double xs = x0 + j * (shelf + aisle);
        s.workspace.boxes.push_back(
            planarBox(xs, 0.5 * crossAisle, xs + shelf, 0.5 * crossAisle + shelfLength));
        s.workspace.boxes.push_back(
            planarBox(xs, -0.5 * crossAisle - shelfLength, xs + shelf, -0.5 * crossAisle));
    }
    const double lane = halfHeight - 0.5 * endCorridor;
    for (const bool top : {true, false})
        for (int i = 0; i < aisles; ++i)
        {
            const double x = x0 + (i + 1) * shelf + i * aisle + 0.5 * aisle;
            const double y = top ? lane : -lane;
            s.robots.push_back(member(robot, (top ? "top_" : "bottom_") + std::to_string(i), planarPose(x, y),
                                      planarPose(x, -y)));
        }
}

void openCross(const Parameters& p, const RobotTemplate& robot, int n, Scenario& s)
{
    const double spacing = p("robot_spacing");
    const double border = p("border");
    const double margin = p("edge_margin");
    if (margin >= border)
        throw FamilyError("edge_margin", "must be less than border (" + number(border) + ")");
    const int horizontal = (n + 1) / 2;
    const int vertical = n / 2;
    const double half = 0.5 * ((horizontal - 1) * spacing + 2.0 * border);
    setBounds(s, planarBox(-half, -half, half, half));
    for (int i = 0; i < horizontal; ++i)
    {
        const double y = centred(i, horizontal, spacing);
        s.robots.push_back(member(robot, "horizontal_" + std::to_string(i), planarPose(-half + margin, y),
                                  planarPose(half - margin, y)));
    }
    for (int j = 0; j < vertical; ++j)
    {
        const double x = centred(j, vertical, spacing);
        s.robots.push_back(member(robot, "vertical_" + std::to_string(j), planarPose(x, half - margin),
                                  planarPose(x, -half + margin)));
    }
}

/// A boolean voxel grid of solid cells, turned into few face-sharing boxes by greedy merging.
class SolidGrid
{
public:
    SolidGrid(int nx, int ny, int nz) : n_{nx, ny, nz}, solid_(static_cast<std::size_t>(nx * ny * nz), true)
    {
    }

    void carve(int i, int j, int k) { solid_[index(i, j, k)] = false; }

    /// Carves the axis-aligned cell runs between consecutive waypoints.
    void carvePath(const std::vector<std::array<int, 3>>& waypoints)
    {
        for (std::size_t w = 0; w + 1 < waypoints.size(); ++w)
        {
            std::array<int, 3> c = waypoints[w];
            const std::array<int, 3>& to = waypoints[w + 1];
            carve(c[0], c[1], c[2]);
            while (c != to)
            {
                for (int a = 0; a < 3; ++a)
                    if (c[a] != to[a])
                    {
                        c[a] += to[a] > c[a] ? 1 : -1;
                        break;
                    }
                carve(c[0], c[1], c[2]);
            }
        }
    }

    /// Boxes of cells [i0, i1) x [j0, j1) x [k0, k1), merged along x, then y, then z.
    std::vector<std::array<int, 6>> boxes() const
    {
        std::vector<bool> used(solid_.size(), false);
        auto free = [&](int i, int j, int k) { return solid_[index(i, j, k)] && !used[index(i, j, k)]; };
        std::vector<std::array<int, 6>> result;
        for (int k = 0; k < n_[2]; ++k)
            for (int j = 0; j < n_[1]; ++j)
                for (int i = 0; i < n_[0]; ++i)
                {
                    if (!free(i, j, k))
                        continue;
                    int i1 = i + 1;
                    while (i1 < n_[0] && free(i1, j, k))
                        ++i1;
                    int j1 = j + 1;
                    auto rowFree = [&](int jj, int kk)
                    {
                        for (int ii = i; ii < i1; ++ii)
                            if (!free(ii, jj, kk))
                                return false;
                        return true;
                    };
                    while (j1 < n_[1] && rowFree(j1, k))
                        ++j1;
                    int k1 = k + 1;
                    auto layerFree = [&](int kk)
                    {
                        for (int jj = j; jj < j1; ++jj)
                            if (!rowFree(jj, kk))
                                return false;
                        return true;
                    };
                    while (k1 < n_[2] && layerFree(k1))
                        ++k1;
                    for (int kk = k; kk < k1; ++kk)
                        for (int jj = j; jj < j1; ++jj)
                            for (int ii = i; ii < i1; ++ii)
                                used[index(ii, jj, kk)] = true;
                    result.push_back({i, j, k, i1, j1, k1});
                }
        return result;
    }

private:
    std::size_t index(int i, int j, int k) const
    {
        return static_cast<std::size_t>((k * n_[1] + j) * n_[0] + i);
    }

    std::array<int, 3> n_;
    std::vector<bool> solid_;
};

void mazeCross3d(const Parameters& p, const RobotTemplate& robot, int n, Scenario& s)
{
    const double cell = p("tunnel_width");
    const double bayDepth = p("bay_depth");
    const double spacing = p("robot_spacing");
    // The maze block is 14 x 7 x 7 cells; the tunnel is one cell wide, enters at cell (0, 1, 1) from the
    // left bay and leaves at (13, 3, 3) into the right bay, turning 8 times through all three axes.
    // Parallel runs are at least two cells apart, so the tunnel never touches itself.
    constexpr int nx = 14, ny = 7, nz = 7;
    const double x0 = -0.5 * nx * cell;
    const double sizeY = ny * cell;
    const double sizeZ = nz * cell;
    setBounds(s, skeleton::Box{Eigen::Vector3d(x0 - bayDepth, 0.0, 0.0),
                               Eigen::Vector3d(-x0 + bayDepth, sizeY, sizeZ)});
    SolidGrid grid(nx, ny, nz);
    grid.carvePath({{0, 1, 1},
                    {3, 1, 1},
                    {3, 5, 1},
                    {3, 5, 5},
                    {7, 5, 5},
                    {7, 1, 5},
                    {7, 1, 3},
                    {10, 1, 3},
                    {10, 3, 3},
                    {13, 3, 3}});
    for (const auto& b : grid.boxes())
        s.workspace.boxes.push_back(
            skeleton::Box{Eigen::Vector3d(x0 + b[0] * cell, b[1] * cell, b[2] * cell),
                          Eigen::Vector3d(x0 + b[3] * cell, b[4] * cell, b[5] * cell)});

    // Slots on a 3 x 3 grid (y, z) in the middle plane of each bay, centre first.
    static const std::array<std::array<int, 2>, 9> offsets{
        {{0, 0}, {1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {-1, -1}, {1, -1}, {-1, 1}}};
    auto slot = [&](int q, int side)
    {
        const double x = side * (-x0 + 0.5 * bayDepth);
        return spatialPose(x, 0.5 * sizeY + offsets[q][0] * spacing, 0.5 * sizeZ + offsets[q][1] * spacing);
    };
    const int group = n / 2;
    for (int q = 0; q < group; ++q)
        s.robots.push_back(member(robot, "left_" + std::to_string(q), slot(q, -1), slot(q, +1)));
    for (int q = 0; q < group; ++q)
        s.robots.push_back(member(robot, "right_" + std::to_string(q), slot(q, +1), slot(q, -1)));
}

std::vector<FamilyType> makeTypes()
{
    const std::vector<FamilyParameter> hallwayParameters{
        {"hallway_length", 8.0, false, "length of the tunnel (x), metres"},
        {"hallway_width", 0.5, false, "width of the tunnel (y), metres"},
        {"robot_spacing", 0.8, false, "distance between neighbouring start/goal slots in a bay"},
        {"bay_rows", 4, true, "slots per bay column; bay height = (bay_rows + 1) * robot_spacing"}};
    return {
        {"hallway_cross", 2, true, 2, 64, hallwayParameters},
        {"hallway_flow", 2, false, 1, 64, hallwayParameters},
        {"track",
         2,
         true,
         2,
         1024,
         {{"corridor_width", 0.5, false, "width of the ring corridor, metres"},
          {"robot_spacing", 0.6, false, "distance between neighbouring robots on a straight"},
          {"center_height", 1.0, false, "height (y) of the central obstacle"}}},
        {"warehouse",
         2,
         true,
         2,
         1024,
         {{"aisle_width", 1.0, false, "width of each length-wise aisle, metres"},
          {"shelf_width", 1.0, false, "width (x) of each shelf block"},
          {"shelf_length", 4.0, false, "length (y) of each shelf block (half an aisle)"},
          {"cross_aisle_width", 1.0, false, "width of the width-wise cross aisle"},
          {"end_corridor_width", 1.0, false, "height of the open corridors above and below the shelves"}}},
        {"open_cross",
         2,
         false,
         1,
         256,
         {{"robot_spacing", 1.0, false, "distance between neighbouring robots of a group"},
          {"border", 2.0, false, "distance from a group's outermost robot line to the walls"},
          {"edge_margin", 0.5, false, "distance from a start/goal column or row to its wall"}}},
        {"maze_cross_3d",
         3,
         true,
         2,
         18,
         {{"tunnel_width", 0.5, false, "side of the tunnel's square cross-section (the maze cell size)"},
          {"bay_depth", 2.0, false, "depth (x) of the open bay at each end"},
          {"robot_spacing", 0.8, false, "distance between neighbouring start/goal slots in a bay"}}},
    };
}
}  // namespace

const std::vector<FamilyType>& familyTypes()
{
    static const std::vector<FamilyType> types = makeTypes();
    return types;
}

const FamilyType* findFamilyType(const std::string& name)
{
    for (const FamilyType& type : familyTypes())
        if (type.name == name)
            return &type;
    return nullptr;
}

Scenario generateFamily(const FamilySpec& spec, int n)
{
    const FamilyType* type = findFamilyType(spec.type);
    if (!type)
    {
        std::string names;
        for (const FamilyType& t : familyTypes())
            names += (names.empty() ? "" : ", ") + t.name;
        throw FamilyError("", "unknown family type '" + spec.type + "' (known: " + names + ")");
    }
    if (n < type->minRobots || n > type->maxRobots || (type->pairs && n % 2 != 0))
        throw FamilyError("", "family type '" + type->name + "' supports " + std::to_string(type->minRobots) +
                                  ".." + std::to_string(type->maxRobots) +
                                  (type->pairs ? " robots, even" : " robots") + "; got " + std::to_string(n));
    const Parameters parameters(*type, spec);

    Scenario s;
    s.dimension = type->dimension;
    s.workspace.dimension = type->dimension;
    s.family = type->name;
    if (type->name == "hallway_cross" || type->name == "hallway_flow")
        hallway(parameters, spec.robot, n, type->name == "hallway_cross", s);
    else if (type->name == "track")
        track(parameters, spec.robot, n, s);
    else if (type->name == "warehouse")
        warehouse(parameters, spec.robot, n, s);
    else if (type->name == "open_cross")
        openCross(parameters, spec.robot, n, s);
    else
        mazeCross3d(parameters, spec.robot, n, s);
    return s;
}
}  // namespace ompl_cdr
