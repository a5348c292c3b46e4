// The writers: what a ROS map, a PNG picture and a Moving AI map hold, cell values and all,
// read back independently (the YAML by yaml-cpp's parser, images by the decoders) and through
// load_map; and clean errors for grids a format cannot hold or paths that cannot be written.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <string>
#include <vector>

#include "fastnav/maps/load.hpp"
#include "fastnav/maps/map_writers.hpp"
#include "fastnav/maps/occupancy_image.hpp"
#include "fastnav/maps/ros_map.hpp"
#include "map_test_files.hpp"

namespace maps = fastnav::maps;
namespace cost = fastnav::core::cost;
using fastnav::core::Cost;

namespace {

maps::GridMap grid_of(std::int32_t w, std::int32_t h, std::vector<Cost> cells) {
  maps::GridMap g;
  g.width = w;
  g.height = h;
  g.cells = std::move(cells);
  return g;
}

std::vector<std::uint8_t> image_samples(const std::string& path) {
  auto r = maps::load_image(path);
  INFO(r.error);
  REQUIRE(r);
  REQUIRE(r.value->channels == 1);
  return r.value->samples;
}

}  // namespace

TEST_CASE("write_ros_map: free, lethal and unknown as map_saver writes them", "[writers][ros]") {
  const maps::test::TempDir dir;
  const auto g = grid_of(3, 2, {cost::free_space, cost::lethal, cost::unknown, cost::inscribed, cost::free_space, cost::lethal});
  maps::MapFrame frame;
  frame.resolution_m = 0.05;
  frame.origin_x_m = -12.5;
  frame.origin_y_m = 3.25;
  frame.origin_yaw_rad = 0.1;
  const std::string yaml = dir.file("office.yaml");
  REQUIRE(maps::write_ros_map(yaml, g, frame) == "");
  CHECK(maps::test::read_all(yaml) ==
        "image: office.pgm\nresolution: 0.05\norigin: [-12.5, 3.25, 0.1]\nnegate: 0\noccupied_thresh: 0.65\n"
        "free_thresh: 0.196\nmode: trinary\n");
  CHECK(maps::test::read_all(dir.file("office.pgm")).substr(0, 11) == "P5\n3 2\n255\n");
  CHECK(image_samples(dir.file("office.pgm")) == std::vector<std::uint8_t>{254, 0, 205, 0, 254, 0});
  const auto back = maps::load_map(yaml);
  REQUIRE(back.error == "");
  CHECK(back.value->grid.cells ==
        std::vector<Cost>{cost::free_space, cost::lethal, cost::unknown, cost::lethal, cost::free_space, cost::lethal});
  CHECK(back.value->frame.resolution_m == 0.05);
  CHECK(back.value->frame.origin_x_m == -12.5);
  CHECK(back.value->frame.origin_y_m == 3.25);
  CHECK(back.value->frame.origin_yaw_rad == 0.1);
}

TEST_CASE("write_ros_map: cost levels go in raw mode and come back as the nearest ROS value", "[writers][ros]") {
  const maps::test::TempDir dir;
  std::vector<Cost> cells;
  for (int level = 1; level <= cost::max_level; ++level) cells.push_back(static_cast<Cost>(level));
  cells.push_back(cost::free_space);
  cells.push_back(cost::unknown);
  cells.push_back(cost::lethal);
  const auto g = grid_of(static_cast<std::int32_t>(cells.size()), 1, cells);
  const std::string yaml = dir.file("levels.yaml");
  REQUIRE(maps::write_ros_map(yaml, g, maps::MapFrame{}, {maps::RosImageFormat::png}) == "");
  CHECK(maps::parse_ros_map_yaml(maps::test::read_all(yaml), yaml).value->rule.mode == maps::RosMode::raw);
  CHECK(maps::parse_ros_map_yaml(maps::test::read_all(yaml), yaml).value->image == "levels.png");
  const auto back = maps::load_map(yaml);
  REQUIRE(back.error == "");
  const auto& got = back.value->grid.cells;
  REQUIRE(got.size() == cells.size());
  std::vector<Cost> representable;
  for (int v = 1; v <= 99; ++v) {
    Cost c = 0;
    REQUIRE(maps::cost_of_ros_value(v, c));
    representable.push_back(c);
  }
  for (std::size_t i = 0; i < cost::max_level; ++i) {
    INFO("level " << int{cells[i]});
    CHECK(std::abs(int{got[i]} - int{cells[i]}) <= 1);  // 99 values over 252 levels: at most one level off
    CHECK(cost::is_level(got[i]));
    CHECK(got[i] != cost::free_space);
    // Exact for the levels a ROS value maps to.
    if (std::find(representable.begin(), representable.end(), cells[i]) != representable.end()) CHECK(got[i] == cells[i]);
  }
  CHECK(got[cost::max_level] == cost::free_space);
  CHECK(got[cost::max_level + 1] == cost::unknown);
  CHECK(got[cost::max_level + 2] == cost::lethal);
}

