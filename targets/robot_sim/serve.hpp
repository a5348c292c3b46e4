#pragma once
// The serving loops of fastnav-robot-sim: the model advanced against the wall clock (times a
// real-time factor) and the robot emulator serviced on a TCP client or a pty.
#include <csignal>

#include "fastnav/host_sim/model/pioneer_model.hpp"
#include "fastnav/host_sim/robot_emulator.hpp"
#include "fastnav/posix/pty_endpoint.hpp"
#include "fastnav/posix/tcp_listener.hpp"

namespace fastnav::robot_sim {

struct ServeSettings {
  host_sim::EmulatorOptions emulator{};
  double realtime_factor = 1.0;
  bool quiet = false;
  const volatile std::sig_atomic_t* stop = nullptr;  ///< set by SIGINT/SIGTERM
};

/// Serves one TCP client at a time until *stop: when a client goes away the robot stops and
/// the next one is accepted. Logs connects, disconnects and watchdog trips to stderr.
void serve_tcp(posix::TcpListener& listener, host_sim::PioneerModel& model, const ServeSettings& settings);
/// Serves whoever opens the pty until *stop; a client that comes back handshakes again.
void serve_pty(posix::PtyEndpoint& pty, host_sim::PioneerModel& model, const ServeSettings& settings);

}  // namespace fastnav::robot_sim
