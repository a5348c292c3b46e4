#include "fastnav/bridge/endpoint.hpp"

#include <charconv>
#include <vector>

namespace fastnav::bridge {
namespace {

constexpr std::string_view kLinkForms =
    " (serial:DEVICE[@BAUD], tcp:HOST:PORT, tcp-listen:HOST:PORT, pty:LINK, can:IFACE[:TXID:RXID], "
    "udpcan:LOCAL:PEER[:TXID:RXID])";
constexpr std::string_view kBridgeTelemetryForms = " (can:IFACE[:ID], udpcan:LOCAL:PEER[:ID], tcp-listen:HOST:PORT)";
constexpr std::string_view kReaderTelemetryForms = " (can:IFACE[:ID], udpcan:LOCAL:PEER[:ID], tcp:HOST:PORT)";

std::vector<std::string_view> split(std::string_view s, char sep) {
  std::vector<std::string_view> out;
  for (;;) {
    const std::size_t at = s.find(sep);
    out.push_back(s.substr(0, at));
    if (at == std::string_view::npos) return out;
    s = s.substr(at + 1);
  }
}

bool parse_unsigned(std::string_view text, std::uint64_t& value) {
  int base = 10;
  if (text.size() > 2 && text[0] == '0' && (text[1] == 'x' || text[1] == 'X')) {
    text = text.substr(2);
    base = 16;
  }
  if (text.empty()) return false;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value, base);
  return ec == std::errc{} && end == text.data() + text.size();
}

class Parser {
 public:
  Parser(std::string_view text, std::string_view forms) : text_(text), forms_(forms) {}

  template <typename T>
  hal::Result<T> fail(const std::string& why) const {
    return hal::Result<T>::failure("endpoint '" + std::string(text_) + "': " + why + std::string(forms_), hal::Failure::bad_input);
  }

  bool port(std::string_view t, std::uint16_t& out, bool zero_ok, std::string& why) const {
    std::uint64_t v = 0;
    if (t.empty()) {
      why = "missing port";
      return false;
    }
    if (t.find_first_not_of("0123456789") != std::string_view::npos || !parse_unsigned(t, v)) {
      why = "port '" + std::string(t) + "' is not a number";
      return false;
    }
    if ((v == 0 && !zero_ok) || v > 65535) {
      why = "port " + std::string(t) + " out of range (1-65535)";
      return false;
    }
    out = static_cast<std::uint16_t>(v);
    return true;
  }

  bool can_id(std::string_view t, std::uint32_t& out, std::string& why) const {
    std::uint64_t v = 0;
    if (!parse_unsigned(t, v)) {
      why = "CAN id '" + std::string(t) + "' is not a number";
      return false;
    }
    if (v > 0x1FFFFFFFU) {
      why = "CAN id " + std::string(t) + " is above 0x1FFFFFFF";
      return false;
    }
    out = static_cast<std::uint32_t>(v);
    return true;
  }

  // HOST:PORT, the host maybe a bracketed IPv6 literal.
  bool host_port(std::string_view rest, TcpEndpoint& out, std::string& why) const {  // out.listen: port 0 picks one
    std::string_view host, port_text;
    if (!rest.empty() && rest.front() == '[') {
      const std::size_t close = rest.find(']');
      if (close == std::string_view::npos) {
        why = "missing ']' after IPv6 host";
        return false;
      }
      host = rest.substr(1, close - 1);
      const std::string_view after = rest.substr(close + 1);
      if (after.empty() || after.front() != ':') {
        why = "missing port";
        return false;
      }
      port_text = after.substr(1);
    } else {
      const std::size_t colon = rest.rfind(':');
      if (colon == std::string_view::npos) {
        why = rest.empty() ? "missing host" : "missing port";
        return false;
      }
      host = rest.substr(0, colon);
      port_text = rest.substr(colon + 1);
      if (host.find(':') != std::string_view::npos) {
        why = "an IPv6 host needs brackets, as [::1]";
        return false;
      }
    }
    if (host.empty()) {
      why = "missing host";
      return false;
    }
    out.host = std::string(host);
    return port(port_text, out.port, out.listen, why);
  }

  // IFACE[:A[:B]] for can, or LOCAL:PEER[:A[:B]] for udpcan; `ids` is how many ids may follow.
  template <typename E>
  bool ids(const std::vector<std::string_view>& parts, std::size_t first, std::size_t count, E& out,
           std::string& why) const {
    const std::size_t given = parts.size() - first;
    if (given != 0 && given != count) {
      why = count == 2 ? "give both ids, TXID:RXID, or none" : "too many fields";
      return false;
    }
    if (given == 0) return true;
    if (!can_id(parts[first], out.tx_id, why)) return false;
    if (count == 2 && !can_id(parts[first + 1], out.rx_id, why)) return false;
    if (count == 1) out.rx_id = out.tx_id;
    const bool ext_tx = out.tx_id > 0x7FF, ext_rx = out.rx_id > 0x7FF;
    if (count == 1 && out.tx_id + 2 > 0x1FFFFFFFU) {
      why = "telemetry id " + std::string(parts[first]) + " leaves no room for ID+1 and ID+2";
      return false;
    }
    if (count == 2 && out.tx_id == out.rx_id) {
      why = "TXID and RXID must differ";
      return false;
    }
    out.extended = ext_tx || ext_rx || (count == 1 && out.tx_id + 2 > 0x7FF);
    return true;
  }

