// The Pioneer client session against the robot emulator on a simulated wire: deterministic,
// threadless, in simulated time. The real transports are in test_link_*.cpp.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <memory>

#include "fastnav/host_sim/model/pioneer_model.hpp"
#include "fastnav/host_sim/robot_emulator.hpp"
#include "fastnav/host_sim/model/world.hpp"
#include "fastnav/pioneer/packet.hpp"
#include "fastnav/pioneer/session.hpp"
#include "fastnav_test/sim_wire.hpp"

namespace {

using namespace fastnav;
using hal::BaseStatus;
using hal::kMicrosPerMilli;
using hal::kMicrosPerSecond;

/// A robot in a room, its emulator on a wire, and a client session on the other end.
struct Rig {
  explicit Rig(float width_m = 8.0F, float height_m = 6.0F, core::Vec2 start = {2.0F, 3.0F})
      : world(host_sim::World::room(width_m, height_m)),
        model(world, core::Pose2{start, 0.0F}, host_sim::model_params_for(pioneer::pioneer_2dx().robot)),
        emulator(model, wire.robot()),
        session(std::make_unique<pioneer::PioneerSession>(wire.client(), clock, pioneer::SessionConfig{})) {
    wire.tick = [this](hal::Micros now) {
      if (robot_alive) {
        model.advance_to(now);
        emulator.service(now);
      }
    };
  }
  /// Services the session for `seconds`, calling `each_cycle` before every wait.
  template <class F>
  void run(double seconds, F&& each_cycle) {
    const hal::Micros end = clock.now_us() + static_cast<hal::Micros>(seconds * 1e6);
    while (clock.now_us() < end) {
      each_cycle();
      if (session->service(100 * kMicrosPerMilli) == pioneer::ServiceEvent::fault) return;
    }
  }
  void run(double seconds) { run(seconds, [] {}); }

  test::WireClock clock;
  test::SimWire wire{clock};
  host_sim::World world;
  host_sim::PioneerModel model;
  host_sim::RobotEmulator emulator;
  std::unique_ptr<pioneer::PioneerSession> session;
  bool robot_alive = true;
};

std::string text(const std::array<char, 32>& a) { return a.data(); }

}  // namespace

TEST_CASE("session: handshake, OPEN and the first SIP against the emulator") {
  Rig rig;
  REQUIRE(rig.session->open(5 * kMicrosPerSecond) == BaseStatus::ok);
  CHECK(text(rig.session->identity().name) == "fastnav-robot-sim");
  CHECK(text(rig.session->identity().robot_class) == "Pioneer");
  CHECK(text(rig.session->identity().subclass) == "p2dx");
  CHECK(rig.emulator.state() == host_sim::LinkState::open);
  const hal::RobotState& s = rig.session->state();
  CHECK(s.sequence == 1);
  CHECK(s.sonar_count == 16);  // p2dx.p: front and rear rings
  CHECK_FALSE(s.motors_enabled);
  CHECK(s.battery_v == Approx(12.5F).margin(0.11F));
  // Within one second every sonar of the ring has reported once at least.
  rig.run(1.0);
  for (std::size_t i = 0; i < 8; ++i) CHECK(rig.session->state().sonars[i].stamp_us >= 0);
  CHECK(rig.session->stats().sips >= 10);
  CHECK(rig.session->reader_stats().bad_checksums == 0);
}

TEST_CASE("session: velocity commands move the robot and odometry follows the truth") {
  Rig rig;
  REQUIRE(rig.session->open(5 * kMicrosPerSecond) == BaseStatus::ok);
  REQUIRE(rig.session->enable_motors(true) == BaseStatus::ok);
  rig.run(3.0, [&] { REQUIRE(rig.session->set_velocity(0.3F, 0.0F) == BaseStatus::ok); });
  CHECK(rig.model.velocity_mps() == Approx(0.3F).margin(1e-3));
  const hal::RobotState& s = rig.session->state();
  CHECK(s.motors_enabled);
  CHECK(s.moving);
  CHECK(s.left_wheel_mps == Approx(0.3F).margin(0.002));
  // Odometry lags the truth by at most one SIP period (100 ms at 0.3 m/s) plus quantisation.
  CHECK(s.odometry.position.x() == Approx(rig.model.odometry().position.x()).margin(0.035));
  CHECK(std::fabs(s.odometry.position.y()) < 0.002F);
  rig.run(2.0, [&] { REQUIRE(rig.session->set_velocity(0.0F, core::deg_to_rad(30.0F)) == BaseStatus::ok); });
  CHECK(rig.model.rot_velocity_radps() == Approx(core::deg_to_rad(30.0F)).margin(1e-3));
  CHECK(s.odometry.heading == Approx(rig.model.odometry().heading).margin(0.06));
}

