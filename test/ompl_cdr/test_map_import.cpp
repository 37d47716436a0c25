// Map import: MovingAI .map/.scen and ROS map.yaml with PGM/PNG images become continuous worlds whose
// boxes cover exactly the blocked cells; bad input is rejected naming the file and the line or field; a
// plan on an imported map passes the validator.
#include <gtest/gtest.h>
#include <ompl/util/Console.h>
#include <png.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "ompl_cdr/MapImport.h"
#include "ompl_cdr/ProblemFactory.h"
#include "ompl_cdr/RosMap.h"
#include "ompl_cdr/ScenarioLoader.h"
#include "ompl_cdr/planners/CDRRRT.h"

namespace fs = std::filesystem;
using namespace ompl_cdr;

namespace
{
const fs::path kBenchmark = fs::path(OMPL_CDR_SHARED_DIR) / "mapf-benchmark";

fs::path tmpDir()
{
    // One folder per test: ctest runs the tests of this file as parallel processes.
    const testing::TestInfo* test = testing::UnitTest::GetInstance()->current_test_info();
    const fs::path dir = fs::path(OMPL_CDR_BINARY_DIR) / "test_map_import_tmp" /
                         (std::string(test->test_suite_name()) + "." + test->name());
    fs::create_directories(dir);
    return dir;
}

std::string write(const std::string& name, const std::string& bytes)
{
    const fs::path file = tmpDir() / name;
    std::ofstream(file, std::ios::binary) << bytes;
    return file.string();
}

std::string errorOf(const std::function<void()>& f)
{
    try
    {
        f();
    }
    catch (const ScenarioError& e)
    {
        return e.what();
    }
    return "";
}

bool inside(const skeleton::Box& b, const Eigen::Vector2d& p)
{
    return p.x() > b.min.x() && p.x() < b.max.x() && p.y() > b.min.y() && p.y() < b.max.y();
}

/// Every blocked cell's centre is inside a box, every free cell's centre outside all boxes, and every box
/// lies on whole cells of the grid.
void expectBoxesCoverExactlyTheBlockedCells(const OccupancyGrid& grid,
                                            const std::vector<skeleton::Box>& boxes)
{
    for (int r = 0; r < grid.height(); ++r)
        for (int c = 0; c < grid.width(); ++c)
        {
            const Eigen::Vector2d p = grid.cellCentre(c, r);
            bool covered = false;
            for (const auto& b : boxes)
                covered = covered || inside(b, p);
            EXPECT_EQ(covered, grid.blocked(c, r)) << "cell (" << c << ", " << r << ")";
        }
    const double s = grid.cellSize();
    for (const auto& b : boxes)
        for (int a = 0; a < 2; ++a)
        {
            const double lo = (b.min[a] - grid.origin()[a]) / s, hi = (b.max[a] - grid.origin()[a]) / s;
            EXPECT_NEAR(lo, std::round(lo), 1e-9);
            EXPECT_NEAR(hi, std::round(hi), 1e-9);
            EXPECT_GT(hi, lo);
        }
}

// 5 x 4: a 2 x 2 block top left, a T, a W, a run of three bottom right.
const char* const kTinyMap =
    "type octile\nheight 4\nwidth 5\nmap\n"
    "@@..@\n"
    "@@.T.\n"
    ".....\n"
    "W.@@@\n";

std::string tinyMap()
{
    return write("tiny.map", kTinyMap);
}

std::string scenLine(int sx, int sy, int gx, int gy)
{
    return "0\ttiny.map\t5\t4\t" + std::to_string(sx) + "\t" + std::to_string(sy) + "\t" +
           std::to_string(gx) + "\t" + std::to_string(gy) + "\t3.0\n";
}

/// A PGM P5 image of the given rows of values (0..255).
std::string pgm(const std::vector<std::vector<int>>& rows)
{
    std::string s = "P5\n# made by the test\n" + std::to_string(rows[0].size()) + " " +
                    std::to_string(rows.size()) + "\n255\n";
    for (const auto& row : rows)
        for (int v : row)
            s += static_cast<char>(v);
    return s;
}

/// A grey 8-bit PNG of the given rows, written with libpng.
std::string writePng(const std::string& name, const std::vector<std::vector<int>>& rows)
{
    const std::string path = (tmpDir() / name).string();
    FILE* f = std::fopen(path.c_str(), "wb");
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png_create_info_struct(png);
    png_init_io(png, f);
    png_set_IHDR(png, info, static_cast<png_uint_32>(rows[0].size()), static_cast<png_uint_32>(rows.size()),
                 8, PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (const auto& row : rows)
    {
        std::vector<png_byte> bytes(row.begin(), row.end());
        png_write_row(png, bytes.data());
    }
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    std::fclose(f);
    return path;
}

// 4 x 3 image: 0 = black (occupied), 254 = white (free), 205 = grey (occupancy 0.196: unknown with
// free_thresh 0.196, so blocked), 100 (occupancy 0.61: unknown below occupied_thresh 0.65).
const std::vector<std::vector<int>> kImage = {{0, 254, 254, 205}, {254, 0, 254, 254}, {100, 254, 254, 0}};
const std::vector<std::vector<bool>> kImageBlocked = {
    {true, false, false, true}, {false, true, false, false}, {true, false, false, true}};

std::string rosYaml(const std::string& name, const std::string& image, const std::string& extra = "")
{
    return write(name, "image: " + image + "\nresolution: 0.5\norigin: [-1.0, 2.0, 0.0]\n" + extra);
}

void expectImageGrid(const OccupancyGrid& grid, bool negate)
{
    ASSERT_EQ(grid.width(), 4);
    ASSERT_EQ(grid.height(), 3);
    EXPECT_DOUBLE_EQ(grid.cellSize(), 0.5);
    const skeleton::Box b = grid.bounds();
    EXPECT_DOUBLE_EQ(b.min.x(), -1.0);
    EXPECT_DOUBLE_EQ(b.min.y(), 2.0);
    EXPECT_DOUBLE_EQ(b.max.x(), 1.0);
    EXPECT_DOUBLE_EQ(b.max.y(), 3.5);
    // Row 0 is the top of the image: its pixel 0 has its centre half a pixel below the top edge.
    EXPECT_TRUE(grid.cellCentre(0, 0).isApprox(Eigen::Vector2d(-0.75, 3.25)));
    EXPECT_TRUE(grid.cellCentre(3, 2).isApprox(Eigen::Vector2d(0.75, 2.25)));
    if (negate)
        return;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c)
            EXPECT_EQ(grid.blocked(c, r), kImageBlocked[r][c]) << "pixel (" << c << ", " << r << ")";
    expectBoxesCoverExactlyTheBlockedCells(grid, grid.mergedBoxes());
}
}  // namespace

