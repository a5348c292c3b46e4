#include "emulator_server.hpp"

#include <chrono>
#include <stdexcept>

#include "fastnav/posix/clock.hpp"
#include "fastnav/posix/tcp_stream.hpp"

namespace fastnav::test {

EmulatorServer::EmulatorServer()
    : world_(host_sim::World::room(8.0F, 6.0F)), model_(world_, core::Pose2{core::Vec2{2.0F, 3.0F}, 0.0F}, host_sim::model_params_for(pioneer::pioneer_2dx().robot)) {}

std::unique_ptr<EmulatorServer> EmulatorServer::tcp() {
  std::unique_ptr<EmulatorServer> s(new EmulatorServer());
  auto l = posix::TcpListener::open("127.0.0.1", 0);
  if (!l) throw std::runtime_error(l.error);
  s->listener_ = std::move(*l.value);
  s->thread_ = std::thread([p = s.get()] { p->run(); });
  return s;
}

std::unique_ptr<EmulatorServer> EmulatorServer::pty(const std::string& link) {
  std::unique_ptr<EmulatorServer> s(new EmulatorServer());
  auto p = posix::PtyEndpoint::open(link);
  if (!p) throw std::runtime_error(p.error);
  s->pty_ = std::move(*p.value);
  s->thread_ = std::thread([ptr = s.get()] { ptr->run(); });
  return s;
}

EmulatorServer::~EmulatorServer() {
  stop_ = true;
  thread_.join();
}

void EmulatorServer::vanish() { vanish_ = true; }

Truth EmulatorServer::truth() const {
  std::lock_guard lock(mutex_);
  return totals_;
}

void EmulatorServer::run() {
  const posix::MonotonicClock clock;
  const hal::Micros t0 = clock.now_us();
  std::unique_ptr<posix::TcpStream> client;
  std::unique_ptr<host_sim::RobotEmulator> emulator;
  host_sim::EmulatorCounters done{};  // counters of the clients served before
  if (pty_) emulator = std::make_unique<host_sim::RobotEmulator>(model_, *pty_);
  while (!stop_) {
    if (vanish_ && pty_) {
      std::lock_guard lock(mutex_);
      emulator.reset();
      pty_.reset();
    }
    if (listener_ && !client) {
      client = listener_->accept(2 * hal::kMicrosPerMilli);
      if (client) {
        emulator = std::make_unique<host_sim::RobotEmulator>(model_, *client);
        std::lock_guard lock(mutex_);
        ++totals_.clients;
      }
    }
    const hal::Micros now = clock.now_us() - t0;
    {
      std::lock_guard lock(mutex_);
      model_.advance_to(now);
      if (emulator && emulator->service(now) == hal::IoStatus::closed && client) {
        // The client went away: a robot stops when its host does.
        model_.stop();
        done.watchdog_trips += emulator->counters().watchdog_trips;
        done.handshakes += emulator->counters().handshakes;
        done.bad_checksums += emulator->counters().bad_checksums;
        emulator.reset();
        client.reset();
      }
      totals_.v_mps = model_.velocity_mps();
      totals_.w_radps = model_.rot_velocity_radps();
      totals_.pose = model_.true_pose();
      totals_.motors_enabled = model_.motors_enabled();
      totals_.link = emulator ? emulator->state() : host_sim::LinkState::wait_sync0;
      const host_sim::EmulatorCounters none{};
      const host_sim::EmulatorCounters& c = emulator ? emulator->counters() : none;
      totals_.watchdog_trips = done.watchdog_trips + c.watchdog_trips;
      totals_.handshakes = done.handshakes + c.handshakes;
      totals_.bad_checksums = done.bad_checksums + c.bad_checksums;
    }
    // While waiting for a TCP client, accept() has already waited.
    if (!listener_ || client) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

}  // namespace fastnav::test
