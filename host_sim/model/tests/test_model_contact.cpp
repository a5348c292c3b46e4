#include <catch2/catch.hpp>
#include <cmath>

#include "model_rig.hpp"

using namespace fastnav;
using namespace fastnav::host_sim;
using namespace fastnav::host_sim::test;

namespace {
// The west wall's cells cover x in [0, 0.1): a 250 mm disc touches it with its centre at 0.35.
const World& room() {
  static const World w = World::room(8.0F, 6.0F, 0.1F);
  return w;
}
constexpr float kContactX = 0.35F;

/// Drives at `v` for `seconds`, checking every step that the disc never overlaps a lethal cell.
void drive_checking(PioneerModel& m, float v, float seconds) {
  m.command_velocity(v);
  const auto steps = static_cast<int>(seconds * 100.0F);
  for (int i = 0; i < steps; ++i) {
    m.step(kStep);
    REQUIRE(room().disc_free(m.true_pose().position, 0.25F));
  }
}
}  // namespace

TEST_CASE("contact: driving into a wall stalls in contact - front bumper pressed - no penetration", "[model][contact]") {
  PioneerModel m(room(), core::Pose2{{1.0F, 3.0F}, core::kPi}, motors_on());  // facing the west wall
  drive_checking(m, 0.4F, 5.0F);
  CHECK(m.left_stall());
  CHECK(m.right_stall());
  CHECK(m.front_bumpers() != 0);
  CHECK(m.front_bumpers() == (1U << 2));  // head-on: the middle segment
  CHECK(m.rear_bumpers() == 0);
  CHECK(m.true_pose().position.x() >= kContactX);
  CHECK(m.true_pose().position.x() < kContactX + 0.002F);  // in contact, not stopped short
  CHECK(m.stalled_steps() > 0);
  // The motors stall against the wall: the wheels stand still, so the encoders (odometry)
  // count only the travel that happened and the wheel speeds read zero.
  const core::Pose2 predicted = core::compose(m.odometry_origin(), m.odometry());
  CHECK(predicted.position.x() == Approx(m.true_pose().position.x()).margin(0.002));
  CHECK(m.velocity_mps() == 0.0F);
}

TEST_CASE("contact: a stalled robot can turn and back away - then the stall clears", "[model][contact]") {
  PioneerModel m(room(), core::Pose2{{1.0F, 3.0F}, core::kPi}, motors_on());
  drive_checking(m, 0.4F, 4.0F);
  REQUIRE(m.left_stall());
  m.command_rot_velocity(core::deg_to_rad(30.0F));  // turning in place is always possible
  const float heading = m.true_pose().heading;
  run_for(m, 0.5F);
  CHECK(m.true_pose().heading != heading);
  m.command_rot_velocity(0.0F);
  drive_checking(m, -0.3F, 3.0F);
  CHECK_FALSE(m.left_stall());
  CHECK(m.front_bumpers() == 0);
  CHECK(m.true_pose().position.x() > kContactX + 0.3F);
}

TEST_CASE("contact: backing into a wall presses a rear bumper", "[model][contact]") {
  PioneerModel m(room(), core::Pose2{{1.0F, 3.0F}, 0.0F}, motors_on());  // west wall behind
  drive_checking(m, -0.3F, 5.0F);
  CHECK(m.left_stall());
  CHECK(m.rear_bumpers() == (1U << 2));
  CHECK(m.front_bumpers() == 0);
  CHECK(m.true_pose().position.x() >= kContactX);
  drive_checking(m, 0.3F, 1.0F);
  CHECK_FALSE(m.right_stall());
  CHECK(m.rear_bumpers() == 0);
}

TEST_CASE("contact: a wall to the front-left presses a left-hand front segment", "[model][contact]") {
  PioneerModel m(room(), core::Pose2{{1.0F, 3.0F}, core::kPi - core::deg_to_rad(50.0F)}, motors_on());
  drive_checking(m, 0.3F, 8.0F);
  REQUIRE(m.left_stall());
  // Heading 130 deg: the west wall lies 50 deg to the robot's left: the second segment.
  CHECK(m.front_bumpers() == (1U << 1));
}

TEST_CASE("contact: BUMPSTALL front stops the robot at the first front bump", "[model][contact]") {
  PioneerModel m(room(), core::Pose2{{1.0F, 3.0F}, core::kPi}, motors_on());
  m.set_bump_stall(BumpStall::front);
  drive_checking(m, 0.4F, 5.0F);
  CHECK_FALSE(m.moving());
  CHECK(m.emergency_stopped());
  CHECK(m.velocity_setpoint_mps() == 0.0F);
}
