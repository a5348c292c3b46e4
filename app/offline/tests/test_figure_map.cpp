// The paper's figure map: its size, start and goal, obstacles with grey cost borders, and that
// it is the same every time.
#include <catch2/catch.hpp>

#include <algorithm>
#include <memory>

#include "fastnav/core/planner.hpp"
#include "fastnav/offline/figure_map.hpp"

using namespace fastnav;
using offline::figure_map;
using offline::FigureMapSpec;

namespace {

core::Cost at(const offline::FigureMap& fm, core::CellXY c) { return fm.map.grid.at(c.x, c.y); }

// Chebyshev distance from `c` to the nearest lethal cell, searched up to `limit` (limit + 1
// when none is that close).
std::int32_t distance_to_obstacle(const offline::FigureMap& fm, core::CellXY c, std::int32_t limit) {
  for (std::int32_t d = 0; d <= limit; ++d)
    for (std::int32_t y = c.y - d; y <= c.y + d; ++y)
      for (std::int32_t x = c.x - d; x <= c.x + d; ++x) {
        const bool in_map = x >= 0 && y >= 0 && x < fm.map.grid.width && y < fm.map.grid.height;
        if (in_map && fm.map.grid.at(x, y) == core::cost::lethal) return d;
      }
  return limit + 1;
}

}  // namespace

TEST_CASE("figure map: the paper's shape, start in the upper-left corner, goal near the centre") {
  const offline::FigureMap fm = figure_map();
  CHECK(fm.map.grid.width == 200);
  CHECK(fm.map.grid.height == 160);
  CHECK(fm.map.grid.cells.size() == 200U * 160U);
  CHECK(fm.map.frame.resolution_m == Approx(0.1));
  CHECK(fm.start == core::CellXY{0, 0});
  CHECK(std::abs(fm.goal.x - 100) <= 5);
  CHECK(std::abs(fm.goal.y - 80) <= 5);
  CHECK(at(fm, fm.start) == core::cost::free_space);
  CHECK(at(fm, fm.goal) == core::cost::free_space);
  CHECK(fm.obstacles.size() >= 8);
  // The straight line from the start to the goal runs into an obstacle.
  bool blocked = false;
  for (int i = 0; i <= 200; ++i) {
    const core::CellXY c{fm.start.x + (fm.goal.x - fm.start.x) * i / 200, fm.start.y + (fm.goal.y - fm.start.y) * i / 200};
    blocked = blocked || at(fm, c) == core::cost::lethal;
  }
  CHECK(blocked);
}

TEST_CASE("figure map: obstacles are lethal and their borders are grey rings, darker nearer") {
  const FigureMapSpec spec;
  const offline::FigureMap fm = figure_map(spec);
  const std::int32_t thickness = offline::ring_thickness(spec.width, spec.height);
  CHECK(thickness == 2);  // one cell a ring at 100 x 80, in proportion above
  CHECK(offline::ring_thickness(100, 80) == 1);
  CHECK(offline::ring_thickness(50, 40) == 1);
  CHECK(offline::ring_thickness(531, 425) == 5);
  const auto rings = static_cast<std::int32_t>(spec.ring_levels.size()) * thickness;
  std::size_t lethal = 0, grey = 0;
  for (std::int32_t y = 0; y < fm.map.grid.height; ++y) {
    for (std::int32_t x = 0; x < fm.map.grid.width; ++x) {
      const core::Cost c = fm.map.grid.at(x, y);
      const bool in_obstacle = std::any_of(fm.obstacles.begin(), fm.obstacles.end(),
                                           [&](const offline::CellRect& r) { return r.contains({x, y}); });
      CHECK((c == core::cost::lethal) == in_obstacle);
      if (in_obstacle) {
        ++lethal;
        continue;
      }
      // Ring levels decrease outward, so the nearest obstacle decides the level.
      const std::int32_t d = distance_to_obstacle(fm, {x, y}, rings);
      const core::Cost want =
          d <= rings ? spec.ring_levels[static_cast<std::size_t>((d - 1) / thickness)] : core::cost::free_space;
      CHECK(c == want);
      if (c != core::cost::free_space) {
        ++grey;
        CHECK(core::cost::is_level(c));
      }
    }
  }
  CHECK(lethal > 0);
  CHECK(grey > lethal / 2);
  // The goal is outside every border.
  CHECK(distance_to_obstacle(fm, fm.goal, rings) > rings);
}

TEST_CASE("figure map: the same spec gives the same map") {
  FigureMapSpec spec;
  spec.width = 131;
  spec.height = 97;
  spec.ring_levels = {200, 100};
  const offline::FigureMap a = figure_map(spec), b = figure_map(spec);
  CHECK(a.map.grid.cells == b.map.grid.cells);
  CHECK(a.obstacles == b.obstacles);
  CHECK(a.start == b.start);
  CHECK(a.goal == b.goal);
  CHECK(a.map.grid.cells != figure_map().map.grid.cells);
}

TEST_CASE("figure map: every size keeps start and goal free and connected") {
  static core::FastAStar<531, 425> planner;
  static core::Grid<531, 425> grid;
  for (const auto& [w, h] : {std::pair{50, 40}, {64, 51}, {100, 80}, {200, 160}, {531, 425}, {77, 333}}) {
    FigureMapSpec spec;
    spec.width = w;
    spec.height = h;
    REQUIRE(offline::check(spec).empty());
    const offline::FigureMap fm = figure_map(spec);
    INFO(w << "x" << h);
    CHECK(at(fm, fm.start) == core::cost::free_space);
    CHECK(at(fm, fm.goal) == core::cost::free_space);
    REQUIRE(maps::copy_to_grid(fm.map.grid, grid) == core::GridStatus::ok);
    std::vector<core::CellXY> path(grid.view().padded_cells());
    core::PathSpan span{path.data(), static_cast<std::uint32_t>(path.size()), 0};
    CHECK(planner.plan(grid.view(), fm.start, fm.goal, core::PlanOptions{}, span).status == core::PlanStatus::found);
  }
}

TEST_CASE("figure map: specs it cannot build are refused") {
  const auto refused = [](FigureMapSpec s) { return !offline::check(s).empty() && figure_map(s).map.grid.cells.empty(); };
  FigureMapSpec s;
  s.width = 49;
  CHECK(refused(s));
  s = {};
  s.height = 1025;
  CHECK(refused(s));
  s = {};
  s.ring_levels = {};
  CHECK(refused(s));
  s = {};
  s.ring_levels = {96, core::cost::lethal};
  CHECK(refused(s));
  s = {};
  s.ring_levels = {0};
  CHECK(refused(s));
  s = {};
  s.resolution_m = 0.0;
  CHECK(refused(s));
  CHECK(offline::check(FigureMapSpec{}).empty());
}
