// TickedPioneerBase, the firmware's robot base, driven from a plain loop in the test (no
// thread of its own) against fastnav-robot-sim over real TCP loopback and a real pty: the
// handshake, states at the SIP rate, commands, the command watchdog, the simulator killed and
// restarted. Wall-clock tests: bounds are generous, the checks are on behaviour.
#include <catch2/catch.hpp>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <unistd.h>

#include "fastnav/pioneer/ticked_base.hpp"
#include "fastnav/posix/clock.hpp"
#include "fastnav/posix/serial_port.hpp"
#include "fastnav/posix/tcp_stream.hpp"
#include "robot_sim_process.hpp"

namespace {

using namespace fastnav;
using hal::BaseStatus;
using hal::kMicrosPerMilli;
using hal::kMicrosPerSecond;
using pioneer::LinkPhase;

const posix::MonotonicClock kClock;

/// Opens a TCP connection or a serial device at each acquire(), as a host opens its link.
class OpeningSource final : public pioneer::StreamSource {
 public:
  static OpeningSource tcp(std::uint16_t port) { return OpeningSource(port, {}); }
  static OpeningSource serial(std::string path) { return OpeningSource(0, std::move(path)); }

  hal::ByteStream* acquire() noexcept override {
    ++acquires;
    if (path_.empty()) {
      auto s = posix::connect_tcp("127.0.0.1", port_, 500 * kMicrosPerMilli);
      if (s) stream_ = std::move(*s.value);
      else error_ = s.error;
    } else {
      auto s = posix::open_serial(path_, 9600);
      if (s) stream_ = std::move(*s.value);
      else error_ = s.error;
    }
    return stream_.get();
  }
  void release(hal::ByteStream&) noexcept override { stream_.reset(); }
  const char* acquire_error() const noexcept override { return error_.c_str(); }
  int acquires = 0;

