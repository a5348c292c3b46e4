// The host bridge's tools on the board (`fastnav bridge`, `fastnav telemetry`): the relay's
// endpoints (serial, TCP, pty, CAN via ISO-TP) opened with the posix devices, the relay and
// its telemetry (hal/bridge), and the telemetry reader.
#include <sys/stat.h>

#include <algorithm>
#include <cstdio>
#include <span>
#include <system_error>
#include <variant>
#include <vector>

#include "board.hpp"
#include "fastnav/bridge/stream_can_bus.hpp"
#include "fastnav/bridge/telemetry.hpp"
#include "fastnav/posix/clock.hpp"
#include "fastnav/posix/pty_endpoint.hpp"
#include "fastnav/posix/serial_port.hpp"
#include "fastnav/posix/socketcan.hpp"
#include "fastnav/posix/tcp_listener.hpp"
#include "fastnav/posix/tcp_stream.hpp"
#include "fastnav/posix/udp_can_bus.hpp"
#include "links.hpp"

namespace fastnav::linux_board {
namespace {

/// Whether an open failure of a serial device is worth retrying: a path that exists and is not
/// a character device (a regular file, a directory) will not become a serial port.
bool serial_error_is_permanent(const std::string& device) {
  struct stat st {};
  return ::stat(device.c_str(), &st) == 0 && !S_ISCHR(st.st_mode);
}

/// A relay endpoint from its address; listeners and ptys are opened here, at once. Without
/// `exit_on_loss` every endpoint waits for its peer (opened by the relay's thread, retrying)
/// and is reopened after a loss; with it, as before: opened at start, and only TCP comes back.
hal::Result<bridge::RelayEndpoint> relay_endpoint(const std::string& text, const hal::Clock& clock, bool exit_on_loss) {
  using R = hal::Result<bridge::RelayEndpoint>;
  auto parsed = bridge::parse_link_endpoint(text);
  if (!parsed) return R::failure(parsed.error, hal::Failure::bad_input);
  const bridge::LinkEndpoint e = *parsed.value;
  bridge::RelayEndpoint out;
  out.name = text;
  out.reopen = !exit_on_loss;
  out.wait_at_start = !exit_on_loss;
  if (const auto* s = std::get_if<bridge::SerialEndpoint>(&e)) {
    if (!posix::is_supported_baud(s->baud))  // the port's own message, at once
      return R::failure(posix::open_serial(s->device, s->baud).error);
    out.open = [d = s->device, b = s->baud](hal::Micros) {
      auto port = posix::open_serial(d, b);
      if (!port && serial_error_is_permanent(d)) port.kind = hal::Failure::permanent;
      return bridge::plain_stream(std::move(port));
    };
  } else if (const auto* t = std::get_if<bridge::TcpEndpoint>(&e)) {
    if (t->listen) {
      auto listener = posix::TcpListener::open(t->host, t->port);
      if (!listener) return R::failure(listener.error);
      std::fprintf(stderr, "fastnav bridge: %s listening on tcp %s:%u\n", text.c_str(), t->host.c_str(),
                   unsigned{(*listener.value)->port()});
      std::shared_ptr<posix::TcpListener> l(std::move(*listener.value));
      out.listener = true;
      out.wait_at_start = false;
      out.open = [l](hal::Micros timeout) { return next_client(*l, timeout); };
    } else {
      out.reopen = true;  // as it always did, --exit-on-loss or not
      out.open = [h = t->host, p = t->port](hal::Micros timeout) {
        return bridge::plain_stream(posix::connect_tcp(h, p, timeout));
      };
    }
  } else if (const auto* p = std::get_if<bridge::PtyEndpointAddress>(&e)) {
    auto pty = posix::PtyEndpoint::open(p->link);
    if (!pty) return R::failure(pty.error);
    std::fprintf(stderr, "fastnav bridge: %s serving pty %s -> %s\n", text.c_str(), p->link.c_str(),
                 (*pty.value)->slave_path().c_str());
    out.wait_at_start = false;
    auto held = std::make_shared<std::unique_ptr<posix::PtyEndpoint>>(std::move(*pty.value));
    out.open = [held, text, link = p->link](hal::Micros) {
      if (*held) return bridge::StreamResult::success({std::move(*held), {}});
      auto again = posix::PtyEndpoint::open(link);  // a new pty at the same link
      if (again)
        std::fprintf(stderr, "fastnav bridge: %s serving pty %s -> %s\n", text.c_str(), link.c_str(),
                     (*again.value)->slave_path().c_str());
      return bridge::plain_stream(std::move(again));
    };
  } else {
    if (exit_on_loss) {
      if (auto probe = open_link_bus(e); !probe)  // the bus's own message, before the relay starts
        return R::failure(probe.error);
    } else if (std::holds_alternative<bridge::CanEndpoint>(e)) {
      if (auto can = posix::socketcan_available(); !can)  // no AF_CAN: waiting would not help
        return R::failure("can " + std::get<bridge::CanEndpoint>(e).interface + ": " + can.error);
    }
    out.open = [e, &clock](hal::Micros) { return open_can_link(e, clock); };
  }
  return R::success(std::move(out));
}

class HostBridge final : public cli::BridgeSession {
 public:
  HostBridge(bridge::RelayEndpoint a, bridge::RelayEndpoint b,
             std::unique_ptr<bridge::TelemetryPublisher> telemetry)
      : telemetry_(std::move(telemetry)), a_name_(a.name), b_name_(b.name) {
    bridge::RelayOptions o;
    bridge::TelemetryPublisher* t = telemetry_.get();
    if (t) o.tap = [t](std::span<const std::uint8_t> bytes, bool from_a) { t->feed(bytes, from_a); };
    o.log = [](const std::string& line) { std::fprintf(stderr, "fastnav bridge: %s\n", line.c_str()); };
    relay_ = std::make_unique<bridge::Relay>(std::move(a), std::move(b), std::move(o));
  }
  bool start(std::string& error) {
    if (!relay_->start(kOpenTimeout)) {
      error = relay_->failure();
      return false;
    }
    if (telemetry_) telemetry_->start();
    return true;
  }
  cli::BridgeStatus status() const override {
    const bridge::RelayCounters c = relay_->counters();
    cli::BridgeStatus s;
    s.a_to_b = direction(c.a_to_b);
    s.b_to_a = direction(c.b_to_a);
    s.a = endpoint(a_name_, c.a);
    s.b = endpoint(b_name_, c.b);
    if (telemetry_) {
      s.telemetry_records = telemetry_->records();
      s.telemetry_errors = telemetry_->errors();
      s.sips_seen = telemetry_->sips();
    }
    s.running = relay_->running();
    s.failure = relay_->failure();
    return s;
  }
  void stop() override {
    if (telemetry_) telemetry_->stop();
    relay_->stop();
  }