TEST(MapImport, MovingAiMapBecomesBoxesCoveringExactlyTheBlockedCells)
{
    for (const double cell : {1.0, 0.4})
    {
        MapImportOptions options;
        options.file = tinyMap();
        options.cellSize = cell;
        const OccupancyGrid grid = loadOccupancyGrid(options);
        ASSERT_EQ(grid.width(), 5);
        ASSERT_EQ(grid.height(), 4);
        EXPECT_EQ(grid.numBlocked(), 10u);
        EXPECT_TRUE(grid.blocked(3, 1));   // T
        EXPECT_TRUE(grid.blocked(0, 3));   // W
        EXPECT_FALSE(grid.blocked(1, 3));  // .
        // Row 0 of the file is the top: cell (0, 0) has the highest y.
        EXPECT_TRUE(grid.cellCentre(0, 0).isApprox(Eigen::Vector2d(0.5, 3.5) * cell));
        const skeleton::Box bounds = grid.bounds();
        EXPECT_TRUE(bounds.min.head<2>().isZero());
        EXPECT_TRUE(bounds.max.head<2>().isApprox(Eigen::Vector2d(5.0, 4.0) * cell));
        const std::vector<skeleton::Box> boxes = grid.mergedBoxes();
        expectBoxesCoverExactlyTheBlockedCells(grid, boxes);
        // The 2 x 2 block, the cell at (4, 0), the T, the W, the bottom run: 5 boxes, not 10 cells.
        EXPECT_EQ(boxes.size(), 5u);
    }
}

