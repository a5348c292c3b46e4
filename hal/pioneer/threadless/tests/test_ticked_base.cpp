// TickedPioneerBase in simulated time over a fixed in-memory wire: the robot emulator (or a
// scripted device) on the far end, the test's plain loop as the firmware's main loop.
#include <catch2/catch.hpp>

#include <cstring>
#include <string>

#include "alloc_counter.hpp"
#include "fastnav/host_sim/model/pioneer_model.hpp"
#include "fastnav/host_sim/model/world.hpp"
#include "fastnav/host_sim/robot_emulator.hpp"
#include "fastnav/pioneer/packet.hpp"
#include "fastnav/pioneer/ticked_base.hpp"
#include "ring_wire.hpp"

namespace {

using namespace fastnav;
using hal::BaseStatus;
using hal::kMicrosPerMilli;
using hal::kMicrosPerSecond;
using pioneer::LinkPhase;
using pioneer::test::RingWire;
using pioneer::test::WireClock;

/// The robot emulator on a p2dx model in a room, stepped by the wire.
struct EmulatedRobot final : pioneer::test::RobotSide {
  explicit EmulatedRobot(RingWire& wire, host_sim::EmulatorOptions options = {})
      : world(host_sim::World::room(8.0F, 6.0F)),
        model(world, core::Pose2{{2.0F, 3.0F}, 0.0F}, host_sim::model_params_for(pioneer::pioneer_2dx().robot)),
        emulator(model, wire.robot(), std::move(options)) {}
  void step(hal::Micros now_us) noexcept override {
    if (!alive) return;
    model.advance_to(now_us);
    emulator.service(now_us);
  }
  host_sim::World world;
  host_sim::PioneerModel model;
  host_sim::RobotEmulator emulator;
  bool alive = true;
};

/// Answers every packet with a well-formed packet of a type no robot sends (0x44).
struct WrongDevice final : pioneer::test::RobotSide {
  explicit WrongDevice(RingWire& wire) : end(wire.robot()) {}
  void step(hal::Micros) noexcept override {
    std::array<std::uint8_t, 64> in{};
    if (!end.read(in, 0).ok()) return;
    const std::uint8_t payload[] = {0x44, 0x01};
    (void)end.write(pioneer::encode(payload).view(), 0);
  }
  hal::ByteStream& end;
};

struct Rig {
  explicit Rig(host_sim::EmulatorOptions options = {}, pioneer::LinkTiming timing = {})
      : robot(wire, std::move(options)), base(wire.client(), clock, timing) {
    wire.set_robot(&robot);
  }
  /// The firmware's loop: `each_cycle`, then one poll of up to 20 ms; counts fresh states.
  template <class F>
  int run(double seconds, F&& each_cycle) {
    int fresh = 0;
    const hal::Micros end = clock.now_us() + static_cast<hal::Micros>(seconds * 1e6);
    while (clock.now_us() < end) {
      each_cycle();
      hal::RobotState state{};
      if (base.poll(state, 20 * kMicrosPerMilli) == BaseStatus::ok) ++fresh;
    }
    return fresh;
  }
  int run(double seconds) {
    return run(seconds, [] {});
  }
  /// Polls until `status` comes or `seconds` pass; returns the simulated seconds it took (-1: never).
  double poll_until(BaseStatus status, double seconds) {
    const hal::Micros start = clock.now_us();
    while (clock.now_us() - start < static_cast<hal::Micros>(seconds * 1e6)) {
      hal::RobotState state{};
      if (base.poll(state, 20 * kMicrosPerMilli) == status) return static_cast<double>(clock.now_us() - start) / 1e6;
    }
    return -1.0;
  }

  WireClock clock;
  RingWire wire{clock};
  EmulatedRobot robot;
  pioneer::TickedPioneerBase base;
};

std::string text(const std::array<char, 32>& a) { return a.data(); }

}  // namespace