 private:
  static cli::BridgeDirection direction(const bridge::DirectionCounters& d) {
    return {d.bytes, d.chunks, d.drops, d.errors};
  }
  static cli::BridgeEndpointStatus endpoint(const std::string& name, const bridge::EndpointCounters& e) {
    cli::BridgeEndpointStatus s;
    s.address = name;
    s.up = e.up;
    s.state = bridge::to_string(e.state);
    s.opens = e.opens;
    s.closes = e.closes;
    s.open_failures = e.open_failures;
    s.frames_in = e.link.frames_in;
    s.frames_out = e.link.frames_out;
    s.messages_in = e.link.messages_in;
    s.messages_out = e.link.messages_out;
    s.dropped_messages = e.link.dropped_messages;
    s.duplicates = e.link.duplicates;
    s.link_errors = e.link.errors;
    s.error_frames = e.link.error_frames;
    s.last_error = e.last_error;
    return s;
  }

  std::unique_ptr<bridge::TelemetryPublisher> telemetry_;
  std::string a_name_, b_name_;
  std::unique_ptr<bridge::Relay> relay_;
};

hal::Result<std::unique_ptr<cli::BridgeSession>> open_bridge(const cli::BridgeRequest& r, const hal::Clock& clock) {
  using R = hal::Result<std::unique_ptr<cli::BridgeSession>>;
  auto a = relay_endpoint(r.a, clock, r.exit_on_loss);
  if (!a) return R::failure(a.error, a.kind);
  auto b = relay_endpoint(r.b, clock, r.exit_on_loss);
  if (!b) return R::failure(b.error, b.kind);
  std::unique_ptr<bridge::TelemetryPublisher> telemetry;
  if (!r.telemetry.empty()) {
    auto output = make_telemetry_output(r.telemetry, "fastnav bridge");
    if (!output) return R::failure(output.error, output.kind);
    telemetry = std::make_unique<bridge::TelemetryPublisher>(
        std::move(*output.value), clock, static_cast<hal::Micros>(1e6 / std::max(r.telemetry_hz, 0.1)));
  }
  auto session = std::make_unique<HostBridge>(std::move(*a.value), std::move(*b.value), std::move(telemetry));
  std::string error;
  if (!session->start(error)) return R::failure(error);
  return R::success(std::move(session));
}

class HostTelemetrySource final : public cli::TelemetrySource {
 public:
  HostTelemetrySource(std::unique_ptr<hal::CanBus> bus, std::unique_ptr<hal::ByteStream> stream,
                      std::uint32_t base, bool extended)
      : stream_(std::move(stream)), bus_(std::move(bus)), decoder_(base, extended) {}
  hal::IoStatus read(cli::TelemetrySample& out, hal::Micros timeout_us) override {
    using namespace fastnav;
    const hal::Micros end = clock_.now_us() + timeout_us;
    for (;;) {
      const hal::Micros left = end - clock_.now_us();
      if (left <= 0) return hal::IoStatus::timeout;
      hal::CanFrame f;
      const hal::IoResult r = bus_->receive(f, left);
      if (r.status == hal::IoStatus::timeout) return r.status;
      if (!r.ok()) {
        error_ = std::string(hal::to_string(r.status)) + (r.sys_errno ? " (" + std::generic_category().message(r.sys_errno) + ")" : "");
        return r.status;
      }
      bridge::Telemetry t;
      if (!decoder_.on_frame(f, t)) continue;
      out.sequence = t.sequence;
      out.x_m = t.x_m;
      out.y_m = t.y_m;
      out.heading_rad = t.heading_rad;
      out.v_mps = t.v_mps;
      out.w_radps = t.w_radps;
      out.battery_v = t.battery_v;
      out.motors = (t.flags & bridge::kMotorsEnabled) != 0;
      out.emergency_stop = (t.flags & bridge::kEmergencyStopped) != 0;
      out.left_stall = (t.flags & bridge::kLeftStall) != 0;
      out.right_stall = (t.flags & bridge::kRightStall) != 0;
      out.moving = (t.flags & bridge::kMoving) != 0;
      out.link_up = (t.flags & bridge::kLinkUp) != 0;
      out.bumped = (t.flags & bridge::kBumped) != 0;
      out.sip_age_s = t.sip_age_us < 0 ? -1.0 : static_cast<double>(t.sip_age_us) / 1e6;
      out.state = bridge::to_string(t.state);
      out.has_goal = t.has_goal;
      out.goal_x_m = t.goal_x_m;
      out.goal_y_m = t.goal_y_m;
      return hal::IoStatus::ok;
    }
  }
  std::string error() const override { return error_; }

