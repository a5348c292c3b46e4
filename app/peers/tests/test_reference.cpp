// Hand-drawn maps whose costs were worked out by hand: both peers must give exactly these.
#include <catch2/catch.hpp>

#include <cstdint>

#include "fastnav/core/planner.hpp"
#include "fastnav/peers/boost_astar.hpp"
#include "fastnav/peers/textbook_astar.hpp"
#include "support.hpp"

using namespace fastnav::core;
using fastnav::peers::BoostAStar;
using fastnav::peers::PeerResult;
using fastnav::peers::TextbookAStar;
using peers_test::draw;

namespace {
Grid<16, 16> grid;
// Written in the core's step units, whatever their values: a straight and a diagonal free step.
constexpr std::uint64_t S = step::straight;
constexpr std::uint64_t D = step::diagonal;

PlanOptions options(Connectivity c, Heuristic h, Cost unknown_as = cost::lethal) {
  PlanOptions o;
  o.connectivity = c;
  o.heuristic = h;
  o.unknown_as = unknown_as;
  return o;
}

// Both peers on one query; checks they agree on everything but expansions and returns one.
PeerResult both(CellXY s, CellXY t, Connectivity c, Heuristic h, Cost unknown_as = cost::lethal) {
  TextbookAStar textbook(grid.view());
  BoostAStar boost_astar(grid.view(), c, unknown_as);
  const PeerResult a = textbook.plan(s, t, options(c, h, unknown_as));
  const PeerResult b = boost_astar.plan(s, t, h);
  CHECK(a.found == b.found);
  CHECK(a.cost_units == b.cost_units);
  CHECK(a.cost == b.cost);
  CHECK(a.cost == static_cast<double>(a.cost_units) / step::units_per_cell);
  return b;
}
}  // namespace

TEST_CASE("reference: open room, straight and diagonal") {
  draw(grid, {"......", "......", "......", "......"});
  for (Heuristic h : {Heuristic::chebyshev, Heuristic::octile, Heuristic::euclidean}) {
    const PeerResult r = both({0, 0}, {5, 3}, Connectivity::eight, h);
    REQUIRE(r.found);
    CHECK(r.cost_units == 3 * D + 2 * S);  // 3 diagonals + 2 straight steps
    CHECK(r.path_cells == 6);
  }
  for (Heuristic h : {Heuristic::manhattan, Heuristic::octile}) {
    const PeerResult r = both({0, 0}, {5, 3}, Connectivity::four, h);
    REQUIRE(r.found);
    CHECK(r.cost_units == 8 * S);
    CHECK(r.path_cells == 9);
  }
}

TEST_CASE("reference: start equals goal") {
  draw(grid, {"...", "..."});
  const PeerResult r = both({1, 1}, {1, 1}, Connectivity::eight, Heuristic::octile);
  REQUIRE(r.found);
  CHECK(r.cost_units == 0);
  CHECK(r.path_cells == 1);
  CHECK(r.expansions == 1);
}

TEST_CASE("reference: a diagonal never cuts a blocked corner") {
  draw(grid, {"..", "@.", ".."});
  // (0,0)->(1,1) and (1,1)->(0,2) both need (0,1): only 4 straight steps remain.
  const PeerResult r = both({0, 0}, {0, 2}, Connectivity::eight, Heuristic::octile);
  REQUIRE(r.found);
  CHECK(r.cost_units == 4 * S);
  CHECK(r.path_cells == 5);
}

TEST_CASE("reference: grey tiles are avoided when a detour is cheaper") {
  // Level 16 doubles the cost of entering ((S * 32 + 8) / 16 = 2S exactly): straight down
  // = 2S + 2S + S = 5S beats the 7-step detour (7S).
  draw(grid, {".....", ".111.", "..1..", "....."});
  PeerResult r = both({2, 0}, {2, 3}, Connectivity::four, Heuristic::manhattan);
  REQUIRE(r.found);
  CHECK(r.cost_units == 5 * S);
  CHECK(r.path_cells == 4);
  // Level 48 costs 4x: straight = 4S + 4S + S = 9S, the 7S detour wins.
  draw(grid, {".....", ".333.", "..3..", "....."});
  r = both({2, 0}, {2, 3}, Connectivity::four, Heuristic::manhattan);
  REQUIRE(r.found);
  CHECK(r.cost_units == 7 * S);
  CHECK(r.path_cells == 8);
}

