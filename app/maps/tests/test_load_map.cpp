// load_map: format detection by first bytes and name, forced formats, plain images with
// ROS's default thresholds, options, errors that name the file, and the frame conversions.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "fastnav/maps/load.hpp"
#include "map_test_files.hpp"

namespace maps = fastnav::maps;
namespace cost = fastnav::core::cost;

namespace {

const std::string movingai_text = "type octile\nheight 2\nwidth 3\nmap\n.@.\n..@\n";
const std::string aria_text = "2D-Map\nMinPos: 0 0\nMaxPos: 200 100\nDATA\n0 0\n";
const std::string ros_yaml =
    "image: m.pgm\nresolution: 0.5\norigin: [1, 2, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
const std::string pgm_text = "P2\n6 1\n255\n0 89 90 205 206 255\n";

maps::LoadedMap loaded(const std::string& path, const maps::LoadOptions& options = {}) {
  auto r = maps::load_map(path, options);
  INFO(r.error);
  REQUIRE(r);
  return *r.value;
}

}  // namespace

TEST_CASE("load_map tells the formats apart by first bytes, then by name", "[load]") {
  const maps::test::TempDir dir;
  CHECK(loaded(dir.write("a.map", movingai_text)).format == maps::MapFormat::movingai);
  CHECK(loaded(dir.write("b.map", aria_text)).format == maps::MapFormat::aria);
  dir.write("m.pgm", pgm_text);
  CHECK(loaded(dir.write("c.yaml", ros_yaml)).format == maps::MapFormat::ros_yaml);
  CHECK(loaded(dir.write("d.yml", ros_yaml)).format == maps::MapFormat::ros_yaml);
  CHECK(loaded(dir.file("m.pgm")).format == maps::MapFormat::image);
  maps::test::PngSpec png;
  png.rows = {0};
  CHECK(loaded(dir.write("e.dat", maps::test::encode_png(png))).format == maps::MapFormat::image);  // bytes win
  CHECK(loaded(dir.write("f.txt", movingai_text)).format == maps::MapFormat::movingai);
  CHECK(loaded(dir.write("g", pgm_text)).format == maps::MapFormat::image);
}

TEST_CASE("load_map: the Moving AI and image frames; the ROS frame comes from its YAML", "[load]") {
  const maps::test::TempDir dir;
  const maps::LoadedMap a = loaded(dir.write("a.map", movingai_text));
  CHECK(a.frame.resolution_m == 0.1);  // maps::kDefaultResolutionM, as in every command
  CHECK(a.frame.origin_x_m == 0.0);
  CHECK(a.grid.cells == std::vector<fastnav::core::Cost>{cost::free_space, cost::lethal, cost::free_space, cost::free_space,
                                                         cost::free_space, cost::lethal});
  maps::LoadOptions half;
  half.resolution_m = 0.5;
  CHECK(loaded(dir.file("a.map"), half).frame.resolution_m == 0.5);

  dir.write("m.pgm", pgm_text);
  const maps::LoadedMap r = loaded(dir.write("r.yaml", ros_yaml), half);
  CHECK(r.frame.resolution_m == 0.5);  // the YAML's, not the option's
  CHECK(r.frame.origin_x_m == 1.0);
  CHECK(r.frame.origin_y_m == 2.0);
}

TEST_CASE("a plain image is read with ROS's default thresholds, dark = occupied", "[load]") {
  const maps::test::TempDir dir;
  const maps::LoadedMap m = loaded(dir.write("plain.pgm", pgm_text));
  CHECK(m.grid.cells == std::vector<fastnav::core::Cost>{cost::lethal, cost::lethal, cost::unknown, cost::unknown,
                                                         cost::free_space, cost::free_space});
  CHECK(m.frame.resolution_m == 0.1);
  maps::LoadOptions options;
  options.resolution_m = 0.05;
  const auto direct = maps::load_image_map(dir.file("plain.pgm"), options);
  REQUIRE(direct.error == "");
  CHECK(direct.value->frame.resolution_m == 0.05);
  CHECK(direct.value->grid.cells == m.grid.cells);
}

TEST_CASE("load_map: a forced format reads the file as that format", "[load]") {
  const maps::test::TempDir dir;
  const std::string path = dir.write("a.map", movingai_text);
  maps::LoadOptions as_aria;
  as_aria.format = maps::MapFormat::aria;
  CHECK(maps::load_map(path, as_aria).error == path + ": line 1: expected '2D-Map', got 'type octile'");
  maps::LoadOptions as_ros;
  as_ros.format = maps::MapFormat::ros_yaml;
  CHECK(maps::load_map(path, as_ros).error == path + ": line 1: expected a mapping of keys (image, resolution, ...)");
}

