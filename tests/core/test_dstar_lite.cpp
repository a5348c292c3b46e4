// Tests of D* Lite (core/dstar_lite.hpp) against the fast A*, which is the reference here: after
// every call -- a first plan, or a repair after random changes and a moved start -- D* Lite's
// cost must equal a fresh FastAStar search on the same grid, in the same integer units, and its
// path must be valid step by step under the documented rules (no blocked cell, no cut corner,
// neighbour steps, start first, goal last, step costs summing to cost_units).
// Failures print the seed, the step and the map.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "fastnav_test/failure_log.hpp"
#include "fastnav_test/test_rng.hpp"
#include "fastnav/core/dstar_lite.hpp"
#include "fastnav/core/occupancy.hpp"
#include "fastnav/core/planner.hpp"
#include "fastnav_test/draw_grid.hpp"

using namespace fastnav::core;

namespace {

constexpr std::int32_t kMax = 48;
constexpr std::uint32_t kMaxCells = static_cast<std::uint32_t>(kMax * kMax);

// Large objects live in static storage, as on the target.
Grid<kMax, kMax> grid;
FastAStar<kMax, kMax> astar;
DStarLite<kMax, kMax> dstar;
PathBuffer<kMaxCells> astar_buffer;
PathBuffer<kMaxCells> dstar_buffer;
CellList<1024> change_list;

using fastnav::test::Rng;

// ---------------------------------------------------------------------------------------------
// The rules, written from the documentation (as in test_planner_property.cpp).
bool passable(CellXY c, Cost unknown_as) noexcept {
  return grid.contains(c) && step::enter_cost(step::straight, grid.at(c), unknown_as) != step::blocked;
}

/// Cost of the single move a -> b, or 0 when the move is not allowed.
std::uint32_t move_cost(CellXY a, CellXY b, const PlanOptions& o) noexcept {
  const std::int32_t dx = b.x - a.x;
  const std::int32_t dy = b.y - a.y;
  if (dx < -1 || dx > 1 || dy < -1 || dy > 1 || (dx == 0 && dy == 0)) return 0;
  if (!passable(a, o.unknown_as) || !passable(b, o.unknown_as)) return 0;
  if (dx != 0 && dy != 0) {
    if (o.connectivity != Connectivity::eight) return 0;
    if (!passable(CellXY{a.x + dx, a.y}, o.unknown_as) || !passable(CellXY{a.x, a.y + dy}, o.unknown_as)) return 0;
    return step::enter_cost(step::diagonal, grid.at(b), o.unknown_as);
  }
  return step::enter_cost(step::straight, grid.at(b), o.unknown_as);
}

/// Checks a returned path; an empty string when it is valid.
std::string check_path(const PlanResult& r, const PathSpan& path, CellXY start, CellXY goal, const PlanOptions& o) {
  std::ostringstream err;
  if (path.size != r.path_cells) err << "path.size " << path.size << " != path_cells " << r.path_cells << "; ";
  if (path.size == 0) return err.str() + "empty path";
  if (!(path.data[0] == start)) err << "path does not start at the start; ";
  if (!(path.data[path.size - 1] == goal)) err << "path does not end at the goal; ";
  std::uint64_t sum = 0;
  for (std::uint32_t i = 0; i < path.size; ++i) {
    const CellXY c = path.data[i];
    if (!passable(c, o.unknown_as)) err << "cell " << i << " (" << c.x << "," << c.y << ") not traversable; ";
    if (i == 0) continue;
    const CellXY p = path.data[i - 1];
    const std::uint32_t step_cost = move_cost(p, c, o);
    if (step_cost == 0) {
      err << "illegal step " << i << " (" << p.x << "," << p.y << ")->(" << c.x << "," << c.y << "); ";
    }
    sum += step_cost;
  }
  if (sum != r.cost_units) err << "step costs sum to " << sum << " but cost_units is " << r.cost_units << "; ";
  return err.str();
}

// ---------------------------------------------------------------------------------------------
// Maps and changes.
Cost random_value(Rng& rng) noexcept {
  switch (rng.below(6)) {
    case 0: return cost::lethal;
    case 1: return cost::inscribed;
    case 2: return cost::unknown;
    case 3: return static_cast<Cost>(rng.range(1, cost::max_level));
    default: return cost::free_space;
  }
}

/// A seeded random map: sides min_side..48, obstacle densities 0..max_density %, cost levels, unknown cells,
/// sometimes wall segments.
void make_random_map(Rng& rng, std::int32_t min_side, std::uint32_t max_density) {
  const std::int32_t w = rng.range(min_side, kMax);
  const std::int32_t h = rng.range(min_side, kMax);
  REQUIRE(grid.resize(w, h, cost::free_space) == GridStatus::ok);
  const std::uint32_t density = rng.below(max_density + 1);
  const std::uint32_t level_pct = rng.chance(50) ? rng.below(60) : 0;
  const std::uint32_t unknown_pct = rng.chance(40) ? rng.below(20) : 0;
  for (std::int32_t y = 0; y < h; ++y) {
    for (std::int32_t x = 0; x < w; ++x) {
      Cost c = cost::free_space;
      if (rng.below(100) < level_pct) c = static_cast<Cost>(rng.range(1, cost::max_level));
      if (rng.below(100) < unknown_pct) c = cost::unknown;
      if (rng.below(100) < density) c = rng.chance(25) ? cost::inscribed : cost::lethal;
      grid.set({x, y}, c);
    }
  }
  const std::int32_t walls = rng.chance(40) ? rng.range(1, 4) : 0;
  for (std::int32_t k = 0; k < walls; ++k) {
    CellXY c{rng.range(0, w - 1), rng.range(0, h - 1)};
    const std::int32_t dx = rng.range(-1, 1);
    const std::int32_t dy = dx == 0 ? 1 : rng.range(-1, 1);
    for (std::int32_t i = rng.range(3, kMax); i > 0 && grid.contains(c); --i, c.x += dx, c.y += dy) {
      if (!rng.chance(8)) grid.set(c, cost::lethal);
    }
  }
}

PlanOptions random_options(Rng& rng) noexcept {
  PlanOptions o;
  o.connectivity = rng.chance(80) ? Connectivity::eight : Connectivity::four;
  const std::uint32_t u = rng.below(4);
  o.unknown_as = u == 0 ? cost::free_space : u == 1 ? static_cast<Cost>(rng.range(1, cost::max_level)) : cost::lethal;
  return o;
}

std::vector<CellXY> passable_cells(Cost unknown_as) {
  std::vector<CellXY> cells;
  for (std::int32_t y = 0; y < grid.height(); ++y) {
    for (std::int32_t x = 0; x < grid.width(); ++x) {
      if (passable(CellXY{x, y}, unknown_as)) cells.push_back({x, y});
    }
  }
  return cells;
}

/// Writes a cell and lists it as changed (only when its value really changes).
void change(CellXY c, Cost value, CellSpan& changed) {
  if (!grid.contains(c) || grid.at(c) == value) return;
  grid.set(c, value);
  changed.push(c);
}


std::string describe(std::uint64_t seed, int step, CellXY start, CellXY goal, const PlanOptions& o) {
  std::ostringstream s;
  s << "seed " << seed << " step " << step << " start (" << start.x << "," << start.y << ") goal (" << goal.x << ","
    << goal.y << ") connectivity " << static_cast<int>(o.connectivity) << " unknown_as " << static_cast<int>(o.unknown_as);
  return s.str();
}

using Failures = fastnav::test::Failures<decltype(grid)>;

/// Plans with both planners on the current grid and checks D* Lite against FastAStar.
/// Returns D* Lite's result; its path is in dstar_buffer.
PlanResult plan_and_compare(CellXY start, CellXY goal, const CellSpan& changed, const PlanOptions& o,
                            const std::string& where, Failures& fails, PathSpan& dpath) {
  dpath = dstar_buffer.span();
  PathSpan apath = astar_buffer.span();
  const PlanResult d = dstar.replan(grid.view(), start, goal, changed, o, dpath);
  const PlanResult a = astar.plan(grid.view(), start, goal, o, apath);
  if (d.status != a.status) {
    fails.add(std::string("status ") + to_string(d.status) + ", FastAStar " + to_string(a.status), where);
  } else if (d.status == PlanStatus::found) {
    if (d.cost_units != a.cost_units) {
      fails.add("cost " + std::to_string(d.cost_units) + ", FastAStar " + std::to_string(a.cost_units), where);
    }
    const std::string bad = check_path(d, dpath, start, goal, o);
    if (!bad.empty()) fails.add("invalid path: " + bad, where);
  } else if (dpath.size != 0) {
    fails.add("a path on " + std::string(to_string(d.status)), where);
  }
  return d;
}

/// A goal FastAStar can reach from `start`, when one of a few random picks is (else the last pick).
CellXY pick_goal(CellXY start, const PlanOptions& o, const std::vector<CellXY>& open, Rng& rng) {
  CellXY goal = start;
  for (int tries = 0; tries < 8; ++tries) {
    goal = open[rng.below(static_cast<std::uint32_t>(open.size()))];
    PathSpan path = astar_buffer.span();
    if (astar.plan(grid.view(), start, goal, o, path).status == PlanStatus::found) break;
  }
  return goal;
}

CellSpan overflowed_span() noexcept {
  CellSpan s = change_list.span();
  s.overflow = true;
  return s;
}

}  // namespace

