#pragma once
// The tool's `--robot` option: `tcp:HOST:PORT` or `serial:DEVICE[@BAUD]`, and opening it.
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <variant>

#include "fastnav/hal/byte_stream.hpp"
#include "fastnav/hal/time.hpp"
#include "fastnav/hal/result.hpp"

namespace fastnav::posix {

struct TcpAddress {
  std::string host;
  std::uint16_t port = 0;
  bool operator==(const TcpAddress&) const = default;
};

struct SerialAddress {
  static constexpr int kDefaultBaud = 9600;  ///< what a Pioneer boots at
  std::string device;
  int baud = kDefaultBaud;
  bool operator==(const SerialAddress&) const = default;
};

using RobotAddress = std::variant<TcpAddress, SerialAddress>;

/// Parses `tcp:HOST:PORT` (an IPv6 HOST in brackets: `tcp:[::1]:8101`) or
/// `serial:DEVICE[@BAUD]` (BAUD defaults to 9600 and must be a supported baud). O(length),
/// never blocks. Errors: "robot address 'TEXT': REASON (tcp:HOST:PORT or serial:DEVICE[@BAUD])".
hal::Result<RobotAddress> parse_robot_address(std::string_view text) noexcept;

/// The address in the form parse_robot_address reads (the baud always spelled out), for
/// logs. O(length); empty only if memory ran out.
std::string to_string(const RobotAddress& address) noexcept;

/// Opens the link: connect_tcp or open_serial. Blocks at most `timeout_us` connecting over
/// TCP (plus name resolution); a serial port opens at once. Errors as those two functions.
hal::Result<std::unique_ptr<hal::ByteStream>> open_robot_link(const RobotAddress& address,
                                                         hal::Micros timeout_us) noexcept;

}  // namespace fastnav::posix
