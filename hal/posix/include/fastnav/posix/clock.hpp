#pragma once
// Host time for the HAL: CLOCK_MONOTONIC, which NTP slews but never steps back.
#include "fastnav/hal/time.hpp"

namespace fastnav::posix {

class MonotonicClock final : public hal::Clock {
 public:
  /// Microseconds of CLOCK_MONOTONIC (epoch: boot). O(1), one vDSO call, never blocks.
  hal::Micros now_us() const noexcept override;
};

/// Sleeps at least `duration_us` (signals do not cut it short); returns at once if <= 0.
/// Blocks for `duration_us` plus the scheduler's latency.
void sleep_us(hal::Micros duration_us) noexcept;

}  // namespace fastnav::posix
