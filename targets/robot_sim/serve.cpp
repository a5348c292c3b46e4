#include "serve.hpp"

#include <cstdio>
#include <memory>

#include "fastnav/posix/clock.hpp"

namespace fastnav::robot_sim {

namespace {
constexpr hal::Micros kIdleSleepUs = 2 * hal::kMicrosPerMilli;

/// Simulated time: wall-clock time since the start, times the real-time factor.
class SimTime {
 public:
  explicit SimTime(double factor) : factor_(factor), start_us_(clock_.now_us()) {}
  hal::Micros now_us() const {
    return static_cast<hal::Micros>(static_cast<double>(clock_.now_us() - start_us_) * factor_);
  }

 private:
  posix::MonotonicClock clock_;
  double factor_;
  hal::Micros start_us_;
};

void log(const ServeSettings& s, const char* text) {
  if (!s.quiet) std::fprintf(stderr, "fastnav-robot-sim: %s\n", text);
}

/// Logs what changed in the emulator since the last look: session opened/closed, watchdog.
class EventLog {
 public:
  explicit EventLog(const ServeSettings& s) : settings_(s) {}
  void update(const host_sim::RobotEmulator& e) {
    const host_sim::EmulatorCounters& c = e.counters();
    if (c.opens > last_.opens) log(settings_, "client opened the session (SIPs flowing)");
    if (c.closes > last_.closes) log(settings_, "client closed the session; waiting for SYNC0");
    if (c.watchdog_trips > last_.watchdog_trips) log(settings_, "firmware watchdog: no client packet for 2 s, robot stopped");
    if (tripped_ && !e.watchdog_tripped()) log(settings_, "client packets are back; motion commands accepted again");
    tripped_ = e.watchdog_tripped();
    last_ = c;
  }
  void restart() {
    last_ = {};
    tripped_ = false;
  }

 private:
  const ServeSettings& settings_;
  host_sim::EmulatorCounters last_{};
  bool tripped_ = false;
};
}  // namespace

void serve_tcp(posix::TcpListener& listener, host_sim::PioneerModel& model, const ServeSettings& settings) {
  const SimTime time(settings.realtime_factor);
  EventLog events(settings);
  std::unique_ptr<posix::TcpStream> client;
  std::unique_ptr<host_sim::RobotEmulator> emulator;
  while (*settings.stop == 0) {
    if (!client) {
      client = listener.accept(kIdleSleepUs);  // waits, so the idle loop does not spin
      if (client) {
        emulator = std::make_unique<host_sim::RobotEmulator>(model, *client, settings.emulator);
        events.restart();
        log(settings, "client connected");
      }
    } else {
      posix::sleep_us(kIdleSleepUs);
    }
    const hal::Micros now = time.now_us();
    model.advance_to(now);
    if (!emulator) continue;
    const hal::IoStatus status = emulator->service(now);
    events.update(*emulator);
    if (status == hal::IoStatus::closed) {
      model.stop();  // a robot stops when its host goes away
      emulator.reset();
      client.reset();
      log(settings, "client disconnected; robot stopped; waiting for the next one");
    }
  }
}

void serve_pty(posix::PtyEndpoint& pty, host_sim::PioneerModel& model, const ServeSettings& settings) {
  const SimTime time(settings.realtime_factor);
  EventLog events(settings);
  host_sim::RobotEmulator emulator(model, pty, settings.emulator);
  bool warned_closed = false;
  while (*settings.stop == 0) {
    posix::sleep_us(kIdleSleepUs);
    const hal::Micros now = time.now_us();
    model.advance_to(now);
    if (emulator.service(now) == hal::IoStatus::closed) {
      // The endpoint keeps the slave open, so this means the pty itself broke.
      if (!warned_closed) log(settings, "the pty reports closed; the robot stops");
      warned_closed = true;
      emulator.reset();
      continue;
    }
    events.update(emulator);
  }
}

}  // namespace fastnav::robot_sim
