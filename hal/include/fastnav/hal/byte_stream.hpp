#pragma once
// A bidirectional byte stream: a serial port, a TCP connection, a pty, an in-memory pipe.
// The robot protocols run over this and nothing else, so every transport is interchangeable.
#include <cstdint>
#include <span>

#include "fastnav/hal/io_result.hpp"
#include "fastnav/hal/time.hpp"

namespace fastnav::hal {

class ByteStream {
 public:
  virtual ~ByteStream() = default;

  /// Reads what is available, up to `buffer.size()` bytes, waiting at most `timeout_us` for
  /// the first byte (0 polls). ok with bytes >= 1, timeout with 0 bytes, closed once the peer
  /// is gone (and forever after). Never blocks past the time-out; allocates nothing.
  virtual IoResult read(std::span<std::uint8_t> buffer, Micros timeout_us) noexcept = 0;

  /// Writes all of `data`, waiting at most `timeout_us` in all for room. A partial write
  /// reports timeout with the bytes that went out. Allocates nothing.
  virtual IoResult write(std::span<const std::uint8_t> data, Micros timeout_us) noexcept = 0;

  /// Discards bytes received but not yet read (after a reconnect, stale SIPs). O(pending).
  virtual void discard_input() noexcept {}
};

}  // namespace fastnav::hal
