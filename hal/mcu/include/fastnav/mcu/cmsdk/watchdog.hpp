#pragma once
// The Arm CMSDK APB watchdog (ARM DDI 0479, 4.5; the SP805 programmer's model): a 32-bit
// counter that counts down from LOAD at the watchdog clock. The first time it reaches zero it
// raises its interrupt and reloads; if the interrupt is still set the second time, it resets
// the system. Kicking clears the interrupt and reloads. start(timeout) loads the time-out: the
// interrupt comes `timeout` after the last kick (on mps2-an386 it is the NMI), and its handler
// stops the robot and resets; if that handler wedges, the watchdog itself resets the system
// another `timeout` later. Writes are locked except while the driver writes.
#include <cstdint>

#include "fastnav/hal/time.hpp"

namespace fastnav::mcu::cmsdk {

enum class WatchdogStart : std::uint8_t {
  ok,
  bad_timeout,  ///< under one watchdog clock cycle, or over 2^32 of them (171 s at 25 MHz)
};
constexpr const char* to_string(WatchdogStart s) noexcept {
  switch (s) {
    case WatchdogStart::ok: return "ok";
    case WatchdogStart::bad_timeout: return "bad_timeout";
  }
  return "?";
}

class Watchdog {
 public:
  constexpr Watchdog(std::uintptr_t base, std::uint32_t clock_hz) noexcept : base_(base), clock_hz_(clock_hz) {}

  /// Arms the watchdog: its interrupt `timeout_us` after the last kick(), the system reset
  /// `timeout_us` after that. On bad_timeout nothing changes. Once started it cannot be
  /// stopped but by a reset (a hung loop must not be able to). O(1), allocates nothing.
  WatchdogStart start(hal::Micros timeout_us) noexcept;

  /// Restarts the count (and clears a warning). O(1), allocates nothing.
  void kick() noexcept;

 private:
  std::uintptr_t base_;
  std::uint32_t clock_hz_;
};

}  // namespace fastnav::mcu::cmsdk
