#include "deadline.hpp"

#include <poll.h>

#include <cerrno>

#include "fastnav/posix/clock.hpp"

namespace fastnav::posix::detail {
namespace {

hal::Micros now_us() noexcept { return MonotonicClock{}.now_us(); }

}  // namespace

Deadline::Deadline(hal::Micros timeout_us) noexcept
    : due_us_(now_us() + (timeout_us > 0 ? timeout_us : 0)) {}

timespec Deadline::remaining() const noexcept {
  const hal::Micros left = due_us_ - now_us();
  if (left <= 0) return timespec{0, 0};
  return timespec{static_cast<time_t>(left / hal::kMicrosPerSecond),
                  static_cast<long>((left % hal::kMicrosPerSecond) * 1000)};
}

bool Deadline::expired() const noexcept { return now_us() >= due_us_; }

WaitOutcome wait_for(int fd, short events, const Deadline& deadline) noexcept {
  for (;;) {
    pollfd request{fd, events, 0};
    const timespec left = deadline.remaining();
    const int n = ::ppoll(&request, 1, &left, nullptr);
    if (n > 0) return WaitOutcome{Wait::ready, request.revents, 0};
    if (n == 0) return WaitOutcome{Wait::timeout, 0, 0};
    if (errno != EINTR) return WaitOutcome{Wait::failed, 0, errno};
  }
}

void sleep_until(const Deadline& deadline) noexcept {
  timespec left = deadline.remaining();
  while (left.tv_sec != 0 || left.tv_nsec != 0) {
    ::nanosleep(&left, nullptr);
    left = deadline.remaining();
  }
}

}  // namespace fastnav::posix::detail