TEST_CASE("ticked base: connect, states at the SIP rate, velocity commands move the robot") {
  Rig rig;
  REQUIRE(rig.base.connect(5 * kMicrosPerSecond) == BaseStatus::ok);
  CHECK(rig.base.phase() == LinkPhase::open);
  CHECK(text(rig.base.identity().subclass) == "p2dx");
  CHECK(rig.base.description().limits.max_speed_mps > 0.0F);
  CHECK_FALSE(rig.base.config_packet().empty());
  const int fresh = rig.run(2.0);
  CHECK(fresh >= 19);  // 10 Hz, the first SIP of connect() included
  CHECK(fresh <= 21);
  REQUIRE(rig.base.enable_motors(true) == BaseStatus::ok);
  rig.run(2.0, [&] { REQUIRE(rig.base.set_velocity(0.3F, 0.0F) == BaseStatus::ok); });
  CHECK(rig.robot.model.velocity_mps() == Approx(0.3F).margin(1e-3));
  CHECK(rig.base.latest_state().odometry.position.x() > 0.3F);
  CHECK(rig.base.latest_state().motors_enabled);
  CHECK(rig.robot.emulator.counters().watchdog_trips == 0);
  rig.base.disconnect();
  rig.wire.run_for(100 * kMicrosPerMilli);
  CHECK(rig.robot.emulator.state() != host_sim::LinkState::open);
  CHECK_FALSE(rig.robot.model.motors_enabled());
  hal::RobotState state{};
  CHECK(rig.base.poll(state, 0) == BaseStatus::not_connected);
}

TEST_CASE("ticked base: the command watchdog stops the robot while the loop ticks but commands nothing") {
  Rig rig;
  REQUIRE(rig.base.connect(5 * kMicrosPerSecond) == BaseStatus::ok);
  REQUIRE(rig.base.enable_motors(true) == BaseStatus::ok);
  rig.run(2.0, [&] { (void)rig.base.set_velocity(0.5F, 0.0F); });
  REQUIRE(rig.robot.model.velocity_mps() > 0.4F);
  REQUIRE(rig.base.set_velocity(0.5F, 0.0F) == BaseStatus::ok);  // the last command
  const hal::Micros quiet_from = rig.clock.now_us();
  while (rig.base.health().session.watchdog_stops == 0 && rig.clock.now_us() - quiet_from < 2 * kMicrosPerSecond)
    rig.base.tick(10 * kMicrosPerMilli);
  const hal::Micros stopped_after = rig.clock.now_us() - quiet_from;
  CHECK(rig.base.health().session.watchdog_stops == 1);
  CHECK(stopped_after >= 500 * kMicrosPerMilli);
  CHECK(stopped_after <= 520 * kMicrosPerMilli);
  rig.run(2.0);
  CHECK(rig.robot.model.velocity_mps() == 0.0F);
  CHECK(rig.robot.emulator.counters().watchdog_trips == 0);  // the keep-alive went on
  CHECK(rig.base.phase() == LinkPhase::open);
  CHECK(rig.base.health().session.pulses_sent >= 3);
}

TEST_CASE("ticked base: a loop that stops ticking is stopped by the robot's own 2 s watchdog, and the link survives") {
  Rig rig;
  REQUIRE(rig.base.connect(5 * kMicrosPerSecond) == BaseStatus::ok);
  REQUIRE(rig.base.enable_motors(true) == BaseStatus::ok);
  rig.run(1.0, [&] { (void)rig.base.set_velocity(0.3F, 0.0F); });
  REQUIRE(rig.robot.model.velocity_mps() > 0.25F);
  rig.wire.run_for(3 * kMicrosPerSecond);  // the main loop hangs: no tick, no command
  CHECK(rig.robot.emulator.counters().watchdog_trips == 1);
  CHECK(rig.robot.model.velocity_mps() == 0.0F);
  // The loop comes back: the SIPs queued meanwhile are read, the link is still up.
  CHECK(rig.run(1.0) >= 9);
  CHECK(rig.base.phase() == LinkPhase::open);
  CHECK(rig.base.health().faults == 0);
}

