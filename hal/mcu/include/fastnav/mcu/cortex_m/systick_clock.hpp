#pragma once
// hal::Clock on the Armv7-M SysTick timer (ARM DDI 0403 B3.3), which every Cortex-M has. The
// 24-bit counter runs at the core clock over the longest whole number of milliseconds it holds
// (671 ms at 25 MHz, 99 ms at 168 MHz); its interrupt extends a 64-bit count of those periods,
// and a reading adds the microseconds into the current period from the counter. A long period
// means a late tick loses nothing (a 1 ms tick lost 13 % of the time on a loaded host's QEMU).
// At 2^63 us the count would wrap after 292,000 years: it never goes back in practice.
#include <cstdint>

#include "fastnav/hal/time.hpp"

namespace fastnav::mcu::cortex_m {

enum class ClockStart : std::uint8_t {
  ok,
  bad_frequency,  ///< the core clock is not a whole number of MHz, or a millisecond exceeds SysTick's 24 bits
};
constexpr const char* to_string(ClockStart s) noexcept {
  switch (s) {
    case ClockStart::ok: return "ok";
    case ClockStart::bad_frequency: return "bad_frequency";
  }
  return "?";
}

class SysTickClock final : public hal::Clock {
 public:
  /// Programs SysTick for periods of whole milliseconds of a `core_clock_hz` core clock (25 MHz on
  /// QEMU's mps2-an386, 168 MHz on an STM32F4). Needs 1 MHz <= core_clock_hz <= 16.7 GHz in whole
  /// MHz; otherwise returns bad_frequency and leaves SysTick as it was. O(1), allocates nothing.
  ClockStart start(std::uint32_t core_clock_hz) noexcept;

  /// Microseconds since start() (0 before it): never decreases, provided the SysTick interrupt is never held
  /// off for a whole period. O(1), allocates nothing; callable from any interrupt handler.
  hal::Micros now_us() const noexcept override;

  /// The length of one SysTick period (its interrupt's interval), after start(). O(1).
  std::uint32_t period_us() const noexcept { return period_us_; }

  /// The SysTick exception handler's body: one more period. O(1).
  void on_tick() noexcept { periods_ = periods_ + 1; }

 private:
  volatile std::uint64_t periods_ = 0;  // written by on_tick() only
  std::uint32_t cycles_per_us_ = 0;
  std::uint32_t period_us_ = 0;
  std::uint32_t reload_ = 0;  // cycles per period - 1
};

}  // namespace fastnav::mcu::cortex_m
