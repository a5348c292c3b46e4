// The --robot option: exact results for good input, exact messages for bad.
#include <catch2/catch.hpp>

#include "fastnav/posix/pty_endpoint.hpp"
#include "fastnav/posix/robot_address.hpp"
#include "fastnav/posix/tcp_listener.hpp"
#include "stream_helpers.hpp"

using namespace fastnav::posix;
using namespace fastnav::posix::test;

namespace {

RobotAddress parsed(std::string_view text) {
  auto result = parse_robot_address(text);
  INFO(result.error);
  REQUIRE(result.ok());
  return (*result.value);
}

std::string refusal(std::string_view text) {
  const auto result = parse_robot_address(text);
  REQUIRE_FALSE(result.ok());
  return result.error;
}

std::string message(std::string_view text, std::string_view reason) {
  return "robot address '" + std::string(text) + "': " + std::string(reason) +
         " (tcp:HOST:PORT or serial:DEVICE[@BAUD])";
}

}  // namespace

TEST_CASE("robot address: tcp forms", "[posix][address]") {
  CHECK(parsed("tcp:localhost:8101") == RobotAddress{TcpAddress{"localhost", 8101}});
  CHECK(parsed("tcp:192.168.0.10:1") == RobotAddress{TcpAddress{"192.168.0.10", 1}});
  CHECK(parsed("tcp:[::1]:65535") == RobotAddress{TcpAddress{"::1", 65535}});
  CHECK(parsed("tcp:robot.lan:08101") == RobotAddress{TcpAddress{"robot.lan", 8101}});
}

TEST_CASE("robot address: serial forms, 9600 baud by default", "[posix][address]") {
  CHECK(parsed("serial:/dev/ttyUSB0") == RobotAddress{SerialAddress{"/dev/ttyUSB0", 9600}});
  CHECK(parsed("serial:/dev/ttyS0@115200") == RobotAddress{SerialAddress{"/dev/ttyS0", 115200}});
  CHECK(parsed("serial:/tmp/robot-pty@38400") == RobotAddress{SerialAddress{"/tmp/robot-pty", 38400}});
}

TEST_CASE("robot address: malformed text is refused with the reason", "[posix][address]") {
  const auto [text, reason] = GENERATE(table<std::string, std::string>({
      {"", "empty"},
      {"localhost", "missing scheme"},
      {"udp:host:1", "unknown scheme 'udp'"},
      {"TCP:host:1", "unknown scheme 'TCP'"},
      {"tcp:", "missing host"},
      {"tcp:localhost", "missing port"},
      {"tcp:localhost:", "missing port"},
      {"tcp::8101", "missing host"},
      {"tcp:localhost:0", "port 0 out of range (1-65535)"},
      {"tcp:localhost:65536", "port 65536 out of range (1-65535)"},
      {"tcp:localhost:99999999999999", "port 99999999999999 out of range (1-65535)"},
      {"tcp:localhost:81o1", "port '81o1' is not a number"},
      {"tcp:localhost:-1", "port '-1' is not a number"},
      {"tcp:localhost: 8101", "port ' 8101' is not a number"},
      {"tcp:::1:8101", "an IPv6 host needs brackets, as [::1]"},
      {"tcp:[::1", "missing ']' after IPv6 host"},
      {"tcp:[::1]", "missing port"},
      {"tcp:[::1]8101", "missing port"},
      {"tcp:[]:8101", "missing host"},
      {"serial:", "missing device"},
      {"serial:@9600", "missing device"},
      {"serial:/dev/ttyS0@", "missing baud after '@'"},
      {"serial:/dev/ttyS0@fast", "baud 'fast' is not a number"},
      {"serial:/dev/ttyS0@12345", "unsupported baud 12345 (9600, 19200, 38400, 57600, 115200)"},
      {"serial:/dev/ttyS0@99999999999", "unsupported baud 99999999999 (9600, 19200, 38400, 57600, 115200)"},
  }));
  CAPTURE(text);
  CHECK(refusal(text) == message(text, reason));
}

TEST_CASE("robot address: to_string reads back as the same address", "[posix][address]") {
  for (const char* text : {"tcp:localhost:8101", "tcp:[::1]:8101", "serial:/dev/ttyUSB0@57600"}) {
    CHECK(to_string(parsed(text)) == text);
    CHECK(parsed(to_string(parsed(text))) == parsed(text));
  }
  CHECK(to_string(parsed("serial:/dev/ttyUSB0")) == "serial:/dev/ttyUSB0@9600");
}

TEST_CASE("robot address: open_robot_link opens either kind of link", "[posix][address]") {
  SECTION("tcp") {
    auto listener = TcpListener::open("127.0.0.1", 0);
    REQUIRE(listener.ok());
    const auto text = "tcp:127.0.0.1:" + std::to_string((*listener.value)->port());
    auto link = open_robot_link(parsed(text), kGenerous);
    INFO(link.error);
    REQUIRE(link.ok());
    auto robot = (*listener.value)->accept(kGenerous);
    REQUIRE(robot != nullptr);
    REQUIRE((*link.value)->write(bytes_of("SYNC0"), kGenerous).ok());
    CHECK(read_exactly(*robot, 5) == bytes_of("SYNC0"));
  }
  SECTION("serial") {
    auto pty = PtyEndpoint::open("");
    REQUIRE(pty.ok());
    auto link = open_robot_link(parsed("serial:" + (*pty.value)->slave_path() + "@19200"), kGenerous);
    INFO(link.error);
    REQUIRE(link.ok());
    REQUIRE((*pty.value)->write(bytes_of("SYNC1"), kGenerous).ok());
    CHECK(read_exactly(*(*link.value), 5) == bytes_of("SYNC1"));
  }
  SECTION("failures carry the opener's message") {
    const auto link = open_robot_link(parsed("serial:/dev/ttyUSB-fastnav-missing"), kGenerous);
    REQUIRE_FALSE(link.ok());
    CHECK(link.error == "serial /dev/ttyUSB-fastnav-missing: No such file or directory");
  }
}
