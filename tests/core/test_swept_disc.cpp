// The collision monitor's geometry: clearance to lethal cells, free travel along an arc, and the
// speed that still stops in it.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <span>

#include "front_ring.hpp"
#include "fastnav/core/grid.hpp"
#include "fastnav/core/swept_disc.hpp"

using namespace fastnav::core;

namespace {
/// A 40 x 40 free grid of 10 cm cells with a wall of lethal cells in column `wall_x`.
Grid<40, 40> walled(std::int32_t wall_x) {
  Grid<40, 40> g;
  REQUIRE(g.resize(40, 40) == GridStatus::ok);
  for (std::int32_t y = 0; y < 40; ++y) g.set({wall_x, y}, cost::lethal);
  return g;
}
const GridFrame kFrame{};  // 0.1 m cells, origin 0
}  // namespace

TEST_CASE("swept disc: clearance is the distance to the nearest lethal cell's square") {
  const Grid<40, 40> g = walled(20);  // the wall covers x in [2.0, 2.1)
  CHECK(lethal_clearance(g.view(), kFrame, {1.5F, 2.0F}, 1.0F) == Approx(0.5F).margin(1e-5));
  CHECK(lethal_clearance(g.view(), kFrame, {2.05F, 2.0F}, 1.0F) == Approx(0.0F).margin(1e-6));  // inside
  CHECK(lethal_clearance(g.view(), kFrame, {2.6F, 2.0F}, 1.0F) == Approx(0.5F).margin(1e-5));   // the far side
  CHECK(lethal_clearance(g.view(), kFrame, {0.5F, 2.0F}, 0.3F) == Approx(0.3F));                // none within reach
}

TEST_CASE("swept disc: straight at a wall, the free travel ends where the disc plus margin meets it") {
  Grid<60, 40> g;
  REQUIRE(g.resize(60, 40) == GridStatus::ok);
  for (std::int32_t y = 0; y < 40; ++y) g.set({20, y}, cost::lethal);  // x in [2.0, 2.1)
  SweptDiscParams p = SweptDiscParams::for_body(test::p2dx_body());  // radius 0.25, margin 0.03, step 0.02, 1 m ahead
  // From x = 3.0 facing the wall, the disc's edge plus margin reaches x = 2.1 after 0.62 m.
  const Pose2 west{{3.0F, 2.0F}, kPi}, east{{3.0F, 2.0F}, 0.0F};
  const float free = free_travel_m(g.view(), kFrame, west, 0.3F, 0.0F, p);
  CHECK(free == Approx(0.62F).margin(p.step_m + 1e-4F));
  CHECK(free <= 0.62F + 1e-4F);
  // Backing towards it: the same room as driving at it.
  CHECK(free_travel_m(g.view(), kFrame, east, -0.3F, 0.0F, p) == Approx(free).margin(1e-4));
  // Facing away, or backing away: nothing within the look-ahead (the map's edge is 2.7 m off).
  CHECK(free_travel_m(g.view(), kFrame, east, 0.3F, 0.0F, p) == Approx(p.max_length_m));
  CHECK(free_travel_m(g.view(), kFrame, west, -0.3F, 0.0F, p) == Approx(p.max_length_m));
  // Turning in place moves no part of a disc.
  CHECK(free_travel_m(g.view(), kFrame, {{2.4F, 2.0F}, kPi}, 0.0F, 1.0F, p) == Approx(p.max_length_m));
}

TEST_CASE("swept disc: an arc that swings into the wall is stopped, one that swings away is not") {
  const Grid<40, 40> g = walled(20);
  SweptDiscParams p = SweptDiscParams::for_body(test::p2dx_body());
  const Pose2 north{{1.45F, 1.0F}, kPi / 2.0F};  // beside the wall, heading along it
  const float straight = free_travel_m(g.view(), kFrame, north, 0.3F, 0.0F, p);
  CHECK(straight == Approx(p.max_length_m));
  CHECK(free_travel_m(g.view(), kFrame, north, 0.3F, -1.0F, p) < 0.5F);                        // right: into it
  CHECK(free_travel_m(g.view(), kFrame, north, 0.3F, 1.0F, p) == Approx(p.max_length_m));     // left: away
}

TEST_CASE("swept disc: a disc already overlapping a cell may move away or along, not deeper") {
  const Grid<40, 40> g = walled(20);
  SweptDiscParams p = SweptDiscParams::for_body(test::p2dx_body());
  const Vec2 close{1.8F, 2.0F};  // edge at 2.05: overlapping the wall's square
  CHECK(free_travel_m(g.view(), kFrame, {close, kPi}, 0.2F, 0.0F, p) == Approx(p.max_length_m));        // away
  CHECK(free_travel_m(g.view(), kFrame, {close, kPi / 2.0F}, 0.2F, 0.0F, p) == Approx(p.max_length_m)); // along
  CHECK(free_travel_m(g.view(), kFrame, {close, 0.0F}, 0.2F, 0.0F, p) == Approx(0.0F));                 // deeper
}

