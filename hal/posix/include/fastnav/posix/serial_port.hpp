#pragma once
// A serial port through termios: raw 8N1, no flow control, CLOCAL (the Pioneer's DB-9 has
// no modem lines worth waiting for), non-blocking with poll()-based time-outs.
#include <array>
#include <memory>
#include <string>

#include "fastnav/posix/fd_stream.hpp"
#include "fastnav/hal/result.hpp"

namespace fastnav::posix {

/// The bauds a Pioneer controller speaks (HOSTBAUD 0..4).
inline constexpr std::array<int, 5> kSupportedBauds = {9600, 19200, 38400, 57600, 115200};

/// True if `baud` is one of kSupportedBauds. O(1).
bool is_supported_baud(int baud) noexcept;

class SerialPort final : public FdStream {
 public:
  /// Wraps an open, configured tty descriptor (use open_serial). Never blocks.
  SerialPort(int fd, std::string path, int baud) noexcept;

  /// Drops bytes received but not yet read (tcflush TCIFLUSH). Never blocks.
  void discard_input() noexcept override;

  /// The device path it was opened with.
  const std::string& path() const noexcept { return path_; }
  /// The configured baud.
  int baud() const noexcept { return baud_; }

 private:
  std::string path_;
  int baud_ = 0;
};

/// Opens `path` as a raw 8N1 port at `baud`, without flow control, and drops stale input.
/// Blocks only on open() and tcsetattr() (a tty driver, not the peer). Errors: an
/// unsupported baud, or the OS reason, as "serial PATH: REASON".
hal::Result<std::unique_ptr<SerialPort>> open_serial(const std::string& path, int baud) noexcept;

}  // namespace fastnav::posix
