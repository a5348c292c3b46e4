#include <catch2/catch.hpp>
#include <cmath>

#include "model_rig.hpp"

using namespace fastnav;
using namespace fastnav::host_sim;
using namespace fastnav::host_sim::test;

namespace {
const World& room() {
  static const World w = World::room(8.0F, 6.0F, 0.1F);
  return w;
}
core::Pose2 middle(float heading = 0.0F) { return core::Pose2{room().centre_m(), heading}; }
}  // namespace

TEST_CASE("model: translational velocity ramps at the set acceleration", "[model]") {
  PioneerModel m(room(), middle(), motors_on());
  m.command_velocity(1.0F);
  float previous = 0.0F;
  for (int i = 0; i < 100; ++i) {
    m.step(kStep);
    CHECK(m.velocity_mps() - previous <= 0.3F * 0.01F + 1e-6F);
    previous = m.velocity_mps();
  }
  CHECK(m.velocity_mps() == Approx(0.3F).margin(1e-4));
  m.set_trans_accel(1.0F);  // SETA 1000
  run_for(m, 0.5F);
  CHECK(m.velocity_mps() == Approx(0.8F).margin(1e-4));
}

TEST_CASE("model: reaches the commanded speed and covers the ramp's distance", "[model]") {
  PioneerModel m(room(), middle(), motors_on());
  const core::Vec2 start = m.true_pose().position;
  m.command_velocity(0.5F);
  run_for(m, 3.0F);
  CHECK(m.velocity_mps() == Approx(0.5F));
  // 0.5^2 / (2 * 0.3) while ramping (1.667 s), then 0.5 m/s for the remaining 1.333 s.
  const float expected = 0.5F * 0.5F / 0.6F + 0.5F * (3.0F - 0.5F / 0.3F);
  CHECK((m.true_pose().position - start).x() == Approx(expected).margin(0.01));
  CHECK(std::fabs((m.true_pose().position - start).y()) < 1e-4F);
}

TEST_CASE("model: SETV caps the speed - and nothing exceeds 2200 mm/s", "[model]") {
  PioneerModel m(room(), middle(), motors_on());
  m.set_max_speed(0.2F);
  m.command_velocity(1.0F);
  run_for(m, 2.0F);
  CHECK(m.velocity_mps() == Approx(0.2F));
  m.set_max_speed(10.0F);
  CHECK(m.max_speed_mps() == Approx(2.2F));
  m.set_trans_accel(50.0F);
  CHECK(m.trans_accel_mps2() == Approx(2.0F));
  m.set_max_turn_rate(deg(900.0F));
  CHECK(m.max_turn_rate_radps() == Approx(deg(500.0F)));
}

TEST_CASE("model: rotation ramps at SETRA and turns the robot", "[model]") {
  PioneerModel m(room(), middle(), motors_on());
  m.command_rot_velocity(deg(45.0F));
  run_for(m, 0.2F);
  CHECK(m.rot_velocity_radps() == Approx(deg(20.0F)).margin(1e-4));  // 100 deg/s^2
  run_for(m, 0.8F);
  CHECK(m.rot_velocity_radps() == Approx(deg(45.0F)));
  const float heading = m.true_pose().heading;
  run_for(m, 1.0F);
  CHECK(core::wrap_angle(m.true_pose().heading - heading) == Approx(deg(45.0F)).margin(1e-3));
  CHECK((m.true_pose().position - room().centre_m()).norm() < 1e-5F);  // turning in place
}

TEST_CASE("model: HEAD and DHEAD converge on the set heading and hold it", "[model]") {
  PioneerModel m(room(), middle(), motors_on());
  m.command_heading(deg(90.0F));
  run_for(m, 5.0F);
  CHECK(m.odometry().heading == Approx(deg(90.0F)).margin(deg(0.5F)));
  CHECK(std::fabs(m.rot_velocity_radps()) < deg(1.0F));
  m.command_turn_by(deg(-135.0F));
  run_for(m, 5.0F);
  CHECK(m.odometry().heading == Approx(deg(-45.0F)).margin(deg(0.5F)));
  m.command_heading(deg(170.0F));  // the short way round, through +-180
  run_for(m, 6.0F);
  CHECK(std::fabs(core::wrap_angle(m.odometry().heading - deg(170.0F))) < deg(0.5F));
  CHECK(m.rotation_mode() == RotationMode::heading);
}