TEST(MapImport, MergingIsExactOnPseudoRandomGrids)
{
    std::uint32_t state = 12345;
    for (int trial = 0; trial < 20; ++trial)
    {
        OccupancyGrid grid(7 + trial % 5, 5 + trial % 7, 0.25, Eigen::Vector2d(1.5, -2.0));
        for (int r = 0; r < grid.height(); ++r)
            for (int c = 0; c < grid.width(); ++c)
            {
                state = state * 1664525u + 1013904223u;
                grid.setBlocked(c, r, static_cast<int>((state >> 24) % 100) < 20 + 3 * trial);
            }
        const auto boxes = grid.mergedBoxes();
        expectBoxesCoverExactlyTheBlockedCells(grid, boxes);
        EXPECT_LE(boxes.size(), grid.numBlocked());
    }
}

TEST(MapImport, ScenRobotsStartAndEndAtCellCentres)
{
    const std::string scen = write(
        "tiny.scen", "version 1\n" + scenLine(2, 0, 4, 2) + scenLine(0, 2, 3, 0) + scenLine(1, 3, 2, 2));
    MapImportOptions map;
    map.file = tinyMap();
    ScenAgentsOptions agents;
    agents.file = scen;
    agents.agents = 2;
    agents.maxSpeed = 0.5;
    const Scenario s = importMapScenario(map, agents);
    EXPECT_EQ(s.name, "tiny");
    EXPECT_EQ(s.dimension, 2);
    ASSERT_EQ(s.robots.size(), 2u);
    EXPECT_EQ(s.robots[0].name, "agent_0");
    EXPECT_TRUE(s.robots[0].start.position.isApprox(Eigen::Vector3d(2.5, 3.5, 0.0)));
    EXPECT_TRUE(s.robots[0].goal.position.isApprox(Eigen::Vector3d(4.5, 1.5, 0.0)));
    EXPECT_TRUE(s.robots[1].start.position.isApprox(Eigen::Vector3d(0.5, 1.5, 0.0)));
    EXPECT_DOUBLE_EQ(s.robots[1].geometry.radius, 0.3);
    EXPECT_DOUBLE_EQ(s.robots[1].maxSpeed, 0.5);
    EXPECT_EQ(s.workspace.boxes.size(), 5u);
    EXPECT_EQ(scenAgentCount(scen), 3u);
}

TEST(MapImport, BadScenInputIsRejectedNamingFileLineAndField)
{
    MapImportOptions map;
    map.file = tinyMap();
    auto error =
        [&](const std::string& name, const std::string& text, std::size_t agents, double radius = 0.3)
    {
        ScenAgentsOptions a;
        a.file = write(name, text);
        a.agents = agents;
        a.geometry.radius = radius;
        return errorOf([&] { importMapScenario(map, a); });
    };
    const std::string two = "version 1\n" + scenLine(2, 0, 4, 2) + scenLine(0, 2, 3, 0);
    std::string e = error("past_end.scen", two, 3);
    EXPECT_NE(e.find("past_end.scen: agents: asked for 3 agents, but the file lists 2"), std::string::npos)
        << e;
    e = error("blocked.scen", two + scenLine(3, 1, 2, 2), 3);  // (3, 1) is the T
    EXPECT_NE(e.find("blocked.scen:4: start: agent 2: cell (3, 1) is blocked"), std::string::npos) << e;
    e = error("outside.scen", two + scenLine(1, 2, 9, 2), 3);
    EXPECT_NE(e.find("outside.scen:4: goal: agent 2: cell (9, 2) is outside the map"), std::string::npos)
        << e;
    e = error("same_start.scen", two + scenLine(2, 0, 1, 2), 3);
    EXPECT_NE(e.find("same_start.scen:4: start: agent 2 at cell (2, 0): overlaps"), std::string::npos) << e;
    // Cell 1 m, radius 0.6: a disc at the centre of (2, 0) reaches into the block at (1, 0).
    e = error("wide.scen", two, 2, 0.6);
    EXPECT_NE(e.find("wide.scen:2: start: agent 0 at cell (2, 0): "), std::string::npos) << e;
    EXPECT_NE(e.find("clearance"), std::string::npos) << e;
    e = error("other_size.scen", "version 1\n0\ttiny.map\t6\t4\t2\t0\t4\t2\t3.0\n", 1);
    EXPECT_NE(e.find("other_size.scen:2: width/height: "), std::string::npos) << e;
    e = error("no_version.scen", scenLine(2, 0, 4, 2), 1);
    EXPECT_NE(e.find("no_version.scen:1: version: "), std::string::npos) << e;
}

