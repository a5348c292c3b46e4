// The Pioneer backend (PioneerBase: session + service thread + reconnects) against the robot
// emulator over a real TCP loopback connection and a real pty, with damage injected by a
// proxy. Wall-clock tests: bounds are generous, the checks are on behaviour.
#include <catch2/catch.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>
#include <unistd.h>

#include "emulator_server.hpp"
#include "fault_proxy.hpp"
#include "fastnav/pioneer/pioneer_base.hpp"
#include "fastnav/posix/clock.hpp"
#include "fastnav/posix/serial_port.hpp"
#include "fastnav/posix/tcp_stream.hpp"

namespace {

using namespace fastnav;
using hal::BaseStatus;
using hal::kMicrosPerMilli;
using hal::kMicrosPerSecond;

const posix::MonotonicClock kClock;

pioneer::LinkOpener tcp_opener(std::uint16_t port) {
  return [port]() -> pioneer::LinkOpener::result_type {
    auto s = posix::connect_tcp("127.0.0.1", port, kMicrosPerSecond);
    if (!s) return pioneer::LinkOpener::result_type::failure(s.error);
    return pioneer::LinkOpener::result_type::success(std::move(*s.value));
  };
}

pioneer::LinkOpener serial_opener(const std::string& path) {
  return [path]() -> pioneer::LinkOpener::result_type {
    auto s = posix::open_serial(path, 9600);
    if (!s) return pioneer::LinkOpener::result_type::failure(s.error);
    return pioneer::LinkOpener::result_type::success(std::move(*s.value));
  };
}

std::string temp_link(const char* name) {
  return (std::filesystem::temp_directory_path() / (std::string(name) + "-" + std::to_string(::getpid()))).string();
}

/// Polls for `seconds`, calling `command` each cycle; counts the fresh states.
template <class F>
int drive(hal::RobotBase& base, double seconds, F&& command, hal::RobotState& state) {
  int fresh = 0;
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    command();
    const BaseStatus s = base.poll(state, 200 * kMicrosPerMilli);
    if (s == BaseStatus::ok) ++fresh;
    // A fault answers at once: pace the loop as a controller's cycle would, not spin.
    else if (s != BaseStatus::timeout) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return fresh;
}

/// Like drive, but until `wanted` fresh states came or `seconds` passed; returns the seconds taken.
/// For damaged links: how many states get through depends on where the damage falls, which
/// depends on how the bytes are chunked, so the check is on whether they come, not how many a
/// fixed window holds.
template <class F>
double drive_until_fresh(hal::RobotBase& base, int wanted, double seconds, F&& command, hal::RobotState& state) {
  int fresh = 0;
  const auto start = std::chrono::steady_clock::now();
  const auto end = start + std::chrono::duration<double>(seconds);
  while (fresh < wanted && std::chrono::steady_clock::now() < end) {
    command();
    const BaseStatus s = base.poll(state, 200 * kMicrosPerMilli);
    if (s == BaseStatus::ok) ++fresh;
    else if (s != BaseStatus::timeout) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (fresh < wanted) return -1.0;
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void sleep_s(double s) { std::this_thread::sleep_for(std::chrono::duration<double>(s)); }

/// Waits until `pred` holds or `seconds` pass; returns whether it held.
template <class P>
bool eventually(double seconds, P&& pred) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    if (pred()) return true;
    sleep_s(0.01);
  }
  return pred();
}

void exercise(hal::RobotBase& base, test::EmulatorServer& server) {
  REQUIRE(base.connect(5 * kMicrosPerSecond) == BaseStatus::ok);
  CHECK(std::string(base.identity().subclass.data()) == "p2dx");
  hal::RobotState state{};
  const int sips = drive(base, 1.0, [] {}, state);
  CHECK(sips >= 6);  // 10 Hz (a loaded machine may miss a few in the window)
  CHECK(sips <= 12);
  REQUIRE(base.enable_motors(true) == BaseStatus::ok);
  drive(base, 2.0, [&] { (void)base.set_velocity(0.3F, 0.0F); }, state);
  CHECK(server.truth().v_mps == Approx(0.3F).margin(0.01));
  CHECK(state.odometry.position.x() > 0.2F);
  REQUIRE(base.stop() == BaseStatus::ok);
  CHECK(eventually(2.0, [&] { return server.truth().v_mps == 0.0F; }));
  base.disconnect();
  CHECK(eventually(1.0, [&] { return !server.truth().motors_enabled; }));
}

}  // namespace

