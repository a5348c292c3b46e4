#pragma once
// A listening TCP socket, for the robot emulator's side of a TCP link.
#include <cstdint>
#include <memory>
#include <string>

#include "fastnav/hal/time.hpp"
#include "fastnav/hal/result.hpp"
#include "fastnav/posix/tcp_stream.hpp"

namespace fastnav::posix {

class TcpListener {
 public:
  /// Binds `bind_host` (empty: every interface) at `port` (0: a free port the OS picks) with
  /// SO_REUSEADDR and listens. Blocks only on name resolution. Errors: "tcp listen HOST:PORT:
  /// REASON" (Address already in use, ...).
  static hal::Result<std::unique_ptr<TcpListener>> open(const std::string& bind_host,
                                                   std::uint16_t port) noexcept;

  /// Takes ownership of a bound, listening, non-blocking socket (use open). Never blocks.
  TcpListener(int fd, std::uint16_t port) noexcept;
  /// Stops listening. Never blocks.
  ~TcpListener();
  TcpListener(const TcpListener&) = delete;
  TcpListener& operator=(const TcpListener&) = delete;

  /// The port it listens on (the one the OS picked, if opened with 0). O(1).
  std::uint16_t port() const noexcept { return port_; }

  /// The next connection (TCP_NODELAY set), or nullptr if none arrived within `timeout_us`
  /// (0 polls). Blocks at most `timeout_us`. On an accept failure (out of descriptors, ...)
  /// it waits out the time-out and returns nullptr, so a caller's loop never spins.
  std::unique_ptr<TcpStream> accept(hal::Micros timeout_us) noexcept;

 private:
  int fd_ = -1;
  std::uint16_t port_ = 0;
};

}  // namespace fastnav::posix