TEST(MapImport, MalformedMovingAiMapIsRejected)
{
    auto error = [](const std::string& name, const std::string& text)
    {
        MapImportOptions map;
        map.file = write(name, text);
        return errorOf([&] { loadOccupancyGrid(map); });
    };
    std::string e = error("short_row.map", "type octile\nheight 2\nwidth 3\nmap\n...\n..\n");
    EXPECT_NE(e.find("short_row.map:6: map row 1: expected 3 characters, got 2"), std::string::npos) << e;
    e = error("bad_height.map", "type octile\nheight x\nwidth 3\nmap\n...\n");
    EXPECT_NE(e.find("bad_height.map:2: height: "), std::string::npos) << e;
    e = errorOf([] { loadOccupancyGrid(MapImportOptions{"/nonexistent.map", MapFormat::Auto, 1.0}); });
    EXPECT_NE(e.find("/nonexistent.map"), std::string::npos) << e;
}

TEST(MapImport, RosMapFromPgmP5P2AndPng)
{
    write("image.pgm", pgm(kImage));
    expectImageGrid(loadRosMap(rosYaml("p5.yaml", "image.pgm")), false);

    std::string ascii = "P2\n4 3\n# comment line\n255\n";
    for (const auto& row : kImage)
        for (int v : row)
            ascii += std::to_string(v) + " ";
    write("ascii.pgm", ascii);
    expectImageGrid(loadRosMap(rosYaml("p2.yaml", "ascii.pgm")), false);

    writePng("image.png", kImage);
    expectImageGrid(loadRosMap(rosYaml("png.yaml", "image.png", "mode: trinary\n")), false);

    // A 16-bit PGM: maxval 1000, the same picture scaled.
    std::string wide = "P5 4 3 1000\n";
    for (const auto& row : kImage)
        for (int v : row)
        {
            const int w = v * 1000 / 255;
            wide += static_cast<char>(w >> 8);
            wide += static_cast<char>(w & 0xff);
        }
    write("wide.pgm", wide);
    expectImageGrid(loadRosMap(rosYaml("wide.yaml", "wide.pgm")), false);
}

TEST(MapImport, RosThresholdsNegateAndUnknownCells)
{
    write("image.pgm", pgm(kImage));
    // negate: occupancy = p / 255, so black (0) is free and white (254) occupied.
    const OccupancyGrid negated = loadRosMap(rosYaml("negate.yaml", "image.pgm", "negate: 1\n"));
    expectImageGrid(negated, true);
    EXPECT_FALSE(negated.blocked(0, 0));
    EXPECT_TRUE(negated.blocked(1, 0));
    EXPECT_TRUE(negated.blocked(3, 0));  // 205: occupancy 0.80 > occupied_thresh
    EXPECT_TRUE(negated.blocked(0, 2));  // 100: occupancy 0.39, unknown
    // A higher free_thresh makes the grey 205 (occupancy 0.196) and 100 (0.61) free.
    const OccupancyGrid lenient =
        loadRosMap(rosYaml("lenient.yaml", "image.pgm", "free_thresh: 0.62\noccupied_thresh: 0.9\n"));
    EXPECT_FALSE(lenient.blocked(3, 0));
    EXPECT_FALSE(lenient.blocked(0, 2));
    EXPECT_TRUE(lenient.blocked(0, 0));
    // Unknown is blocked: 100 has occupancy 0.61 < occupied_thresh 0.65 but above free_thresh 0.196.
    const OccupancyGrid strict = loadRosMap(rosYaml("strict.yaml", "image.pgm"));
    EXPECT_TRUE(strict.blocked(0, 2));
    // scale mode counts the same cells as blocked.
    const OccupancyGrid scale = loadRosMap(rosYaml("scale.yaml", "image.pgm", "mode: scale\n"));
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c)
            EXPECT_EQ(scale.blocked(c, r), strict.blocked(c, r));
}

