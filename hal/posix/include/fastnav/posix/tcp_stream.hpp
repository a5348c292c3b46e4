#pragma once
// A TCP connection as a byte stream: the link to MobileSim/AMRISim (port 8101) or to the
// robot emulator. Nagle is off, since the protocol sends small packets that must go at once.
#include <cstdint>
#include <memory>
#include <string>

#include "fastnav/hal/time.hpp"
#include "fastnav/posix/fd_stream.hpp"
#include "fastnav/hal/result.hpp"

namespace fastnav::posix {

/// The port MobileSim and AMRISim listen on.
inline constexpr std::uint16_t kSimulatorPort = 8101;

class TcpStream final : public FdStream {
 public:
  /// Takes ownership of a connected, non-blocking socket. Never blocks.
  explicit TcpStream(int fd) noexcept;

  /// Reads and drops whatever has already arrived. Never blocks; O(pending).
  void discard_input() noexcept override;

 protected:
  long write_some(const std::uint8_t* data, std::size_t size) noexcept override;
};

/// Connects to `host`:`port` (a name or a numeric IPv4/IPv6 address), trying each resolved
/// address in turn, with TCP_NODELAY set. Blocks at most `timeout_us` for the connection,
/// plus however long name resolution takes (getaddrinfo has no time-out; numeric addresses
/// resolve at once). Errors: "tcp HOST:PORT: REASON" (Connection refused, timed out, ...).
hal::Result<std::unique_ptr<TcpStream>> connect_tcp(const std::string& host, std::uint16_t port,
                                               hal::Micros timeout_us) noexcept;

}  // namespace fastnav::posix