TEST_CASE("dstar-lite: the first plan costs exactly FastAStar's optimum on random maps", "[dstar]") {
  Failures fails{grid};
  std::size_t found = 0, no_path = 0;
  for (std::uint64_t n = 0; n < 600; ++n) {
    const std::uint64_t seed = 0xD57A'0000ULL + n;
    Rng rng{seed};
    make_random_map(rng, 2, 40);
    const PlanOptions o = random_options(rng);
    const std::vector<CellXY> open = passable_cells(o.unknown_as);
    if (open.empty()) continue;
    const CellXY start = open[rng.below(static_cast<std::uint32_t>(open.size()))];
    const CellXY goal = rng.chance(3) ? start : open[rng.below(static_cast<std::uint32_t>(open.size()))];
    dstar.reset();  // a new map: the last search says nothing about it
    PathSpan dpath;
    const PlanResult r = plan_and_compare(start, goal, change_list.span(), o, describe(seed, 0, start, goal, o), fails, dpath);
    CHECK(dstar.last_stats().started_over);
    found += r.status == PlanStatus::found ? 1U : 0U;
    no_path += r.status == PlanStatus::no_path ? 1U : 0U;
  }
  fails.report();
  CHECK(found >= 300);
  CHECK(no_path >= 30);
}

TEST_CASE("dstar-lite: random replanning episodes stay exactly optimal after every change and move", "[dstar][property]") {
  Failures fails{grid};
  std::size_t repairs = 0, repaired_found = 0, repaired_no_path = 0, moves = 0, steps_total = 0;
  for (std::uint64_t n = 0; n < 1000; ++n) {
    const std::uint64_t seed = 0xE915'0000ULL + n;
    Rng rng{seed};
    make_random_map(rng, 8, 25);
    const PlanOptions o = random_options(rng);
    const std::vector<CellXY> open = passable_cells(o.unknown_as);
    if (open.size() < 2) continue;
    CellXY start = open[rng.below(static_cast<std::uint32_t>(open.size()))];
    CellXY goal = pick_goal(start, o, open, rng);
    CellSpan changed = overflowed_span();  // a new map: "anything may have changed"
    for (int step = 0; step < 30; ++step) {
      ++steps_total;
      PathSpan dpath;
      const PlanResult r = plan_and_compare(start, goal, changed, o, describe(seed, step, start, goal, o), fails, dpath);
      if (!dstar.last_stats().started_over) {
        ++repairs;
        repaired_found += r.status == PlanStatus::found ? 1U : 0U;
        repaired_no_path += r.status == PlanStatus::no_path ? 1U : 0U;
      }
      changed = change_list.span();
      if (r.status == PlanStatus::start_blocked) change(start, cost::free_space, changed);
      if (r.status == PlanStatus::goal_blocked) change(goal, cost::free_space, changed);

      // The robot moves a few cells along its path; at the goal, it gets a new one.
      if (r.status == PlanStatus::found && dpath.size > 1) {
        const auto ahead = static_cast<std::uint32_t>(rng.range(0, 4));
        const std::uint32_t at = ahead < dpath.size - 1 ? ahead : dpath.size - 1;
        moves += at > 0 ? 1U : 0U;
        start = dpath.data[at];
      }
      if (start == goal || rng.chance(3)) goal = pick_goal(start, o, open, rng);

      // Changes: scattered anywhere, and clusters near the path ahead (where sonars look).
      const std::int32_t scattered = rng.range(0, 4);
      for (std::int32_t k = 0; k < scattered; ++k) {
        change({rng.range(0, grid.width() - 1), rng.range(0, grid.height() - 1)}, random_value(rng), changed);
      }
      if (r.status == PlanStatus::found && dpath.size > 2 && rng.chance(60)) {
        const std::uint32_t lo = dpath.size > 6 ? 3 : 1;
        const CellXY centre = dpath.data[lo + rng.below(dpath.size - lo)];
        const std::int32_t radius = rng.range(0, 2);
        const std::uint32_t kind = rng.below(10);  // a box, a patch of cost levels, or unobserved cells
        const Cost value = kind < 5   ? cost::lethal
                           : kind < 8 ? static_cast<Cost>(rng.range(1, cost::max_level))
                                      : cost::unknown;
        for (std::int32_t dy = -radius; dy <= radius; ++dy) {
          for (std::int32_t dx = -radius; dx <= radius; ++dx) {
            if (rng.chance(75)) change({centre.x + dx, centre.y + dy}, value, changed);
          }
        }
      }
      // Sonars clear cells: blocked ones become free (more of them once the way is shut).
      if (rng.chance(r.status == PlanStatus::no_path ? 90 : 40)) {
        for (std::int32_t k = rng.range(1, r.status == PlanStatus::no_path ? 24 : 8); k > 0; --k) {
          const CellXY c{rng.range(0, grid.width() - 1), rng.range(0, grid.height() - 1)};
          if (!passable(c, o.unknown_as)) change(c, cost::free_space, changed);
        }
      }
    }
  }
  fails.report();
  INFO("steps " << steps_total << ", repairs " << repairs << " (found " << repaired_found << ", no_path "
                << repaired_no_path << "), moves " << moves);
  CHECK(repairs >= 20000);
  CHECK(repaired_found >= 15000);
  CHECK(repaired_no_path >= 1000);
  CHECK(moves >= 10000);
}