TEST(MapImport, BadRosMapsAreRejectedNamingFileAndField)
{
    write("image.pgm", pgm(kImage));
    auto error = [](const std::string& yaml) { return errorOf([&] { loadRosMap(yaml); }); };
    std::string e = error(rosYaml("thresh.yaml", "image.pgm", "occupied_thresh: 1.5\n"));
    EXPECT_NE(e.find("thresh.yaml:4:18: occupied_thresh: must be in [0, 1], got 1.5"), std::string::npos)
        << e;
    e = error(rosYaml("negative.yaml", "image.pgm", "free_thresh: -0.1\n"));
    EXPECT_NE(e.find("negative.yaml:4:14: free_thresh: must be in [0, 1]"), std::string::npos) << e;
    e = error(rosYaml("order.yaml", "image.pgm", "free_thresh: 0.7\noccupied_thresh: 0.6\n"));
    EXPECT_NE(e.find("order.yaml:4:14: free_thresh: must be below occupied_thresh"), std::string::npos) << e;
    e = error(rosYaml("raw.yaml", "image.pgm", "mode: raw\n"));
    EXPECT_NE(e.find("raw.yaml:4:7: mode: mode 'raw'"), std::string::npos) << e;
    e = error(rosYaml("unknown.yaml", "image.pgm", "colour: 3\n"));
    EXPECT_NE(e.find("unknown.yaml:4:1: colour: unknown key"), std::string::npos) << e;
    e = error(write("no_res.yaml", "image: image.pgm\norigin: [0, 0, 0]\n"));
    EXPECT_NE(e.find("no_res.yaml:1:1: resolution: missing required key"), std::string::npos) << e;
    e = error(write("yaw.yaml", "image: image.pgm\nresolution: 1\norigin: [0, 0, 0.5]\n"));
    EXPECT_NE(e.find("yaw.yaml:3:16: origin[2]: a rotated map"), std::string::npos) << e;
    e = error(rosYaml("missing.yaml", "nothing.pgm"));
    EXPECT_NE(e.find("missing.yaml: image: "), std::string::npos) << e;
    EXPECT_NE(e.find("nothing.pgm: image: cannot open the file"), std::string::npos) << e;
    write("garbage.png", "this is not an image at all");
    e = error(rosYaml("garbage.yaml", "garbage.png"));
    EXPECT_NE(e.find("garbage.png: format: neither a PGM (P5, P2) nor a PNG image"), std::string::npos) << e;
    write("broken.png", std::string("\x89PNG\r\n\x1a\n", 8) + "truncated");
    e = error(rosYaml("broken.yaml", "broken.png"));
    EXPECT_NE(e.find("broken.png: image: not a readable PNG"), std::string::npos) << e;
    write("header.pgm", "P5\n4 x\n255\n");
    e = error(rosYaml("header.yaml", "header.pgm"));
    EXPECT_NE(e.find("header.pgm:2: height: expected a number, got 'x"), std::string::npos) << e;
    write("short.pgm", "P5\n4 3\n255\nab");
    e = error(rosYaml("short.yaml", "short.pgm"));
    EXPECT_NE(e.find("short.pgm: raster: truncated"), std::string::npos) << e;
    write("colour.ppm", "P6\n1 1\n255\nabc");
    e = error(rosYaml("colour.yaml", "colour.ppm"));
    EXPECT_NE(e.find("colour.ppm:1: format: a P6 Netpbm file"), std::string::npos) << e;
}

