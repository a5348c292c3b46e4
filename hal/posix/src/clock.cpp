#include "fastnav/posix/clock.hpp"

#include <ctime>

#include "deadline.hpp"

namespace fastnav::posix {

hal::Micros MonotonicClock::now_us() const noexcept {
  timespec t{};
  ::clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<hal::Micros>(t.tv_sec) * hal::kMicrosPerSecond + t.tv_nsec / 1000;
}

void sleep_us(hal::Micros duration_us) noexcept {
  if (duration_us <= 0) return;
  detail::sleep_until(detail::Deadline(duration_us));
}

}  // namespace fastnav::posix
