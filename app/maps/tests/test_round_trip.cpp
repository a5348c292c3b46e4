// Round trips: a Moving AI benchmark map from shared/ written as a ROS map (PGM and PNG), as a
// PNG picture and as Moving AI text, loaded back through load_map, gives the identical grid;
// and the core's fast A* plans the published optimal cost on the .scen queries on every copy.
// An ARIA map goes through a ROS map unchanged too.
#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "fastnav/core/grid.hpp"
#include "fastnav/core/planner.hpp"
#include "fastnav/maps/aria_map.hpp"
#include "fastnav/maps/load.hpp"
#include "fastnav/maps/map_writers.hpp"
#include "map_test_files.hpp"

namespace maps = fastnav::maps;
namespace core = fastnav::core;

namespace {

const std::string shared_dir = std::string{FASTNAV_SHARED_DIR} + "/movingai/";
constexpr std::int32_t side = 49;  // arena.map is 49 x 49

core::Grid<side, side> grid;
core::FastAStar<side, side> planner;
core::PathBuffer<side * side> path;

maps::LoadedMap loaded(const std::string& file) {
  auto r = maps::load_map(file);
  INFO(r.error);
  REQUIRE(r);
  return *r.value;
}

// Plans every query on `m`; returns the costs in step units (0 for no path).
std::vector<std::uint32_t> plan_all(const maps::GridMap& m, const std::vector<maps::ScenarioQuery>& queries) {
  REQUIRE(maps::copy_to_grid(m, grid) == core::GridStatus::ok);
  std::vector<std::uint32_t> costs;
  for (const auto& q : queries) {
    core::PathSpan span = path.span();
    const core::PlanResult r = planner.plan(grid.view(), q.start, q.goal, core::PlanOptions{}, span);
    costs.push_back(r.status == core::PlanStatus::found ? r.cost_units : 0);
  }
  return costs;
}

}  // namespace

TEST_CASE("arena.map through ROS (PGM, PNG), PNG and Moving AI writers loads back identical and plans the same",
          "[round-trip][shared]") {
  const auto original = maps::load_map(shared_dir + "arena.map");
  REQUIRE(original.error == "");
  const maps::GridMap& source = original.value->grid;
  REQUIRE(source.width == side);
  REQUIRE(source.height == side);
  const auto scen = maps::load_movingai_scen(shared_dir + "arena.map.scen");
  REQUIRE(scen.error == "");
  // A spread of queries: the first and last few, and every 10th in between (short to long).
  std::vector<maps::ScenarioQuery> queries;
  const auto& all = scen.value->queries;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (i < 5 || i + 5 >= all.size() || i % 10 == 0) queries.push_back(all[i]);
  }
  REQUIRE(queries.size() >= 20);

  const std::vector<std::uint32_t> expected = plan_all(source, queries);
  for (std::size_t i = 0; i < queries.size(); ++i) {
    INFO("query " << i << ": optimal " << queries[i].optimal);
    REQUIRE(expected[i] > 0);
    const double cells = static_cast<double>(expected[i]) / core::step::units_per_cell;
    CHECK(std::abs(cells - queries[i].optimal) <=
          maps::scen_tolerance(queries[i]) + core::step::diagonal_relative_error * queries[i].optimal);
  }

  const maps::test::TempDir dir;
  maps::MapFrame frame;
  frame.resolution_m = 0.25;
  frame.origin_x_m = -3.0;
  frame.origin_y_m = 4.5;
  REQUIRE(maps::write_ros_map(dir.file("arena_pgm.yaml"), source, frame) == "");
  REQUIRE(maps::write_ros_map(dir.file("arena_png.yaml"), source, frame, {maps::RosImageFormat::png}) == "");
  REQUIRE(maps::write_png_map(dir.file("arena.png"), source) == "");
  REQUIRE(maps::write_movingai_map(dir.file("arena.map"), source) == "");

  for (const char* name : {"arena_pgm.yaml", "arena_png.yaml", "arena.png", "arena.map"}) {
    INFO(name);
    const maps::LoadedMap back = loaded(dir.file(name));
    CHECK(back.grid.width == source.width);
    CHECK(back.grid.height == source.height);
    CHECK(back.grid.cells == source.cells);
    if (back.format == maps::MapFormat::ros_yaml) {
      CHECK(back.frame.resolution_m == frame.resolution_m);
      CHECK(back.frame.origin_x_m == frame.origin_x_m);
      CHECK(back.frame.origin_y_m == frame.origin_y_m);
    }
    CHECK(plan_all(back.grid, queries) == expected);
  }
}

TEST_CASE("an ARIA map written as a ROS map loads back identical, frame included", "[round-trip][aria]") {
  const auto aria = maps::parse_aria_map(
      "2D-Map\nMinPos: -2000 -1000\nMaxPos: 2000 1000\nNumLines: 2\nNumPoints: 2\nLINES\n"
      "-2000 -1000 2000 1000\n-2000 1000 1500 -700\nDATA\n0 0\n1999 -999\n");
  REQUIRE(aria.error == "");
  const maps::test::TempDir dir;
  REQUIRE(maps::write_ros_map(dir.file("aria.yaml"), aria.value->grid, aria.value->frame) == "");
  const maps::LoadedMap back = loaded(dir.file("aria.yaml"));
  CHECK(back.grid.cells == aria.value->grid.cells);
  CHECK(back.frame.resolution_m == aria.value->frame.resolution_m);
  CHECK(back.frame.origin_x_m == -2.0);
  CHECK(back.frame.origin_y_m == -1.0);
}