  template <typename T>
  hal::Result<T> can(std::string_view rest, std::size_t id_count) const {
    const auto parts = split(rest, ':');
    std::string why;
    CanEndpoint e;
    e.interface = std::string(parts[0]);
    if (e.interface.empty()) return fail<T>("missing interface");
    if (e.interface.size() > 15) return fail<T>("interface name longer than 15 characters");
    if (id_count == 1) e.tx_id = e.rx_id = 0x6F0;
    if (!ids(parts, 1, id_count, e, why)) return fail<T>(why);
    return hal::Result<T>{T{e}, {}};
  }

  template <typename T>
  hal::Result<T> udpcan(std::string_view rest, std::size_t id_count) const {
    const auto parts = split(rest, ':');
    std::string why;
    UdpCanEndpoint e;
    if (parts.size() < 2) return fail<T>("needs LOCAL:PEER ports");
    if (!port(parts[0], e.local_port, true, why) || !port(parts[1], e.peer_port, false, why)) return fail<T>(why);
    if (id_count == 1) e.tx_id = e.rx_id = 0x6F0;
    if (!ids(parts, 2, id_count, e, why)) return fail<T>(why);
    return hal::Result<T>{T{e}, {}};
  }

  hal::Result<LinkEndpoint> link() const {
    using P = hal::Result<LinkEndpoint>;
    const std::size_t colon = text_.find(':');
    if (text_.empty()) return fail<LinkEndpoint>("empty");
    if (colon == std::string_view::npos) return fail<LinkEndpoint>("missing scheme");
    const std::string_view scheme = text_.substr(0, colon), rest = text_.substr(colon + 1);
    std::string why;
    if (scheme == "serial") {
      const std::size_t at = rest.rfind('@');
      SerialEndpoint s;
      s.device = std::string(rest.substr(0, at));
      if (s.device.empty()) return fail<LinkEndpoint>("missing device");
      if (at != std::string_view::npos) {
        std::uint64_t baud = 0;
        const std::string_view b = rest.substr(at + 1);
        if (b.empty() || b.find_first_not_of("0123456789") != std::string_view::npos || !parse_unsigned(b, baud) ||
            baud == 0 || baud > 4000000) {
          return fail<LinkEndpoint>("baud '" + std::string(b) + "' is not a number of bits per second");
        }
        s.baud = static_cast<int>(baud);
      }
      return P{LinkEndpoint{s}, {}};
    }
    if (scheme == "tcp" || scheme == "tcp-listen") {
      TcpEndpoint t;
      t.listen = scheme == "tcp-listen";
      if (!host_port(rest, t, why)) return fail<LinkEndpoint>(why);
      return P{LinkEndpoint{t}, {}};
    }
    if (scheme == "pty") {
      if (rest.empty()) return fail<LinkEndpoint>("missing the path of the link");
      return P{LinkEndpoint{PtyEndpointAddress{std::string(rest)}}, {}};
    }
    if (scheme == "can") return can<LinkEndpoint>(rest, 2);
    if (scheme == "udpcan") return udpcan<LinkEndpoint>(rest, 2);
    return fail<LinkEndpoint>("unknown scheme '" + std::string(scheme) + "'");
  }

  hal::Result<TelemetryEndpoint> telemetry(bool for_reader) const {
    using P = hal::Result<TelemetryEndpoint>;
    const std::size_t colon = text_.find(':');
    if (text_.empty()) return fail<TelemetryEndpoint>("empty");
    if (colon == std::string_view::npos) return fail<TelemetryEndpoint>("missing scheme");
    const std::string_view scheme = text_.substr(0, colon), rest = text_.substr(colon + 1);
    const std::string_view tcp_scheme = for_reader ? "tcp" : "tcp-listen";
    if (scheme == tcp_scheme) {
      TcpEndpoint t;
      t.listen = !for_reader;
      std::string why;
      if (!host_port(rest, t, why)) return fail<TelemetryEndpoint>(why);
      return P{TelemetryEndpoint{t}, {}};
    }
    if (scheme == "can") return can<TelemetryEndpoint>(rest, 1);
    if (scheme == "udpcan") return udpcan<TelemetryEndpoint>(rest, 1);
    return fail<TelemetryEndpoint>("unknown scheme '" + std::string(scheme) + "'");
  }

 private:
  std::string_view text_;
  std::string_view forms_;
};

}  // namespace

hal::Result<LinkEndpoint> parse_link_endpoint(std::string_view text) {
  try {
    return Parser(text, kLinkForms).link();
  } catch (...) {
    return {std::nullopt, "out of memory"};
  }
}

hal::Result<TelemetryEndpoint> parse_telemetry_endpoint(std::string_view text, bool for_reader) {
  try {
    return Parser(text, for_reader ? kReaderTelemetryForms : kBridgeTelemetryForms).telemetry(for_reader);
  } catch (...) {
    return {std::nullopt, "out of memory"};
  }
}

}  // namespace fastnav::bridge
