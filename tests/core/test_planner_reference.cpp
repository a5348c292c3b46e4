// A tiny reference map whose answers were worked out by hand.
#include <catch2/catch.hpp>

#include <string_view>

#include "fastnav/core/planner.hpp"
#include "fastnav_test/draw_grid.hpp"

using namespace fastnav::core;

namespace {
constexpr std::uint32_t S = step::straight;  // a free straight step
constexpr std::uint32_t D = step::diagonal;  // a free diagonal step
// Entering a level-v cell with a straight step.
constexpr std::uint32_t level(Cost v) { return step::enter_cost(S, v); }
}  // namespace

namespace {
using fastnav::test::draw;

Grid<16, 16> grid;
FastAStar<16, 16> planner;
PathBuffer<256> buffer;
}  // namespace

TEST_CASE("reference: open room, straight and diagonal") {
  draw(grid, {"......", "......", "......", "......"});
  PathSpan path = buffer.span();
  PlanOptions o;
  auto r = planner.plan(grid.view(), {0, 0}, {5, 3}, o, path);
  REQUIRE(r.status == PlanStatus::found);
  CHECK(r.cost_units == 3 * D + 2 * S);  // 3 diagonals + 2 straight
  CHECK(r.path_cells == 6);
  REQUIRE(path.size == 6);
  CHECK(path.data[0] == CellXY{0, 0});
  CHECK(path.data[5] == CellXY{5, 3});
  o.connectivity = Connectivity::four;
  o.heuristic = Heuristic::manhattan;
  r = planner.plan(grid.view(), {0, 0}, {5, 3}, o, path);
  REQUIRE(r.status == PlanStatus::found);
  CHECK(r.cost_units == 8 * S);
  CHECK(path.size == 9);
}

TEST_CASE("reference: a diagonal never cuts a blocked corner") {
  draw(grid, {"..", "@.", ".."});
  // from (0,0) to (0,2): around the wall through (1,1); (0,0)->(1,1) is allowed (both
  // orthogonals (1,0) and (0,1)? (0,1) is blocked) -> not allowed: the path goes (0,0)(1,0)(1,1)(0,2)?
  // (1,1)->(0,2) needs (0,1) too: blocked. So: (0,0)(1,0)(1,1)(1,2)(0,2) = 4 straight steps.
  PathSpan path = buffer.span();
  auto r = planner.plan(grid.view(), {0, 0}, {0, 2}, PlanOptions{}, path);
  REQUIRE(r.status == PlanStatus::found);
  CHECK(r.cost_units == 4 * S);
  REQUIRE(path.size == 5);
  CHECK(path.data[1] == CellXY{1, 0});
  CHECK(path.data[2] == CellXY{1, 1});
  CHECK(path.data[3] == CellXY{1, 2});
}

TEST_CASE("reference: grey tiles are avoided when a detour is cheaper") {
  draw(grid, {".....", ".111.", "..1..", "....."});
  // Level 16 doubles the cost of entering: going over costs 2*408 per grey cell.
  PathSpan path = buffer.span();
  PlanOptions o;
  o.connectivity = Connectivity::four;
  auto r = planner.plan(grid.view(), {2, 0}, {2, 3}, o, path);
  REQUIRE(r.status == PlanStatus::found);
  // Straight down: (2,1) grey + (2,2) grey + (2,3) = 2 * 2S + S = 5S.
  // Around: (2,0)->(3,0)->(4,0)->(4,1)->(4,2)->(4,3)->(3,3)->(2,3) = 7S. Straight wins.
  CHECK(r.cost_units == 2 * level(16) + S);
  draw(grid, {".....", ".333.", "..3..", "....."});
  // Level 48 costs 4x: straight = 4S + 4S + S = 9S > 7S: the detour wins.
  r = planner.plan(grid.view(), {2, 0}, {2, 3}, o, path);
  REQUIRE(r.status == PlanStatus::found);
  CHECK(r.cost_units == 7 * S);
}

TEST_CASE("reference: failures are answers") {
  draw(grid, {"..@..", "..@..", "..@.."});
  PathSpan path = buffer.span();
  PlanOptions o;
  CHECK(planner.plan(grid.view(), {0, 0}, {4, 2}, o, path).status == PlanStatus::no_path);
  CHECK(path.size == 0);
  CHECK(planner.plan(grid.view(), {2, 0}, {4, 2}, o, path).status == PlanStatus::start_blocked);
  CHECK(planner.plan(grid.view(), {0, 0}, {2, 1}, o, path).status == PlanStatus::goal_blocked);
  CHECK(planner.plan(grid.view(), {-1, 0}, {1, 1}, o, path).status == PlanStatus::start_outside);
  CHECK(planner.plan(grid.view(), {0, 0}, {5, 0}, o, path).status == PlanStatus::goal_outside);
  o.weight = -1.0F;
  CHECK(planner.plan(grid.view(), {0, 0}, {1, 1}, o, path).status == PlanStatus::bad_options);
}

