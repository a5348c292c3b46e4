#pragma once
// The endpoint addresses of `fastnav bridge` and `fastnav telemetry`, parsed (opening them is
// the composition root's work, with the posix backends). Pure code; errors are values:
// "endpoint 'TEXT': REASON (FORMS)".
//
// Link endpoints (--a, --b):
//   serial:DEVICE[@BAUD]           a serial port, raw 8N1 (BAUD default 9600)
//   tcp:HOST:PORT                  connect; reconnects after the connection drops
//   tcp-listen:HOST:PORT           listen; one client at a time, the next after it leaves
//   pty:LINK                       a new pty, its slave linked at LINK (a "serial port" for a program)
//   can:IFACE[:TXID:RXID]          ISO-TP over SocketCAN (TXID 0x600, RXID 0x601 by default)
//   udpcan:LOCAL:PEER[:TXID:RXID]  the same over the UDP stand-in for vcan (127.0.0.1 ports)
// An id above 0x7FF is a 29-bit one; ids are hex (0x...) or decimal.
// Telemetry endpoints (--telemetry of the bridge; --from of the reader):
//   can:IFACE[:ID] | udpcan:LOCAL:PEER[:ID]   the three frames on ID, ID+1, ID+2 (0x6F0)
//   tcp-listen:HOST:PORT (the bridge serves) | tcp:HOST:PORT (a reader connects): the same
//   frames as 16-byte SocketCAN records
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>

#include "fastnav/hal/result.hpp"

namespace fastnav::bridge {

struct SerialEndpoint {
  std::string device;
  int baud = 9600;
  bool operator==(const SerialEndpoint&) const = default;
};
struct TcpEndpoint {
  std::string host;
  std::uint16_t port = 0;
  bool listen = false;
  bool operator==(const TcpEndpoint&) const = default;
};
struct PtyEndpointAddress {
  std::string link;
  bool operator==(const PtyEndpointAddress&) const = default;
};
struct CanEndpoint {
  std::string interface;
  std::uint32_t tx_id = 0x600, rx_id = 0x601;  ///< for telemetry: tx_id is the base id
  bool extended = false;
  bool operator==(const CanEndpoint&) const = default;
};
struct UdpCanEndpoint {
  std::uint16_t local_port = 0, peer_port = 0;
  std::uint32_t tx_id = 0x600, rx_id = 0x601;
  bool extended = false;
  bool operator==(const UdpCanEndpoint&) const = default;
};

using LinkEndpoint = std::variant<SerialEndpoint, TcpEndpoint, PtyEndpointAddress, CanEndpoint, UdpCanEndpoint>;
using TelemetryEndpoint = std::variant<TcpEndpoint, CanEndpoint, UdpCanEndpoint>;

/// A link endpoint (--a/--b); a malformed one is a Failure::bad_input. O(length).
hal::Result<LinkEndpoint> parse_link_endpoint(std::string_view text);
/// A telemetry endpoint: `for_reader` takes tcp:HOST:PORT, the bridge tcp-listen:HOST:PORT.
hal::Result<TelemetryEndpoint> parse_telemetry_endpoint(std::string_view text, bool for_reader);

}  // namespace fastnav::bridge
