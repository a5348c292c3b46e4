#include "fastnav/posix/robot_address.hpp"

#include <charconv>
#include <utility>

#include "baud_list.hpp"
#include "fastnav/posix/serial_port.hpp"
#include "fastnav/posix/tcp_stream.hpp"

namespace fastnav::posix {
namespace {

using ParseResult = hal::Result<RobotAddress>;

constexpr std::string_view kTcpScheme = "tcp";
constexpr std::string_view kSerialScheme = "serial";
constexpr std::string_view kForms = " (tcp:HOST:PORT or serial:DEVICE[@BAUD])";

class Parser {
 public:
  explicit Parser(std::string_view text) : text_(text) {}

  ParseResult parse() const {
    if (text_.empty()) return fail("empty");
    const std::size_t colon = text_.find(':');
    if (colon == std::string_view::npos) return fail("missing scheme");
    const std::string_view scheme = text_.substr(0, colon);
    const std::string_view rest = text_.substr(colon + 1);
    if (scheme == kTcpScheme) return parse_tcp(rest);
    if (scheme == kSerialScheme) return parse_serial(rest);
    return fail("unknown scheme '" + std::string(scheme) + "'");
  }

 private:
  ParseResult parse_tcp(std::string_view rest) const {
    std::string_view host;
    std::string_view port_text;
    if (!rest.empty() && rest.front() == '[') {  // an IPv6 literal: [::1]:8101
      const std::size_t close = rest.find(']');
      if (close == std::string_view::npos) return fail("missing ']' after IPv6 host");
      host = rest.substr(1, close - 1);
      const std::string_view after = rest.substr(close + 1);
      if (after.empty() || after.front() != ':') return fail("missing port");
      port_text = after.substr(1);
    } else {
      const std::size_t colon = rest.rfind(':');
      if (colon == std::string_view::npos) return fail(rest.empty() ? "missing host" : "missing port");
      host = rest.substr(0, colon);
      port_text = rest.substr(colon + 1);
      if (host.find(':') != std::string_view::npos) return fail("an IPv6 host needs brackets, as [::1]");
    }
    if (host.empty()) return fail("missing host");
    if (port_text.empty()) return fail("missing port");
    unsigned value = 0;
    if (!parse_digits(port_text, value)) return fail("port '" + std::string(port_text) + "' is not a number");
    if (value == 0 || value > 65535) return fail("port " + std::string(port_text) + " out of range (1-65535)");
    return ParseResult::success(TcpAddress{std::string(host), static_cast<std::uint16_t>(value)});
  }

  ParseResult parse_serial(std::string_view rest) const {
    const std::size_t at = rest.rfind('@');
    const std::string_view device = rest.substr(0, at);
    if (device.empty()) return fail("missing device");
    if (at == std::string_view::npos) return ParseResult::success(SerialAddress{std::string(device)});
    const std::string_view baud_text = rest.substr(at + 1);
    if (baud_text.empty()) return fail("missing baud after '@'");
    unsigned value = 0;
    if (!parse_digits(baud_text, value)) return fail("baud '" + std::string(baud_text) + "' is not a number");
    if (value > 1000000 || !is_supported_baud(static_cast<int>(value))) {
      return fail("unsupported baud " + std::string(baud_text) + " " + detail::supported_bauds_text());
    }
    return ParseResult::success(SerialAddress{std::string(device), static_cast<int>(value)});
  }

  // Digits only (no sign, no spaces); an overflow reads as a huge value, never wraps.
  static bool parse_digits(std::string_view text, unsigned& value) {
    for (const char c : text) {
      if (c < '0' || c > '9') return false;
    }
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error == std::errc::result_out_of_range) value = ~0U;
    return end == text.data() + text.size() || error == std::errc::result_out_of_range;
  }

  ParseResult fail(const std::string& reason) const {
    return ParseResult::failure("robot address '" + std::string(text_) + "': " + reason + std::string(kForms));
  }

  std::string_view text_;
};

}  // namespace

hal::Result<RobotAddress> parse_robot_address(std::string_view text) noexcept {
  try {
    return Parser(text).parse();
  } catch (...) {
    return ParseResult::failure("out of memory");
  }
}

std::string to_string(const RobotAddress& address) noexcept {
  try {
    if (const auto* tcp = std::get_if<TcpAddress>(&address)) {
      const bool ipv6 = tcp->host.find(':') != std::string::npos;
      return "tcp:" + (ipv6 ? "[" + tcp->host + "]" : tcp->host) + ":" + std::to_string(tcp->port);
    }
    const auto& serial = std::get<SerialAddress>(address);
    return "serial:" + serial.device + "@" + std::to_string(serial.baud);
  } catch (...) {
    return {};
  }
}

hal::Result<std::unique_ptr<hal::ByteStream>> open_robot_link(const RobotAddress& address,
                                                         hal::Micros timeout_us) noexcept {
  using R = hal::Result<std::unique_ptr<hal::ByteStream>>;
  try {
    if (const auto* tcp = std::get_if<TcpAddress>(&address)) {
      auto opened = connect_tcp(tcp->host, tcp->port, timeout_us);
      if (!opened) return R::failure(opened.error);
      return R::success(std::move(*opened.value));
    }
    const auto& serial = std::get<SerialAddress>(address);
    auto opened = open_serial(serial.device, serial.baud);
    if (!opened) return R::failure(opened.error);
    return R::success(std::move(*opened.value));
  } catch (...) {
    return R::failure("out of memory");
  }
}

}  // namespace fastnav::posix