TEST_CASE("model: STOP decelerates at the set deceleration", "[model]") {
  PioneerModel m(room(), middle(), motors_on());
  m.command_velocity(0.5F);
  run_for(m, 3.0F);
  m.stop();
  m.step(kStep);
  CHECK(m.velocity_mps() == Approx(0.5F - 0.003F).margin(1e-5));
  run_for(m, 1.0F);
  CHECK(m.velocity_mps() == Approx(0.5F - 0.303F).margin(1e-4));
  run_for(m, 1.0F);
  CHECK(m.velocity_mps() == 0.0F);
  CHECK_FALSE(m.moving());
}

TEST_CASE("model: E_STOP stops within one step and flags it until the next motion command", "[model]") {
  PioneerModel m(room(), middle(), motors_on());
  m.command_velocity(0.5F);
  m.command_rot_velocity(deg(30.0F));
  run_for(m, 3.0F);
  m.emergency_stop();
  m.step(kStep);
  CHECK(m.velocity_mps() == 0.0F);
  CHECK(m.rot_velocity_radps() == 0.0F);
  CHECK(m.emergency_stopped());
  const core::Pose2 held = m.true_pose();
  run_for(m, 1.0F);
  CHECK(m.true_pose().position == held.position);
  m.command_velocity(0.1F);
  CHECK_FALSE(m.emergency_stopped());
}

TEST_CASE("model: VEL2 sets the wheel speeds", "[model]") {
  PioneerModel m(room(), middle(), motors_on());
  m.command_wheels(0.2F, 0.4F);
  run_for(m, 3.0F);
  CHECK(m.left_wheel_mps() == Approx(0.2F).margin(1e-4));
  CHECK(m.right_wheel_mps() == Approx(0.4F).margin(1e-4));
  CHECK(m.rot_velocity_radps() == Approx(0.2F / m.params().robot.body.wheel_track_m).margin(1e-4));
}

TEST_CASE("model: with the motors disabled commands are ignored and nothing moves", "[model]") {
  PioneerModel m(room(), middle(), p2dx_params());  // power-on: motors off
  REQUIRE_FALSE(m.motors_enabled());
  m.command_velocity(0.5F);
  m.command_rot_velocity(deg(30.0F));
  m.command_heading(deg(90.0F));
  run_for(m, 1.0F);
  CHECK_FALSE(m.moving());
  CHECK(m.true_pose().position == room().centre_m());
  m.set_motors_enabled(true);
  run_for(m, 1.0F);
  CHECK_FALSE(m.moving());  // the ignored commands did not linger
  m.command_velocity(0.5F);
  run_for(m, 1.0F);
  REQUIRE(m.moving());
  m.set_motors_enabled(false);
  m.step(kStep);
  CHECK_FALSE(m.moving());
}

TEST_CASE("model: SETO resets the odometry at the current pose", "[model]") {
  PioneerModel m(room(), middle(), motors_on());
  m.command_velocity(0.3F);
  m.command_rot_velocity(deg(10.0F));
  run_for(m, 2.0F);
  REQUIRE(m.odometry().position.norm() > 0.1F);
  m.reset_odometry();
  CHECK(m.odometry().position == core::Vec2::Zero());
  CHECK(m.odometry().heading == 0.0F);
  CHECK(m.odometry_origin().position == m.true_pose().position);
  run_for(m, 1.0F);
  const core::Pose2 predicted = core::compose(m.odometry_origin(), m.odometry());
  CHECK((predicted.position - m.true_pose().position).norm() < 1e-4F);
}

TEST_CASE("model: odometry equals the truth while nothing stalls (noise off)", "[model]") {
  PioneerModel m(room(), core::Pose2{{2.0F, 2.0F}, deg(30.0F)}, motors_on());
  m.command_velocity(0.3F);
  m.command_rot_velocity(deg(20.0F));
  for (int i = 0; i < 500; ++i) {
    m.step(kStep);
    const core::Pose2 predicted = core::compose(m.odometry_origin(), m.odometry());
    REQUIRE((predicted.position - m.true_pose().position).norm() < 1e-4F);
    REQUIRE(std::fabs(core::wrap_angle(predicted.heading - m.true_pose().heading)) < 1e-4F);
  }
  CHECK(m.stalled_steps() == 0);
}

TEST_CASE("model: odometry noise is seeded: same seed same drift - other seed other drift", "[model]") {
  auto run = [](std::uint64_t seed) {
    ModelParams p = motors_on();
    p.odometry_noise_sigma = 0.05F;
    p.seed = seed;
    PioneerModel m(room(), middle(), p);
    m.command_velocity(0.3F);
    m.command_rot_velocity(deg(10.0F));
    run_for(m, 3.0F);
    return m.odometry();
  };
  const core::Pose2 a = run(7), b = run(7), c = run(8);
  CHECK(a.position == b.position);
  CHECK(a.heading == b.heading);
  CHECK(a.position != c.position);
}
