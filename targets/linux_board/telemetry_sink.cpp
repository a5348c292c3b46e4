// The controller's and the bridge's telemetry output (hal/bridge's publisher) on the board's
// buses and sockets: can: (SocketCAN), udpcan: (the UDP stand-in) or tcp-listen:.
#include <cstdio>
#include <variant>
#include <vector>

#include "fastnav/posix/socketcan.hpp"
#include "fastnav/posix/tcp_listener.hpp"
#include "fastnav/posix/udp_can_bus.hpp"
#include "links.hpp"

namespace fastnav::linux_board {

bool make_telemetry_output(const std::string& text, bridge::TelemetryOutput& out, std::string& error,
                           bool& bad_address, const char* who) {
  auto parsed = bridge::parse_telemetry_endpoint(text, false);
  if (!parsed) {
    error = parsed.error;
    bad_address = true;
    return false;
  }
  if (const auto* c = std::get_if<bridge::CanEndpoint>(&*parsed.value)) {
    posix::SocketCanOptions o;
    o.filters = std::vector<hal::CanFilter>{};  // it only sends
    auto bus = posix::SocketCanBus::open(c->interface, o);
    if (!bus) {
      error = bus.error;
      return false;
    }
    out.bus = std::move(*bus.value);
    out.base_id = c->tx_id;
    out.extended = c->extended;
  } else if (const auto* u = std::get_if<bridge::UdpCanEndpoint>(&*parsed.value)) {
    auto bus = posix::UdpCanBus::open(u->local_port, u->peer_port, std::vector<hal::CanFilter>{});
    if (!bus) {
      error = bus.error;
      return false;
    }
    out.bus = std::move(*bus.value);
    out.base_id = u->tx_id;
    out.extended = u->extended;
  } else {
    const auto& t = std::get<bridge::TcpEndpoint>(*parsed.value);
    auto listener = posix::TcpListener::open(t.host, t.port);
    if (!listener) {
      error = listener.error;
      return false;
    }
    std::fprintf(stderr, "%s: telemetry listening on tcp %s:%u\n", who, t.host.c_str(), unsigned{(*listener.value)->port()});
    std::shared_ptr<posix::TcpListener> l(std::move(*listener.value));
    out.accept = [l](hal::Micros timeout) -> bridge::OpenedStream { return {l->accept(timeout), {}, {}}; };
  }
  return true;
}

/// `fastnav run --telemetry`: the bridge's publisher as the controller's telemetry sink,
/// sending the controller's own records (once each, or at `hz`).
cli::OpenedTelemetrySink open_telemetry_sink(const cli::TelemetrySinkRequest& r,
                                                       const hal::Clock& clock) {
  cli::OpenedTelemetrySink out;
  bridge::TelemetryOutput o;
  if (!make_telemetry_output(r.endpoint, o, out.error, out.bad_address, "fastnav run")) return out;
  o.producer_only = true;
  const hal::Micros period = r.hz > 0 ? static_cast<hal::Micros>(1e6 / r.hz) : 0;
  auto publisher = std::make_unique<bridge::TelemetryPublisher>(std::move(o), clock, period);
  publisher->start();
  out.sink = std::move(publisher);
  return out;
}

}  // namespace fastnav::linux_board
