#pragma once
// A point on CLOCK_MONOTONIC a blocking call must return by, and the wait for a descriptor
// to become ready before it: every time-out in the posix backend goes through these two.
#include <ctime>

#include "fastnav/hal/time.hpp"

namespace fastnav::posix::detail {

class Deadline {
 public:
  /// `timeout_us` from now; <= 0 means already due (a poll).
  explicit Deadline(hal::Micros timeout_us) noexcept;
  /// Time left, never negative.
  timespec remaining() const noexcept;
  bool expired() const noexcept;

 private:
  hal::Micros due_us_;
};

enum class Wait { ready, timeout, failed };

struct WaitOutcome {
  Wait wait = Wait::timeout;
  short revents = 0;  ///< with ready: what poll reported (POLLIN/POLLOUT/POLLHUP/...)
  int sys_errno = 0;  ///< with failed
};

/// Waits until `fd` reports one of `events` (or a hang-up/error) or `deadline` passes;
/// signals do not end the wait early.
WaitOutcome wait_for(int fd, short events, const Deadline& deadline) noexcept;

/// Sleeps until `deadline`.
void sleep_until(const Deadline& deadline) noexcept;

}  // namespace fastnav::posix::detail
