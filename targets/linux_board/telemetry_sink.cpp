// The controller's and the bridge's telemetry output (hal/bridge's publisher) on the board's
// buses and sockets: can: (SocketCAN), udpcan: (the UDP stand-in) or tcp-listen:.
#include <cstdio>
#include <variant>
#include <vector>

#include "fastnav/posix/socketcan.hpp"
#include "fastnav/posix/udp_can_bus.hpp"
#include "links.hpp"

namespace fastnav::linux_board {

bridge::StreamResult next_client(posix::TcpListener& listener, hal::Micros timeout_us) {
  std::unique_ptr<hal::ByteStream> client = listener.accept(timeout_us);
  if (!client) return bridge::StreamResult::failure("no client yet", hal::Failure::timed_out);
  return bridge::StreamResult::success({std::move(client), {}});
}

hal::Result<bridge::TelemetryOutput> make_telemetry_output(const std::string& text, const char* who) {
  using R = hal::Result<bridge::TelemetryOutput>;
  auto parsed = bridge::parse_telemetry_endpoint(text, false);
  if (!parsed) return R::failure(parsed.error, hal::Failure::bad_input);
  bridge::TelemetryOutput out;
  if (const auto* c = std::get_if<bridge::CanEndpoint>(&*parsed.value)) {
    posix::SocketCanOptions o;
    o.filters = std::vector<hal::CanFilter>{};  // it only sends
    auto bus = posix::SocketCanBus::open(c->interface, o);
    if (!bus) return R::failure(bus.error, bus.kind);
    out.bus = std::move(*bus.value);
    out.base_id = c->tx_id;
    out.extended = c->extended;
  } else if (const auto* u = std::get_if<bridge::UdpCanEndpoint>(&*parsed.value)) {
    auto bus = posix::UdpCanBus::open(u->local_port, u->peer_port, std::vector<hal::CanFilter>{});
    if (!bus) return R::failure(bus.error, bus.kind);
    out.bus = std::move(*bus.value);
    out.base_id = u->tx_id;
    out.extended = u->extended;
  } else {
    const auto& t = std::get<bridge::TcpEndpoint>(*parsed.value);
    auto listener = posix::TcpListener::open(t.host, t.port);
    if (!listener) return R::failure(listener.error, listener.kind);
    std::fprintf(stderr, "%s: telemetry listening on tcp %s:%u\n", who, t.host.c_str(), unsigned{(*listener.value)->port()});
    std::shared_ptr<posix::TcpListener> l(std::move(*listener.value));
    out.accept = [l](hal::Micros timeout) { return next_client(*l, timeout); };
  }
  return R::success(std::move(out));
}

/// `fastnav run --telemetry`: the bridge's publisher as the controller's telemetry sink,
/// sending the controller's own records (once each, or at `hz`).
hal::Result<std::unique_ptr<hal::TelemetrySink>> open_telemetry_sink(const cli::TelemetrySinkRequest& r,
                                                                     const hal::Clock& clock) {
  using R = hal::Result<std::unique_ptr<hal::TelemetrySink>>;
  auto output = make_telemetry_output(r.endpoint, "fastnav run");
  if (!output) return R::failure(output.error, output.kind);
  output.value->producer_only = true;
  const hal::Micros period = r.hz > 0 ? static_cast<hal::Micros>(1e6 / r.hz) : 0;
  auto publisher = std::make_unique<bridge::TelemetryPublisher>(std::move(*output.value), clock, period);
  publisher->start();
  return R::success(std::move(publisher));
}

}  // namespace fastnav::linux_board
