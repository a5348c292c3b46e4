// Composition root for a Linux PC: the fastnav tool with the host backends. The tool sees
// only hal interfaces; this file is the one place that knows they are POSIX and Pioneer.
#include <memory>
#include <string>

#include <algorithm>
#include <cstdio>
#include <span>
#include <system_error>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

#include "fastnav/bridge/can_byte_stream.hpp"
#include "fastnav/bridge/endpoint.hpp"
#include "fastnav/bridge/relay.hpp"
#include "fastnav/bridge/stream_can_bus.hpp"
#include "fastnav/bridge/telemetry.hpp"
#include "fastnav/bridge/telemetry_publisher.hpp"
#include "fastnav/cli/cli.hpp"
#include "fastnav/host_sim/simulated_base.hpp"
#include "fastnav/host_sim/model/world.hpp"
#include "fastnav/pioneer/pioneer_base.hpp"
#include "fastnav/pioneer/robot_table.hpp"
#include "pioneer_robot.hpp"
#include "fastnav/posix/clock.hpp"
#include "fastnav/posix/pty_endpoint.hpp"
#include "fastnav/posix/robot_address.hpp"
#include "fastnav/posix/serial_port.hpp"
#include "fastnav/posix/socketcan.hpp"
#include "fastnav/posix/tcp_listener.hpp"
#include "fastnav/posix/tcp_stream.hpp"
#include "fastnav/posix/udp_can_bus.hpp"

namespace {

constexpr fastnav::hal::Micros kTcpConnectTimeout = 3 * fastnav::hal::kMicrosPerSecond;

fastnav::cli::OpenedRobot open_pioneer_over_can(const std::string& text, const fastnav::cli::RobotChoice& choice,
                                                const fastnav::hal::Clock& clock);

fastnav::cli::OpenedRobot open_pioneer(const std::string& text, const fastnav::cli::RobotChoice& choice,
                                       const fastnav::hal::Clock& clock) {
  using namespace fastnav;
  if (text.rfind("can:", 0) == 0 || text.rfind("udpcan:", 0) == 0) return open_pioneer_over_can(text, choice, clock);
  cli::OpenedRobot out;
  auto address = posix::parse_robot_address(text);
  if (!address) {
    out.error = address.error();
    out.bad_address = true;
    return out;
  }
  const posix::RobotAddress where = address.value();
  pioneer::LinkOpener opener = [where]() -> pioneer::OpenedLink {
    auto link = posix::open_robot_link(where, kTcpConnectTimeout);
    if (!link) return {nullptr, link.error()};
    return {std::move(link).value(), {}};
  };
  std::optional<pioneer::BaseConfig> config = linux_board::base_config(choice, out);
  if (!config) return out;
  // ARIA's radio-modem string: harmless for a robot (it skips bytes before a header) and
  // needed by the serial-to-radio bridges some Pioneers carry.
  config->session.send_modem_preamble = std::holds_alternative<posix::SerialAddress>(where);
  auto base = std::make_unique<pioneer::PioneerBase>(std::move(opener), clock, std::move(*config));
  pioneer::PioneerBase* raw = base.get();
  out.diagnostics = [raw] {
    const pioneer::BaseHealth h = raw->health();
    std::string d = "faults " + std::to_string(h.faults) + ", reconnects " + std::to_string(h.reconnects) +
                    ", bad checksums " + std::to_string(h.reader.bad_checksums) + ", junk bytes " +
                    std::to_string(h.reader.junk_bytes) + ", pulses " + std::to_string(h.session.pulses_sent) +
                    ", watchdog stops " + std::to_string(h.session.watchdog_stops);
    if (!h.last_error.empty()) d += ", last error: " + h.last_error;
    return d;
  };
  linux_board::attach(out, std::move(base), choice);
  return out;
}

/// The in-process simulator as the tool's simulated robot: a copy of the world, the Pioneer
/// model and its RobotBase in simulated time.
class InProcessRobot final : public fastnav::cli::SimulatedRobot {
 public:
  InProcessRobot(fastnav::host_sim::World world, const fastnav::core::Pose2& start, std::uint64_t seed)
      : world_(std::move(world)), base_(world_, start, options(seed)) {}
  fastnav::hal::RobotBase& base() override { return base_; }
  fastnav::core::Pose2 true_pose() const override { return base_.model().true_pose(); }
  std::uint64_t contact_steps() const override { return base_.model().stalled_steps(); }