TEST_CASE("dstar-lite: a repair after moving along the path is exact on 4- and 8-connected maps", "[dstar]") {
  // A fixed map, small enough to read: the robot walks, a wall closes the direct way, a door opens.
  fastnav::test::draw(grid, {
                                "..........",
                                "....1.....",
                                "..........",
                                "....?.....",
                                "....2.....",
                                "..........",
                            });
  for (const Connectivity conn : {Connectivity::eight, Connectivity::four}) {
    Failures fails{grid};
    PlanOptions o;
    o.connectivity = conn;
    o.unknown_as = cost::free_space;
    PathSpan dpath;
    CellSpan changed = overflowed_span();
    plan_and_compare({0, 3}, {9, 3}, changed, o, "first", fails, dpath);
    changed = change_list.span();
    for (std::int32_t y = 0; y < 5; ++y) change({5, y}, cost::lethal, changed);
    const PlanResult r = plan_and_compare({1, 3}, {9, 3}, changed, o, "wall", fails, dpath);
    CHECK_FALSE(dstar.last_stats().started_over);
    CHECK(r.status == PlanStatus::found);
    changed = change_list.span();
    change({5, 5}, cost::lethal, changed);
    CHECK(plan_and_compare({2, 3}, {9, 3}, changed, o, "closed", fails, dpath).status == PlanStatus::no_path);
    changed = change_list.span();
    change({5, 2}, cost::free_space, changed);
    CHECK(plan_and_compare({2, 3}, {9, 3}, changed, o, "door", fails, dpath).status == PlanStatus::found);
    CHECK_FALSE(dstar.last_stats().started_over);
    fails.report();
    // Undo the walls for the next connectivity.
    for (std::int32_t y = 0; y < 6; ++y) grid.set({5, y}, cost::free_space);
    dstar.reset();
  }
}

