// The endpoint addresses of `fastnav bridge` and `fastnav telemetry`: every form, and the
// exact messages for malformed ones.
#include <catch2/catch.hpp>

#include "fastnav/bridge/endpoint.hpp"

using namespace fastnav::bridge;

TEST_CASE("endpoint: every link form parses to what it says") {
  CHECK(std::get<SerialEndpoint>(*parse_link_endpoint("serial:/dev/ttyUSB0").value) == SerialEndpoint{"/dev/ttyUSB0", 9600});
  CHECK(std::get<SerialEndpoint>(*parse_link_endpoint("serial:/dev/ttyS1@115200").value) == SerialEndpoint{"/dev/ttyS1", 115200});
  CHECK(std::get<TcpEndpoint>(*parse_link_endpoint("tcp:127.0.0.1:8101").value) == TcpEndpoint{"127.0.0.1", 8101, false});
  CHECK(std::get<TcpEndpoint>(*parse_link_endpoint("tcp-listen:[::1]:9000").value) == TcpEndpoint{"::1", 9000, true});
  CHECK(std::get<TcpEndpoint>(*parse_link_endpoint("tcp-listen:127.0.0.1:0").value).port == 0);  // the OS picks one
  CHECK(std::get<PtyEndpointAddress>(*parse_link_endpoint("pty:/tmp/robot").value) == PtyEndpointAddress{"/tmp/robot"});
  CHECK(std::get<CanEndpoint>(*parse_link_endpoint("can:vcan0").value) == CanEndpoint{"vcan0", 0x600, 0x601, false});
  CHECK(std::get<CanEndpoint>(*parse_link_endpoint("can:can1:0x601:1536").value) == CanEndpoint{"can1", 0x601, 0x600, false});
  CHECK(std::get<CanEndpoint>(*parse_link_endpoint("can:can1:0x18DA00F1:0x18DAF100").value) ==
        CanEndpoint{"can1", 0x18DA00F1, 0x18DAF100, true});
  CHECK(std::get<UdpCanEndpoint>(*parse_link_endpoint("udpcan:0:7001").value) == UdpCanEndpoint{0, 7001, 0x600, 0x601, false});
  CHECK(std::get<UdpCanEndpoint>(*parse_link_endpoint("udpcan:7001:7000:0x601:0x600").value) ==
        UdpCanEndpoint{7001, 7000, 0x601, 0x600, false});
}

TEST_CASE("endpoint: malformed link addresses give one line naming the address and the reason") {
  const std::string forms =
      " (serial:DEVICE[@BAUD], tcp:HOST:PORT, tcp-listen:HOST:PORT, pty:LINK, can:IFACE[:TXID:RXID], "
      "udpcan:LOCAL:PEER[:TXID:RXID])";
  const std::pair<const char*, const char*> cases[] = {
      {"", "empty"},
      {"vcan0", "missing scheme"},
      {"udp:1.2.3.4:5", "unknown scheme 'udp'"},
      {"serial:", "missing device"},
      {"serial:/dev/x@fast", "baud 'fast' is not a number of bits per second"},
      {"tcp:host", "missing port"},
      {"tcp::8101", "missing host"},
      {"tcp:h:99999", "port 99999 out of range (1-65535)"},
      {"tcp:h:0", "port 0 out of range (1-65535)"},
      {"tcp-listen:::1:80", "an IPv6 host needs brackets, as [::1]"},
      {"pty:", "missing the path of the link"},
      {"can:", "missing interface"},
      {"can:averyveryverylongname", "interface name longer than 15 characters"},
      {"can:vcan0:0x600", "give both ids, TXID:RXID, or none"},
      {"can:vcan0:0x600:0x600", "TXID and RXID must differ"},
      {"can:vcan0:0x600:zz", "CAN id 'zz' is not a number"},
      {"can:vcan0:0x20000000:1", "CAN id 0x20000000 is above 0x1FFFFFFF"},
      {"udpcan:7000", "needs LOCAL:PEER ports"},
      {"udpcan:7000:0", "port 0 out of range (1-65535)"},
  };
  for (const auto& [text, why] : cases) {
    const fastnav::hal::Result<LinkEndpoint> p = parse_link_endpoint(text);
    INFO(text);
    CHECK_FALSE(p);
    CHECK(p.error == "endpoint '" + std::string(text) + "': " + why + forms);
  }
}

TEST_CASE("endpoint: telemetry forms for the bridge and for a reader") {
  CHECK(std::get<CanEndpoint>(*parse_telemetry_endpoint("can:vcan0", false).value).tx_id == 0x6F0);
  CHECK(std::get<CanEndpoint>(*parse_telemetry_endpoint("can:vcan0:0x700", true).value).tx_id == 0x700);
  CHECK(std::get<CanEndpoint>(*parse_telemetry_endpoint("can:vcan0:0x7FE", true).value).extended);  // 0x7FE+2 needs 29 bits
  CHECK(std::get<UdpCanEndpoint>(*parse_telemetry_endpoint("udpcan:7100:7101", true).value).tx_id == 0x6F0);
  CHECK(std::get<TcpEndpoint>(*parse_telemetry_endpoint("tcp-listen:127.0.0.1:7200", false).value).listen);
  CHECK_FALSE(std::get<TcpEndpoint>(*parse_telemetry_endpoint("tcp:127.0.0.1:7200", true).value).listen);
  const fastnav::hal::Result<TelemetryEndpoint> wrong = parse_telemetry_endpoint("tcp:127.0.0.1:7200", false);
  CHECK(wrong.error ==
        "endpoint 'tcp:127.0.0.1:7200': unknown scheme 'tcp' (can:IFACE[:ID], udpcan:LOCAL:PEER[:ID], tcp-listen:HOST:PORT)");
  CHECK(wrong.kind == fastnav::hal::Failure::bad_input);  // a usage error, not a failure to retry
  CHECK(parse_telemetry_endpoint("can:vcan0:1:2", true).error ==
        "endpoint 'can:vcan0:1:2': too many fields (can:IFACE[:ID], udpcan:LOCAL:PEER[:ID], tcp:HOST:PORT)");
}