TEST_CASE("session: the command watchdog stops a robot whose controller went quiet") {
  Rig rig;
  REQUIRE(rig.session->open(5 * kMicrosPerSecond) == BaseStatus::ok);
  REQUIRE(rig.session->enable_motors(true) == BaseStatus::ok);
  rig.run(2.0, [&] { (void)rig.session->set_velocity(0.5F, 0.0F); });
  REQUIRE(rig.model.velocity_mps() > 0.4F);
  REQUIRE(rig.session->set_velocity(0.5F, 0.0F) == BaseStatus::ok);  // the last command
  const hal::Micros quiet_from = rig.clock.now_us();
  // The controller stops commanding; the session keeps servicing the link (its thread does).
  while (rig.session->stats().watchdog_stops == 0 && rig.clock.now_us() - quiet_from < 2 * kMicrosPerSecond)
    rig.session->service(10 * kMicrosPerMilli);
  const hal::Micros stopped_after = rig.clock.now_us() - quiet_from;
  CHECK(rig.session->stats().watchdog_stops == 1);
  CHECK(stopped_after >= 500 * kMicrosPerMilli);
  CHECK(stopped_after <= 520 * kMicrosPerMilli);
  rig.run(2.0);
  CHECK(rig.model.velocity_mps() == 0.0F);
  CHECK(rig.emulator.counters().watchdog_trips == 0);  // the keep-alive went on meanwhile
  CHECK(rig.session->is_open());
}

TEST_CASE("session: the keep-alive holds off the firmware watchdog while idle") {
  Rig rig;
  REQUIRE(rig.session->open(5 * kMicrosPerSecond) == BaseStatus::ok);
  rig.run(6.0);
  CHECK(rig.session->stats().pulses_sent >= 10);
  CHECK(rig.emulator.counters().watchdog_trips == 0);
  CHECK(rig.session->is_open());
}

TEST_CASE("session: a silent robot is a fault within the SIP time-out") {
  Rig rig;
  REQUIRE(rig.session->open(5 * kMicrosPerSecond) == BaseStatus::ok);
  rig.run(0.5);
  rig.wire.set_cut(true);
  const hal::Micros cut_at = rig.clock.now_us();
  pioneer::ServiceEvent e = pioneer::ServiceEvent::idle;
  while (e != pioneer::ServiceEvent::fault && rig.clock.now_us() - cut_at < 5 * kMicrosPerSecond)
    e = rig.session->service(100 * kMicrosPerMilli);
  CHECK(e == pioneer::ServiceEvent::fault);
  CHECK(rig.clock.now_us() - cut_at <= 1200 * kMicrosPerMilli);
  CHECK_FALSE(rig.session->is_open());
  CHECK(std::strstr(rig.session->fault_reason(), "SIP") != nullptr);
}

TEST_CASE("session: a robot left open by an earlier client is closed and reopened") {
  Rig rig;
  REQUIRE(rig.session->open(5 * kMicrosPerSecond) == BaseStatus::ok);
  rig.run(0.5);
  // The first client dies without CLOSE; a new one connects on the same line.
  rig.session = std::make_unique<pioneer::PioneerSession>(rig.wire.client(), rig.clock, pioneer::SessionConfig{});
  REQUIRE(rig.session->open(10 * kMicrosPerSecond) == BaseStatus::ok);
  CHECK(rig.emulator.counters().closes >= 1);
  CHECK(rig.emulator.counters().handshakes == 2);
  CHECK(text(rig.session->identity().subclass) == "p2dx");
}

TEST_CASE("session: no robot on the line is a time-out, after every attempt, in bounded time") {
  Rig rig;
  rig.robot_alive = false;
  const hal::Micros t0 = rig.clock.now_us();
  CHECK(rig.session->open(30 * kMicrosPerSecond) == BaseStatus::timeout);
  CHECK(rig.session->stats().handshake_restarts == 4);  // 5 attempts in all, 1 s each
  CHECK(rig.clock.now_us() - t0 <= 5 * kMicrosPerSecond + 10 * kMicrosPerMilli);
  CHECK_FALSE(rig.session->is_open());
}

