#pragma once
// Helpers shared by the peer tests.
#include <catch2/catch.hpp>

#include <initializer_list>
#include <string_view>

#include "fastnav_test/draw_grid.hpp"

namespace peers_test {

using fastnav::test::draw;

}  // namespace peers_test
