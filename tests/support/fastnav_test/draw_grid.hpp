#pragma once
// Test helper: draw a small map from text rows.
//   '.' free   '@' lethal   '?' unknown   a digit d: cost level 16 * d (d = 1 doubles the step cost)
#include <catch2/catch.hpp>

#include <initializer_list>
#include <string_view>

#include "fastnav/core/grid.hpp"

namespace fastnav::test {

template <std::int32_t W, std::int32_t H>
void draw(core::Grid<W, H>& grid, std::initializer_list<std::string_view> rows) {
  const auto h = static_cast<std::int32_t>(rows.size());
  const auto w = static_cast<std::int32_t>(rows.begin()->size());
  REQUIRE(grid.resize(w, h) == core::GridStatus::ok);
  std::int32_t y = 0;
  for (std::string_view row : rows) {
    REQUIRE(static_cast<std::int32_t>(row.size()) == w);
    for (std::int32_t x = 0; x < w; ++x) {
      const char ch = row[static_cast<std::size_t>(x)];
      const core::Cost c = ch == '@'   ? core::cost::lethal
                           : ch == '?' ? core::cost::unknown
                           : ch == '.' ? core::cost::free_space
                                       : static_cast<core::Cost>(16 * (ch - '0'));
      grid.set({x, y}, c);
    }
    ++y;
  }
}

}  // namespace fastnav::test