TEST(MapImport, MapsBeyondTheLimitsAreRejectedBeforeTheirGeometryIsBuilt)
{
    auto movingAiError = [](const std::string& name, const std::string& text)
    {
        MapImportOptions map;
        map.file = write(name, text);
        return errorOf([&] { importMapScenario(map, std::nullopt); });
    };
    // Headers alone: the size is refused before a row is read.
    std::string e = movingAiError("wide.map", "type octile\nheight 1\nwidth 9000\nmap\n");
    EXPECT_NE(e.find("wide.map:3: width: 9000 cells, more than the 8192 a map side may have"),
              std::string::npos)
        << e;
    e = movingAiError("big.map", "type octile\nheight 4096\nwidth 2048\nmap\n");
    EXPECT_NE(e.find("big.map:4: width x height: 2048 x 4096 = 8388608 cells, more than the 4194304"),
              std::string::npos)
        << e;
    // A checkerboard: every blocked cell is its own box, 51200 > 50000.
    const int side = 320;
    std::string board =
        "type octile\nheight " + std::to_string(side) + "\nwidth " + std::to_string(side) + "\nmap\n";
    for (int r = 0; r < side; ++r)
    {
        for (int c = 0; c < side; ++c)
            board += (r + c) % 2 ? '@' : '.';
        board += '\n';
    }
    e = movingAiError("board.map", board);
    EXPECT_NE(
        e.find("board.map: map: the blocked cells merge into 51200 obstacle boxes, more than the 50000"),
        std::string::npos)
        << e;
    // The same through a scenario file's map section: the scenario names the key, the map file the field.
    const std::string scenario = write("board.yaml", "name: board\nmap:\n  file: board.map\n");
    e = errorOf([&] { loadScenario(scenario); });
    EXPECT_NE(e.find("board.yaml:3:9: map.file: "), std::string::npos) << e;
    EXPECT_NE(e.find("merge into 51200 obstacle boxes"), std::string::npos) << e;
    // A file larger than 64 MiB is refused unread (a sparse file: no disk is used).
    MapImportOptions huge;
    huge.file = write("huge.map", "");
    fs::resize_file(huge.file, (std::uintmax_t{64} << 20) + 1);
    e = errorOf([&] { importMapScenario(huge, std::nullopt); });
    EXPECT_NE(e.find("huge.map: file: the file has 67108865 bytes; the limit is 67108864"), std::string::npos)
        << e;

    // ROS images: side and cell count from the header, before the pixels are allocated.
    auto rosError = [](const std::string& name, const std::string& header)
    {
        write(name + ".pgm", header);
        return errorOf([&] { loadRosMap(rosYaml(name + ".yaml", name + ".pgm")); });
    };
    e = rosError("wide", "P5\n9000 1\n255\n");
    EXPECT_NE(e.find("wide.pgm:2: size: 9000 x 1 pixels: a side is more than the 8192"), std::string::npos)
        << e;
    e = rosError("big", "P5\n2100 2100\n255\n");
    EXPECT_NE(e.find("big.pgm:2: size: 2100 x 2100 pixels, more than the 4194304 cells"), std::string::npos)
        << e;
    std::vector<std::vector<int>> checker(side, std::vector<int>(side, 254));
    for (int r = 0; r < side; ++r)
        for (int c = (r + 1) % 2; c < side; c += 2)
            checker[r][c] = 0;
    const std::string png = writePng("board.png", checker);
    MapImportOptions rosBoard;
    rosBoard.file = rosYaml("board_png.yaml", png);
    e = errorOf([&] { importMapScenario(rosBoard, std::nullopt); });
    EXPECT_NE(e.find("board_png.yaml: image: the blocked cells merge into 51200 obstacle boxes"),
              std::string::npos)
        << e;
}