TEST_CASE("dstar-lite: a new goal, new options, another map size or an overflowed span start over", "[dstar]") {
  REQUIRE(grid.resize(30, 20) == GridStatus::ok);
  PlanOptions o;
  Failures fails{grid};
  PathSpan dpath;
  CellSpan none = change_list.span();
  dstar.reset();
  plan_and_compare({1, 1}, {28, 18}, none, o, "first", fails, dpath);
  CHECK(dstar.last_stats().started_over);
  plan_and_compare({2, 2}, {28, 18}, none, o, "moved", fails, dpath);
  CHECK_FALSE(dstar.last_stats().started_over);
  plan_and_compare({2, 2}, {27, 18}, none, o, "new goal", fails, dpath);
  CHECK(dstar.last_stats().started_over);
  plan_and_compare({2, 3}, {27, 18}, none, o, "repair", fails, dpath);
  CHECK_FALSE(dstar.last_stats().started_over);

  // Cells change without being listed, but the span says it overflowed: a start-over sees them.
  for (std::int32_t y = 0; y < 19; ++y) grid.set({15, y}, cost::lethal);
  const PlanResult r = plan_and_compare({2, 3}, {27, 18}, overflowed_span(), o, "overflowed span", fails, dpath);
  CHECK(dstar.last_stats().started_over);
  CHECK(r.status == PlanStatus::found);

  o.unknown_as = cost::free_space;
  plan_and_compare({2, 3}, {27, 18}, none, o, "new unknown_as", fails, dpath);
  CHECK(dstar.last_stats().started_over);
  o.connectivity = Connectivity::four;
  plan_and_compare({2, 3}, {27, 18}, none, o, "new connectivity", fails, dpath);
  CHECK(dstar.last_stats().started_over);
  REQUIRE(grid.resize(30, 21) == GridStatus::ok);
  plan_and_compare({2, 3}, {27, 18}, none, o, "new size", fails, dpath);
  CHECK(dstar.last_stats().started_over);
  plan_and_compare({2, 3}, {27, 18}, none, o, "same again", fails, dpath);
  CHECK_FALSE(dstar.last_stats().started_over);
  CHECK(dstar.last_stats().expansions == 0);  // nothing changed, nothing moved: nothing to repair
  fails.report();
}

