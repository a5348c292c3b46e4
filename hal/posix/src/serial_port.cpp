#include "fastnav/posix/serial_port.hpp"

#include <fcntl.h>
#include <termios.h>

#include <algorithm>
#include <cerrno>
#include <utility>

#include "baud_list.hpp"
#include "errno_text.hpp"
#include "tty_raw.hpp"
#include "unique_fd.hpp"

namespace fastnav::posix {
namespace {

hal::Result<std::unique_ptr<SerialPort>> open_serial_unguarded(const std::string& path, int baud) {
  using R = hal::Result<std::unique_ptr<SerialPort>>;
  const std::string prefix = "serial " + path + ": ";
  const auto speed = detail::speed_for_baud(baud);
  if (!speed) {
    return R::failure(prefix + "unsupported baud " + std::to_string(baud) + " " +
                      detail::supported_bauds_text());
  }
  // O_NOCTTY: a robot port must never become our controlling terminal.
  detail::UniqueFd fd(::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC));
  if (!fd.valid()) return R::failure(prefix + detail::errno_text(errno));
  if (const int failed = detail::configure_raw_8n1(fd.get(), speed); failed != 0) {
    return R::failure(prefix + detail::errno_text(failed));
  }
  // Some USB adapters' drivers accept a speed they cannot do and keep the old one.
  termios applied{};
  if (::tcgetattr(fd.get(), &applied) != 0) return R::failure(prefix + detail::errno_text(errno));
  if (::cfgetospeed(&applied) != *speed) {
    return R::failure(prefix + "the driver did not take baud " + std::to_string(baud));
  }
  // Bytes that sat in the driver before we came are from another session.
  ::tcflush(fd.get(), TCIOFLUSH);
  return R::success(std::make_unique<SerialPort>(fd.release(), path, baud));
}

}  // namespace

namespace detail {

std::string supported_bauds_text() {
  std::string text = "(";
  for (const int baud : kSupportedBauds) {
    if (text.size() > 1) text += ", ";
    text += std::to_string(baud);
  }
  return text + ")";
}

}  // namespace detail

bool is_supported_baud(int baud) noexcept {
  return std::find(kSupportedBauds.begin(), kSupportedBauds.end(), baud) != kSupportedBauds.end();
}

SerialPort::SerialPort(int fd, std::string path, int baud) noexcept
    : FdStream(fd, EIO), path_(std::move(path)), baud_(baud) {}

void SerialPort::discard_input() noexcept { ::tcflush(native_handle(), TCIFLUSH); }

hal::Result<std::unique_ptr<SerialPort>> open_serial(const std::string& path, int baud) noexcept {
  try {
    return open_serial_unguarded(path, baud);
  } catch (...) {
    return hal::Result<std::unique_ptr<SerialPort>>::failure("out of memory");
  }
}

}  // namespace fastnav::posix