TEST_CASE("ticked base: a silent robot is a fault within the SIP time-out, it comes back and the same stream re-handshakes") {
  Rig rig;
  REQUIRE(rig.base.connect(5 * kMicrosPerSecond) == BaseStatus::ok);
  REQUIRE(rig.base.enable_motors(true) == BaseStatus::ok);
  rig.run(1.0, [&] { (void)rig.base.set_velocity(0.2F, 0.0F); });
  const std::uint32_t sequence_before = rig.base.latest_state().sequence;
  const float x_before = rig.base.latest_state().odometry.position.x();
  rig.wire.set_cut(true);
  const double faulted_after = rig.poll_until(BaseStatus::link_fault, 5.0);
  CHECK(faulted_after > 0.0);
  CHECK(faulted_after <= 1.2);
  CHECK(rig.base.phase() == LinkPhase::reconnecting);
  CHECK(rig.base.set_velocity(0.2F, 0.0F) == BaseStatus::link_fault);
  CHECK(std::strstr(rig.base.health().last_error, "SIP") != nullptr);
  rig.wire.run_for(2500 * kMicrosPerMilli);  // the robot's watchdog stops it meanwhile
  CHECK(rig.robot.model.velocity_mps() == 0.0F);
  rig.wire.set_cut(false);
  const double back_after = rig.poll_until(BaseStatus::ok, 15.0);
  CHECK(back_after > 0.0);
  CHECK(rig.base.phase() == LinkPhase::open);
  CHECK(rig.base.health().faults == 1);
  CHECK(rig.base.health().reconnects == 1);
  CHECK(rig.robot.emulator.counters().handshakes == 2);
  CHECK(rig.base.latest_state().sequence > sequence_before);
  // The odometry goes on from where it was; the motors are on again, the robot stays stopped.
  CHECK(rig.base.latest_state().odometry.position.x() >= x_before - 0.01F);
  rig.run(0.5);
  CHECK(rig.robot.model.motors_enabled());
  CHECK(rig.robot.model.velocity_mps() == 0.0F);
  rig.run(1.0, [&] { (void)rig.base.set_velocity(0.2F, 0.0F); });
  CHECK(rig.robot.model.velocity_mps() == Approx(0.2F).margin(1e-3));
}

TEST_CASE("ticked base: a closed stream is a fault at once, and reconnect attempts on it fail without end, each tick bounded") {
  Rig rig;
  REQUIRE(rig.base.connect(5 * kMicrosPerSecond) == BaseStatus::ok);
  rig.run(0.5);
  rig.wire.close();
  const double faulted_after = rig.poll_until(BaseStatus::link_fault, 1.0);
  CHECK(faulted_after >= 0.0);
  CHECK(faulted_after < 0.05);
  CHECK(std::strstr(rig.base.health().last_error, "closed") != nullptr);
  const hal::Micros from = rig.clock.now_us();
  hal::Micros longest_tick = 0;
  while (rig.clock.now_us() - from < 3 * kMicrosPerSecond) {
    const hal::Micros t0 = rig.clock.now_us();
    rig.base.tick(10 * kMicrosPerMilli);
    longest_tick = std::max(longest_tick, rig.clock.now_us() - t0);
    if (rig.clock.now_us() == t0) rig.wire.run_for(RingWire::kStep);  // closed: nothing waits
  }
  CHECK(rig.base.phase() == LinkPhase::reconnecting);
  CHECK(longest_tick <= 11 * kMicrosPerMilli);
  CHECK(std::string(rig.base.health().last_error) == "reconnect handshake: i/o error");
  CHECK(rig.base.health().reconnects == 0);
}

TEST_CASE("ticked base: no robot on the line: connect gives up at its time-out, no tick waits longer than asked") {
  Rig rig;
  rig.robot.alive = false;
  rig.base.begin_connect(3 * kMicrosPerSecond);
  const hal::Micros from = rig.clock.now_us();
  hal::Micros longest_tick = 0;
  int ticks = 0;
  while (rig.base.phase() == LinkPhase::connecting && ticks < 10000) {
    const hal::Micros t0 = rig.clock.now_us();
    rig.base.tick(10 * kMicrosPerMilli);
    longest_tick = std::max(longest_tick, rig.clock.now_us() - t0);
    ++ticks;
  }
  CHECK(rig.base.phase() == LinkPhase::disconnected);
  CHECK(rig.base.connect_status() == BaseStatus::timeout);
  CHECK(rig.clock.now_us() - from <= 3 * kMicrosPerSecond + 20 * kMicrosPerMilli);
  CHECK(longest_tick <= 11 * kMicrosPerMilli);
  CHECK(ticks > 250);  // the loop ran all along, in short steps
  CHECK(std::string(rig.base.health().last_error) == "handshake: timeout");
  CHECK(rig.base.set_velocity(0.1F, 0.0F) == BaseStatus::not_connected);
}