TEST_CASE("dstar-lite: unsupported options and bad queries are refused; errors start over", "[dstar]") {
  REQUIRE(grid.resize(20, 20) == GridStatus::ok);
  grid.set({5, 5}, cost::lethal);
  PathSpan path = dstar_buffer.span();
  const CellSpan none = change_list.span();
  auto status_with = [&](PlanOptions o) { return dstar.replan(grid.view(), {0, 0}, {19, 19}, none, o, path).status; };
  PlanOptions o;
  o.heuristic = Heuristic::manhattan;
  CHECK(status_with(o) == PlanStatus::bad_options);
  o.heuristic = Heuristic::euclidean;
  CHECK(status_with(o) == PlanStatus::bad_options);
  o = PlanOptions{};
  for (const float w : {0.0F, 0.5F, 1.5F, 2.0F, -1.0F, 300.0F, std::numeric_limits<float>::quiet_NaN(),
                        std::numeric_limits<float>::infinity()}) {
    o.weight = w;
    INFO("weight " << w);
    CHECK(status_with(o) == PlanStatus::bad_options);
    CHECK(path.size == 0);
  }
  o.weight = 1.0F;
  CHECK(status_with(o) == PlanStatus::found);
  CHECK(dstar.last_stats().started_over);  // the refusals invalidated the search

  CHECK(dstar.replan(grid.view(), {-1, 0}, {19, 19}, none, o, path).status == PlanStatus::start_outside);
  CHECK(dstar.replan(grid.view(), {0, 0}, {20, 19}, none, o, path).status == PlanStatus::goal_outside);
  CHECK(dstar.replan(grid.view(), {5, 5}, {19, 19}, none, o, path).status == PlanStatus::start_blocked);
  CHECK(dstar.replan(grid.view(), {0, 0}, {5, 5}, none, o, path).status == PlanStatus::goal_blocked);
  static Grid<60, 60> too_large;
  REQUIRE(too_large.resize(60, 60) == GridStatus::ok);
  CHECK(dstar.replan(too_large.view(), {0, 0}, {1, 1}, none, o, path).status == PlanStatus::map_too_large);
  const PlanResult r = dstar.replan(grid.view(), {0, 0}, {19, 19}, none, o, path);
  CHECK(r.status == PlanStatus::found);
  CHECK(dstar.last_stats().started_over);

  PathBuffer<3> tiny;
  PathSpan tiny_path = tiny.span();
  const PlanResult small = dstar.replan(grid.view(), {0, 0}, {19, 19}, none, o, tiny_path);
  CHECK(small.status == PlanStatus::path_buffer_too_small);
  CHECK(small.cost_units == r.cost_units);
  CHECK(small.path_cells == r.path_cells);
  CHECK(tiny_path.size == 0);

  const PlanResult same = dstar.replan(grid.view(), {7, 7}, {7, 7}, none, o, path);
  CHECK(same.status == PlanStatus::found);
  CHECK(same.cost_units == 0);
  CHECK(path.size == 1);
  CHECK(std::string(dstar.name()) == "dstar-lite");
}

