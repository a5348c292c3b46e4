#include "fastnav/mcu/cmsdk/timer.hpp"

namespace fastnav::mcu::cmsdk {
namespace {

// ARM DDI 0479 table 4-11: CTRL, VALUE, RELOAD, INTSTATUS (read) / INTCLEAR (write).
struct Registers {
  volatile std::uint32_t ctrl, value, reload, intstatus;
};
constexpr std::uint32_t kCtrlEnable = 1U << 0, kCtrlInterrupt = 1U << 3;
constexpr std::uint32_t kIntClear = 1U << 0;
constexpr std::uint64_t kMaxCycles = 0xFFFFFFFFU;
// Bounds period x clock to 64 bits for any 32-bit clock; far above what RELOAD can count anyway.
constexpr hal::Micros kMaxPeriodUs = hal::Micros{1} << 32;

}  // namespace

TimerStart PeriodicTimer::start(std::uint32_t apb_clock_hz, hal::Micros period_us) noexcept {
  auto& r = *reinterpret_cast<Registers*>(base_);
  r.ctrl = 0;
  if (period_us <= 0 || period_us > kMaxPeriodUs) return TimerStart::bad_period;
  const std::uint64_t cycles = static_cast<std::uint64_t>(period_us) * apb_clock_hz / static_cast<std::uint64_t>(hal::kMicrosPerSecond);
  if (cycles == 0 || cycles - 1 > kMaxCycles) return TimerStart::bad_period;
  r.reload = static_cast<std::uint32_t>(cycles - 1);
  r.value = static_cast<std::uint32_t>(cycles - 1);
  r.intstatus = kIntClear;
  r.ctrl = kCtrlEnable | kCtrlInterrupt;
  return TimerStart::ok;
}

void PeriodicTimer::on_interrupt() noexcept { reinterpret_cast<Registers*>(base_)->intstatus = kIntClear; }

}  // namespace fastnav::mcu::cmsdk
