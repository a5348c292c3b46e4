#pragma once
// Helpers shared by the peer tests.
#include <catch2/catch.hpp>

#include <initializer_list>
#include <string_view>

#include "fastnav/core/grid.hpp"

namespace peers_test {

// '.' free, '@' lethal, '?' unknown, a digit d: cost level 16 * d (as in core's reference test).
template <std::int32_t W, std::int32_t H>
void draw(fastnav::core::Grid<W, H>& grid, std::initializer_list<std::string_view> rows) {
  using namespace fastnav::core;
  const auto h = static_cast<std::int32_t>(rows.size());
  const auto w = static_cast<std::int32_t>(rows.begin()->size());
  REQUIRE(grid.resize(w, h) == GridStatus::ok);
  std::int32_t y = 0;
  for (std::string_view row : rows) {
    for (std::int32_t x = 0; x < w; ++x) {
      const char ch = row[static_cast<std::size_t>(x)];
      const Cost c = ch == '@'   ? cost::lethal
                     : ch == '?' ? cost::unknown
                     : ch == '.' ? cost::free_space
                                 : static_cast<Cost>(16 * (ch - '0'));
      grid.set({x, y}, c);
    }
    ++y;
  }
}

}  // namespace peers_test
