#include <catch2/catch.hpp>

#include "fastnav/scenarios/scenario.hpp"
#include "fastnav_test/p2dx_body.hpp"
#include "reference_bfs.hpp"

using namespace fastnav;

namespace {
const core::RobotBody& kBody = test::p2dx_body();  // the simulated robot's: the 2DX
}  // namespace
using scenarios::Box;

namespace {
// Entry parameter t in [0, 1] of the segment a->b into the box, or -1 if it misses (slab test).
float entry(const core::Vec2& a, const core::Vec2& b, const Box& box) {
  float t0 = 0.0F, t1 = 1.0F;
  const float lo[2] = {box.x0, box.y0}, hi[2] = {box.x1, box.y1};
  for (int k = 0; k < 2; ++k) {
    const float d = b[k] - a[k];
    float u0 = (lo[k] - a[k]) / d, u1 = (hi[k] - a[k]) / d;
    if (u0 > u1) std::swap(u0, u1);
    t0 = std::max(t0, u0);
    t1 = std::min(t1, u1);
  }
  return t0 <= t1 ? t0 : -1.0F;
}
}  // namespace

TEST_CASE("paper room: 60 x 80 cells of 10 cm, walled all round, free inside") {
  const scenarios::Scenario s = scenarios::paper_room(2, kBody);
  REQUIRE(s.known != nullptr);
  CHECK(s.name == "paper-room");
  CHECK(s.known->width() == 60);
  CHECK(s.known->height() == 80);
  CHECK(s.world->view().width == 60);
  CHECK(s.world->view().height == 80);
  CHECK(s.frame.resolution_m == Approx(0.1F));
  CHECK(s.frame.origin_m == core::Vec2::Zero());
  for (std::int32_t x = 0; x < 60; ++x) {
    CHECK(s.known->at({x, 0}) == core::cost::lethal);
    CHECK(s.known->at({x, 79}) == core::cost::lethal);
  }
  for (std::int32_t y = 0; y < 80; ++y) {
    CHECK(s.known->at({0, y}) == core::cost::lethal);
    CHECK(s.known->at({59, y}) == core::cost::lethal);
  }
  std::size_t inner_lethal = 0;
  for (std::int32_t y = 1; y < 79; ++y)
    for (std::int32_t x = 1; x < 59; ++x) inner_lethal += s.known->at({x, y}) == core::cost::lethal ? 1U : 0U;
  CHECK(inner_lethal == 0);
}

TEST_CASE("paper room: start R, goal D and heading as in the paper") {
  const scenarios::Scenario s = scenarios::paper_room(0, kBody);
  CHECK(s.start.position.x() == Approx(1.0F));
  CHECK(s.start.position.y() == Approx(1.0F));
  CHECK(s.start.heading == Approx(core::kPi / 2.0F));
  CHECK(s.goal.x() == Approx(5.0F));
  CHECK(s.goal.y() == Approx(7.0F));
}

TEST_CASE("paper room: O1 and O2 are in the world and not in the known map") {
  const scenarios::Scenario s = scenarios::paper_room(2, kBody);
  REQUIRE(s.unknown_obstacles.size() == 2);
  CHECK(s.unknown_obstacles[0] == Box{2.2F, 3.0F, 2.8F, 3.6F});
  CHECK(s.unknown_obstacles[1] == Box{3.3F, 4.6F, 3.9F, 5.2F});
  // O1 covers cells 22..27 x 30..35, O2 cells 33..38 x 46..51: 36 cells each.
  for (std::int32_t y = 30; y <= 35; ++y)
    for (std::int32_t x = 22; x <= 27; ++x) {
      CHECK(s.world->view().at({x, y}) == core::cost::lethal);
      CHECK(s.known->at({x, y}) == core::cost::free_space);
    }
  for (std::int32_t y = 46; y <= 51; ++y)
    for (std::int32_t x = 33; x <= 38; ++x) {
      CHECK(s.world->view().at({x, y}) == core::cost::lethal);
      CHECK(s.known->at({x, y}) == core::cost::free_space);
    }
  CHECK(scenarios::test::cells_differing(s.world->view(), s.known->view()) == 72);
  CHECK(s.world->view().at({21, 30}) == core::cost::free_space);
  CHECK(s.world->view().at({28, 36}) == core::cost::free_space);

  const scenarios::Scenario one = scenarios::paper_room(1, kBody);
  REQUIRE(one.unknown_obstacles.size() == 1);
  CHECK(scenarios::test::cells_differing(one.world->view(), one.known->view()) == 36);
  CHECK(one.world->view().at({35, 48}) == core::cost::free_space);
  CHECK(scenarios::paper_room(0, kBody).unknown_obstacles.empty());
}

TEST_CASE("paper room: the straight line R->D crosses O1 and then O2") {
  const scenarios::Scenario s = scenarios::paper_room(2, kBody);
  const float t1 = entry(s.start.position, s.goal, s.unknown_obstacles[0]);
  const float t2 = entry(s.start.position, s.goal, s.unknown_obstacles[1]);
  CHECK(t1 > 0.0F);
  CHECK(t2 > t1);
}

TEST_CASE("paper room: D is reachable in the truth with 0, 1 and 2 obstacles") {
  for (int n = 0; n <= 2; ++n) {
    CAPTURE(n);
    const scenarios::Scenario s = scenarios::paper_room(n, kBody);
    CHECK(s.goal_reachable_in_truth);
    CHECK(scenarios::test::bfs_reachable(s.world->view(), s.frame, s.start.position, s.goal, kBody.radius_m));
    // On the 8-connected grid the free room's shortest path is the octile distance from cell
    // (10, 10) to (50, 70): 4 * sqrt(2) + 2 = 7.66 m; the boxes add a little detour.
    CHECK(s.truth_path_length_m >= 7.65);
    CHECK(s.truth_path_length_m < 8.0);
  }
}

TEST_CASE("paper room: obstacle counts outside 0..2 are clamped") {
  CHECK(scenarios::paper_room(-3, kBody).unknown_obstacles.empty());
  CHECK(scenarios::paper_room(7, kBody).unknown_obstacles.size() == 2);
}