 private:
  OpeningSource(std::uint16_t port, std::string path) : port_(port), path_(std::move(path)) {}
  std::uint16_t port_;
  std::string path_;
  std::unique_ptr<hal::ByteStream> stream_;
  std::string error_;
};

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

/// The firmware's main loop for `seconds`: `each_cycle`, then one poll of up to 50 ms (a fault
/// answers at once: the loop then keeps its own 20 ms pace). Counts the fresh states.
template <class F>
int loop(pioneer::TickedPioneerBase& base, double seconds, F&& each_cycle) {
  int fresh = 0;
  const auto start = std::chrono::steady_clock::now();
  while (seconds_since(start) < seconds) {
    each_cycle();
    hal::RobotState state{};
    const BaseStatus s = base.poll(state, 50 * kMicrosPerMilli);
    if (s == BaseStatus::ok) ++fresh;
    else if (s != BaseStatus::timeout) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return fresh;
}

/// Runs the loop until `pred` holds or `seconds` pass; returns the seconds taken (-1: never).
template <class P>
double loop_until(pioneer::TickedPioneerBase& base, double seconds, P&& pred) {
  const auto start = std::chrono::steady_clock::now();
  while (seconds_since(start) < seconds) {
    hal::RobotState state{};
    const BaseStatus s = base.poll(state, 50 * kMicrosPerMilli);
    if (pred(s)) return seconds_since(start);
    if (s != BaseStatus::ok && s != BaseStatus::timeout) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return -1.0;
}

bool wheels_stopped(const hal::RobotState& s) { return s.left_wheel_mps == 0.0F && s.right_wheel_mps == 0.0F; }

void drive_and_watchdog(pioneer::TickedPioneerBase& base) {
  REQUIRE(base.connect(5 * kMicrosPerSecond) == BaseStatus::ok);
  CHECK(std::string(base.identity().subclass.data()) == "p2dx");
  CHECK(std::string(base.identity().name.data()) == "fastnav-robot-sim");
  const int fresh = loop(base, 2.0, [] {});
  CHECK(fresh >= 14);  // 10 Hz (a loaded machine may miss a few in the window)
  CHECK(fresh <= 22);
  REQUIRE(base.enable_motors(true) == BaseStatus::ok);
  loop(base, 2.0, [&] { (void)base.set_velocity(0.3F, 0.0F); });
  CHECK(base.latest_state().left_wheel_mps == Approx(0.3F).margin(0.02));
  CHECK(base.latest_state().odometry.position.x() > 0.2F);
  // The last command; then the loop goes on ticking but commands nothing: the base stops the
  // robot, well before the robot's own 2 s watchdog would.
  REQUIRE(base.set_velocity(0.3F, 0.0F) == BaseStatus::ok);
  const auto quiet = std::chrono::steady_clock::now();
  const double stop_sent = loop_until(base, 2.0, [&](BaseStatus) { return base.health().session.watchdog_stops > 0; });
  CHECK(stop_sent >= 0.49);  // 500 ms after the last command (the clocks differ by microseconds)
  CHECK(stop_sent < 0.9);
  CHECK(loop_until(base, 3.0, [&](BaseStatus) { return wheels_stopped(base.latest_state()); }) >= 0.0);
  CHECK(seconds_since(quiet) < 1.95);  // 0.5 s watchdog + 1 s deceleration from 300 mm/s
}

std::string temp_link(const char* name) {
  return (std::filesystem::temp_directory_path() / (std::string(name) + "-" + std::to_string(::getpid()))).string();
}

}  // namespace

TEST_CASE("ticked link: a plain loop drives fastnav-robot-sim over TCP, the simulator killed and restarted, the base reconnects") {
  auto sim = std::make_unique<test::RobotSimProcess>(FASTNAV_ROBOT_SIM, std::vector<std::string>{"--tcp", "127.0.0.1:0", "--quiet"});
  const unsigned port = sim->port();
  REQUIRE(port != 0);
  OpeningSource source = OpeningSource::tcp(static_cast<std::uint16_t>(port));
  pioneer::TickedPioneerBase base(source, kClock);
  drive_and_watchdog(base);

  // The robot dies: the link is a fault within bounded time (the SIP time-out at the latest).
  sim->kill();
  const double faulted_after = loop_until(base, 3.0, [](BaseStatus s) { return s == BaseStatus::link_fault; });
  CHECK(faulted_after >= 0.0);
  CHECK(faulted_after < 1.5);
  CHECK(base.phase() == LinkPhase::reconnecting);
  CHECK(base.set_velocity(0.1F, 0.0F) == BaseStatus::link_fault);
  // While it is down every attempt is refused, and the loop keeps running.
  const int acquires_before = source.acquires;
  loop(base, 1.5, [] {});
  CHECK(source.acquires - acquires_before >= 2);  // every 0.5 s
  CHECK(std::strstr(base.health().last_error, "refused") != nullptr);
  CHECK(base.phase() == LinkPhase::reconnecting);

  // The robot comes back on the same port: the base reconnects by itself.
  sim = std::make_unique<test::RobotSimProcess>(FASTNAV_ROBOT_SIM,
                                                std::vector<std::string>{"--tcp", "127.0.0.1:" + std::to_string(port), "--quiet"});
  const double back_after = loop_until(base, 10.0, [](BaseStatus s) { return s == BaseStatus::ok; });
  INFO("last error: " << base.health().last_error);
  CHECK(back_after >= 0.0);
  CHECK(back_after < 5.0);  // the next attempt within 0.5 s, then the handshake and the first SIP
  CHECK(base.phase() == LinkPhase::open);
  CHECK(base.health().faults == 1);
  CHECK(base.health().reconnects == 1);
  // The motors are on again and commands move the new robot.
  loop(base, 1.5, [&] { (void)base.set_velocity(0.2F, 0.0F); });
  CHECK(base.latest_state().motors_enabled);
  CHECK(base.latest_state().left_wheel_mps == Approx(0.2F).margin(0.02));
  base.disconnect();
}

TEST_CASE("ticked link: a plain loop drives fastnav-robot-sim over a real pty, as over a serial port") {
  const std::string link = temp_link("fastnav-ticked-pty");
  test::RobotSimProcess sim(FASTNAV_ROBOT_SIM, {"--pty", link, "--quiet"});
  OpeningSource source = OpeningSource::serial(link);
  pioneer::TickedPioneerBase base(source, kClock);
  drive_and_watchdog(base);
  base.disconnect();
}