TEST_CASE("dstar-lite: an exhausted budget keeps the search, and the next call finishes it", "[dstar]") {
  REQUIRE(grid.resize(48, 48) == GridStatus::ok);
  for (std::int32_t y = 0; y < 40; ++y) grid.set({24, y}, cost::lethal);
  PlanOptions o;
  o.max_expansions = 50;
  Failures fails{grid};
  PathSpan path = dstar_buffer.span();
  dstar.reset();
  const PlanResult partial = dstar.replan(grid.view(), {2, 2}, {45, 2}, change_list.span(), o, path);
  CHECK(partial.status == PlanStatus::budget_exhausted);
  CHECK(partial.expansions == 50);
  CHECK(path.size == 0);
  o.max_expansions = 0;
  const PlanResult rest = plan_and_compare({2, 2}, {45, 2}, change_list.span(), o, "after the budget", fails, path);
  CHECK(rest.status == PlanStatus::found);
  CHECK_FALSE(dstar.last_stats().started_over);
  fails.report();
}

namespace {
// The expansions scenario, a 200 x 200 floor: the robot starts in a corridor 9 cells wide
// (y = 96..104, open only at its east end, x = 181) and its goal lies south, behind a long wall
// (y = 120, x = 0..185), so the way runs east out of the corridor, round the wall's end and back
// west. A fresh search from the robot floods the floor the heuristic wrongly points into;
// D* Lite's search tree from the goal already holds it, and repairs only around the new wall.
Grid<200, 200> floor_grid;
FastAStar<200, 200> floor_astar;
DStarLite<200, 200> floor_dstar;
PathBuffer<200 * 200> floor_path;
CellList<64> floor_changes;
}  // namespace

TEST_CASE("dstar-lite: a wall across the corridor ahead repairs with fewer expansions than a fresh search", "[dstar]") {
  REQUIRE(floor_grid.resize(200, 200) == GridStatus::ok);
  for (std::int32_t x = 0; x <= 180; ++x) {
    floor_grid.set({x, 95}, cost::lethal);
    floor_grid.set({x, 105}, cost::lethal);
  }
  for (std::int32_t x = 0; x <= 185; ++x) floor_grid.set({x, 120}, cost::lethal);
  const PlanOptions o;
  const CellXY goal{100, 160};
  PathSpan path = floor_path.span();
  CellSpan changed = floor_changes.span();
  changed.overflow = true;
  REQUIRE(floor_dstar.replan(floor_grid.view(), {5, 100}, goal, changed, o, path).status == PlanStatus::found);
  // The robot has come 60 cells down the corridor; 10 cells ahead, a wall appears across it,
  // leaving a two-cell gap at one side.
  const CellXY robot = path.data[60];
  REQUIRE(robot.y > 95);
  REQUIRE(robot.y < 105);
  changed = floor_changes.span();
  for (std::int32_t y = 96; y <= 102; ++y) {
    floor_grid.set({robot.x + 10, y}, cost::lethal);
    changed.push({robot.x + 10, y});
  }
  const PlanResult repair = floor_dstar.replan(floor_grid.view(), robot, goal, changed, o, path);
  REQUIRE(repair.status == PlanStatus::found);
  REQUIRE_FALSE(floor_dstar.last_stats().started_over);
  PathSpan apath = floor_path.span();
  const PlanResult fresh = floor_astar.plan(floor_grid.view(), robot, goal, o, apath);
  REQUIRE(fresh.status == PlanStatus::found);
  CHECK(repair.cost_units == fresh.cost_units);
  INFO("D* Lite repair: " << repair.expansions << " expansions + " << floor_dstar.last_stats().key_updates
                          << " key updates; FastAStar: " << fresh.expansions << " expansions");
  CHECK(repair.expansions + floor_dstar.last_stats().key_updates < fresh.expansions);
}

TEST_CASE("dstar-lite: bytes per cell", "[dstar]") {
  CHECK(DStarLiteBase::bytes_per_cell == 14);
  CHECK(DStarLiteBase::bytes_per_queue_slot == 16);
  CHECK(DStarLite<48, 48>::storage_bytes == 50U * 50U * 30U);
  CHECK(dstar.capacity_cells() == 50U * 50U);
  CHECK(dstar.queue_capacity() == 50U * 50U);
}
