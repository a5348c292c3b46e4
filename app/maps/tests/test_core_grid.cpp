// One metric frame for every format: maps::to_core_grid gives the core grid (cell y up) and
// frame in which a map-frame point lands on the same cell as cell_at_m says, for a Moving AI
// map (origin 0), a ROS map with an origin and an ARIA map (millimetres as metres).
#include <catch2/catch.hpp>
#include <memory>
#include <string>

#include "fastnav/core/grid.hpp"
#include "fastnav/maps/core_grid.hpp"
#include "fastnav/maps/load.hpp"
#include "map_test_files.hpp"

namespace maps = fastnav::maps;
namespace core = fastnav::core;
namespace cost = fastnav::core::cost;

namespace {

using SmallGrid = core::Grid<16, 16>;

struct InCore {
  maps::LoadedMap map;
  std::unique_ptr<SmallGrid> grid = std::make_unique<SmallGrid>();
  core::GridFrame frame;
};

InCore load(const std::string& path, double resolution_m) {
  maps::LoadOptions options;
  options.resolution_m = resolution_m;
  auto r = maps::load_map(path, options);
  INFO(r.error);
  REQUIRE(r);
  InCore out;
  out.map = std::move(*r.value);
  const std::string error = maps::to_core_grid(out.map, *out.grid, out.frame);
  INFO(error);
  REQUIRE(error.empty());
  return out;
}

core::Cost cost_at(const InCore& m, double x, double y) {
  return m.grid->at(m.frame.cell_of(core::Vec2{static_cast<float>(x), static_cast<float>(y)}));
}

// Every cell: the core frame's centre is cell_centre_m's, and cell_at_m agrees with cell_of.
void check_agrees(const InCore& m) {
  const std::int32_t h = m.map.grid.height;
  for (std::int32_t row = 0; row < h; ++row) {
    for (std::int32_t x = 0; x < m.map.grid.width; ++x) {
      const maps::PointM c = maps::cell_centre_m(m.map.frame, h, {x, row});
      const core::Vec2 k = m.frame.center_of(maps::core_cell(h, {x, row}));
      CHECK(k.x() == Approx(c.x));
      CHECK(k.y() == Approx(c.y));
      const core::CellXY in_core = m.frame.cell_of(k);
      const core::CellXY in_file = maps::cell_at_m(m.map.frame, h, c);
      CHECK(in_core == maps::core_cell(h, in_file));
      CHECK(m.grid->at(in_core) == m.map.grid.at(x, row));
    }
  }
}

}  // namespace

TEST_CASE("core grid: a Moving AI map's top row is the core grid's top, y up from the bottom edge", "[maps][frame]") {
  const maps::test::TempDir dir;
  // 4 x 3 cells of 0.5 m: the obstacle is the top-right cell, so at (1.75, 1.25) m.
  const InCore m = load(dir.write("m.map", "type octile\nheight 3\nwidth 4\nmap\n...@\n....\n....\n"), 0.5);
  CHECK(m.frame.resolution_m == 0.5F);
  CHECK(m.frame.origin_m.isApprox(core::Vec2::Zero()));
  CHECK(m.grid->at({3, 2}) == cost::lethal);  // file row 0 is core row 2
  CHECK(m.grid->at({3, 0}) == cost::free_space);
  CHECK(cost_at(m, 1.75, 1.25) == cost::lethal);
  CHECK(cost_at(m, 1.75, 0.25) == cost::free_space);
  CHECK(maps::cell_at_m(m.map.frame, 3, {1.75, 1.25}) == core::CellXY{3, 0});
  check_agrees(m);
}

TEST_CASE("core grid: a ROS map's origin moves the same cells to its own metres", "[maps][frame]") {
  const maps::test::TempDir dir;
  // The same picture as a PGM (black = occupied) with origin (1, -2).
  dir.write("m.pgm", "P2\n4 3\n255\n254 254 254 0\n254 254 254 254\n254 254 254 254\n");
  const InCore m = load(dir.write("m.yaml",
                                  "image: m.pgm\nresolution: 0.5\norigin: [1.0, -2.0, 0.0]\nnegate: 0\n"
                                  "occupied_thresh: 0.65\nfree_thresh: 0.196\n"),
                        0.0);
  CHECK(m.frame.origin_m.isApprox(core::Vec2{1.0F, -2.0F}));
  CHECK(cost_at(m, 2.75, -0.75) == cost::lethal);
  CHECK_FALSE(m.grid->view().contains(m.frame.cell_of(core::Vec2{1.75F, 1.25F})));  // off this map
  CHECK(cost_at(m, 2.75, -1.75) == cost::free_space);
  check_agrees(m);
}

TEST_CASE("core grid: an ARIA map's millimetres are its metres", "[maps][frame]") {
  const maps::test::TempDir dir;
  // MinPos (-1000, 500): a 4 x 3 grid of 0.5 m from (-1, 0.5); the point (700, 1800) mm is
  // the top-right cell, (0.75, 1.75) m.
  const InCore m = load(dir.write("m.map",
                                  "2D-Map\nMinPos: -1000 500\nMaxPos: 999 1999\nNumPoints: 1\n"
                                  "Cairn: Goal 250 750 0 \"\" ICON \"near\"\nLINES\nDATA\n700 1800\n"),
                        0.5);
  REQUIRE(m.map.grid.width == 4);
  REQUIRE(m.map.grid.height == 3);
  CHECK(m.frame.origin_m.isApprox(core::Vec2{-1.0F, 0.5F}));
  CHECK(cost_at(m, 0.75, 1.75) == cost::lethal);
  CHECK(m.grid->at({3, 2}) == cost::lethal);
  const maps::MapPoint* goal = maps::find_point(m.map, maps::PointKind::goal, "near");
  REQUIRE(goal != nullptr);
  CHECK(m.frame.cell_of(core::Vec2{static_cast<float>(goal->position.x), static_cast<float>(goal->position.y)}) ==
        core::CellXY{2, 0});
  check_agrees(m);
}

TEST_CASE("core grid: a turned map, an empty one and one too large are refused with the reason", "[maps][frame]") {
  maps::LoadedMap m;
  m.grid.width = 2;
  m.grid.height = 2;
  m.grid.cells.assign(4, cost::free_space);
  m.frame.resolution_m = 0.1;
  m.frame.origin_yaw_rad = 0.5;
  SmallGrid grid;
  core::GridFrame frame;
  CHECK(maps::to_core_grid(m, grid, frame).find("turned") != std::string::npos);
  m.frame.origin_yaw_rad = 0.0;
  CHECK(maps::to_core_grid(m, grid, frame).empty());
  m.grid.width = 17;
  m.grid.cells.assign(34, cost::free_space);
  CHECK(maps::to_core_grid(m, grid, frame) == "the map is 17 x 2 cells, larger than this build's 16 x 16");
  m.grid.width = 0;
  CHECK(maps::to_core_grid(m, grid, frame) == "the map has no cells");
}
