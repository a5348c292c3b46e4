// PlannerBase::expanded_in_last_search: which cells the last search expanded, read from the
// marker array (what `fastnav plan --png` draws).
#include <catch2/catch.hpp>

#include <cstddef>

#include "fastnav/core/planner.hpp"
#include "fastnav_test/draw_grid.hpp"

using namespace fastnav::core;
using fastnav::test::draw;

namespace {

Grid<24, 24> grid;
FastAStar<24, 24> planner;
PathBuffer<24 * 24> buffer;

std::size_t count_expanded(const PlannerBase& p, const GridView& g) {
  std::size_t n = 0;
  for (std::int32_t y = 0; y < g.height; ++y)
    for (std::int32_t x = 0; x < g.width; ++x) n += p.expanded_in_last_search(g.index({x, y})) ? 1U : 0U;
  return n;
}

}  // namespace

static_assert(noexcept(planner.expanded_in_last_search(std::size_t{0})), "the query must not throw");

TEST_CASE("expanded cells: none before the first search, none outside the capacity") {
  static FastAStar<8, 8> fresh;
  for (std::size_t i = 0; i < fresh.capacity_cells(); ++i) CHECK_FALSE(fresh.expanded_in_last_search(i));
  CHECK_FALSE(fresh.expanded_in_last_search(fresh.capacity_cells()));
  CHECK_FALSE(fresh.expanded_in_last_search(static_cast<std::size_t>(-1)));
}

TEST_CASE("expanded cells: exactly the search's expansions, the path among them, walls never") {
  draw(grid, {"..........",
              "..@@@@@@..",
              "..@....@..",
              "..@.2..@..",
              "..@....@..",
              "......3...",
              ".........."});
  PathSpan path = buffer.span();
  for (const float w : {0.0F, 1.0F}) {
    PlanOptions o;
    o.weight = w;
    const PlanResult r = planner.plan(grid.view(), {0, 0}, {4, 3}, o, path);
    REQUIRE(r.status == PlanStatus::found);
    // Octile is consistent and levels only raise costs: nothing is reopened, so every
    // expansion is one closed cell.
    CHECK(count_expanded(planner, grid.view()) == r.expansions);
    for (std::uint32_t i = 0; i < path.size; ++i) CHECK(planner.expanded_in_last_search(grid.view().index(path.data[i])));
    for (std::int32_t y = 0; y < grid.height(); ++y)
      for (std::int32_t x = 0; x < grid.width(); ++x)
        if (grid.at({x, y}) == cost::lethal) CHECK_FALSE(planner.expanded_in_last_search(grid.view().index({x, y})));
  }
}

TEST_CASE("expanded cells: a new search forgets the last one, a refused call keeps it") {
  draw(grid, {"........", "........", "........", "....@..."});
  PathSpan path = buffer.span();
  const PlanResult big = planner.plan(grid.view(), {0, 0}, {7, 3}, PlanOptions{.weight = 0.0F}, path);
  REQUIRE(big.status == PlanStatus::found);
  CHECK(count_expanded(planner, grid.view()) == big.expansions);
  REQUIRE(big.expansions > 20);

  const PlanResult small = planner.plan(grid.view(), {0, 0}, {1, 0}, PlanOptions{}, path);
  REQUIRE(small.status == PlanStatus::found);
  CHECK(small.expansions == 2);
  CHECK(count_expanded(planner, grid.view()) == 2);
  CHECK(planner.expanded_in_last_search(grid.view().index({0, 0})));
  CHECK(planner.expanded_in_last_search(grid.view().index({1, 0})));

  // Refused before searching: the previous search's cells stay the answer.
  REQUIRE(planner.plan(grid.view(), {4, 3}, {0, 0}, PlanOptions{}, path).status == PlanStatus::start_blocked);
  CHECK(count_expanded(planner, grid.view()) == 2);
}

TEST_CASE("expanded cells: no path expands exactly the start's region") {
  draw(grid, {"..@...", "..@...", "@@@...", "......"});
  PathSpan path = buffer.span();
  const PlanResult r = planner.plan(grid.view(), {0, 0}, {5, 3}, PlanOptions{}, path);
  REQUIRE(r.status == PlanStatus::no_path);
  CHECK(r.expansions == 4);
  CHECK(count_expanded(planner, grid.view()) == 4);
  for (const CellXY c : {CellXY{0, 0}, CellXY{1, 0}, CellXY{0, 1}, CellXY{1, 1}})
    CHECK(planner.expanded_in_last_search(grid.view().index(c)));
}

TEST_CASE("expanded cells: a search that reuses an old search id sees only its own cells") {
  // Search 1 expands the whole map; 4094 searches of a 1x1 map follow, so search 4096 takes
  // id 1 again. The wrap clears the markers, so search 1's cells must not show through.
  static FastAStar<24, 24> wrap_planner;
  static Grid<1, 1> dot;
  REQUIRE(dot.resize(1, 1) == GridStatus::ok);
  draw(grid, {"..........", "..........", "..........", ".........."});
  PathSpan path = buffer.span();
  const PlanResult first = wrap_planner.plan(grid.view(), {0, 0}, {9, 3}, PlanOptions{.weight = 0.0F}, path);
  REQUIRE(first.status == PlanStatus::found);
  REQUIRE(first.expansions == 40);
  for (int i = 0; i < 4094; ++i) REQUIRE(wrap_planner.plan(dot.view(), {0, 0}, {0, 0}, PlanOptions{}, path).status == PlanStatus::found);
  const PlanResult again = wrap_planner.plan(grid.view(), {5, 1}, {6, 1}, PlanOptions{}, path);
  REQUIRE(again.status == PlanStatus::found);
  CHECK(count_expanded(wrap_planner, grid.view()) == again.expansions);
}
