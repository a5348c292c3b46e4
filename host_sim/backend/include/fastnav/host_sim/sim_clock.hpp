#pragma once
// A hal::Clock that the simulation advances: time passes only when the simulator says so, so
// a run is as fast as the CPU allows and the same on every run.
#include <type_traits>

#include "fastnav/hal/time.hpp"
#include "fastnav/host_sim/model/sim_time.hpp"

namespace fastnav::host_sim {

// The model's times go to the HAL unchanged.
static_assert(std::is_same_v<Micros, hal::Micros>, "the model's time is the HAL's");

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
