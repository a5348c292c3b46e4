#pragma once
// The robot emulator served for real, in a thread of the test: over a TCP listener on
// loopback or a pty with a symlink, on the wall clock, with the model's ground truth readable
// from the test. Test support only (fastnav-robot-sim is the served tool).
#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "fastnav/host_sim/model/pioneer_model.hpp"
#include "fastnav/host_sim/robot_emulator.hpp"
#include "fastnav/host_sim/model/world.hpp"
#include "fastnav/posix/pty_endpoint.hpp"
#include "fastnav/posix/tcp_listener.hpp"

namespace fastnav::test {

struct Truth {
  float v_mps = 0, w_radps = 0;
  core::Pose2 pose{};
  bool motors_enabled = false;
  host_sim::LinkState link = host_sim::LinkState::wait_sync0;
  std::uint32_t watchdog_trips = 0;  ///< over every client
  std::uint32_t handshakes = 0;      ///< over every client
  std::uint32_t bad_checksums = 0;   ///< over every client
  std::uint32_t clients = 0;
};

class EmulatorServer {
 public:
  /// Serves TCP on 127.0.0.1 at a free port.
  static std::unique_ptr<EmulatorServer> tcp();
  /// Serves a pty whose slave is linked at `link`.
  static std::unique_ptr<EmulatorServer> pty(const std::string& link);
  ~EmulatorServer();

  std::uint16_t port() const { return listener_ ? listener_->port() : 0; }
  Truth truth() const;
  /// Closes the pty for good, as an unplugged USB adapter vanishes.
  void vanish();

 private:
  EmulatorServer();
  void run();

  host_sim::World world_;
  host_sim::PioneerModel model_;
  std::unique_ptr<posix::TcpListener> listener_;
  std::unique_ptr<posix::PtyEndpoint> pty_;
  mutable std::mutex mutex_;
  Truth totals_{};
  std::atomic<bool> stop_{false}, vanish_{false};
  std::thread thread_;
};

}  // namespace fastnav::test
