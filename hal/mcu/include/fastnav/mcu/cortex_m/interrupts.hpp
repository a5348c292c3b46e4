#pragma once
// The Armv7-M core's interrupt controls every Cortex-M board shares (ARM DDI 0403, B3.4 NVIC,
// B1.4 PRIMASK): mask/unmask, enable an external interrupt, sleep until the next one.
// Inline and header-only: each is one or two instructions.
#include <cstdint>

namespace fastnav::mcu::cortex_m {

/// NVIC registers (ARM DDI 0403 B3.4.3): ISER0 enables external interrupts 0..31, IPR0 their
/// priorities (one byte each).
inline constexpr std::uintptr_t kNvicIser0 = 0xE000E100U;
inline constexpr std::uintptr_t kNvicIpr0 = 0xE000E400U;

/// Masks every configurable interrupt for its lifetime and restores the previous mask after, so
/// locks nest. Keep it short: the clock counts a SysTick wrap it missed only once.
class InterruptLock {
 public:
  InterruptLock() noexcept {
    asm volatile("mrs %0, primask\n\tcpsid i" : "=r"(saved_primask_)::"memory");
  }
  ~InterruptLock() { asm volatile("msr primask, %0" ::"r"(saved_primask_) : "memory"); }
  InterruptLock(const InterruptLock&) = delete;
  InterruptLock& operator=(const InterruptLock&) = delete;

 private:
  std::uint32_t saved_primask_ = 0;
};

/// Enables external interrupt `irq` (0..31, as the board numbers it) at `priority` (0 highest;
/// the top bits count, as many as the chip implements). O(1), allocates nothing.
inline void enable_irq(std::uint32_t irq, std::uint8_t priority) noexcept {
  reinterpret_cast<volatile std::uint8_t*>(kNvicIpr0)[irq] = priority;
  reinterpret_cast<volatile std::uint32_t*>(kNvicIser0)[irq / 32U] = 1U << (irq % 32U);
}

/// Sleeps until an interrupt is pending (returns at once if one already is). The caller must
/// have a periodic interrupt running (a board's wake-up tick) when it waits for a time-out.
inline void wait_for_interrupt() noexcept { asm volatile("dsb\n\twfi" ::: "memory"); }

}  // namespace fastnav::mcu::cortex_m