TEST_CASE("ticked base: a corrupted SYNC1 reply costs one attempt, then the handshake completes") {
  Rig rig;
  // The robot's replies: SYNC0 bytes 0-5 (FA FB 03 00 00 00), SYNC1 bytes 6-11: flip its
  // command byte, so the checksum fails and the step times out.
  rig.wire.flip_robot_byte(9);
  const hal::Micros from = rig.clock.now_us();
  REQUIRE(rig.base.connect(10 * kMicrosPerSecond) == BaseStatus::ok);
  CHECK(rig.base.health().session.handshake_restarts == 1);
  CHECK(rig.base.health().reader.bad_checksums >= 1);
  CHECK(rig.clock.now_us() - from >= 1 * kMicrosPerSecond);  // one SYNC step time-out
  CHECK(rig.clock.now_us() - from < 3 * kMicrosPerSecond);
  CHECK(text(rig.base.identity().subclass) == "p2dx");
}

TEST_CASE("ticked base: a truncated SYNC2 reply is abandoned, and the next attempt completes") {
  Rig rig;
  // SYNC2's reply starts at byte 12: keep its header and count, drop the rest for 300 ms.
  rig.wire.drop_robot_bytes_from(15, 300 * kMicrosPerMilli);
  REQUIRE(rig.base.connect(10 * kMicrosPerSecond) == BaseStatus::ok);
  CHECK(rig.base.health().session.handshake_restarts == 1);
  CHECK(rig.base.health().reader.abandoned >= 1);
  CHECK(text(rig.base.identity().name) == "fastnav-robot-sim");
}

TEST_CASE("ticked base: a device that answers wrongly fails the handshake, and connect reports it at its time-out") {
  Rig rig;
  rig.robot.alive = false;
  WrongDevice device(rig.wire);
  rig.wire.set_robot(&device);
  CHECK(rig.base.connect(8 * kMicrosPerSecond) == BaseStatus::handshake_failed);
  CHECK(rig.base.phase() == LinkPhase::disconnected);
  CHECK(std::string(rig.base.health().last_error) == "handshake: handshake failed");
}

TEST_CASE("ticked base: a robot of an unknown model is refused at once and not retried") {
  host_sim::EmulatorOptions options;
  options.robot.subclass = pioneer::ModelName("p9xx");
  Rig rig(options);
  const hal::Micros from = rig.clock.now_us();
  CHECK(rig.base.connect(10 * kMicrosPerSecond) == BaseStatus::refused);
  CHECK(rig.base.phase() == LinkPhase::refused);
  CHECK(rig.clock.now_us() - from < 1 * kMicrosPerSecond);
  CHECK(std::strstr(rig.base.health().last_error, "p9xx") != nullptr);
  rig.base.tick(10 * kMicrosPerMilli);
  CHECK(rig.robot.emulator.counters().handshakes == 1);
  CHECK(rig.robot.emulator.counters().opens == 0);
}

namespace {
/// Gives no stream for the first `refusals` asks, then the wire's client end.
struct FlakySource final : pioneer::StreamSource {
  FlakySource(hal::ByteStream& s, const hal::Clock& c, int n) : stream(s), clock(c), refusals(n) {}
  hal::ByteStream* acquire() noexcept override {
    asked_at[static_cast<std::size_t>(asks++ % 8)] = clock.now_us();
    return asks <= refusals ? nullptr : &stream;
  }
  void release(hal::ByteStream&) noexcept override { ++releases; }
  const char* acquire_error() const noexcept override { return "test: the adapter is unplugged"; }
  hal::ByteStream& stream;
  const hal::Clock& clock;
  int refusals;
  int asks = 0;
  int releases = 0;
  std::array<hal::Micros, 8> asked_at{};
};
}  // namespace

TEST_CASE("ticked base: a source with no stream yet is asked again after the retry interval, its reason kept") {
  WireClock clock;
  RingWire wire{clock};
  EmulatedRobot robot(wire);
  wire.set_robot(&robot);
  FlakySource source(wire.client(), clock, 3);
  pioneer::TickedPioneerBase base(source, clock);
  base.begin_connect(5 * kMicrosPerSecond);
  while (base.phase() == LinkPhase::connecting && source.asks < 3) {
    base.tick(10 * kMicrosPerMilli);
    wire.run_for(10 * kMicrosPerMilli);  // nothing to wait on: the loop's own pace
  }
  CHECK(std::string(base.health().last_error) == "test: the adapter is unplugged");
  CHECK(source.asked_at[1] - source.asked_at[0] >= 250 * kMicrosPerMilli);
  CHECK(source.asked_at[2] - source.asked_at[1] >= 250 * kMicrosPerMilli);
  for (int i = 0; i < 1000 && base.phase() == LinkPhase::connecting; ++i) {
    base.tick(10 * kMicrosPerMilli);
    wire.run_for(RingWire::kStep);
  }
  CHECK(base.phase() == LinkPhase::open);
  CHECK(source.asks == 4);
  base.disconnect();
  CHECK(source.releases == 1);
}

