// Both peers against fastnav's FastAStar on seeded random grids: the same optimal costs for
// every admissible heuristic at w = 1, and "not found" exactly when fastnav finds no path.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <random>

#include "fastnav/core/planner.hpp"
#include "fastnav/peers/boost_astar.hpp"
#include "fastnav/peers/textbook_astar.hpp"

using namespace fastnav::core;
using fastnav::peers::BoostAStar;
using fastnav::peers::PeerResult;
using fastnav::peers::TextbookAStar;

namespace {
// Static: the planner's storage is too large for the stack.
Grid<40, 40> grid;
FastAStar<40, 40> fast;
PathBuffer<2000> buffer;

constexpr std::array<Heuristic, 5> kHeuristics = {Heuristic::manhattan, Heuristic::chebyshev, Heuristic::octile,
                                                  Heuristic::euclidean, Heuristic::squared_euclidean};
constexpr std::array<Cost, 3> kUnknownAs = {cost::lethal, cost::free_space, Cost{100}};

std::int32_t pick(std::mt19937& rng, std::int32_t lo, std::int32_t hi) {
  return std::uniform_int_distribution<std::int32_t>(lo, hi)(rng);
}

// Random lethal cells, cost levels 0..252 and unknown cells, in seeded random proportions.
void random_grid(std::mt19937& rng) {
  // Mostly small maps: the textbook planner is O(n^2).
  const std::int32_t w = pick(rng, 0, 3) == 0 ? pick(rng, 20, 40) : pick(rng, 1, 20);
  const std::int32_t h = pick(rng, 0, 3) == 0 ? pick(rng, 20, 40) : pick(rng, 1, 20);
  REQUIRE(grid.resize(w, h) == GridStatus::ok);
  const int lethal_pct = pick(rng, 0, 40);
  const int level_pct = pick(rng, 0, 60);
  const int unknown_pct = pick(rng, 0, 10);
  for (std::int32_t y = 0; y < h; ++y) {
    for (std::int32_t x = 0; x < w; ++x) {
      const int roll = pick(rng, 0, 99);
      Cost c = cost::free_space;
      if (roll < lethal_pct) {
        c = pick(rng, 0, 3) == 0 ? cost::inscribed : cost::lethal;
      } else if (roll < lethal_pct + unknown_pct) {
        c = cost::unknown;
      } else if (roll < lethal_pct + unknown_pct + level_pct) {
        c = static_cast<Cost>(pick(rng, 0, cost::max_level));
      }
      grid.set({x, y}, c);
    }
  }
}

// Any cell one time in five (blocked ends must be refused), else a traversable one if the
// map has any, so that most queries are searched.
CellXY random_cell(std::mt19937& rng, Cost unknown_as) {
  CellXY c{pick(rng, 0, grid.width() - 1), pick(rng, 0, grid.height() - 1)};
  if (pick(rng, 0, 4) == 0) return c;
  for (int tries = 0; tries < 100 && step::enter_cost(1, grid.at(c), unknown_as) == step::blocked; ++tries)
    c = {pick(rng, 0, grid.width() - 1), pick(rng, 0, grid.height() - 1)};
  return c;
}

struct Counts {
  int found = 0;
  int no_path = 0;   // searched and unreachable
  int refused = 0;   // start or goal blocked
};
}  // namespace

