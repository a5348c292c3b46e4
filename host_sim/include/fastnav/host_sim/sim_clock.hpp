#pragma once
// A hal::Clock that the simulation advances: time passes only when the simulator says so, so
// a run is as fast as the CPU allows and the same on every run.
#include "fastnav/hal/time.hpp"

namespace fastnav::host_sim {

class SimClock final : public hal::Clock {
 public:
  /// Microseconds of simulated time. O(1).
  hal::Micros now_us() const noexcept override { return now_us_; }
  /// Moves time forward to `t_us`; an earlier time is ignored (a clock never steps back). O(1).
  void advance_to(hal::Micros t_us) noexcept {
    if (t_us > now_us_) now_us_ = t_us;
  }

 private:
  hal::Micros now_us_ = 0;
};

}  // namespace fastnav::host_sim
