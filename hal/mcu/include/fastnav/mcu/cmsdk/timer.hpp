#pragma once
// A CMSDK APB timer (ARM DDI 0479, 4.4) as a periodic interrupt: a 32-bit counter down from
// RELOAD at the APB clock, interrupting at each reload. The board runs one as its wake-up
// tick, so a wait that sleeps (wfi) until its deadline wakes at least once a period.
#include <cstdint>

#include "fastnav/hal/time.hpp"

namespace fastnav::mcu::cmsdk {

enum class TimerStart : std::uint8_t {
  ok,
  bad_period,  ///< zero, or more cycles than 32 bits hold
};
constexpr const char* to_string(TimerStart s) noexcept {
  switch (s) {
    case TimerStart::ok: return "ok";
    case TimerStart::bad_period: return "bad_period";
  }
  return "?";
}

class PeriodicTimer {
 public:
  explicit constexpr PeriodicTimer(std::uintptr_t base) noexcept : base_(base) {}

  /// Interrupts every `period_us` of an `apb_clock_hz` clock; on bad_period the timer is left
  /// stopped. O(1), allocates nothing.
  TimerStart start(std::uint32_t apb_clock_hz, hal::Micros period_us) noexcept;

  /// The timer vector's body: acknowledges the interrupt. O(1).
  void on_interrupt() noexcept;

 private:
  std::uintptr_t base_;
};

}  // namespace fastnav::mcu::cmsdk
