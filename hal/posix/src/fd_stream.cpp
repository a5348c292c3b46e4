#include "fastnav/posix/fd_stream.hpp"

#include <poll.h>
#include <unistd.h>

#include <cerrno>

#include "deadline.hpp"

namespace fastnav::posix {
namespace {

using hal::IoResult;
using hal::IoStatus;

// The errors that mean the other end is gone for good: a vanished tty (EIO, ENXIO, ENODEV),
// a closed pty master (EIO), a reset or dead TCP connection.
bool is_disconnect(int sys_errno) noexcept {
  switch (sys_errno) {
    case EIO:
    case ENXIO:
    case ENODEV:
    case EPIPE:
    case ECONNRESET:
    case ECONNABORTED:
    case ENOTCONN:
    case ESHUTDOWN:
    case ETIMEDOUT:
      return true;
    default:
      return false;
  }
}

bool is_would_block(int sys_errno) noexcept {
  return sys_errno == EAGAIN || sys_errno == EWOULDBLOCK;
}

constexpr short kHangupEvents = POLLHUP | POLLERR;

}  // namespace

FdStream::FdStream(int fd, int end_of_file_errno) noexcept
    : fd_(fd), end_of_file_errno_(end_of_file_errno) {}

FdStream::~FdStream() {
  if (fd_ >= 0) ::close(fd_);
}

long FdStream::write_some(const std::uint8_t* data, std::size_t size) noexcept {
  return ::write(fd_, data, size);
}

IoResult FdStream::mark_closed(std::size_t bytes, int sys_errno) noexcept {
  closed_errno_.store(sys_errno, std::memory_order_relaxed);
  closed_.store(true, std::memory_order_release);
  return IoResult{IoStatus::closed, bytes, sys_errno};
}

IoResult FdStream::closed_result() const noexcept {
  return IoResult{IoStatus::closed, 0, closed_errno_.load(std::memory_order_relaxed)};
}

IoResult FdStream::read(std::span<std::uint8_t> buffer, hal::Micros timeout_us) noexcept {
  if (closed_.load(std::memory_order_acquire)) return closed_result();
  if (fd_ < 0) return IoResult{IoStatus::error, 0, EBADF};
  if (buffer.empty()) return IoResult{IoStatus::ok, 0, 0};

  const detail::Deadline deadline(timeout_us);
  bool woke_by_hangup = false;
  for (;;) {
    const ssize_t n = ::read(fd_, buffer.data(), buffer.size());
    if (n > 0) return IoResult{IoStatus::ok, static_cast<std::size_t>(n), 0};
    // Ttys are opened with VMIN=1, so 0 is end of file (a hung-up tty), never "no data yet".
    if (n == 0) return mark_closed(0, end_of_file_errno_);
    const int sys_errno = errno;
    if (sys_errno == EINTR) continue;
    if (is_disconnect(sys_errno)) return mark_closed(0, sys_errno);
    if (!is_would_block(sys_errno)) return IoResult{IoStatus::error, 0, sys_errno};

    // A hang-up that still reads as "no data" would otherwise wake poll() forever.
    if (woke_by_hangup) return mark_closed(0, end_of_file_errno_);
    const detail::WaitOutcome ready = detail::wait_for(fd_, POLLIN, deadline);
    if (ready.wait == detail::Wait::timeout) return IoResult{IoStatus::timeout, 0, 0};
    if (ready.wait == detail::Wait::failed) return IoResult{IoStatus::error, 0, ready.sys_errno};
    if ((ready.revents & POLLNVAL) != 0) return IoResult{IoStatus::error, 0, EBADF};
    woke_by_hangup = (ready.revents & kHangupEvents) != 0 && (ready.revents & POLLIN) == 0;
  }
}

IoResult FdStream::write(std::span<const std::uint8_t> data, hal::Micros timeout_us) noexcept {
  if (closed_.load(std::memory_order_acquire)) return closed_result();
  if (fd_ < 0) return IoResult{IoStatus::error, 0, EBADF};

  const detail::Deadline deadline(timeout_us);
  std::size_t sent = 0;
  bool woke_by_hangup = false;
  while (sent < data.size()) {
    const long n = write_some(data.data() + sent, data.size() - sent);
    if (n > 0) {
      sent += static_cast<std::size_t>(n);
      continue;
    }
    const int sys_errno = n < 0 ? errno : EAGAIN;  // 0 bytes taken: treat as "no room yet"
    if (sys_errno == EINTR) continue;
    if (is_disconnect(sys_errno)) return mark_closed(sent, sys_errno);
    if (!is_would_block(sys_errno)) return IoResult{IoStatus::error, sent, sys_errno};

    if (woke_by_hangup) return mark_closed(sent, end_of_file_errno_);
    const detail::WaitOutcome ready = detail::wait_for(fd_, POLLOUT, deadline);
    if (ready.wait == detail::Wait::timeout) return IoResult{IoStatus::timeout, sent, 0};
    if (ready.wait == detail::Wait::failed) return IoResult{IoStatus::error, sent, ready.sys_errno};
    if ((ready.revents & POLLNVAL) != 0) return IoResult{IoStatus::error, sent, EBADF};
    woke_by_hangup = (ready.revents & kHangupEvents) != 0 && (ready.revents & POLLOUT) == 0;
  }
  return IoResult{IoStatus::ok, sent, 0};
}

}  // namespace fastnav::posix