TEST(MapImport, ScenarioYamlWithMapAndScen)
{
    tinyMap();
    write("tiny3.scen", "version 1\n" + scenLine(2, 0, 4, 2) + scenLine(0, 2, 3, 0) + scenLine(1, 3, 2, 2));
    const std::string file = write("map_scen.yaml",
                                   "name: tiny_world\n"
                                   "map: {file: tiny.map, cell_size: 2.0}\n"
                                   "scen:\n"
                                   "  file: tiny3.scen\n"
                                   "  agents: 2\n"
                                   "  geometry: {type: disc, radius: 0.5}\n"
                                   "  max_speed: 2.0\n");
    const Scenario s = loadScenario(file);
    EXPECT_EQ(s.name, "tiny_world");
    ASSERT_EQ(s.robots.size(), 2u);
    EXPECT_TRUE(s.robots[0].start.position.isApprox(Eigen::Vector3d(5.0, 7.0, 0.0)));
    EXPECT_DOUBLE_EQ(s.robots[0].geometry.radius, 0.5);
    EXPECT_DOUBLE_EQ(s.robots[1].maxSpeed, 2.0);
    EXPECT_TRUE(s.workspace.bounds.max.head<2>().isApprox(Eigen::Vector2d(10.0, 8.0)));
    EXPECT_EQ(loadScenario(file, 3).robots.size(), 3u);  // --robots picks how many agents
    const TeamSizeRange sizes = scenarioTeamSizes(file);
    EXPECT_EQ(sizes.min, 1);
    EXPECT_EQ(sizes.max, 3);
    EXPECT_EQ(sizes.defaultSize, 2);
    std::string e = errorOf([&] { loadScenario(file, 4); });
    EXPECT_NE(e.find("map_scen.yaml:3:1: scen.agents: requested 4 robots"), std::string::npos) << e;
}

TEST(MapImport, ScenarioYamlWithRosMapAndExplicitRobots)
{
    write("image.pgm", pgm(kImage));
    rosYaml("room.yaml", "image.pgm");
    const std::string good =
        write("ros_robots.yaml",
              "map: {file: room.yaml}\n"
              "robots:\n"
              "  - {name: a, geometry: {type: disc, radius: 0.2}, start: [-0.25, 3.25, 0], "
              "goal: [0.25, 2.25, 0]}\n");
    const Scenario s = loadScenario(good);
    EXPECT_EQ(s.robots.size(), 1u);
    EXPECT_TRUE(s.workspace.bounds.min.head<2>().isApprox(Eigen::Vector2d(-1.0, 2.0)));
    const std::string bad =
        write("ros_robot_in_wall.yaml",
              "map: {file: room.yaml}\n"
              "robots:\n"
              "  - {name: a, geometry: {type: disc, radius: 0.2}, start: [-0.75, 3.25, 0], "
              "goal: [0.25, 2.25, 0]}\n");
    std::string e = errorOf([&] { loadScenario(bad); });
    EXPECT_NE(e.find("ros_robot_in_wall.yaml:3:"), std::string::npos) << e;
    EXPECT_NE(e.find("robots[0].start: "), std::string::npos) << e;
    const std::string cell = write("ros_cell.yaml", "map: {file: room.yaml, cell_size: 2}\nrobots: []\n");
    e = errorOf([&] { loadScenario(cell); });
    EXPECT_NE(e.find("ros_cell.yaml:1:35: map.cell_size: applies to MovingAI maps only"), std::string::npos)
        << e;
    const std::string bounds =
        write("map_bounds.yaml", "map: {file: room.yaml}\nbounds: {min: [0, 0], max: [1, 1]}\n");
    e = errorOf([&] { loadScenario(bounds); });
    EXPECT_NE(e.find("map_bounds.yaml:2:1: bounds: not allowed with 'map'"), std::string::npos) << e;
    const std::string badImage = write("bad_image_map.yaml", "map: {file: thresh_bad.yaml}\nrobots: []\n");
    rosYaml("thresh_bad.yaml", "image.pgm", "occupied_thresh: 2\n");
    e = errorOf([&] { loadScenario(badImage); });
    EXPECT_NE(e.find("bad_image_map.yaml:1:13: map.file: "), std::string::npos) << e;
    EXPECT_NE(e.find("thresh_bad.yaml:4:18: occupied_thresh: must be in [0, 1]"), std::string::npos) << e;
}

