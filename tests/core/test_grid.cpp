#include <catch2/catch.hpp>

#include "fastnav/core/grid.hpp"

using namespace fastnav::core;

TEST_CASE("grid resize fills the map and walls the border") {
  static Grid<8, 6> grid;
  REQUIRE(grid.resize(5, 4, cost::free_space) == GridStatus::ok);
  CHECK(grid.width() == 5);
  CHECK(grid.height() == 4);
  const GridView v = grid.view();
  CHECK(v.stride() == 7);
  CHECK(v.padded_cells() == 42U);
  for (std::int32_t x = -1; x <= 5; ++x) {
    CHECK(v.cells[v.index({x, -1})] == cost::lethal);
    CHECK(v.cells[v.index({x, 4})] == cost::lethal);
  }
  for (std::int32_t y = 0; y < 4; ++y) {
    CHECK(v.cells[v.index({-1, y})] == cost::lethal);
    CHECK(v.cells[v.index({5, y})] == cost::lethal);
    for (std::int32_t x = 0; x < 5; ++x) CHECK(grid.at({x, y}) == cost::free_space);
  }
}

TEST_CASE("grid rejects sizes outside its capacity and keeps its contents") {
  static Grid<8, 6> grid;
  REQUIRE(grid.resize(3, 3, 7) == GridStatus::ok);
  CHECK(grid.resize(9, 6) == GridStatus::too_large);
  CHECK(grid.resize(8, 7) == GridStatus::too_large);
  CHECK(grid.resize(0, 3) == GridStatus::empty);
  CHECK(grid.resize(3, -1) == GridStatus::empty);
  CHECK(grid.width() == 3);
  CHECK(grid.at({2, 2}) == 7);
  REQUIRE(grid.resize(8, 6) == GridStatus::ok);
  CHECK(grid.at({7, 5}) == cost::free_space);
}

TEST_CASE("grid set and at stay inside the map") {
  static Grid<4, 4> grid;
  REQUIRE(grid.resize(4, 4) == GridStatus::ok);
  CHECK(grid.set({1, 2}, cost::unknown));
  CHECK(grid.at({1, 2}) == cost::unknown);
  CHECK_FALSE(grid.set({4, 0}, 1));
  CHECK_FALSE(grid.set({0, -1}, 1));
  CHECK(grid.at({-1, 0}) == cost::lethal);
  CHECK(grid.at({0, 4}) == cost::lethal);
  const GridView v = grid.view();
  CHECK(v.cell(v.index({3, 1})) == CellXY{3, 1});
}

TEST_CASE("step costs grow with the cost level and block sentinels") {
  CHECK(step::enter_cost(step::straight, cost::free_space) == 985U);
  CHECK(step::enter_cost(step::diagonal, cost::free_space) == 1393U);
  CHECK(step::enter_cost(step::straight, 16) == 1970U);
  CHECK(step::enter_cost(step::straight, cost::max_level) > step::enter_cost(step::straight, 100));
  CHECK(step::enter_cost(step::straight, cost::inscribed) == step::blocked);
  CHECK(step::enter_cost(step::straight, cost::lethal) == step::blocked);
  CHECK(step::enter_cost(step::straight, cost::unknown) == step::blocked);
  CHECK(step::enter_cost(step::straight, cost::unknown, cost::free_space) == 985U);
  CHECK(step::enter_cost(step::straight, cost::unknown, 32) == 2955U);
}

TEST_CASE("the Euclidean unit never exceeds a step, so the heuristic stays admissible on any run") {
  // A diagonal run of n cells costs n * diagonal; its Euclidean length is n * sqrt(2) cells.
  CHECK(step::euclidean_units_per_cell * 1.4142135623730951 <= static_cast<double>(step::diagonal));
  CHECK(step::euclidean_units_per_cell <= static_cast<double>(step::straight));
  CHECK(static_cast<double>(step::diagonal) / step::straight < 1.4142135623730951);
  CHECK(1.4142135623730951 - static_cast<double>(step::diagonal) / step::straight <
        step::diagonal_relative_error * 1.4142135623730951);
}