TEST_CASE("swept disc: the stoppable speed brakes within the free room, after the latency") {
  SweptDiscParams p = SweptDiscParams::for_body(test::p2dx_body());  // 0.3 m/s^2, 0.2 s
  CHECK(stoppable_speed(0.0F, p) == 0.0F);
  CHECK(stoppable_speed(-1.0F, p) == 0.0F);
  for (const float free : {0.05F, 0.2F, 0.72F, 1.0F}) {
    const float v = stoppable_speed(free, p);
    CHECK(v * p.latency_s + v * v / (2.0F * p.decel_mps2) == Approx(free).epsilon(1e-4));
  }
}

TEST_CASE("swept disc: among echo points, the disc stops before a point it closes on, not one it passes") {
  const SweptDiscParams p = SweptDiscParams::for_body(test::p2dx_body());  // needs radius 0.25 + margin 0.03
  const std::array<Vec2, 1> ahead{Vec2{1.0F, 0.0F}};
  const float free = free_travel_among_m(ahead, 0.3F, 0.0F, p);
  CHECK(free == Approx(0.72F).margin(p.step_m + 1e-4F));
  CHECK(free <= 0.72F + 1e-4F);
  CHECK(free_travel_among_m(ahead, -0.3F, 0.0F, p) == Approx(p.max_length_m));  // backing away from it
  // Passing it straight keeps out of the margin; an arc that swings into it stops.
  const std::array<Vec2, 1> beside{Vec2{0.3F, 0.30F}};  // ahead left: straight on passes it 0.30 off
  CHECK(free_travel_among_m(beside, 0.3F, 0.0F, p) == Approx(p.max_length_m));
  CHECK(free_travel_among_m(beside, 0.3F, 1.0F, p) < 0.25F);
  CHECK(free_travel_among_m(beside, 0.3F, -1.0F, p) == Approx(p.max_length_m));
  // Nothing heard, or a NaN point: nothing to stop for. The nearest point decides.
  CHECK(free_travel_among_m(std::span<const Vec2>{}, 0.3F, 0.0F, p) == Approx(p.max_length_m));
  const std::array<Vec2, 3> mixed{Vec2{std::nanf(""), 0.0F}, Vec2{2.0F, 0.0F}, Vec2{0.5F, 0.05F}};
  CHECK(free_travel_among_m(mixed, 0.3F, 0.0F, p) == Approx(0.5F - std::sqrt(0.28F * 0.28F - 0.05F * 0.05F)).margin(p.step_m + 1e-4F));
}

TEST_CASE("swept disc: among given cells, the disc stops before a cell's square it closes on, not one it passes") {
  SweptDiscParams p = SweptDiscParams::for_body(test::p2dx_body());
  p.margin_m = 0.01F;
  const std::array<CellXY, 1> ahead{CellXY{20, 20}};  // the square [2.0, 2.1) x [2.0, 2.1)
  const Pose2 facing{Vec2{1.5F, 2.05F}, 0.0F};
  const float free = free_travel_among_cells_m(ahead, kFrame, facing, 0.3F, 0.0F, p);
  CHECK(free == Approx(0.5F - 0.26F).margin(p.step_m + 1e-4F));  // to its square's face, not its centre
  CHECK(free <= 0.24F + 1e-4F);
  // The same cell as a lethal one of a grid gives the same length.
  Grid<40, 40> g;
  REQUIRE(g.resize(40, 40) == GridStatus::ok);
  g.set({20, 20}, cost::lethal);
  CHECK(free == Approx(free_travel_m(g.view(), kFrame, facing, 0.3F, 0.0F, p)));
  CHECK(free_travel_among_cells_m(ahead, kFrame, facing, -0.3F, 0.0F, p) == Approx(p.max_length_m));  // backing away
  const Pose2 passing{Vec2{1.5F, 2.05F + 0.05F + 0.27F}, 0.0F};  // straight on, 0.27 m off its square
  CHECK(free_travel_among_cells_m(ahead, kFrame, passing, 0.3F, 0.0F, p) == Approx(p.max_length_m));
  CHECK(free_travel_among_cells_m(std::span<const CellXY>{}, kFrame, facing, 0.3F, 0.0F, p) == Approx(p.max_length_m));
}
