// ARIA's front safety actions and the paper's decision distance, on hand-placed echo points.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <limits>

#include "front_ring.hpp"
#include "fastnav/core/action_limiter.hpp"

using namespace fastnav::core;

namespace {
const LimiterParams kDefaults = LimiterParams::for_body(test::p2dx_body());
constexpr float kFront = 0.25F;  // the 250 mm disc's front

/// One echo straight ahead, `d` beyond the front.
std::array<Vec2, 1> ahead(float d, float y = 0.0F) { return {Vec2{kFront + d, y}}; }
}  // namespace

TEST_CASE("limiter: forward speed follows ArActionLimiterForwards at the listed distances") {
  const float slow_at_0_6 = 0.2F * (0.6F - 0.25F) / (1.0F - 0.25F);  // 0.09333 m/s
  struct Case {
    float d, cap, limited_0_5;
  };
  const Case cases[] = {
      {0.1F, 0.0F, 0.0F},           // inside the stop distance
      {0.25F, 0.0F, 0.0F},          // at the stop distance: slow speed x 0
      {0.6F, slow_at_0_6, slow_at_0_6},
      {1.0F, kNoLimit, 0.5F},       // at the slow distance: no limit
      {2.0F, kNoLimit, 0.5F},       // beyond the box
  };
  for (const Case& c : cases) {
    INFO("d = " << c.d);
    const auto echo = ahead(c.d);
    if (c.d <= 1.0F) {
      CHECK(front_box_distance(echo, kDefaults) == Approx(c.d));
      CHECK(forward_speed_cap(front_box_distance(echo, kDefaults), kDefaults) == Approx(c.cap).margin(1e-6));
    } else {
      CHECK(front_box_distance(echo, kDefaults) == kNoLimit);  // not in the box at all
    }
    CHECK(forward_speed_limit(echo, 0.5F, kDefaults) == Approx(c.limited_0_5).margin(1e-6));
  }
  CHECK(forward_speed_cap(0.6F, kDefaults) == Approx(slow_at_0_6));
  CHECK(forward_speed_cap(1.0F, kDefaults) == kNoLimit);
  CHECK(forward_speed_cap(0.2499F, kDefaults) == 0.0F);
  // A slower request than the cap passes unchanged.
  CHECK(forward_speed_limit(ahead(0.6F), 0.05F, kDefaults) == 0.05F);
}

TEST_CASE("limiter: the box is the robot's width ahead of it; the nearest echo in it decides") {
  const float half = 0.425F / 2.0F;
  const std::array<Vec2, 4> outside{Vec2{0.6F, half + 0.01F}, Vec2{0.6F, -half - 0.01F},  // beside
                                    Vec2{-0.3F, 0.0F},                                  // behind
                                    Vec2{kFront + 1.01F, 0.0F}};                        // past the box
  CHECK(front_box_distance(outside, kDefaults) == kNoLimit);
  CHECK(forward_speed_limit(outside, 0.5F, kDefaults) == 0.5F);

  const std::array<Vec2, 3> inside{Vec2{0.9F, half - 0.01F}, Vec2{0.7F, -0.1F}, Vec2{1.1F, 0.0F}};
  CHECK(front_box_distance(inside, kDefaults) == Approx(0.7F - kFront));

  // The margin widens the box on both sides.
  LimiterParams wide = kDefaults;
  wide.box_side_margin_m = 0.05F;
  CHECK(front_box_distance(outside, wide) == Approx(0.6F - kFront));

  // An echo already beside the front (x between centre and front) stops the robot.
  const std::array<Vec2, 1> touching{Vec2{0.2F, 0.15F}};
  CHECK(front_box_distance(touching, kDefaults) == Approx(-0.05F));
  CHECK(forward_speed_limit(touching, 0.3F, kDefaults) == 0.0F);

  // No echoes, or NaN ones: no limit.
  CHECK(forward_speed_limit(std::span<const Vec2>{}, 0.4F, kDefaults) == 0.4F);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::array<Vec2, 1> broken{Vec2{nan, 0.0F}};
  CHECK(front_box_distance(broken, kDefaults) == kNoLimit);
}

TEST_CASE("limiter: backing up is never limited by the front") {
  const auto wall = ahead(0.05F);
  CHECK(forward_speed_limit(wall, -0.2F, kDefaults) == -0.2F);
  CHECK(forward_speed_limit(wall, 0.0F, kDefaults) == 0.0F);
  CHECK(forward_speed_limit(wall, 0.2F, kDefaults) == 0.0F);
  CHECK(forward_speed_limit(wall, std::numeric_limits<float>::quiet_NaN(), kDefaults) == 0.0F);
}