 private:
  posix::MonotonicClock clock_;
  std::unique_ptr<hal::ByteStream> stream_;  // under bus_ for a TCP source
  std::unique_ptr<hal::CanBus> bus_;
  bridge::TelemetryDecoder decoder_;
  std::string error_;
};

hal::Result<std::unique_ptr<cli::TelemetrySource>> open_telemetry(const std::string& text) {
  using R = hal::Result<std::unique_ptr<cli::TelemetrySource>>;
  auto parsed = bridge::parse_telemetry_endpoint(text, true);
  if (!parsed) return R::failure(parsed.error, hal::Failure::bad_input);
  const auto ids = [](std::uint32_t base, bool ext) {
    return std::vector<hal::CanFilter>{hal::CanFilter::exact(base, ext), hal::CanFilter::exact(base + 1, ext),
                                       hal::CanFilter::exact(base + 2, ext)};
  };
  if (const auto* c = std::get_if<bridge::CanEndpoint>(&*parsed.value)) {
    posix::SocketCanOptions o;
    o.filters = ids(c->tx_id, c->extended);
    auto bus = posix::SocketCanBus::open(c->interface, o);
    if (!bus) return R::failure(bus.error);
    return R::success(std::make_unique<HostTelemetrySource>(std::move(*bus.value), nullptr, c->tx_id, c->extended));
  }
  if (const auto* u = std::get_if<bridge::UdpCanEndpoint>(&*parsed.value)) {
    auto bus = posix::UdpCanBus::open(u->local_port, u->peer_port, ids(u->tx_id, u->extended));
    if (!bus) return R::failure(bus.error);
    return R::success(std::make_unique<HostTelemetrySource>(std::move(*bus.value), nullptr, u->tx_id, u->extended));
  }
  const auto& t = std::get<bridge::TcpEndpoint>(*parsed.value);
  auto stream = posix::connect_tcp(t.host, t.port, kOpenTimeout);
  if (!stream) return R::failure(stream.error);
  std::unique_ptr<hal::ByteStream> s = std::move(*stream.value);
  auto bus = std::make_unique<bridge::StreamCanBus>(*s);
  return R::success(
      std::make_unique<HostTelemetrySource>(std::move(bus), std::move(s), bridge::kDefaultTelemetryId, false));
}

/// One link endpoint opened once, as a bridge endpoint with --exit-on-loss opens it (`fastnav mcu`).
hal::Result<std::unique_ptr<hal::ByteStream>> open_link(const std::string& text, hal::Micros timeout_us) {
  using R = hal::Result<std::unique_ptr<hal::ByteStream>>;
  auto endpoint = relay_endpoint(text, clock(), true);
  if (!endpoint) return R::failure(endpoint.error, endpoint.kind);
  bridge::StreamResult opened = endpoint.value->open(timeout_us);
  if (opened) return R::success(std::move(opened.value->stream));
  if (opened.kind == hal::Failure::timed_out) return R::failure(text + ": nobody connected within the connect time-out");
  return R::failure(opened.error, opened.kind);
}

}  // namespace

void add_bridge_tools(cli::Platform& platform) {
  platform.open_bridge = [](const cli::BridgeRequest& r) { return open_bridge(r, clock()); };
  platform.open_telemetry = open_telemetry;
  platform.open_link = open_link;
}

}  // namespace fastnav::linux_board