TEST_CASE("link: PioneerBase drives the emulator over TCP loopback") {
  auto server = test::EmulatorServer::tcp();
  pioneer::PioneerBase base(tcp_opener(server->port()), kClock);
  exercise(base, *server);
}

TEST_CASE("link: PioneerBase drives the emulator over a real pty, as over a serial port") {
  const std::string link = temp_link("fastnav-test-pty");
  auto server = test::EmulatorServer::pty(link);
  pioneer::PioneerBase base(serial_opener(link), kClock);
  exercise(base, *server);
}

TEST_CASE("link: a controller that stops commanding is stopped by the backend, not the firmware") {
  auto server = test::EmulatorServer::tcp();
  pioneer::PioneerBase base(tcp_opener(server->port()), kClock);
  REQUIRE(base.connect(5 * kMicrosPerSecond) == BaseStatus::ok);
  REQUIRE(base.enable_motors(true) == BaseStatus::ok);
  hal::RobotState state{};
  drive(base, 1.5, [&] { (void)base.set_velocity(0.3F, 0.0F); }, state);
  REQUIRE(server->truth().v_mps > 0.25F);
  // The controller hangs: no call at all. The service thread must stop the robot.
  const auto hung = std::chrono::steady_clock::now();
  REQUIRE(eventually(3.0, [&] { return server->truth().v_mps == 0.0F; }));
  const double stopped_after = std::chrono::duration<double>(std::chrono::steady_clock::now() - hung).count();
  CHECK(stopped_after < 1.95);  // 0.5 s watchdog + 1 s deceleration at 300 mm/s^2, before the firmware's 2 s
  CHECK(base.health().session.watchdog_stops == 1);
  CHECK(server->truth().watchdog_trips == 0);
}

TEST_CASE("link: random bytes, bit flips and truncation: the link survives or recovers, the robot ends stopped") {
  auto server = test::EmulatorServer::tcp();
  test::FaultProxy proxy(server->port(), 42);
  pioneer::PioneerBase base(tcp_opener(proxy.port()), kClock);
  REQUIRE(base.connect(5 * kMicrosPerSecond) == BaseStatus::ok);
  REQUIRE(base.enable_motors(true) == BaseStatus::ok);
  test::Damage d;
  d.junk_per_kib = 8;
  d.flips_per_kib = 4;
  d.truncate_chance = 0.02;
  proxy.set_damage(d);
  hal::RobotState state{};
  int unexpected = 0;  // answers other than ok or link_fault
  // 20 states take 2 s on a clean link. Through this damage each truncation costs the session a
  // fault and a reconnect (about a second), so they took 3.9-9.7 s in runs on an idle machine;
  // the bound is for a loaded one. A link that stops recovering gets none after its last fault.
  const double took = drive_until_fresh(base, 20, 30.0, [&] {
    const BaseStatus s = base.set_velocity(0.2F, 0.1F);
    if (s != BaseStatus::ok && s != BaseStatus::link_fault) ++unexpected;
  }, state);
  proxy.set_damage({});
  INFO("20 fresh states took " << took << " s (-1: not within 30 s), faults " << base.health().faults << " (" << base.health().last_error << ")");
  CHECK(unexpected == 0);
  CHECK(took > 0.0);
  CHECK(proxy.damaged() > 0);
  // Clean again: the link is (or comes back) up, and the stop reaches the robot.
  CHECK(eventually(8.0, [&] { return base.poll(state, 200 * kMicrosPerMilli) == BaseStatus::ok; }));
  CHECK(eventually(5.0, [&] {
    (void)base.stop();
    return server->truth().v_mps == 0.0F && server->truth().w_radps == 0.0F;
  }));
  const pioneer::BaseHealth h = base.health();
  INFO("faults " << h.faults << ", reconnects " << h.reconnects << ", bad checksums " << h.reader.bad_checksums);
  CHECK(h.faults == h.reconnects);
  CHECK(server->truth().bad_checksums + h.reader.bad_checksums > 0);
}

