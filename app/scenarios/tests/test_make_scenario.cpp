#include <catch2/catch.hpp>

#include "fastnav/scenarios/scenario.hpp"
#include "fastnav_test/p2dx_body.hpp"
#include "fastnav/scenarios/truth.hpp"

using namespace fastnav;

namespace {
const core::RobotBody& kBody = test::p2dx_body();  // the simulated robot's: the 2DX
}  // namespace

TEST_CASE("make_scenario: dispatches on the name") {
  const scenarios::ScenarioOrError room = scenarios::make_scenario("paper-room", 1, 0, kBody);
  REQUIRE(room.ok());
  CHECK(room.error.empty());
  CHECK(room.scenario->name == "paper-room");
  CHECK(room.scenario->unknown_obstacles.size() == 1);

  const scenarios::ScenarioOrError random = scenarios::make_scenario("random", 0, 7, kBody);
  REQUIRE(random.ok());
  CHECK(random.scenario->start.position == scenarios::random_scenario(7, kBody).start.position);

  const scenarios::ScenarioOrError office = scenarios::make_scenario("two-room-office", 0, 0, kBody);
  REQUIRE(office.ok());
  CHECK(office.scenario->known->width() == 160);
  CHECK(office.scenario->unknown_obstacles.size() == 4);
  CHECK(office.scenario->goal_reachable_in_truth);
  CHECK(scenarios::scenario_names().size() == 5);
}

TEST_CASE("make_scenario: an unknown name or obstacle count is an error value") {
  const scenarios::ScenarioOrError bad = scenarios::make_scenario("maze", 0, 0, kBody);
  CHECK_FALSE(bad.ok());
  CHECK(bad.error.find("maze") != std::string::npos);
  CHECK(bad.error.find("paper-room") != std::string::npos);
  const scenarios::ScenarioOrError too_many = scenarios::make_scenario("paper-room", 3, 0, kBody);
  CHECK_FALSE(too_many.ok());
  CHECK_FALSE(too_many.error.empty());
}

TEST_CASE("truth: inflation blocks the cells within 0.25 m of a lethal centre") {
  REQUIRE(kBody.radius_m == 0.25F);  // the cells below are counted for the 2DX's radius
  const core::GridFrame frame{};
  const std::unique_ptr<scenarios::MapGrid> w = scenarios::closed_room(3.0F, 3.0F, frame);
  w->set({15, 15}, core::cost::lethal);
  auto out = std::make_unique<scenarios::MapGrid>();
  scenarios::inflate(w->view(), frame, kBody.radius_m, *out);
  CHECK(out->at({15, 15}) == core::cost::lethal);
  CHECK(out->at({17, 15}) == core::cost::lethal);  // 0.20 m
  CHECK(out->at({17, 16}) == core::cost::lethal);  // 0.224 m
  CHECK(out->at({17, 17}) == core::cost::free_space);  // 0.283 m
  CHECK(out->at({18, 15}) == core::cost::free_space);  // 0.30 m
  CHECK(out->at({2, 10}) == core::cost::lethal);   // 0.20 m from the outer wall
  CHECK(out->at({3, 10}) == core::cost::free_space);
}

TEST_CASE("truth: a gap narrower than the robot is closed, a wider one open") {
  // A wall across a 4 m x 3 m room at x = 2 m with a gap of `gap` cells.
  for (const auto& [gap, open] : {std::pair{4, false}, std::pair{5, true}}) {
    CAPTURE(gap);
    const core::GridFrame frame{};
    const std::unique_ptr<scenarios::MapGrid> w = scenarios::closed_room(4.0F, 3.0F, frame);
    for (std::int32_t y = 0; y < 30; ++y)
      if (y < 10 || y >= 10 + gap) w->set({20, y}, core::cost::lethal);
    const scenarios::TruthPath p =
        scenarios::plan_in_truth(w->view(), frame, {0.55F, 1.5F}, {3.45F, 1.5F}, kBody.radius_m);
    CHECK(p.reachable == open);
  }
}