TEST_CASE("random: both peers match fastnav's optimal cost for admissible heuristics at w = 1") {
  std::mt19937 rng(20240611U);
  Counts counts;
  for (int map = 0; map < 300; ++map) {
    random_grid(rng);
    const Cost unknown_as = kUnknownAs[static_cast<std::size_t>(pick(rng, 0, 2))];
    TextbookAStar textbook(grid.view());
    for (Connectivity conn : {Connectivity::four, Connectivity::eight}) {
      BoostAStar boost_astar(grid.view(), conn, unknown_as);
      for (int q = 0; q < 3; ++q) {
        const CellXY s = random_cell(rng, unknown_as);
        const CellXY t = random_cell(rng, unknown_as);
        for (Heuristic h : kHeuristics) {
          if (!is_admissible(h, conn)) continue;
          INFO("map " << map << " " << grid.width() << "x" << grid.height() << " conn " << static_cast<int>(conn)
                      << " " << to_string(h) << " unknown_as " << int{unknown_as} << " (" << s.x << "," << s.y
                      << ")->(" << t.x << "," << t.y << ")");
          PlanOptions o;
          o.connectivity = conn;
          o.heuristic = h;
          o.unknown_as = unknown_as;
          PathSpan path = buffer.span();
          const PlanResult ref = fast.plan(grid.view(), s, t, o, path);
          const PeerResult a = textbook.plan(s, t, o);
          const PeerResult b = boost_astar.plan(s, t, h, 1.0);
          if (ref.status == PlanStatus::found) {
            ++counts.found;
            REQUIRE(a.found);
            REQUIRE(b.found);
            CHECK(a.cost_units == ref.cost_units);
            CHECK(b.cost_units == ref.cost_units);
            CHECK(a.cost == ref.cost());
            CHECK(b.cost == ref.cost());
            // Equal-cost paths may differ in length, but none is shorter than the Chebyshev distance.
            const auto cheb = static_cast<std::size_t>(std::max(std::abs(s.x - t.x), std::abs(s.y - t.y))) + 1;
            CHECK(a.path_cells >= cheb);
            CHECK(b.path_cells >= cheb);
            CHECK(a.expansions >= 1);
            CHECK(b.expansions >= 1);
          } else {
            if (ref.status == PlanStatus::no_path) {
              ++counts.no_path;
            } else {
              ++counts.refused;
              CHECK((ref.status == PlanStatus::start_blocked || ref.status == PlanStatus::goal_blocked));
            }
            CHECK_FALSE(a.found);
            CHECK_FALSE(b.found);
          }
        }
      }
    }
  }
  // The generator must exercise both outcomes, in fair numbers.
  CHECK(counts.found > 2000);
  CHECK(counts.no_path > 300);
  CHECK(counts.refused > 300);
}

TEST_CASE("random: weighted and inadmissible searches find a path exactly when fastnav does, within w x optimal") {
  std::mt19937 rng(7U);
  for (int map = 0; map < 150; ++map) {
    random_grid(rng);
    const Cost unknown_as = kUnknownAs[static_cast<std::size_t>(pick(rng, 0, 2))];
    TextbookAStar textbook(grid.view());
    for (Connectivity conn : {Connectivity::four, Connectivity::eight}) {
      BoostAStar boost_astar(grid.view(), conn, unknown_as);
      const CellXY s = random_cell(rng, unknown_as);
      const CellXY t = random_cell(rng, unknown_as);
      PlanOptions o;
      o.connectivity = conn;
      o.unknown_as = unknown_as;
      o.heuristic = conn == Connectivity::four ? Heuristic::manhattan : Heuristic::octile;
      PathSpan path = buffer.span();
      const PlanResult optimal = fast.plan(grid.view(), s, t, o, path);
      for (Heuristic h : kHeuristics) {
        for (float w : {1.0F, 1.5F, 2.7F}) {
          INFO("map " << map << " conn " << static_cast<int>(conn) << " " << to_string(h) << " w " << w);
          o.heuristic = h;
          o.weight = w;
          const PlanResult ref = fast.plan(grid.view(), s, t, o, path);
          const PeerResult a = textbook.plan(s, t, o);
          const PeerResult b = boost_astar.plan(s, t, h, static_cast<double>(w));
          REQUIRE(a.found == (ref.status == PlanStatus::found));
          REQUIRE(b.found == (ref.status == PlanStatus::found));
          if (!b.found) continue;
          CHECK(a.cost_units >= optimal.cost_units);
          CHECK(b.cost_units >= optimal.cost_units);
          if (is_admissible(h, conn)) {
            // cost <= (floor(256 w) / 256) x optimal, in integers.
            const auto wq = static_cast<std::uint64_t>(w * 256.0F);
            CHECK(a.cost_units * 256 <= optimal.cost_units * wq);
            CHECK(b.cost_units * 256 <= optimal.cost_units * wq);
          }
        }
      }
    }
  }
}
