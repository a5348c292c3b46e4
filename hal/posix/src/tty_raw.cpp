#include "tty_raw.hpp"

#include <cerrno>

namespace fastnav::posix::detail {

std::optional<speed_t> speed_for_baud(int baud) noexcept {
  switch (baud) {
    case 9600: return B9600;
    case 19200: return B19200;
    case 38400: return B38400;
    case 57600: return B57600;
    case 115200: return B115200;
    default: return std::nullopt;
  }
}

int configure_raw_8n1(int fd, std::optional<speed_t> speed) noexcept {
  termios tio{};
  if (::tcgetattr(fd, &tio) != 0) return errno;
  ::cfmakeraw(&tio);  // no echo, no line editing, no CR/LF translation, 8 bits, no parity
  tio.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | PARENB | CRTSCTS | CSIZE);
  tio.c_cflag |= CS8 | CLOCAL | CREAD;
  tio.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY);
  tio.c_cc[VMIN] = 1;
  tio.c_cc[VTIME] = 0;
  if (speed && (::cfsetispeed(&tio, *speed) != 0 || ::cfsetospeed(&tio, *speed) != 0)) {
    return errno;
  }
  if (::tcsetattr(fd, TCSANOW, &tio) != 0) return errno;
  return 0;
}

}  // namespace fastnav::posix::detail