TEST_CASE("limiter: avoid_front slows and turns away from the nearer side") {
  // Right of centre (y < 0): turn left, by 15 deg; 0.608 m from the centre is 0.358 m past the radius.
  const std::array<Vec2, 2> right{Vec2{0.6F, -0.1F}, Vec2{1.5F, 0.3F}};
  const AvoidFront r = avoid_front(right, kDefaults);
  const float d = std::sqrt(0.37F) - 0.25F;
  REQUIRE(r.active);
  CHECK(r.distance_m == Approx(d));
  CHECK(r.turn == Turn::left);
  CHECK(r.turn_rad == Approx(deg_to_rad(15.0F)));
  CHECK(r.max_speed_mps == Approx(0.2F * d / 0.45F));

  const std::array<Vec2, 1> left{Vec2{0.6F, 0.1F}};
  const AvoidFront l = avoid_front(left, kDefaults);
  REQUIRE(l.active);
  CHECK(l.turn == Turn::right);
  CHECK(l.turn_rad == Approx(-deg_to_rad(15.0F)));

  // Keep turning the way it started (a wall met head-on must not make it dither).
  CHECK(avoid_front(left, kDefaults, Turn::left).turn == Turn::left);

  // Below half the avoid distance: turn only, speed 0.
  const std::array<Vec2, 1> close{Vec2{0.45F, -0.05F}};
  const AvoidFront c = avoid_front(close, kDefaults);
  REQUIRE(c.active);
  CHECK(c.max_speed_mps == 0.0F);
  CHECK(c.turn == Turn::left);

  // Nothing within 450 mm past the radius, or only beside the robot (bearing > 70 deg): inactive.
  const std::array<Vec2, 2> clear{Vec2{0.71F, 0.0F}, Vec2{0.05F, 0.4F}};
  const AvoidFront none = avoid_front(clear, kDefaults);
  CHECK_FALSE(none.active);
  CHECK(none.turn == Turn::none);
  CHECK(none.turn_rad == 0.0F);
  CHECK(none.max_speed_mps == kNoLimit);
  CHECK(none.distance_m == Approx(0.46F));
  CHECK_FALSE(avoid_front(std::span<const Vec2>{}, kDefaults).active);
  CHECK(avoid_front(std::array<Vec2, 1>{Vec2{0.69F, 0.0F}}, kDefaults).active);  // 0.44 m past the radius
}

TEST_CASE("limiter: sonar readings become echo points at the mounts; max-range readings none") {
  std::array<SonarReading, 8> readings{};
  for (SonarReading& r : readings) r = SonarReading{5.0F, false};  // nothing heard anywhere
  CHECK(ring_echoes(test::front_ring(), readings).count == 0);

  readings[0] = SonarReading{0.5F, true};   // straight left
  readings[3] = SonarReading{1.0F, true};   // 10 deg left of ahead
  readings[5] = SonarReading{std::numeric_limits<float>::quiet_NaN(), true};
  readings[6] = SonarReading{-0.1F, true};
  const EchoPoints e = ring_echoes(test::front_ring(), readings);
  REQUIRE(e.count == 2);
  CHECK(e.sonar[0] == 0);
  CHECK(e.points[0].x() == Approx(0.069F));
  CHECK(e.points[0].y() == Approx(0.136F + 0.5F));
  CHECK(e.sonar[1] == 3);
  CHECK(e.points[1].x() == Approx(0.166F + std::cos(deg_to_rad(10.0F))));
  CHECK(e.points[1].y() == Approx(0.027F + std::sin(deg_to_rad(10.0F))));
  CHECK(e.span().size() == 2);

  // Sonar 4 (10 deg right) at 0.5 m lands in the box: the limiter sees it through the span.
  readings = {};
  readings[4] = SonarReading{0.5F, true};
  const EchoPoints ahead_right = ring_echoes(test::front_ring(), readings);
  const float x = 0.166F + 0.5F * std::cos(deg_to_rad(10.0F));
  CHECK(front_box_distance(ahead_right.span(), kDefaults) == Approx(x - kFront));
  CHECK(avoid_front(ahead_right.span(), kDefaults).turn == Turn::left);
}

TEST_CASE("limiter: the decision distance of modes M1 and M2, at the boundary") {
  const float radius = 0.25F;
  CHECK(within_decision_distance(Vec2{0.299F, 0.0F}, kDecisionDistanceM1, radius));
  CHECK_FALSE(within_decision_distance(Vec2{0.301F, 0.0F}, kDecisionDistanceM1, radius));
  CHECK(within_decision_distance(Vec2{0.0F, -0.474F}, kDecisionDistanceM2, radius));
  CHECK_FALSE(within_decision_distance(Vec2{0.0F, -0.476F}, kDecisionDistanceM2, radius));
  CHECK(within_decision_distance(Vec2{0.3F, 0.1F}, kDecisionDistanceM2, radius));  // M2 sees what M1 does not
  CHECK_FALSE(within_decision_distance(Vec2{0.3F, 0.1F}, kDecisionDistanceM1, radius));
  // Inclusive at exactly radius + decision distance (exact in binary: 0.25 + 0.25).
  CHECK(within_decision_distance(Vec2{0.5F, 0.0F}, 0.25F, radius));
  CHECK(within_decision_distance(Vec2{0.0F, -0.5F}, 0.25F, radius));
  CHECK_FALSE(within_decision_distance(Vec2{std::numeric_limits<float>::quiet_NaN(), 0.0F}, 0.25F, radius));
}
