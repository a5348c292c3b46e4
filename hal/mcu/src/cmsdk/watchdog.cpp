#include "fastnav/mcu/cmsdk/watchdog.hpp"

namespace fastnav::mcu::cmsdk {
namespace {

// ARM DDI 0479 table 4-14 (offsets from the base): LOAD, VALUE, CONTROL, INTCLR, ... LOCK.
struct Registers {
  volatile std::uint32_t load, value, control, intclr, ris, mis;
};
constexpr std::uintptr_t kLockOffset = 0xC00;
constexpr std::uint32_t kUnlockKey = 0x1ACCE551U;
constexpr std::uint32_t kLockAny = 0;  // any other value locks
constexpr std::uint32_t kControlInterrupt = 1U << 0, kControlReset = 1U << 1;
constexpr std::uint64_t kMaxLoad = 0xFFFFFFFFU;
// Bounds timeout x clock to 64 bits for any 32-bit clock; far above what LOAD can count anyway.
constexpr hal::Micros kMaxTimeoutUs = hal::Micros{1} << 32;

}  // namespace

WatchdogStart Watchdog::start(hal::Micros timeout_us) noexcept {
  if (timeout_us <= 0 || timeout_us > kMaxTimeoutUs) return WatchdogStart::bad_timeout;
  const std::uint64_t ticks = static_cast<std::uint64_t>(timeout_us) * clock_hz_ / static_cast<std::uint64_t>(hal::kMicrosPerSecond);
  if (ticks == 0 || ticks > kMaxLoad) return WatchdogStart::bad_timeout;
  auto& r = *reinterpret_cast<Registers*>(base_);
  auto& lock = *reinterpret_cast<volatile std::uint32_t*>(base_ + kLockOffset);
  lock = kUnlockKey;
  r.load = static_cast<std::uint32_t>(ticks);
  r.intclr = 1;
  r.control = kControlInterrupt | kControlReset;  // the interrupt bit also starts the count
  lock = kLockAny;
  return WatchdogStart::ok;
}

void Watchdog::kick() noexcept {
  auto& lock = *reinterpret_cast<volatile std::uint32_t*>(base_ + kLockOffset);
  lock = kUnlockKey;
  reinterpret_cast<Registers*>(base_)->intclr = 1;
  lock = kLockAny;
}

}  // namespace fastnav::mcu::cmsdk
