// Unit conversions, the 15-bit position unwrap and the robot table (robot_params.hpp,
// robot_table.hpp): every model's factors through the client's SIP interpreter.
#include <catch2/catch.hpp>

#include <cstdint>

#include <cmath>
#include <string>

#include "fastnav/pioneer/odometry.hpp"
#include "fastnav/pioneer/robot_table.hpp"
#include "fastnav/pioneer/sip.hpp"

using namespace fastnav::pioneer;
namespace core = fastnav::core;
namespace hal = fastnav::hal;

TEST_CASE("position_delta unwraps the 15-bit counters", "[pioneer][params]") {
  CHECK(position_delta(100, 130) == 30);
  CHECK(position_delta(130, 100) == -30);
  CHECK(position_delta(0x7FFF, 0x0001) == 2);    // forward across the wrap
  CHECK(position_delta(0x0001, 0x7FFF) == -2);   // backward across the wrap
  CHECK(position_delta(0, 0x3FFF) == 0x3FFF);    // the largest forward step
  CHECK(position_delta(0, 0x4000) == -0x4000);   // ...one more reads as backward
  CHECK(position_delta(0x8005, 0x0006) == 1);    // bit 15 is ignored
  // Summing deltas over a long drive recovers the distance however often it wrapped.
  std::int32_t total = 0;
  std::int32_t truth = 0;
  std::uint16_t prev = wrap_position(0);
  for (int i = 0; i < 1000; ++i) {
    truth += 377;
    const std::uint16_t now = wrap_position(truth);
    total += position_delta(prev, now);
    prev = now;
  }
  CHECK(total == truth);
}

TEST_CASE("wrap_position keeps 0..0x7FFF", "[pioneer][params]") {
  CHECK(wrap_position(0) == 0);
  CHECK(wrap_position(0x8000) == 0);
  CHECK(wrap_position(0x8001) == 1);
  CHECK(wrap_position(-1) == 0x7FFF);
  CHECK(wrap_position(-0x8000) == 0);
}

namespace {
const RobotParams& p2dx() { return *find_model("p2dx"); }
double d(float v) { return static_cast<double>(v); }
}  // namespace

TEST_CASE("distance, velocity and range units", "[pioneer][params]") {
  const RobotParams& p = p2dx();
  CHECK(counts_to_mm(100, p) == Approx(84.0));
  CHECK(mm_to_counts(84.0, p) == 100);
  CHECK(mm_to_counts(-84.0, p) == -100);
  CHECK(mm_to_counts(0.41, p) == 0);
  CHECK(mm_to_counts(0.43, p) == 1);  // rounds to nearest
  CHECK(vel_to_mm_s(-250, p) == Approx(-250.0));
  CHECK(mm_s_to_vel(1e9, p) == INT16_MAX);  // saturates
  CHECK(mm_s_to_vel(-1e9, p) == INT16_MIN);
  CHECK(range_to_mm(1000, p) == Approx(268.0));
  CHECK(mm_to_range(268.0, p) == 1000);
  CHECK(mm_to_range(-5.0, p) == 0);
  CHECK(mm_to_range(1e9, p) == UINT16_MAX);
}

TEST_CASE("heading units: 4096 per turn, normalised to -2048..2047", "[pioneer][params]") {
  constexpr double pi = 3.141592653589793;
  const RobotParams& p = p2dx();
  CHECK(p.heading_units_per_turn() == 4096);
  CHECK(heading_to_rad(1024, p) == Approx(pi / 2));
  CHECK(heading_to_rad(4096, p) == Approx(2 * pi));
  CHECK(rad_to_heading(pi / 2, p) == 1024);
  CHECK(rad_to_heading(-pi / 2, p) == -1024);
  CHECK(rad_to_heading(pi, p) == -2048);
  CHECK(rad_to_heading(2 * pi + 0.1, p) == rad_to_heading(0.1, p));
  CHECK(rad_to_heading(0.0, p) == 0);
  for (std::int16_t u = -2048; u < 2048; u = static_cast<std::int16_t>(u + 13)) {
    REQUIRE(rad_to_heading(heading_to_rad(u, p), p) == u);
  }
}

TEST_CASE("the table holds every model of ROBOT-PARAMS.md, found by class and subclass", "[pioneer][params]") {
  CHECK(robot_models().size() == 25);
  for (const RobotParams& m : robot_models()) {
    INFO(std::string(m.subclass.view()));
    CHECK(find_model(m.subclass.view()) == &m);
    CHECK(find_robot(m.robot_class.view(), m.subclass.view()) == &m);
    CHECK(m.dist_conv_mm > 0.0);
    CHECK(m.robot.body.radius_m > 0.0F);
    CHECK(m.robot.body.wheel_track_m == Approx(2.0 / m.diff_conv / 1000.0));
  }
  // Case-insensitive, as ARIA lower-cases the subclass; the class must agree.
  CHECK(find_robot("PIONEER", "P2DE") == find_model("p2de"));
  CHECK(find_robot("Pioneer", "p2xx") == nullptr);
  CHECK(find_robot("MTX", "p3dx") == nullptr);
  CHECK(find_robot("MTX", "pioneer-lx") == find_model("pioneer-lx"));
  CHECK(find_model("") == nullptr);
  // A few values straight from the files.
  CHECK(find_model("p2de")->dist_conv_mm == 0.969);
  CHECK(find_model("p3dx")->dist_conv_mm == 0.485);
  CHECK(find_model("amigo")->vel_conv_mm_s == 0.6154);
  CHECK(find_model("pion1m")->heading_units_per_turn() == 1024);
  CHECK(find_model("peoplebot-sh")->robot.sonars.count == 32);
  CHECK(find_model("amigo")->robot.sonars.count == 8);
  CHECK(find_model("seekurjr")->robot.sonars.count == 0);
  // powerbot's three placeholders have no transducer.
  const core::SonarRing& pb = find_model("powerbot")->robot.sonars;
  CHECK(pb.count == 31);
  CHECK(pb.present_count() == 28);
  CHECK_FALSE(pb.present[7]);
  CHECK(find_model("p3at")->robot.body.radius_m == Approx(0.5F));
  CHECK(find_model("p2dx")->robot.sonars.has_rear());
  CHECK_FALSE(find_model("pion1m")->robot.sonars.has_rear());
  // The p2dx ring as p2dx.p lists it: sonar 0 at (69, 136) facing left, 11 at (-255, -27) -170.
  const core::SonarRing& dx = p2dx().robot.sonars;
  CHECK(dx.units[0].x_m == Approx(0.069F));
  CHECK(dx.units[0].heading_rad == Approx(core::deg_to_rad(90.0F)));
  CHECK(dx.units[11].x_m == Approx(-0.255F));
  CHECK(dx.units[11].heading_rad == Approx(core::deg_to_rad(-170.0F)));
}