TEST_CASE("write_png_map: free white, lethal black, unknown 205, levels as greys", "[writers][png]") {
  const maps::test::TempDir dir;
  const auto g = grid_of(3, 2, {cost::free_space, cost::lethal, cost::unknown, cost::inscribed, 10, cost::max_level});
  const std::string path = dir.file("map.png");
  REQUIRE(maps::write_png_map(path, g) == "");
  CHECK(image_samples(path) == std::vector<std::uint8_t>{255, 0, 205, 0, 244, 2});
  const auto back = maps::load_map(path);
  REQUIRE(back.error == "");
  // Levels fall on either side of ROS's thresholds: 244 is free, 2 lethal.
  CHECK(back.value->grid.cells ==
        std::vector<Cost>{cost::free_space, cost::lethal, cost::unknown, cost::lethal, cost::free_space, cost::lethal});
}

TEST_CASE("write_movingai_map: '.' and '@', and a refusal for what the format lacks", "[writers][movingai]") {
  const maps::test::TempDir dir;
  const std::string path = dir.file("out.map");
  REQUIRE(maps::write_movingai_map(path, grid_of(3, 2,
                                                 {cost::free_space, cost::lethal, cost::free_space, cost::inscribed,
                                                  cost::free_space, cost::free_space})) == "");
  CHECK(maps::test::read_all(path) == "type octile\nheight 2\nwidth 3\nmap\n.@.\n@..\n");
  CHECK(maps::write_movingai_map(path, grid_of(2, 1, {cost::free_space, cost::unknown})) ==
        "cannot write " + path + ": cell (1, 0) is unknown, and a Moving AI map holds only free and blocked cells");
  CHECK(maps::write_movingai_map(path, grid_of(2, 2, {0, 0, 0, 5})) ==
        "cannot write " + path + ": cell (1, 1) is cost level 5, and a Moving AI map holds only free and blocked cells");
}

TEST_CASE("the writers refuse empty grids and report paths they cannot write", "[writers]") {
  const maps::GridMap empty;
  CHECK(maps::write_png_map("x.png", empty) == "cannot write x.png: the grid is empty or its cells do not match its size");
  CHECK(maps::write_movingai_map("x.map", grid_of(2, 2, {0})) ==
        "cannot write x.map: the grid is empty or its cells do not match its size");
  CHECK(maps::write_ros_map("x.yaml", empty, maps::MapFrame{}) ==
        "cannot write x.yaml: the grid is empty or its cells do not match its size");
  maps::MapFrame bad;
  bad.resolution_m = 0.0;
  CHECK(maps::write_ros_map("x.yaml", grid_of(1, 1, {0}), bad) ==
        "cannot write x.yaml: the frame needs a finite resolution > 0 and a finite origin");
  const auto g = grid_of(1, 1, {0});
  CHECK(maps::write_ros_map("m.pgm", g, maps::MapFrame{}) ==
        "cannot write m.pgm: the YAML would overwrite its own image (give it a .yaml name)");
  CHECK(maps::write_ros_map("/nonexistent/dir/m.yaml", g, maps::MapFrame{}) ==
        "cannot write /nonexistent/dir/m.pgm: No such file or directory");
  CHECK(maps::write_movingai_map("/nonexistent/dir/m.map", g).rfind("cannot write /nonexistent/dir/m.map: ", 0) == 0);
  CHECK(maps::write_png_map("/nonexistent/dir/m.png", g).rfind("cannot write /nonexistent/dir/m.png: ", 0) == 0);
}
