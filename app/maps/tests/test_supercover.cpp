// The supercover rasteriser: exact cells on simple segments, and on many seeded segments the
// properties walls rely on: it ends at the end cell, its cells are 4-connected, every cell it
// gives touches the segment, and no cell the segment passes through is missing.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "supercover.hpp"

namespace {

using Cell = std::pair<std::int64_t, std::int64_t>;

std::vector<Cell> cells_of(double x0, double y0, double x1, double y1) {
  std::vector<Cell> out;
  fastnav::maps::detail::supercover_line(x0, y0, x1, y1, [&](std::int64_t i, std::int64_t j) { out.emplace_back(i, j); });
  return out;
}

// The segment meets the closed unit square of cell (i, j), grown by a hair: the rasteriser
// counts crossings within 1e-9 of each other in t as one corner.
bool touches(const Cell& c, double x0, double y0, double x1, double y1) {
  // Clip the segment to the square, Liang-Barsky style.
  const double lo_x = static_cast<double>(c.first) - 1e-6, hi_x = static_cast<double>(c.first) + 1 + 1e-6;
  const double lo_y = static_cast<double>(c.second) - 1e-6, hi_y = static_cast<double>(c.second) + 1 + 1e-6;
  double t0 = 0.0, t1 = 1.0;
  const double dx = x1 - x0, dy = y1 - y0;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {x0 - lo_x, hi_x - x0, y0 - lo_y, hi_y - y0};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0.0) {
      if (q[k] < 0.0) return false;
    } else {
      const double t = q[k] / p[k];
      if (p[k] < 0.0)
        t0 = std::max(t0, t);
      else
        t1 = std::min(t1, t);
    }
  }
  return t0 <= t1;
}

}  // namespace

TEST_CASE("supercover: a point, a row, a column, a reversed row", "[supercover]") {
  CHECK(cells_of(2.5, 3.5, 2.7, 3.1) == std::vector<Cell>{{2, 3}});
  CHECK(cells_of(0.5, 0.5, 3.5, 0.5) == std::vector<Cell>{{0, 0}, {1, 0}, {2, 0}, {3, 0}});
  CHECK(cells_of(1.5, 2.5, 1.5, -0.5) == std::vector<Cell>{{1, 2}, {1, 1}, {1, 0}, {1, -1}});
  CHECK(cells_of(3.5, 0.5, 0.5, 0.5) == std::vector<Cell>{{3, 0}, {2, 0}, {1, 0}, {0, 0}});
}

TEST_CASE("supercover: through a corner both side cells are added", "[supercover]") {
  CHECK(cells_of(0.5, 0.5, 1.5, 1.5) == std::vector<Cell>{{0, 0}, {1, 0}, {0, 1}, {1, 1}});
  // A shallow segment is one cell a column, stepping up where it crosses a row boundary.
  CHECK(cells_of(0.5, 0.2, 3.5, 1.2) == std::vector<Cell>{{0, 0}, {1, 0}, {2, 0}, {2, 1}, {3, 1}});
}

TEST_CASE("supercover: seeded segments end at the end cell, stay 4-connected, miss nothing", "[supercover]") {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> coord(-20.0, 20.0);
  std::uniform_int_distribution<int> grid_point(-10, 10);
  for (int n = 0; n < 2000; ++n) {
    // Half the segments start and end on cell corners, where ties happen.
    const bool corners = n % 2 == 0;
    const double x0 = corners ? grid_point(rng) : coord(rng), y0 = corners ? grid_point(rng) : coord(rng);
    const double x1 = corners ? grid_point(rng) : coord(rng), y1 = corners ? grid_point(rng) : coord(rng);
    INFO(x0 << " " << y0 << " -> " << x1 << " " << y1);
    const auto cells = cells_of(x0, y0, x1, y1);
    REQUIRE(!cells.empty());
    CHECK(cells.front() == Cell{static_cast<std::int64_t>(std::floor(x0)), static_cast<std::int64_t>(std::floor(y0))});
    CHECK(cells.back() == Cell{static_cast<std::int64_t>(std::floor(x1)), static_cast<std::int64_t>(std::floor(y1))});
    std::set<Cell> seen{cells.front()};
    for (std::size_t k = 1; k < cells.size(); ++k) {
      const Cell& c = cells[k];
      const bool joined = seen.count({c.first - 1, c.second}) + seen.count({c.first + 1, c.second}) +
                              seen.count({c.first, c.second - 1}) + seen.count({c.first, c.second + 1}) >
                          0;
      CHECK(joined);
      CHECK(touches(c, x0, y0, x1, y1));
      seen.insert(c);
    }
    // Sample the segment: every point's cell is among those given.
    for (int s = 0; s <= 400; ++s) {
      const double t = s / 400.0;
      const Cell at{static_cast<std::int64_t>(std::floor(x0 + t * (x1 - x0))),
                    static_cast<std::int64_t>(std::floor(y0 + t * (y1 - y0)))};
      CHECK(seen.count(at) == 1);
    }
  }
}