// What the robot encodes with its factors, the client decodes with the same ones: a known pose,
// wheel speeds and every sonar's range, through a SIP's bytes, for every model of the table.
TEST_CASE("every model's SIP round-trips through the client's interpreter to the unit", "[pioneer][params]") {
  for (const RobotParams& m : robot_models()) {
    INFO(std::string(m.subclass.view()));
    // Within half the 15-bit counter range of every model (a pion1m counts 0.05 mm: 0.83 m).
    const double x_mm = 234.5, y_mm = -178.9, heading = 0.7, left_mm_s = 321.0, right_mm_s = -87.0;
    Sip sip;
    sip.xpos = wrap_position(mm_to_counts(x_mm, m));
    sip.ypos = wrap_position(mm_to_counts(y_mm, m));
    sip.thpos = rad_to_heading(heading, m);
    sip.left_vel = mm_s_to_vel(left_mm_s, m);
    sip.right_vel = mm_s_to_vel(right_mm_s, m);
    const core::SonarRing& ring = m.robot.sonars;
    for (std::uint8_t i = 0; i < ring.count; ++i)
      sip.sonars[sip.sonar_count++] = SonarField{i, mm_to_range(500.0 + 100.0 * i, m)};
    const Frame frame = encode_sip(sip);
    REQUIRE_FALSE(frame.empty());
    Sip decoded;
    REQUIRE(decode_sip(frame.payload(), decoded) == SipError::ok);
    SipInterpreter interpreter;
    interpreter.set_params(m);
    hal::RobotState state;
    interpreter.apply(decoded, 1000, state);
    // Within half a unit of each factor (the wire rounds to whole units).
    CHECK(std::fabs(d(state.odometry.position.x()) * 1000.0 - x_mm) <= m.dist_conv_mm * 0.5 + 1e-3);
    CHECK(std::fabs(d(state.odometry.position.y()) * 1000.0 - y_mm) <= m.dist_conv_mm * 0.5 + 1e-3);
    CHECK(std::fabs(d(state.odometry.heading) - heading) <= m.heading_unit_rad() * 0.5 + 1e-6);
    CHECK(std::fabs(d(state.left_wheel_mps) * 1000.0 - left_mm_s) <= m.vel_conv_mm_s * 0.5 + 1e-3);
    CHECK(std::fabs(d(state.right_wheel_mps) * 1000.0 - right_mm_s) <= m.vel_conv_mm_s * 0.5 + 1e-3);
    CHECK(state.sonar_count == ring.count);
    for (std::uint8_t i = 0; i < ring.count; ++i) {
      if (!ring.present[i]) {
        CHECK_FALSE(state.sonars[i].fresh);  // a placeholder number is never a reading
        continue;
      }
      CHECK(state.sonars[i].fresh);
      CHECK(std::fabs(d(state.sonars[i].range_m) * 1000.0 - (500.0 + 100.0 * i)) <= m.range_conv_mm * 0.5 + 1e-3);
    }
  }
}

TEST_CASE("a p2de's distances decoded with its own factor, not the 2DX's", "[pioneer][params]") {
  // The field report: a p2de encodes 367 mm as 379 units; read with 0.84 that is 318 mm.
  const RobotParams& p2de = *find_model("p2de");
  const std::int32_t units = mm_to_counts(367.0, p2de);
  CHECK(counts_to_mm(units, p2de) == Approx(367.0).margin(0.5));
  CHECK(counts_to_mm(units, p2dx()) == Approx(318.4).margin(0.5));
}

TEST_CASE("VEL2 and the turn rate use the model's divisor and DiffConvFactor", "[pioneer][params]") {
  const RobotParams& dx = p2dx();
  CHECK(mm_s_to_vel2(400.0, dx) == 20);
  CHECK(vel2_to_mm_s(-7, dx) == Approx(-140.0));
  CHECK(mm_s_to_vel2(1e6, dx) == 127);
  const RobotParams& pion = *find_model("pion1m");
  CHECK(mm_s_to_vel2(400.0, pion) == 100);
  // A 2DX turning with the wheels at -/+ 178.6 mm/s: 1 rad/s on its 357 mm track.
  CHECK(turn_rate_radps(-178.57, 178.57, dx) == Approx(1.0).epsilon(1e-3));
  CHECK(wheel_track_m(dx) == Approx(0.35714).epsilon(1e-4));
}
