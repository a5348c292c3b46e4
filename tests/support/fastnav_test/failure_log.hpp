#pragma once
// Test helper for property suites: a map drawn as text, and a failure log that keeps the first
// few failures with the map they happened on (a real bug would otherwise print thousands of
// identical lines). '.' free, '@' lethal, '#' inscribed, '?' unknown, a..z cost level 1..252.
#include <catch2/catch.hpp>

#include <sstream>
#include <string>
#include <vector>

#include "fastnav/core/cost.hpp"
#include "fastnav/core/grid.hpp"

namespace fastnav::test {

inline char cell_char(core::Cost c) noexcept {
  if (c == core::cost::free_space) return '.';
  if (c == core::cost::lethal) return '@';
  if (c == core::cost::inscribed) return '#';
  if (c == core::cost::unknown) return '?';
  return static_cast<char>('a' + (c - 1) * 26 / core::cost::max_level);  // level 1..252 -> a..z
}

template <class Grid>
std::string render_map(const Grid& grid) {
  std::ostringstream s;
  s << "map " << grid.width() << "x" << grid.height()
    << " ('.' free, '@' lethal, '#' inscribed, '?' unknown, a..z level 1..252):\n";
  for (std::int32_t y = 0; y < grid.height(); ++y) {
    for (std::int32_t x = 0; x < grid.width(); ++x) s << cell_char(grid.at({x, y}));
    s << '\n';
  }
  return s.str();
}

/// Collects failures against `grid` (drawn as it is when the failure is added); report()
/// shows the first four and fails the test if there were any.
template <class Grid>
struct Failures {
  explicit Failures(const Grid& g) : grid(g) {}
  const Grid& grid;
  std::size_t count = 0;
  std::vector<std::string> shown;
  void add(const std::string& what, const std::string& query) {
    if (count++ < 4) shown.push_back(what + "\n  " + query + "\n" + render_map(grid));
  }
  void report() const {
    for (const auto& m : shown) WARN(m);
    CHECK(count == 0);
  }
};

}  // namespace fastnav::test
