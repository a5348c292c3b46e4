#pragma once
// Monotonic time for the HAL: microseconds since an arbitrary epoch, never stepping back.
#include <cstdint>

namespace fastnav::hal {

using Micros = std::int64_t;

inline constexpr Micros kMicrosPerMilli = 1000;
inline constexpr Micros kMicrosPerSecond = 1000000;

/// A monotonic clock. The posix backend reads CLOCK_MONOTONIC; simulators advance their own.
class Clock {
 public:
  virtual ~Clock() = default;
  /// Microseconds since the clock's epoch. O(1), allocates nothing, never decreases.
  virtual Micros now_us() const noexcept = 0;
};

}  // namespace fastnav::hal
