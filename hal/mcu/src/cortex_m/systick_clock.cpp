#include "fastnav/mcu/cortex_m/systick_clock.hpp"

#include "fastnav/mcu/cortex_m/interrupts.hpp"

namespace fastnav::mcu::cortex_m {
namespace {

// SysTick and the SCB's interrupt control register (ARM DDI 0403 B3.3.2, B3.2.4).
struct SysTickRegisters {
  volatile std::uint32_t csr, rvr, cvr, calib;
};
SysTickRegisters& systick() noexcept { return *reinterpret_cast<SysTickRegisters*>(0xE000E010U); }
volatile std::uint32_t& icsr() noexcept { return *reinterpret_cast<volatile std::uint32_t*>(0xE000ED04U); }

constexpr std::uint32_t kCsrEnable = 1U << 0, kCsrTickInterrupt = 1U << 1, kCsrCoreClock = 1U << 2;
constexpr std::uint32_t kIcsrSysTickPending = 1U << 26;
constexpr std::uint32_t kMaxReload = 0x00FFFFFFU;
constexpr std::uint32_t kHzPerMhz = 1000000U;
constexpr std::uint32_t kMicrosPerMilli = 1000U;

}  // namespace

ClockStart SysTickClock::start(std::uint32_t core_clock_hz) noexcept {
  if (core_clock_hz < kHzPerMhz || core_clock_hz % kHzPerMhz != 0) return ClockStart::bad_frequency;
  const std::uint32_t cycles_per_ms = core_clock_hz / kMicrosPerMilli;
  if (cycles_per_ms - 1U > kMaxReload) return ClockStart::bad_frequency;
  // The longest whole number of milliseconds the 24-bit counter holds: 671 ms at 25 MHz,
  // 99 ms at 168 MHz. The interrupt may then be late (masked, or its emulator's timer behind)
  // by almost that long without a period being lost.
  const std::uint32_t ms_per_period = (kMaxReload + 1U) / cycles_per_ms;
  cycles_per_us_ = core_clock_hz / kHzPerMhz;
  period_us_ = ms_per_period * kMicrosPerMilli;
  reload_ = ms_per_period * cycles_per_ms - 1U;
  auto& st = systick();
  st.csr = 0;
  periods_ = 0;
  st.rvr = reload_;
  st.cvr = 0;  // any write clears the counter; it reloads on the next cycle
  st.csr = kCsrEnable | kCsrTickInterrupt | kCsrCoreClock;
  return ClockStart::ok;
}

hal::Micros SysTickClock::now_us() const noexcept {
  if (cycles_per_us_ == 0) return 0;  // not started: SysTick is not ours to read yet
  std::uint64_t periods = 0;
  std::uint32_t counter = 0;
  {
    const InterruptLock lock;
    periods = periods_;
    counter = systick().cvr;
    // Wrapped, but its interrupt has not run yet (we mask it, or a handler of higher priority
    // calls us): count that period here and read the counter again, after the wrap.
    if ((icsr() & kIcsrSysTickPending) != 0) {
      counter = systick().cvr;
      ++periods;
    }
  }
  // The counter runs reload_, ..., 1, 0: a period begins as it reaches 0 (when the interrupt
  // pends), so 0 is that period's first cycle and reload_ its second.
  const std::uint32_t cycles_into_period = counter == 0 ? 0 : reload_ + 1U - counter;
  return static_cast<hal::Micros>(periods * period_us_ + cycles_into_period / cycles_per_us_);
}

}  // namespace fastnav::mcu::cortex_m