TEST_CASE("ticked base: a whole session allocates nothing: connect, drive, watchdog, fault, reconnect, disconnect") {
  Rig rig;
  struct Seen {
    BaseStatus connected, motors, command;
    int fresh_driving = 0, fresh_back = 0;
    std::uint32_t watchdog_stops = 0;
    LinkPhase after_cut, after_back;
  } seen{};
  test::start_counting();
  seen.connected = rig.base.connect(5 * kMicrosPerSecond);
  seen.motors = rig.base.enable_motors(true);
  seen.fresh_driving = rig.run(2.0, [&] { seen.command = rig.base.set_velocity(0.3F, 0.1F); });
  rig.run(1.0);  // the command watchdog stops it
  seen.watchdog_stops = rig.base.health().session.watchdog_stops;
  rig.wire.set_cut(true);
  rig.run(2.0);
  seen.after_cut = rig.base.phase();
  rig.wire.set_cut(false);
  seen.fresh_back = rig.run(5.0, [&] { (void)rig.base.set_velocity(0.1F, 0.0F); });
  seen.after_back = rig.base.phase();
  rig.base.disconnect();
  const test::AllocCounts counts = test::stop_counting();
  CHECK(counts.total() == 0);
  CHECK(seen.connected == BaseStatus::ok);
  CHECK(seen.motors == BaseStatus::ok);
  CHECK(seen.command == BaseStatus::ok);
  CHECK(seen.fresh_driving >= 19);
  CHECK(seen.after_cut == LinkPhase::reconnecting);
  CHECK(seen.after_back == LinkPhase::open);
  CHECK(seen.fresh_back >= 20);
  CHECK(seen.watchdog_stops == 1);
  CHECK(rig.base.health().reconnects == 1);
}

TEST_CASE("ticked base: tick(0) never waits: a loop that keeps its own time connects, drives, and reconnects after a cut") {
  Rig rig;
  hal::Micros waited_in_ticks = 0;  // simulated time that passed inside tick(0) calls
  const auto cycle = [&] {
    const hal::Micros t0 = rig.clock.now_us();
    rig.base.tick(0);
    waited_in_ticks += rig.clock.now_us() - t0;
    rig.wire.run_for(2 * kMicrosPerMilli);  // the rest of the loop's 2 ms cycle
  };
  const auto cycle_until = [&](auto done, double seconds) {
    const hal::Micros start = rig.clock.now_us();
    while (!done() && rig.clock.now_us() - start < static_cast<hal::Micros>(seconds * 1e6)) cycle();
    return done();
  };
  rig.base.begin_connect(5 * kMicrosPerSecond);
  REQUIRE(cycle_until([&] { return rig.base.phase() != LinkPhase::connecting; }, 6.0));
  REQUIRE(rig.base.phase() == LinkPhase::open);
  REQUIRE(rig.base.enable_motors(true) == BaseStatus::ok);
  const std::uint32_t first = rig.base.latest_state().sequence;
  const hal::Micros drive_from = rig.clock.now_us();
  while (rig.clock.now_us() - drive_from < 2 * kMicrosPerSecond) {
    (void)rig.base.set_velocity(0.3F, 0.0F);
    cycle();
  }
  CHECK(rig.base.latest_state().sequence - first >= 19);
  CHECK(rig.robot.model.velocity_mps() == Approx(0.3F).margin(1e-3));
  rig.wire.set_cut(true);
  CHECK(cycle_until([&] { return rig.base.phase() == LinkPhase::reconnecting; }, 2.0));
  rig.wire.set_cut(false);
  CHECK(cycle_until([&] { return rig.base.phase() == LinkPhase::open; }, 10.0));
  CHECK(rig.base.health().reconnects == 1);
  CHECK(waited_in_ticks == 0);
}
