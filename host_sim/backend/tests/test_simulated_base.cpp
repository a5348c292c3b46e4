#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <string_view>

#include "fastnav/host_sim/simulated_base.hpp"
#include "fastnav/pioneer/robot_table.hpp"

using namespace fastnav;
using namespace fastnav::host_sim;

namespace {
const World& room() {
  static const World w = World::room(8.0F, 6.0F, 0.1F);
  return w;
}
core::Pose2 middle() { return core::Pose2{room().centre_m(), 0.0F}; }

bool is_multiple(float value_m, double unit_mm) {
  const double units = static_cast<double>(value_m) * 1000.0 / unit_mm;
  return std::fabs(units - std::round(units)) < 1e-3;
}

bool same(const hal::RobotState& a, const hal::RobotState& b) {
  bool sonars = true;
  for (std::size_t i = 0; i < hal::kMaxSonars; ++i) {
    sonars = sonars && a.sonars[i].range_m == b.sonars[i].range_m && a.sonars[i].stamp_us == b.sonars[i].stamp_us &&
             a.sonars[i].fresh == b.sonars[i].fresh;
  }
  return sonars && a.stamp_us == b.stamp_us && a.sequence == b.sequence && a.odometry.position == b.odometry.position &&
         a.odometry.heading == b.odometry.heading && a.left_wheel_mps == b.left_wheel_mps &&
         a.right_wheel_mps == b.right_wheel_mps && a.left_stall == b.left_stall && a.front_bumpers == b.front_bumpers &&
         a.motors_enabled == b.motors_enabled && a.battery_v == b.battery_v && a.moving == b.moving;
}
}  // namespace

TEST_CASE("simulated base: not connected until connect() - then a Pioneer p2dx", "[simulated_base]") {
  SimulatedBase base(room(), middle());
  hal::RobotState s;
  CHECK(base.poll(s, 0) == hal::BaseStatus::not_connected);
  CHECK(base.set_velocity(0.1F, 0.0F) == hal::BaseStatus::not_connected);
  CHECK(base.identity().name[0] == '\0');
  REQUIRE(base.connect(0) == hal::BaseStatus::ok);
  const hal::RobotIdentity id = base.identity();
  CHECK(std::string_view(id.robot_class.data()) == "Pioneer");
  CHECK(std::string_view(id.subclass.data()) == "p2dx");
  REQUIRE(base.poll(s, 0) == hal::BaseStatus::ok);
  CHECK(s.sequence == 1);
  CHECK(s.stamp_us == 100 * hal::kMicrosPerMilli);
  CHECK(base.clock().now_us() == 100 * hal::kMicrosPerMilli);
  CHECK(s.motors_enabled);
  CHECK(s.sonar_count == 16);  // p2dx.p's ring: front and rear
  CHECK(s.battery_v == Approx(12.5F));
  base.disconnect();
  CHECK(base.poll(s, 0) == hal::BaseStatus::not_connected);
}

TEST_CASE("simulated base: drives - and reports in the protocol's units", "[simulated_base]") {
  SimulatedBase base(room(), middle());
  REQUIRE(base.connect(0) == hal::BaseStatus::ok);
  hal::RobotState s;
  for (int i = 0; i < 30; ++i) {
    REQUIRE(base.set_velocity(0.3F, 0.1F) == hal::BaseStatus::ok);
    REQUIRE(base.poll(s, 0) == hal::BaseStatus::ok);
    std::size_t fresh = 0;
    for (const hal::SonarSample& sonar : s.sonars) {
      if (!sonar.fresh) continue;
      ++fresh;
      CHECK(sonar.stamp_us == s.stamp_us);
      CHECK(is_multiple(sonar.range_m, 0.268));
    }
    CHECK((fresh == 4 || fresh == 6));  // 40 ms cycle, one front and one rear sonar each, 100 ms SIPs
  }
  CHECK(s.moving);
  CHECK(is_multiple(s.odometry.position.x(), 0.84));
  CHECK(is_multiple(s.odometry.position.y(), 0.84));
  CHECK(s.odometry.position.x() > 0.4F);
  CHECK(s.left_wheel_mps == Approx(0.3F - 0.05F * base.model().params().robot.body.wheel_track_m).margin(0.001));
  CHECK(is_multiple(s.left_wheel_mps, 1.0));
  const float units = s.odometry.heading / static_cast<float>(pioneer::pioneer_2dx().heading_unit_rad());
  CHECK(std::fabs(units - std::round(units)) < 1e-2F);
  CHECK(s.odometry.heading == Approx(base.model().odometry().heading).margin(0.002));
}

TEST_CASE("simulated base: two runs with the same seed give identical states", "[simulated_base]") {
  auto run = [](std::uint64_t seed) {
    SimulatedBaseOptions o;
    o.model.seed = seed;
    o.model.odometry_noise_sigma = 0.02F;
    SimulatedBase base(room(), middle(), o);
    base.connect(0);
    std::vector<hal::RobotState> states(60);
    for (std::size_t i = 0; i < states.size(); ++i) {
      base.set_velocity(0.4F, i < 30 ? 0.3F : -0.2F);
      base.poll(states[i], 0);
    }
    return states;
  };
  const auto a = run(11), b = run(11), c = run(12);
  for (std::size_t i = 0; i < a.size(); ++i) REQUIRE(same(a[i], b[i]));
  bool differs = false;
  for (std::size_t i = 0; i < a.size(); ++i) differs = differs || !same(a[i], c[i]);
  CHECK(differs);
}

TEST_CASE("simulated base: the command watchdog stops a robot left without commands", "[simulated_base]") {
  SimulatedBase base(room(), middle());
  REQUIRE(base.connect(0) == hal::BaseStatus::ok);
  hal::RobotState s;
  base.set_velocity(0.3F, 0.0F);
  for (int i = 0; i < 4; ++i) base.poll(s, 0);  // 400 ms: still commanded
  CHECK(base.model().velocity_setpoint_mps() == Approx(0.3F));
  CHECK(base.watchdog_trips() == 0);
  base.poll(s, 0);  // 500 ms: stale
  CHECK(base.watchdog_trips() == 1);
  CHECK(base.model().velocity_setpoint_mps() == 0.0F);
  for (int i = 0; i < 10; ++i) base.poll(s, 0);
  CHECK_FALSE(s.moving);
  CHECK(base.watchdog_trips() == 1);  // one trip per stale stretch
  // Commands every poll keep it going.
  for (int i = 0; i < 20; ++i) {
    base.set_velocity(0.2F, 0.0F);
    base.poll(s, 0);
  }
  CHECK(s.moving);
  CHECK(base.watchdog_trips() == 1);
}

TEST_CASE("simulated base: emergency stop halts at once and disables the motors", "[simulated_base]") {
  SimulatedBase base(room(), middle());
  base.connect(0);
  hal::RobotState s;
  for (int i = 0; i < 20; ++i) {
    base.set_velocity(0.5F, 0.0F);
    base.poll(s, 0);
  }
  REQUIRE(s.moving);
  REQUIRE(base.emergency_stop() == hal::BaseStatus::ok);
  base.poll(s, 0);
  CHECK_FALSE(s.moving);
  CHECK_FALSE(s.motors_enabled);
  CHECK(s.emergency_stopped);
  base.set_velocity(0.5F, 0.0F);  // ignored: motors are off
  base.poll(s, 0);
  CHECK_FALSE(s.moving);
  REQUIRE(base.enable_motors(true) == hal::BaseStatus::ok);
  base.set_velocity(0.5F, 0.0F);
  base.poll(s, 0);
  CHECK(s.moving);
}
