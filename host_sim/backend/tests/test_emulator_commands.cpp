#include <catch2/catch.hpp>
#include <cmath>

#include "emulator_rig.hpp"
#include "fastnav/pioneer/robot_table.hpp"

using namespace fastnav;
using namespace fastnav::host_sim;
using namespace fastnav::host_sim::test;
using pioneer::Command;
using pioneer::encode_command;

namespace {
pioneer::Sip last_sip(EmulatorRig& rig) {
  const std::vector<pioneer::Sip> sips = EmulatorRig::sips(rig.received());
  REQUIRE_FALSE(sips.empty());
  return sips.back();
}
}  // namespace

TEST_CASE("emulator: VEL drives the model and the SIPs report it", "[emulator][commands]") {
  EmulatorRig rig;
  rig.open_session();
  rig.send(encode_command(Command::vel, 300));
  rig.run_for_ms(2000);
  CHECK(rig.model.velocity_mps() == Approx(0.3F));
  const pioneer::Sip sip = last_sip(rig);
  CHECK(sip.moving);
  CHECK(sip.left_vel == 300);
  CHECK(sip.right_vel == 300);
  const double x_mm = pioneer::counts_to_mm(sip.xpos, pioneer::pioneer_2dx());
  CHECK(x_mm == Approx(rig.model.odometry().position.x() * 1000.0F).margin(1.0));
  CHECK(x_mm > 350.0);
  rig.send(encode_command(Command::vel, -200));
  rig.run_for_ms(3000);
  CHECK(rig.model.velocity_mps() == Approx(-0.2F));
}

TEST_CASE("emulator: RVEL - HEAD and DHEAD turn the model", "[emulator][commands]") {
  EmulatorRig rig;
  rig.open_session();
  rig.send(encode_command(Command::rvel, 30));
  rig.run_for_ms(2000);
  CHECK(rig.model.rot_velocity_radps() == Approx(core::deg_to_rad(30.0F)));
  pioneer::Sip sip = last_sip(rig);
  CHECK(sip.right_vel > 0);
  CHECK(sip.left_vel == -sip.right_vel);
  CHECK(sip.tail.rot_vel == 300);  // 0.1 deg/s
  rig.send(encode_command(Command::head, 90));
  rig.run_for_ms(4000);
  sip = last_sip(rig);
  CHECK(pioneer::heading_to_rad(sip.thpos, pioneer::pioneer_2dx()) == Approx(core::deg_to_rad(90.0F)).margin(0.01));
  CHECK(sip.control == pioneer::rad_to_heading(core::deg_to_rad(90.0F), pioneer::pioneer_2dx()));
  rig.send(encode_command(Command::dhead, -45));
  rig.run_for_ms(4000);
  CHECK(pioneer::heading_to_rad(last_sip(rig).thpos, pioneer::pioneer_2dx()) == Approx(core::deg_to_rad(45.0F)).margin(0.01));
}

TEST_CASE("emulator: VEL2 packs the right wheel in the low byte - the left in the high byte", "[emulator][commands]") {
  EmulatorRig rig;
  rig.open_session();
  // left -5 (x 20 = -100 mm/s), right +10 (200 mm/s): bytes 0x0A, 0xFB after the 0x3B.
  rig.send(pioneer::encode(Bytes{static_cast<std::uint8_t>(Command::vel2), 0x3B, 0x0A, 0xFB}));
  rig.run_for_ms(3000);
  CHECK(rig.model.left_wheel_mps() == Approx(-0.1F).margin(1e-4));
  CHECK(rig.model.right_wheel_mps() == Approx(0.2F).margin(1e-4));
  const pioneer::Sip sip = last_sip(rig);
  CHECK(sip.left_vel == -100);
  CHECK(sip.right_vel == 200);
}