TEST_CASE("load_map: unknown, missing and unreadable files and bad options are errors naming the file", "[load]") {
  const maps::test::TempDir dir;
  const std::string unknown = dir.write("notes.txt", std::string{"hello\n"});
  CHECK(maps::load_map(unknown).error == unknown +
                                             ": unknown map format: expected a Moving AI map ('type octile'), an ARIA map "
                                             "('2D-Map'), a ROS map_server .yaml, or a PNG/PGM image");
  const std::string missing = dir.file("missing.yaml");
  CHECK(maps::load_map(missing).error == missing + ": cannot open file: No such file or directory");
  CHECK(maps::load_map(dir.path().string()).error == dir.path().string() + ": cannot read file: Is a directory");
  const std::string fake_png = dir.write("fake.png", std::string{"not really"});
  CHECK(maps::load_map(fake_png).error == fake_png + ": not a PNG or PGM image: the file starts with 'not real'");
  const std::string map = dir.write("a.map", movingai_text);
  maps::LoadOptions bad;
  bad.resolution_m = -0.1;
  CHECK(maps::load_map(map, bad).error == map + ": resolution must be finite and >= 0 (0: the format's default), got -0.100000");
  bad.resolution_m = std::numeric_limits<double>::quiet_NaN();
  CHECK_FALSE(maps::load_map(map, bad));
  maps::LoadOptions tiny;
  tiny.max_cells = 5;
  CHECK(maps::load_map(map, tiny).error == map + ": map of 6 cells exceeds the limit of 5 cells");
  const std::string image = dir.write("p.pgm", pgm_text);
  CHECK(maps::load_map(image, tiny).error == image + ": image of 6x1 pixels exceeds the limit of 5 pixels");
}

TEST_CASE("cell_centre_m and cell_at_m: rows count down, the map frame's y up", "[load][frame]") {
  maps::MapFrame f;
  f.resolution_m = 0.5;
  f.origin_x_m = -1.0;
  f.origin_y_m = 2.0;
  const std::int32_t height = 4;
  const maps::PointM bottom_left = maps::cell_centre_m(f, height, {0, 3});
  CHECK(bottom_left.x == -0.75);
  CHECK(bottom_left.y == 2.25);
  const maps::PointM top_left = maps::cell_centre_m(f, height, {0, 0});
  CHECK(top_left.x == -0.75);
  CHECK(top_left.y == 3.75);
  CHECK(maps::cell_at_m(f, height, bottom_left) == fastnav::core::CellXY{0, 3});
  CHECK(maps::cell_at_m(f, height, top_left) == fastnav::core::CellXY{0, 0});
  CHECK(maps::cell_at_m(f, height, {-1.0, 2.0}) == fastnav::core::CellXY{0, 3});     // the origin: a lower-left corner
  CHECK(maps::cell_at_m(f, height, {-1.01, 1.99}) == fastnav::core::CellXY{-1, 4});  // outside, below and left
  CHECK(maps::cell_at_m(f, height, {0.5, 3.9}) == fastnav::core::CellXY{3, 0});
  for (std::int32_t y = 0; y < height; ++y) {
    for (std::int32_t x = 0; x < 5; ++x)
      CHECK(maps::cell_at_m(f, height, maps::cell_centre_m(f, height, {x, y})) == fastnav::core::CellXY{x, y});
  }
  const fastnav::core::CellXY nowhere{std::numeric_limits<std::int32_t>::min(), std::numeric_limits<std::int32_t>::min()};
  CHECK(maps::cell_at_m(f, height, {std::numeric_limits<double>::quiet_NaN(), 0.0}) == nowhere);
  CHECK(maps::cell_at_m(f, height, {1e300, 0.0}).x == std::numeric_limits<std::int32_t>::max());
  maps::MapFrame zero = f;
  zero.resolution_m = 0.0;
  CHECK(maps::cell_at_m(zero, height, {0.0, 0.0}) == nowhere);
}

TEST_CASE("the origin's yaw turns the grid about the origin", "[load][frame]") {
  maps::MapFrame f;
  f.resolution_m = 1.0;
  f.origin_x_m = 10.0;
  f.origin_y_m = 20.0;
  f.origin_yaw_rad = std::acos(-1.0) / 2.0;  // 90 degrees: the grid's x runs along the frame's y
  const std::int32_t height = 2;
  const maps::PointM p = maps::cell_centre_m(f, height, {3, 1});  // local (3.5, 0.5)
  CHECK(p.x == Approx(9.5));
  CHECK(p.y == Approx(23.5));
  CHECK(maps::cell_at_m(f, height, p) == fastnav::core::CellXY{3, 1});
  CHECK(maps::cell_at_m(f, height, {9.1, 20.1}) == fastnav::core::CellXY{0, 1});
}

TEST_CASE("load_text_map: Moving AI and ARIA only (fastnav-arm's reader), others refused naming the file", "[load]") {
  const maps::test::TempDir dir;
  const auto m = maps::load_text_map(dir.write("a.map", movingai_text));
  REQUIRE(m);
  CHECK(m.value->format == maps::MapFormat::movingai);
  CHECK(m.value->frame.resolution_m == 0.1);
  const auto a = maps::load_text_map(dir.write("b.map", "2D-Map\nMinPos: 0 0\nMaxPos: 500 500\n"
                                                        "Cairn: Goal 100 200 0 \"\" ICON \"g 1\"\nLINES\nDATA\n"));
  REQUIRE(a);
  CHECK(a.value->format == maps::MapFormat::aria);
  REQUIRE(maps::find_point(*a.value, maps::PointKind::goal, "g 1") != nullptr);
  const std::string pgm = dir.write("c.pgm", pgm_text);
  CHECK(maps::load_text_map(pgm).error ==
        pgm + ": not a Moving AI map ('type octile') or an ARIA map ('2D-Map'), the formats this program reads");
  CHECK(maps::load_text_map(dir.file("missing.map")).error.find("missing.map: cannot open file") != std::string::npos);
  maps::LoadOptions bad;
  bad.resolution_m = -1.0;
  CHECK_FALSE(maps::load_text_map(dir.file("a.map"), bad));
}