TEST_CASE("link: a 5 s cut: fault reported, firmware stops the robot, the backend reconnects, the robot stays stopped") {
  auto server = test::EmulatorServer::tcp();
  test::FaultProxy proxy(server->port(), 7);
  pioneer::PioneerBase base(tcp_opener(proxy.port()), kClock);
  REQUIRE(base.connect(5 * kMicrosPerSecond) == BaseStatus::ok);
  REQUIRE(base.enable_motors(true) == BaseStatus::ok);
  hal::RobotState state{};
  drive(base, 1.5, [&] { (void)base.set_velocity(0.3F, 0.0F); }, state);
  REQUIRE(server->truth().v_mps > 0.25F);

  test::Damage cut;
  cut.cut = true;
  proxy.set_damage(cut);
  const auto cut_at = std::chrono::steady_clock::now();
  BaseStatus seen = BaseStatus::ok;
  // The controller keeps commanding; the backend must say the link is gone.
  REQUIRE(eventually(3.0, [&] {
    seen = base.poll(state, 50 * kMicrosPerMilli);
    (void)base.set_velocity(0.3F, 0.0F);
    return seen == BaseStatus::link_fault;
  }));
  CHECK(std::chrono::duration<double>(std::chrono::steady_clock::now() - cut_at).count() < 2.0);
  // The robot gets no packet: its 2 s firmware watchdog stops it.
  CHECK(eventually(4.0, [&] { return server->truth().v_mps == 0.0F; }));
  sleep_s(5.0 - std::chrono::duration<double>(std::chrono::steady_clock::now() - cut_at).count());
  proxy.set_damage({});
  // Back: the backend reconnects by itself and reports states again.
  CHECK(eventually(10.0, [&] { return base.poll(state, 100 * kMicrosPerMilli) == BaseStatus::ok; }));
  CHECK(base.health().reconnects >= 1);
  CHECK(std::string(base.health().last_error).size() > 0);
  // No stale velocity came back with the link.
  sleep_s(0.5);
  CHECK(server->truth().v_mps == 0.0F);
  CHECK(server->truth().motors_enabled);  // restored, so the next command moves it again
  drive(base, 1.5, [&] { (void)base.set_velocity(0.2F, 0.0F); }, state);
  CHECK(server->truth().v_mps > 0.15F);
  base.disconnect();
}

TEST_CASE("link: a vanished serial port is a fault with the reason, never a hang or a crash") {
  const std::string link = temp_link("fastnav-test-vanish");
  auto server = test::EmulatorServer::pty(link);
  pioneer::BaseConfig config;
  config.reconnect_interval_us = 100 * kMicrosPerMilli;
  pioneer::PioneerBase base(serial_opener(link), kClock, config);
  REQUIRE(base.connect(5 * kMicrosPerSecond) == BaseStatus::ok);
  hal::RobotState state{};
  drive(base, 0.5, [] {}, state);
  server->vanish();
  CHECK(eventually(3.0, [&] { return base.poll(state, 50 * kMicrosPerMilli) == BaseStatus::link_fault; }));
  CHECK(base.set_velocity(0.2F, 0.0F) == BaseStatus::link_fault);
  CHECK(eventually(3.0, [&] { return base.health().last_error.find("No such file") != std::string::npos; }));
  base.disconnect();  // returns promptly although the device is gone
}
