#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "fastnav/core/disc_contact.hpp"
#include "fastnav/scenarios/scenario.hpp"
#include "fastnav_test/p2dx_body.hpp"
#include "reference_bfs.hpp"

using namespace fastnav;

namespace {
const core::RobotBody& kBody = test::p2dx_body();  // the simulated robot's: the 2DX
}  // namespace

namespace {
/// How far the robot's disc edge is from the nearest lethal cell straight ahead (metres).
float gap_ahead(const scenarios::Scenario& s) {
  const core::Vec2 dir = core::direction(s.start.heading);
  for (float d = 0.0F; d < 1.0F; d += 0.005F) {
    const core::Vec2 p = s.start.position + (kBody.radius_m + d) * dir;
    if (s.world->view().at(s.frame.cell_of(p)) == core::cost::lethal) return d;
  }
  return 1e9F;
}

/// Lethal cells in the truth within `r` of the start's side (left and right), beside the disc.
bool something_beside(const scenarios::Scenario& s, float r) {
  const core::Vec2 left = core::direction(s.start.heading + core::kPi / 2.0F);
  for (const float sign : {1.0F, -1.0F})
    for (float d = kBody.radius_m; d <= kBody.radius_m + r; d += 0.02F)
      if (s.world->view().at(s.frame.cell_of(s.start.position + sign * d * left)) == core::cost::lethal) return true;
  return false;
}
}  // namespace

TEST_CASE("docked: the start faces a wall 0.05-0.30 m away, in every kind of dock, deterministically") {
  int pockets = 0, boxes_beside = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    CAPTURE(seed);
    const scenarios::Scenario s = scenarios::docked_scenario(seed, kBody);
    CHECK(s.name == "docked");
    CHECK(core::disc_free(s.world->view(), s.frame, s.start.position, 0.27F));  // the robot stands clear
    const float gap = gap_ahead(s);
    CHECK(gap >= 0.05F - 0.05F);  // the wall's cell may start up to a cell short of its face
    CHECK(gap <= 0.30F + 0.01F);
    // Facing the wall square, within 5 degrees.
    const float to_axis = std::fabs(std::remainder(s.start.heading, core::kPi / 2.0F));
    CHECK(to_axis <= core::deg_to_rad(5.5F));
    CHECK(s.goal_reachable_in_truth == (seed % 5 != 0));
    const std::uint64_t kind = (seed / 2) % 4;
    if (kind == 1 || kind == 2) {
      CHECK(something_beside(s, 0.27F));  // pocket sides 0.10-0.25 m from the disc
      ++pockets;
    }
    if (kind == 3) {
      // The unknown box 0.05-0.15 m from the disc (the other boxes keep 0.75 m from the start).
      REQUIRE_FALSE(s.unknown_obstacles.empty());
      float nearest = 1e9F;
      for (const scenarios::Box& b : s.unknown_obstacles) {
        const float dx = std::max({b.x0 - s.start.position.x(), 0.0F, s.start.position.x() - b.x1});
        const float dy = std::max({b.y0 - s.start.position.y(), 0.0F, s.start.position.y() - b.y1});
        nearest = std::min(nearest, std::sqrt(dx * dx + dy * dy) - kBody.radius_m);
      }
      CHECK(nearest >= 0.05F - 0.005F);
      CHECK(nearest <= 0.15F + 0.005F);
      ++boxes_beside;
    }
    const scenarios::Scenario again = scenarios::docked_scenario(seed, kBody);
    CHECK(again.start.position == s.start.position);
    CHECK(again.goal == s.goal);
    CHECK(scenarios::test::cells_differing(again.world->view(), s.world->view()) == 0);
  }
  CHECK(pockets == 20);
  CHECK(boxes_beside == 10);
}

TEST_CASE("docked: make_scenario knows it, and it differs from random for the same seed") {
  const auto made = scenarios::make_scenario("docked", 0, 7, kBody);
  REQUIRE(made.ok());
  CHECK(made.scenario->name == "docked");
  CHECK(made.scenario->start.position != scenarios::random_scenario(7, kBody).start.position);
}