TEST_CASE("reference: unknown cells follow the options") {
  draw(grid, {"..?..", "..?..", "..?.."});
  PathSpan path = buffer.span();
  PlanOptions o;
  CHECK(planner.plan(grid.view(), {0, 1}, {4, 1}, o, path).status == PlanStatus::no_path);
  o.unknown_as = cost::free_space;
  auto r = planner.plan(grid.view(), {0, 1}, {4, 1}, o, path);
  REQUIRE(r.status == PlanStatus::found);
  CHECK(r.cost_units == 4 * S);
}

TEST_CASE("reference: small buffers, budgets and start == goal") {
  draw(grid, {"........"});
  PathBuffer<3> small;
  PathSpan path = small.span();
  auto r = planner.plan(grid.view(), {0, 0}, {7, 0}, PlanOptions{}, path);
  CHECK(r.status == PlanStatus::path_buffer_too_small);
  CHECK(r.path_cells == 8);
  CHECK(r.cost_units == 7 * S);
  CHECK(path.size == 0);
  PlanOptions o;
  o.max_expansions = 3;
  path = buffer.span();
  r = planner.plan(grid.view(), {0, 0}, {7, 0}, o, path);
  CHECK(r.status == PlanStatus::budget_exhausted);
  CHECK(r.expansions == 3);
  r = planner.plan(grid.view(), {4, 0}, {4, 0}, PlanOptions{}, path);
  REQUIRE(r.status == PlanStatus::found);
  CHECK(r.cost_units == 0);
  REQUIRE(path.size == 1);
  CHECK(path.data[0] == CellXY{4, 0});
}

TEST_CASE("reference: a map larger than the planner is refused") {
  static Grid<32, 32> big;
  REQUIRE(big.resize(20, 20) == GridStatus::ok);
  PathSpan path = buffer.span();
  CHECK(planner.plan(big.view(), {0, 0}, {1, 1}, PlanOptions{}, path).status == PlanStatus::map_too_large);
}

TEST_CASE("reference: search ids wrap without stale markers") {
  draw(grid, {"....", ".@@.", "...."});
  PathSpan path = buffer.span();
  for (int i = 0; i < 9000; ++i) {
    auto r = planner.plan(grid.view(), {0, 0}, {3, 2}, PlanOptions{}, path);
    REQUIRE(r.status == PlanStatus::found);
    REQUIRE(r.cost_units == 5 * S);
  }
}

TEST_CASE("reference: a planner of odd capacity plans like any other") {
  static Grid<49, 3> odd_grid;  // 51 x 5 padded cells: an odd count
  static FastAStar<49, 3> odd_planner;
  REQUIRE(odd_grid.resize(49, 3) == GridStatus::ok);
  PathSpan path = buffer.span();
  const auto r = odd_planner.plan(odd_grid.view(), {0, 0}, {48, 2}, PlanOptions{}, path);
  REQUIRE(r.status == PlanStatus::found);
  CHECK(r.cost_units == 46 * S + 2 * D);
  CHECK(PlannerBase::bytes_per_cell + PlannerBase::bytes_per_open_slot == 18);
  CHECK(FastAStar<49, 3>::storage_bytes == 51 * 5 * 18);
}

TEST_CASE("reference: a small open list fills up and says so; a large enough one is exact") {
  // A 30 x 30 free room searched by Dijkstra: the frontier grows to about 2 * 30 cells.
  static Grid<30, 30> room;
  static FastAStar<30, 30, 16> tiny;
  static FastAStar<30, 30, 256> enough;
  static FastAStar<30, 30> full;
  REQUIRE(room.resize(30, 30) == GridStatus::ok);
  PlanOptions dijkstra;
  dijkstra.weight = 0.0F;
  PathSpan path = buffer.span();
  auto r = tiny.plan(room.view(), {0, 0}, {29, 29}, dijkstra, path);
  CHECK(r.status == PlanStatus::open_list_full);
  CHECK(path.size == 0);
  CHECK(tiny.open_capacity() == 16);
  PathBuffer<1024> big;
  PathSpan p1 = big.span();
  const auto a = enough.plan(room.view(), {0, 0}, {29, 29}, dijkstra, p1);
  PathSpan p2 = big.span();
  const auto b = full.plan(room.view(), {0, 0}, {29, 29}, dijkstra, p2);
  REQUIRE(a.status == PlanStatus::found);
  REQUIRE(b.status == PlanStatus::found);
  CHECK(a.cost_units == 29 * D);
  CHECK(a.expansions == b.expansions);
  // A short query keeps few cells open: the same small list is plenty, and exact.
  r = tiny.plan(room.view(), {0, 0}, {3, 3}, PlanOptions{}, path);
  REQUIRE(r.status == PlanStatus::found);
  CHECK(r.cost_units == 3 * D);
  CHECK(FastAStar<30, 30, 16>::storage_bytes == 32 * 32 * 6 + 16 * 12);
}
