#pragma once
// A hal::ByteStream over one non-blocking file descriptor (tty, pty master or socket): the
// poll()-based time-outs and the hang-up rules live here once for every posix transport.
// One thread may read while another writes; two concurrent readers (or writers) may not.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <span>

#include "fastnav/hal/byte_stream.hpp"

namespace fastnav::posix {

class FdStream : public hal::ByteStream {
 public:
  /// Takes ownership of `fd`, which must be non-blocking. `end_of_file_errno` is the errno
  /// a read reports when the descriptor reads end of file: 0 for a socket's orderly close,
  /// EIO for a tty (a hung-up tty, e.g. an unplugged adapter, reads end of file). Never blocks.
  explicit FdStream(int fd, int end_of_file_errno = 0) noexcept;
  /// Closes the descriptor. Blocks only where the kernel does: closing a serial port first
  /// sends the output still queued (without flow control, at most that queue at the baud).
  ~FdStream() override;

  FdStream(const FdStream&) = delete;
  FdStream& operator=(const FdStream&) = delete;

  /// See hal::ByteStream::read. Blocks at most `timeout_us`. A zero-length read or write
  /// returns ok with 0 bytes; EINTR is retried; EIO/ENXIO/EPIPE/ECONNRESET, end of file and
  /// a hang-up give closed (with the errno, or end_of_file_errno), for good.
  hal::IoResult read(std::span<std::uint8_t> buffer, hal::Micros timeout_us) noexcept override;
  /// See hal::ByteStream::write: all of `data`, or timeout with the bytes that went out.
  /// Blocks at most `timeout_us` in all.
  hal::IoResult write(std::span<const std::uint8_t> data, hal::Micros timeout_us) noexcept override;

  /// True once a read or write has seen the peer or the device go away.
  bool closed() const noexcept { return closed_.load(std::memory_order_relaxed); }
  /// The descriptor, for a caller's own poll() over several streams; still owned by this.
  int native_handle() const noexcept { return fd_; }

 protected:
  /// One write attempt, as ::write (sockets override it to avoid SIGPIPE).
  virtual long write_some(const std::uint8_t* data, std::size_t size) noexcept;

 private:
  hal::IoResult mark_closed(std::size_t bytes, int sys_errno) noexcept;
  hal::IoResult closed_result() const noexcept;

  int fd_ = -1;
  int end_of_file_errno_ = 0;
  // Shared by the reading and the writing side.
  std::atomic<bool> closed_{false};
  std::atomic<int> closed_errno_{0};
};

}  // namespace fastnav::posix