TEST(MapImport, CdrRrtSolvesASmallImportedMapAndTheValidatorAcceptsThePlan)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    // 10 x 8 with two walls; four agents cross it.
    write("walls.map",
          "type octile\nheight 8\nwidth 10\nmap\n"
          "..........\n"
          "..@@@.....\n"
          "..@.......\n"
          "..@...@@..\n"
          ".......@..\n"
          ".......@..\n"
          "..........\n"
          "....@@....\n");
    const std::string scen = write("walls.scen",
                                   "version 1\n0\twalls.map\t10\t8\t0\t0\t9\t7\t12\n"
                                   "0\twalls.map\t10\t8\t9\t7\t0\t0\t12\n"
                                   "0\twalls.map\t10\t8\t0\t7\t9\t0\t12\n"
                                   "0\twalls.map\t10\t8\t9\t0\t0\t7\t12\n");
    MapImportOptions map;
    map.file = (tmpDir() / "walls.map").string();
    ScenAgentsOptions agents;
    agents.file = scen;
    agents.agents = 4;
    auto problem = ProblemFactory::create(importMapScenario(map, agents));
    auto planner = CDRRRT::forProblem(*problem);
    planner->setSeed(3);
    auto& ss = *problem->setup();
    ss.setPlanner(planner);
    ASSERT_EQ(ss.solve(20.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
    const auto violation = problem->validator().firstViolation(problem->makePlan(ss.getSolutionPath()));
    EXPECT_FALSE(violation) << violation->describe();
}

TEST(MapImport, ShippedMapScenariosAreSolvedAndValidated)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    for (const char* name : {"office", "office_ros"})
    {
        SCOPED_TRACE(name);
        const std::string file = std::string(OMPL_CDR_SOURCE_DIR) + "/scenarios/" + name + ".yaml";
        auto problem = ProblemFactory::fromFile(file);
        EXPECT_GE(problem->robotCount(), 4u);
        auto planner = CDRRRT::forProblem(*problem);
        planner->setSeed(1);
        auto& ss = *problem->setup();
        ss.setPlanner(planner);
        ASSERT_EQ(ss.solve(20.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
        const auto violation = problem->validator().firstViolation(problem->makePlan(ss.getSolutionPath()));
        EXPECT_FALSE(violation) << violation->describe();
    }
    // The two files describe the same floor: the ROS map's free cells are the MovingAI map's, and the
    // band of unknown pixels around it is blocked.
    const OccupancyGrid movingAi =
        loadOccupancyGrid({std::string(OMPL_CDR_SOURCE_DIR) + "/scenarios/maps/office.map"});
    const OccupancyGrid ros =
        loadRosMap(std::string(OMPL_CDR_SOURCE_DIR) + "/scenarios/maps/office_map.yaml");
    for (int r = 0; r < ros.height(); ++r)
        for (int c = 0; c < ros.width(); ++c)
        {
            const Eigen::Vector2d p = ros.cellCentre(c, r);
            const int mc = static_cast<int>(std::floor(p.x())),
                      mr = movingAi.height() - 1 - static_cast<int>(std::floor(p.y()));
            const bool inside = mc >= 0 && mr >= 0 && mc < movingAi.width() && mr < movingAi.height();
            EXPECT_EQ(ros.blocked(c, r), !inside || movingAi.blocked(mc, mr))
                << "pixel (" << c << ", " << r << ")";
        }
}

TEST(MapImport, BenchmarkMapsImportIntoFewBoxes)
{
    if (!fs::is_directory(kBenchmark))
        GTEST_SKIP() << "no MovingAI benchmark at " << kBenchmark
                     << " (it is not shipped; tests using it skip)";
    for (const char* name : {"den312d", "random-32-32-10", "random-32-32-20", "warehouse-10-20-10-2-1"})
    {
        SCOPED_TRACE(name);
        MapImportOptions map;
        map.file = (kBenchmark / name / (std::string(name) + ".map")).string();
        const OccupancyGrid grid = loadOccupancyGrid(map);
        const auto boxes = grid.mergedBoxes();
        expectBoxesCoverExactlyTheBlockedCells(grid, boxes);
        EXPECT_LT(boxes.size(), grid.numBlocked());
        ScenAgentsOptions agents;
        agents.file = (kBenchmark / name / (std::string(name) + "-random-1.scen")).string();
        agents.agents = 100;
        EXPECT_EQ(importMapScenario(map, agents).robots.size(), 100u);
    }
}