TEST_CASE("emulator: settings - STOP - E_STOP - ENABLE 0 - SETO", "[emulator][commands]") {
  EmulatorRig rig;
  rig.open_session();
  rig.send(encode_command(Command::setv, 400));
  rig.send(encode_command(Command::seta, 1000));
  rig.send(encode_command(Command::seta, -500));
  rig.send(encode_command(Command::setrv, 90));
  rig.send(encode_command(Command::setra, 200));
  rig.send(encode_command(Command::setra, -150));
  rig.send(encode_command(Command::vel, 1000));
  rig.run_for_ms(1000);
  CHECK(rig.model.max_speed_mps() == Approx(0.4F));
  CHECK(rig.model.trans_accel_mps2() == Approx(1.0F));
  CHECK(rig.model.trans_decel_mps2() == Approx(0.5F));
  CHECK(rig.model.max_turn_rate_radps() == Approx(core::deg_to_rad(90.0F)));
  CHECK(rig.model.rot_accel_radps2() == Approx(core::deg_to_rad(200.0F)));
  CHECK(rig.model.rot_decel_radps2() == Approx(core::deg_to_rad(150.0F)));
  CHECK(rig.model.velocity_mps() == Approx(0.4F));

  rig.send(encode_command(Command::stop));
  rig.run_for_ms(400);
  CHECK(rig.model.velocity_mps() == Approx(0.2F).margin(0.006));  // 0.5 m/s^2 deceleration
  rig.run_for_ms(1000);
  CHECK_FALSE(rig.model.moving());

  rig.send(encode_command(Command::vel, 300));
  rig.run_for_ms(1000);
  rig.send(encode_command(Command::estop));
  rig.run_for_ms(100);
  CHECK_FALSE(rig.model.moving());
  CHECK((last_sip(rig).flags & pioneer::Sip::kEstop) != 0);

  rig.send(encode_command(Command::seto));
  rig.run_for_ms(100);
  pioneer::Sip sip = last_sip(rig);
  CHECK(sip.xpos == 0);
  CHECK(sip.ypos == 0);
  CHECK(sip.thpos == 0);

  rig.send(encode_command(Command::enable, 0));
  rig.send(encode_command(Command::vel, 300));
  rig.run_for_ms(500);
  sip = last_sip(rig);
  CHECK((sip.flags & pioneer::Sip::kMotorsEnabled) == 0);
  CHECK_FALSE(sip.moving);
}

TEST_CASE("emulator: SONAR - SONARCYCLE and BUMPSTALL", "[emulator][commands]") {
  EmulatorRig rig;
  rig.open_session();
  rig.run_for_ms(1000);
  std::vector<pioneer::Sip> sips = EmulatorRig::sips(rig.received());
  REQUIRE(sips.size() >= 9);
  // A 40 ms cycle fires a front and a rear sonar (p2dx.p's two arrays): 4 or 6 in 100 ms.
  for (std::size_t i = 1; i < sips.size(); ++i) CHECK((sips[i].sonar_count == 4 || sips[i].sonar_count == 6));
  const pioneer::Sip& s = sips.back();
  for (std::size_t i = 0; i < s.sonar_count; ++i) CHECK(s.sonars[i].number < 16);

  rig.send(encode_command(Command::sonar, 0));
  rig.run_for_ms(110);
  rig.received();
  rig.run_for_ms(500);
  sips = EmulatorRig::sips(rig.received());
  REQUIRE_FALSE(sips.empty());
  for (const pioneer::Sip& sip : sips) {
    CHECK(sip.sonar_count == 0);
    CHECK((sip.flags & pioneer::Sip::kSonarArraysMask) == 0);
  }

  rig.send(encode_command(Command::sonar, 1));
  rig.send(encode_command(Command::sonarcycle, 20));
  rig.run_for_ms(210);
  rig.received();
  rig.run_for_ms(100);
  CHECK(last_sip(rig).sonar_count == 10);  // five cycles of two

  rig.send(encode_command(Command::bumpstall, 3));
  rig.service_now();
  CHECK(rig.model.bump_stall() == BumpStall::both);
}

TEST_CASE("emulator: CONFIG replies with the robot's current settings", "[emulator][commands]") {
  EmulatorRig rig;
  rig.open_session();
  rig.send(encode_command(Command::setv, 750));
  rig.send(encode_command(Command::config));
  rig.service_now();
  const std::vector<Bytes> packets = rig.received();
  REQUIRE(packets.size() == 1);
  pioneer::ConfigReply c;
  REQUIRE(pioneer::decode_config_reply(packets[0], c) == pioneer::ConfigError::ok);
  CHECK(c.robot_type == "Pioneer");
  CHECK(c.subtype == "p2dx");
  CHECK(c.trans_vel_max == 750);
  CHECK(c.sip_cycle == 100);
  CHECK(c.watchdog == 2000);
  CHECK(c.sonar_cycle == 40);
  CHECK(c.trans_accel == 300);
  CHECK(c.rot_accel == 100);
}

TEST_CASE("emulator: unknown commands are ignored and counted", "[emulator][commands]") {
  EmulatorRig rig;
  rig.open_session();
  rig.send(encode_command(Command::move, 500));
  rig.send(encode_command(std::uint8_t{99}));
  rig.send(encode_command(Command::say, std::string_view("hello")));
  rig.send(pioneer::encode(Bytes{static_cast<std::uint8_t>(Command::vel), 0x77, 0x01}));  // bad argument type
  rig.run_for_ms(200);
  CHECK(rig.emulator.counters().unknown_commands == 3);
  CHECK(rig.emulator.counters().malformed_commands == 1);
  CHECK(rig.emulator.state() == LinkState::open);
  CHECK_FALSE(rig.model.moving());
}