TEST_CASE("session: a device that answers wrongly fails the handshake") {
  Rig rig;
  rig.robot_alive = false;
  // Something that answers every packet with a well-formed but wrong one (type 0x44).
  rig.wire.tick = [&](hal::Micros) {
    std::array<std::uint8_t, 64> in{};
    if (rig.wire.robot().read(in, 0).ok()) {
      const std::uint8_t payload[] = {0x44, 0x01};
      const pioneer::Frame f = pioneer::encode(payload);
      (void)rig.wire.robot().write(f.view(), 0);
    }
  };
  CHECK(rig.session->open(30 * kMicrosPerSecond) == BaseStatus::handshake_failed);
}

TEST_CASE("session: bit errors both ways cost packets, never the link or a wrong command") {
  Rig rig;
  REQUIRE(rig.session->open(5 * kMicrosPerSecond) == BaseStatus::ok);
  REQUIRE(rig.session->enable_motors(true) == BaseStatus::ok);
  rig.wire.set_bit_error_rate(2e-3, 7);  // about one SIP in six damaged
  rig.run(20.0, [&] { (void)rig.session->set_velocity(0.2F, 0.0F); });
  rig.wire.set_bit_error_rate(0.0, 0);
  rig.run(1.0, [&] { (void)rig.session->set_velocity(0.2F, 0.0F); });
  CHECK(rig.session->is_open());
  CHECK(rig.session->reader_stats().bad_checksums > 0);
  CHECK(rig.emulator.counters().bad_checksums > 0);
  CHECK(rig.model.velocity_mps() == Approx(0.2F).margin(1e-3));  // never another speed
  CHECK(rig.model.true_pose().position.x() > 5.0F);                 // reached the far wall area
}

TEST_CASE("session: odometry stays continuous across the 15-bit counter wrap") {
  // 0x8000 counts of 0.84 mm are 27.5 m: drive 30 m down a long corridor.
  Rig rig(40.0F, 3.0F, {1.0F, 1.5F});
  REQUIRE(rig.session->open(5 * kMicrosPerSecond) == BaseStatus::ok);
  REQUIRE(rig.session->enable_motors(true) == BaseStatus::ok);
  float last_x = rig.session->state().odometry.position.x();
  bool monotone = true;
  rig.run(20.0, [&] {
    (void)rig.session->set_velocity(2.0F, 0.0F);
    const float x = rig.session->state().odometry.position.x();
    monotone = monotone && x >= last_x - 1e-3F;
    last_x = x;
  });
  CHECK(monotone);
  CHECK(rig.model.odometry().position.x() > 30.0F);
  CHECK(rig.session->state().odometry.position.x() == Approx(rig.model.odometry().position.x()).margin(0.25));
}

TEST_CASE("session: a reconnect carries the odometry on, with no jump of the counter range") {
  Rig rig(40.0F, 3.0F, {1.0F, 1.5F});
  REQUIRE(rig.session->open(5 * kMicrosPerSecond) == BaseStatus::ok);
  REQUIRE(rig.session->enable_motors(true) == BaseStatus::ok);
  rig.run(14.0, [&] { (void)rig.session->set_velocity(2.0F, 0.0F); });
  rig.run(8.0, [&] { (void)rig.session->stop(); });
  const float before = rig.session->state().odometry.position.x();
  REQUIRE(before > 15.0F);  // past half the counter range (13.8 m)

  // The link drops and comes back: a new session on the same robot.
  auto fresh = std::make_unique<pioneer::PioneerSession>(rig.wire.client(), rig.clock, pioneer::SessionConfig{});
  fresh->continue_from(*rig.session);
  REQUIRE(fresh->open(10 * kMicrosPerSecond) == BaseStatus::ok);
  CHECK(fresh->state().odometry.position.x() == Approx(before).margin(0.01));

  // Without it, the counters are read afresh and the pose jumps by the counter range.
  auto naive = std::make_unique<pioneer::PioneerSession>(rig.wire.client(), rig.clock, pioneer::SessionConfig{});
  REQUIRE(naive->open(10 * kMicrosPerSecond) == BaseStatus::ok);
  CHECK(naive->state().odometry.position.x() == Approx(static_cast<double>(before) - 0x8000 * 0.84e-3).margin(0.01));
}
