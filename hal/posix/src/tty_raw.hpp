#pragma once
// Raw 8N1 termios for a tty, shared by the serial port and the pty's slave side.
#include <termios.h>

#include <optional>

namespace fastnav::posix::detail {

/// The termios speed constant for a supported baud, or nothing.
std::optional<speed_t> speed_for_baud(int baud) noexcept;

/// Raw mode, 8 data bits, no parity, 1 stop bit, no flow control, CLOCAL, receiver on;
/// VMIN=1/VTIME=0 so a non-blocking read says EAGAIN (not 0) when nothing is there.
/// `speed`: set both directions to it, or keep the current one. Returns 0 or the errno.
int configure_raw_8n1(int fd, std::optional<speed_t> speed) noexcept;

}  // namespace fastnav::posix::detail