 private:
  static fastnav::host_sim::SimulatedBaseOptions options(std::uint64_t seed) {
    fastnav::host_sim::SimulatedBaseOptions o;
    o.model.seed = seed;
    return o;
  }
  fastnav::host_sim::World world_;
  fastnav::host_sim::SimulatedBase base_;
};

std::unique_ptr<fastnav::cli::SimulatedRobot> open_simulator(const fastnav::core::GridView& world,
                                                             const fastnav::core::GridFrame& frame,
                                                             const fastnav::core::Pose2& start, std::uint64_t seed) {
  using namespace fastnav;
  auto grid = std::make_unique<host_sim::WorldGrid>();
  if (grid->resize(world.width, world.height) != core::GridStatus::ok) return nullptr;
  for (std::int32_t y = 0; y < world.height; ++y)
    for (std::int32_t x = 0; x < world.width; ++x) grid->set({x, y}, world.at({x, y}));
  return std::make_unique<InProcessRobot>(host_sim::World(std::move(grid), frame), start, seed);
}


// ---------------------------------------------------------------------------------------
// The host bridge (issue #7): CAN links through ISO-TP for --robot and `fastnav bridge`,
// the bridge's endpoints and telemetry, and the telemetry reader. The posix devices are
// opened here; the relay, the segmentation and the telemetry codec are hal/bridge.

constexpr fastnav::hal::Micros kBridgeOpenTimeout = 3 * fastnav::hal::kMicrosPerSecond;

fastnav::bridge::CanStreamOptions can_stream_options(std::uint32_t tx, std::uint32_t rx, bool extended) {
  fastnav::bridge::CanStreamOptions o;
  o.tx_id = tx;
  o.rx_id = rx;
  o.extended = extended;
  o.isotp.block_size = 16;
  return o;
}

fastnav::bridge::LinkStats link_stats(const fastnav::bridge::CanByteStream& s) {
  const fastnav::bridge::CanStreamStats st = s.stats();
  fastnav::bridge::LinkStats l;
  l.frames_in = st.rx.frames;
  l.frames_out = st.tx.frames;
  l.messages_in = st.rx.messages;
  l.messages_out = st.tx.messages;
  l.dropped_messages = st.rx.dropped();
  l.duplicates = st.rx.duplicates;
  l.errors = st.bus_errors + st.failed_writes;
  l.error_frames = st.error_frames;
  return l;
}

/// Opens the CAN bus of a can: or udpcan: link endpoint, receiving only its RX id.
fastnav::posix::Result<std::unique_ptr<fastnav::hal::CanBus>> open_link_bus(const fastnav::bridge::LinkEndpoint& e) {
  using namespace fastnav;
  using R = posix::Result<std::unique_ptr<hal::CanBus>>;
  if (const auto* c = std::get_if<bridge::CanEndpoint>(&e)) {
    posix::SocketCanOptions o;
    o.filters = std::vector<hal::CanFilter>{hal::CanFilter::exact(c->rx_id, c->extended)};
    o.error_classes = posix::kAllCanErrors;
    auto bus = posix::SocketCanBus::open(c->interface, o);
    if (!bus) return R::failure(bus.error());
    return R::success(std::move(bus).value());
  }
  const auto& u = std::get<bridge::UdpCanEndpoint>(e);
  auto bus = posix::UdpCanBus::open(u.local_port, u.peer_port, std::vector<hal::CanFilter>{hal::CanFilter::exact(u.rx_id, u.extended)});
  if (!bus) return R::failure(bus.error());
  return R::success(std::move(bus).value());
}

bool is_can_link(const fastnav::bridge::LinkEndpoint& e) {
  return std::holds_alternative<fastnav::bridge::CanEndpoint>(e) || std::holds_alternative<fastnav::bridge::UdpCanEndpoint>(e);
}

/// Opens a CAN link endpoint as a byte stream (the bus inside).
fastnav::bridge::OpenedStream open_can_link(const fastnav::bridge::LinkEndpoint& e, const fastnav::hal::Clock& clock) {
  using namespace fastnav;
  auto bus = open_link_bus(e);
  if (!bus) return {nullptr, bus.error(), {}};
  bridge::CanStreamOptions o;
  if (const auto* c = std::get_if<bridge::CanEndpoint>(&e)) o = can_stream_options(c->tx_id, c->rx_id, c->extended);
  if (const auto* u = std::get_if<bridge::UdpCanEndpoint>(&e)) o = can_stream_options(u->tx_id, u->rx_id, u->extended);
  auto stream = std::make_unique<bridge::CanByteStream>(std::move(bus).value(), clock, o);
  const bridge::CanByteStream* raw = stream.get();
  return {std::move(stream), {}, [raw] { return link_stats(*raw); }};
}

/// `--robot can:IFACE[:TXID:RXID]` or `udpcan:...`: the Pioneer client over ISO-TP.
fastnav::cli::OpenedRobot open_pioneer_over_can(const std::string& text, const fastnav::cli::RobotChoice& choice,
                                                const fastnav::hal::Clock& clock) {
  using namespace fastnav;
  cli::OpenedRobot out;
  auto parsed = bridge::parse_link_endpoint(text);
  if (!parsed || !is_can_link(*parsed.value)) {
    out.error = parsed ? "robot address '" + text + "': not a CAN address" : parsed.error;
    out.bad_address = true;
    return out;
  }
  const bridge::LinkEndpoint where = *parsed.value;
  // A clear error now rather than five silent reconnects later.
  if (auto probe = open_link_bus(where); !probe) {
    out.error = probe.error();
    return out;
  }
  std::optional<pioneer::BaseConfig> config = linux_board::base_config(choice, out);
  if (!config) return out;
  auto last = std::make_shared<std::function<bridge::LinkStats()>>();
  pioneer::LinkOpener opener = [where, &clock, last]() -> pioneer::OpenedLink {
    bridge::OpenedStream s = open_can_link(where, clock);
    *last = s.stats;
    return {std::move(s.stream), s.error};
  };
  auto base = std::make_unique<pioneer::PioneerBase>(std::move(opener), clock, std::move(*config));
  pioneer::PioneerBase* raw = base.get();
  out.diagnostics = [raw, last] {
    const pioneer::BaseHealth h = raw->health();
    std::string d = "faults " + std::to_string(h.faults) + ", reconnects " + std::to_string(h.reconnects) +
                    ", bad checksums " + std::to_string(h.reader.bad_checksums);
    if (*last) {
      const bridge::LinkStats l = (*last)();
      d += ", CAN frames in " + std::to_string(l.frames_in) + " out " + std::to_string(l.frames_out) +
           ", messages dropped " + std::to_string(l.dropped_messages) + ", error frames " + std::to_string(l.error_frames);
    }
    if (!h.last_error.empty()) d += ", last error: " + h.last_error;
    return d;
  };
  linux_board::attach(out, std::move(base), choice);
  return out;
}

/// Whether an open failure of a serial device is worth retrying: a path that exists and is not
/// a character device (a regular file, a directory) will not become a serial port.
bool serial_error_is_permanent(const std::string& device) {
  struct stat st {};
  return ::stat(device.c_str(), &st) == 0 && !S_ISCHR(st.st_mode);
}

/// A relay endpoint from its address; listeners and ptys are opened here, at once. Without
/// `exit_on_loss` every endpoint waits for its peer (opened by the relay's thread, retrying)
/// and is reopened after a loss; with it, as before: opened at start, and only TCP comes back.
bool make_relay_endpoint(const std::string& text, const fastnav::hal::Clock& clock, bool exit_on_loss,
                         fastnav::bridge::RelayEndpoint& out, std::string& error, bool& bad_address) {
  using namespace fastnav;
  auto parsed = bridge::parse_link_endpoint(text);
  if (!parsed) {
    error = parsed.error;
    bad_address = true;
    return false;
  }
  const bridge::LinkEndpoint e = *parsed.value;
  out.name = text;
  out.reopen = !exit_on_loss;
  out.wait_at_start = !exit_on_loss;
  if (const auto* s = std::get_if<bridge::SerialEndpoint>(&e)) {
    if (!posix::is_supported_baud(s->baud)) {  // the port's own message, at once
      error = posix::open_serial(s->device, s->baud).error();
      return false;
    }
    out.open = [d = s->device, b = s->baud](hal::Micros) -> bridge::OpenedStream {
      auto port = posix::open_serial(d, b);
      if (!port) return {nullptr, port.error(), {}, serial_error_is_permanent(d)};
      return {std::move(port).value(), {}, {}};
    };
  } else if (const auto* t = std::get_if<bridge::TcpEndpoint>(&e)) {
    if (t->listen) {
      auto listener = posix::TcpListener::open(t->host, t->port);
      if (!listener) {
        error = listener.error();
        return false;
      }
      std::fprintf(stderr, "fastnav bridge: %s listening on tcp %s:%u\n", text.c_str(), t->host.c_str(),
                   unsigned{listener.value()->port()});
      std::shared_ptr<posix::TcpListener> l(std::move(listener).value());
      out.listener = true;
      out.wait_at_start = false;
      out.open = [l](hal::Micros timeout) -> bridge::OpenedStream { return {l->accept(timeout), {}, {}}; };
    } else {
      out.reopen = true;  // as it always did, --exit-on-loss or not
      out.open = [h = t->host, p = t->port](hal::Micros timeout) -> bridge::OpenedStream {
        auto connection = posix::connect_tcp(h, p, timeout);
        if (!connection) return {nullptr, connection.error(), {}};
        return {std::move(connection).value(), {}, {}};
      };
    }
  } else if (const auto* p = std::get_if<bridge::PtyEndpointAddress>(&e)) {
    auto pty = posix::PtyEndpoint::open(p->link);
    if (!pty) {
      error = pty.error();
      return false;
    }
    std::fprintf(stderr, "fastnav bridge: %s serving pty %s -> %s\n", text.c_str(), p->link.c_str(),
                 pty.value()->slave_path().c_str());
    out.wait_at_start = false;
    auto held = std::make_shared<std::unique_ptr<posix::PtyEndpoint>>(std::move(pty).value());
    out.open = [held, text, link = p->link](hal::Micros) -> bridge::OpenedStream {
      if (*held) return {std::move(*held), {}, {}};
      auto again = posix::PtyEndpoint::open(link);  // a new pty at the same link
      if (!again) return {nullptr, again.error(), {}};
      std::fprintf(stderr, "fastnav bridge: %s serving pty %s -> %s\n", text.c_str(), link.c_str(),
                   again.value()->slave_path().c_str());
      return {std::move(again).value(), {}, {}};
    };
  } else {
    if (exit_on_loss) {
      if (auto probe = open_link_bus(e); !probe) {  // the bus's own message, before the relay starts
        error = probe.error();
        return false;
      }
    } else if (std::holds_alternative<bridge::CanEndpoint>(e)) {
      if (auto can = posix::socketcan_available(); !can) {  // no AF_CAN: waiting would not help
        error = "can " + std::get<bridge::CanEndpoint>(e).interface + ": " + can.error();
        return false;
      }
    }
    out.open = [e, &clock](hal::Micros) { return open_can_link(e, clock); };
  }
  return true;
}

class HostBridge final : public fastnav::cli::BridgeSession {
 public:
  HostBridge(fastnav::bridge::RelayEndpoint a, fastnav::bridge::RelayEndpoint b,
             std::unique_ptr<fastnav::bridge::TelemetryPublisher> telemetry)
      : telemetry_(std::move(telemetry)), a_name_(a.name), b_name_(b.name) {
    fastnav::bridge::RelayOptions o;
    fastnav::bridge::TelemetryPublisher* t = telemetry_.get();
    if (t) o.tap = [t](std::span<const std::uint8_t> bytes, bool from_a) { t->feed(bytes, from_a); };
    o.log = [](const std::string& line) { std::fprintf(stderr, "fastnav bridge: %s\n", line.c_str()); };
    relay_ = std::make_unique<fastnav::bridge::Relay>(std::move(a), std::move(b), std::move(o));
  }
  bool start(std::string& error) {
    if (!relay_->start(kBridgeOpenTimeout)) {
      error = relay_->failure();
      return false;
    }
    if (telemetry_) telemetry_->start();
    return true;
  }
  fastnav::cli::BridgeStatus status() const override {
    const fastnav::bridge::RelayCounters c = relay_->counters();
    fastnav::cli::BridgeStatus s;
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
  static fastnav::cli::BridgeDirection direction(const fastnav::bridge::DirectionCounters& d) {
    return {d.bytes, d.chunks, d.drops, d.errors};
  }
  static fastnav::cli::BridgeEndpointStatus endpoint(const std::string& name, const fastnav::bridge::EndpointCounters& e) {
    fastnav::cli::BridgeEndpointStatus s;
    s.address = name;
    s.up = e.up;
    s.state = fastnav::bridge::to_string(e.state);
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

  std::unique_ptr<fastnav::bridge::TelemetryPublisher> telemetry_;
  std::string a_name_, b_name_;
  std::unique_ptr<fastnav::bridge::Relay> relay_;
};

/// The bridge's telemetry output from its address.
bool make_telemetry_output(const std::string& text, fastnav::bridge::TelemetryOutput& out, std::string& error,
                           bool& bad_address, const char* who = "fastnav bridge") {
  using namespace fastnav;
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
      error = bus.error();
      return false;
    }
    out.bus = std::move(bus).value();
    out.base_id = c->tx_id;
    out.extended = c->extended;
  } else if (const auto* u = std::get_if<bridge::UdpCanEndpoint>(&*parsed.value)) {
    auto bus = posix::UdpCanBus::open(u->local_port, u->peer_port, std::vector<hal::CanFilter>{});
    if (!bus) {
      error = bus.error();
      return false;
    }
    out.bus = std::move(bus).value();
    out.base_id = u->tx_id;
    out.extended = u->extended;
  } else {
    const auto& t = std::get<bridge::TcpEndpoint>(*parsed.value);
    auto listener = posix::TcpListener::open(t.host, t.port);
    if (!listener) {
      error = listener.error();
      return false;
    }
    std::fprintf(stderr, "%s: telemetry listening on tcp %s:%u\n", who, t.host.c_str(), unsigned{listener.value()->port()});
    std::shared_ptr<posix::TcpListener> l(std::move(listener).value());
    out.accept = [l](hal::Micros timeout) -> bridge::OpenedStream { return {l->accept(timeout), {}, {}}; };
  }
  return true;
}

fastnav::cli::OpenedBridge open_bridge(const fastnav::cli::BridgeRequest& r, const fastnav::hal::Clock& clock) {
  using namespace fastnav;
  cli::OpenedBridge out;
  bridge::RelayEndpoint a, b;
  if (!make_relay_endpoint(r.a, clock, r.exit_on_loss, a, out.error, out.bad_address)) return out;
  if (!make_relay_endpoint(r.b, clock, r.exit_on_loss, b, out.error, out.bad_address)) return out;
  std::unique_ptr<bridge::TelemetryPublisher> telemetry;
  if (!r.telemetry.empty()) {
    bridge::TelemetryOutput o;
    if (!make_telemetry_output(r.telemetry, o, out.error, out.bad_address)) return out;
    telemetry = std::make_unique<bridge::TelemetryPublisher>(
        std::move(o), clock, static_cast<hal::Micros>(1e6 / std::max(r.telemetry_hz, 0.1)));
  }
  auto session = std::make_unique<HostBridge>(std::move(a), std::move(b), std::move(telemetry));
  if (!session->start(out.error)) return out;
  out.session = std::move(session);
  return out;
}

/// `fastnav run --telemetry`: the bridge's publisher as the controller's telemetry sink,
/// sending the controller's own records (once each, or at `hz`).
fastnav::cli::OpenedTelemetrySink open_telemetry_sink(const fastnav::cli::TelemetrySinkRequest& r,
                                                       const fastnav::hal::Clock& clock) {
  using namespace fastnav;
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

class HostTelemetrySource final : public fastnav::cli::TelemetrySource {
 public:
  HostTelemetrySource(std::unique_ptr<fastnav::hal::CanBus> bus, std::unique_ptr<fastnav::hal::ByteStream> stream,
                      std::uint32_t base, bool extended)
      : stream_(std::move(stream)), bus_(std::move(bus)), decoder_(base, extended) {}
  fastnav::hal::IoStatus read(fastnav::cli::TelemetrySample& out, fastnav::hal::Micros timeout_us) override {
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
  fastnav::posix::MonotonicClock clock_;
  std::unique_ptr<fastnav::hal::ByteStream> stream_;  // under bus_ for a TCP source
  std::unique_ptr<fastnav::hal::CanBus> bus_;
  fastnav::bridge::TelemetryDecoder decoder_;
  std::string error_;
};

fastnav::cli::OpenedTelemetry open_telemetry(const std::string& text) {
  using namespace fastnav;
  cli::OpenedTelemetry out;
  auto parsed = bridge::parse_telemetry_endpoint(text, true);
  if (!parsed) {
    out.error = parsed.error;
    out.bad_address = true;
    return out;
  }
  const auto ids = [](std::uint32_t base, bool ext) {
    return std::vector<hal::CanFilter>{hal::CanFilter::exact(base, ext), hal::CanFilter::exact(base + 1, ext),
                                       hal::CanFilter::exact(base + 2, ext)};
  };
  if (const auto* c = std::get_if<bridge::CanEndpoint>(&*parsed.value)) {
    posix::SocketCanOptions o;
    o.filters = ids(c->tx_id, c->extended);
    auto bus = posix::SocketCanBus::open(c->interface, o);
    if (!bus) {
      out.error = bus.error();
      return out;
    }
    out.source = std::make_unique<HostTelemetrySource>(std::move(bus).value(), nullptr, c->tx_id, c->extended);
  } else if (const auto* u = std::get_if<bridge::UdpCanEndpoint>(&*parsed.value)) {
    auto bus = posix::UdpCanBus::open(u->local_port, u->peer_port, ids(u->tx_id, u->extended));
    if (!bus) {
      out.error = bus.error();
      return out;
    }
    out.source = std::make_unique<HostTelemetrySource>(std::move(bus).value(), nullptr, u->tx_id, u->extended);
  } else {
    const auto& t = std::get<bridge::TcpEndpoint>(*parsed.value);
    auto stream = posix::connect_tcp(t.host, t.port, kBridgeOpenTimeout);
    if (!stream) {
      out.error = stream.error();
      return out;
    }
    std::unique_ptr<hal::ByteStream> s = std::move(stream).value();
    auto bus = std::make_unique<bridge::StreamCanBus>(*s);
    out.source = std::make_unique<HostTelemetrySource>(std::move(bus), std::move(s), bridge::kDefaultTelemetryId, false);
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  static const fastnav::posix::MonotonicClock clock;
  fastnav::cli::Platform platform;
  platform.clock = &clock;
  platform.open_robot = [](const std::string& address, const fastnav::cli::RobotChoice& choice) {
    return open_pioneer(address, choice, clock);
  };
  platform.robot_model = [](const std::string& name) -> std::optional<fastnav::core::RobotDescription> {
    const fastnav::pioneer::RobotParams* p = fastnav::pioneer::find_model(name);
    if (p == nullptr) return std::nullopt;
    return p->robot;
  };
  platform.sleep = [](fastnav::hal::Micros us) { fastnav::posix::sleep_us(us); };
  platform.open_simulator = open_simulator;
  platform.open_bridge = [](const fastnav::cli::BridgeRequest& r) { return open_bridge(r, clock); };
  platform.open_telemetry = open_telemetry;
  platform.open_telemetry_sink = [](const fastnav::cli::TelemetrySinkRequest& r) { return open_telemetry_sink(r, clock); };
  platform.stderr_is_terminal = [] { return isatty(STDERR_FILENO) == 1; };
  return fastnav::cli::run(argc, argv, platform);
}