TEST_CASE("reference: the highest cost level, straight and diagonal") {
  REQUIRE(grid.resize(2, 2, cost::max_level) == GridStatus::ok);
  grid.set({0, 0}, cost::free_space);
  // Entering level 252 multiplies by 268/16, rounded to nearest: (S * 268 + 8) / 16 straight,
  // (D * 268 + 8) / 16 diagonal; one diagonal beats two straight steps.
  PeerResult r = both({0, 0}, {1, 1}, Connectivity::eight, Heuristic::octile);
  REQUIRE(r.found);
  CHECK(r.cost_units == (D * 268 + 8) / 16);
  r = both({0, 0}, {1, 1}, Connectivity::four, Heuristic::manhattan);
  REQUIRE(r.found);
  CHECK(r.cost_units == 2 * ((S * 268 + 8) / 16));
  CHECK(r.path_cells == 3);
}

TEST_CASE("reference: an unknown gap in a wall, by unknown_as") {
  // The only way down is the unknown cell (2,1); no diagonal can use it, as (1,1) and (3,1) are
  // walls: right 2, down 2, left 2.
  draw(grid, {".....", "@@?@@", "....."});
  for (Connectivity c : {Connectivity::four, Connectivity::eight}) {
    const Heuristic h = c == Connectivity::four ? Heuristic::manhattan : Heuristic::octile;
    CHECK_FALSE(both({0, 0}, {0, 2}, c, h, cost::lethal).found);
    PeerResult r = both({0, 0}, {0, 2}, c, h, cost::free_space);
    REQUIRE(r.found);
    CHECK(r.cost_units == 6 * S);
    CHECK(r.path_cells == 7);
    r = both({0, 0}, {0, 2}, c, h, Cost{16});  // entering the gap costs 2S
    REQUIRE(r.found);
    CHECK(r.cost_units == 7 * S);
  }
}

TEST_CASE("reference: unreachable, blocked and outside are reported as not found") {
  draw(grid, {"..@..", "..@..", "@@@.."});
  CHECK_FALSE(both({0, 0}, {4, 0}, Connectivity::eight, Heuristic::octile).found);  // walled off
  CHECK_FALSE(both({0, 0}, {2, 0}, Connectivity::eight, Heuristic::octile).found);  // goal blocked
  CHECK_FALSE(both({2, 1}, {0, 0}, Connectivity::eight, Heuristic::octile).found);  // start blocked
  CHECK_FALSE(both({0, 0}, {5, 0}, Connectivity::eight, Heuristic::octile).found);  // goal outside
  CHECK_FALSE(both({-1, 0}, {0, 0}, Connectivity::eight, Heuristic::octile).found);  // start outside
}

TEST_CASE("reference: an invalid weight is not a plan") {
  draw(grid, {"...", "..."});
  TextbookAStar textbook(grid.view());
  BoostAStar boost_astar(grid.view());
  PlanOptions o;
  o.weight = -1.0F;
  CHECK_FALSE(textbook.plan({0, 0}, {2, 1}, o).found);
  CHECK_FALSE(boost_astar.plan({0, 0}, {2, 1}, Heuristic::octile, -1.0).found);
  CHECK_FALSE(boost_astar.plan({0, 0}, {2, 1}, Heuristic::octile, 256.0).found);
  // w = 0 is Dijkstra: still optimal.
  o.weight = 0.0F;
  CHECK(textbook.plan({0, 0}, {2, 1}, o).cost_units == D + S);
  CHECK(boost_astar.plan({0, 0}, {2, 1}, Heuristic::octile, 0.0).cost_units == D + S);
}

TEST_CASE("reference: the textbook planner honours max_expansions") {
  draw(grid, {"........"});
  TextbookAStar textbook(grid.view());
  PlanOptions o;
  o.max_expansions = 3;
  const PeerResult r = textbook.plan({0, 0}, {7, 0}, o);
  CHECK_FALSE(r.found);
  CHECK(r.expansions == 3);
  o.max_expansions = 8;  // exactly enough: the 8 cells of the corridor, goal included
  CHECK(textbook.plan({0, 0}, {7, 0}, o).found);
}
