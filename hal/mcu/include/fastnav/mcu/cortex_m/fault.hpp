#pragma once
// What a Cortex-M does when it faults, in parts the board composes in its fault vectors:
// record the fault where the next boot can read it (64 bytes of RAM that neither the startup
// nor a loader touches: the board's linker script must define `fastnav_persistent_record`
// there, outside every section; targets/cortex_m/mps2_an386.ld does), say the last words the
// firmware installed (e.g. a prepared Pioneer STOP written to the robot's UART by polling),
// then reset the system.
// Everything here runs in a fault or NMI handler: no interrupts, no clock, no heap.
#include <cstdint>

namespace fastnav::mcu::cortex_m {

enum class FaultKind : std::uint8_t {
  none,
  nmi,
  hard_fault,
  mem_manage,
  bus_fault,
  usage_fault,
  unexpected_interrupt,  ///< a vector nothing was installed for
  watchdog_warning,      ///< the watchdog's first expiry: the main loop stopped kicking it
};
constexpr const char* to_string(FaultKind k) noexcept {
  switch (k) {
    case FaultKind::none: return "none";
    case FaultKind::nmi: return "nmi";
    case FaultKind::hard_fault: return "hard_fault";
    case FaultKind::mem_manage: return "mem_manage";
    case FaultKind::bus_fault: return "bus_fault";
    case FaultKind::usage_fault: return "usage_fault";
    case FaultKind::unexpected_interrupt: return "unexpected_interrupt";
    case FaultKind::watchdog_warning: return "watchdog_warning";
  }
  return "?";
}

/// The registers the core stacked on exception entry (ARM DDI 0403 B1.5.6), in stack order.
struct ExceptionFrame {
  std::uint32_t r0, r1, r2, r3, r12, lr, pc, xpsr;
};

/// A fault as recorded: its kind, where it happened and the fault status registers
/// (ARM DDI 0403 B3.2.15-B3.2.18: CFSR, HFSR, MMFAR, BFAR).
struct FaultRecord {
  FaultKind kind = FaultKind::none;
  std::uint32_t pc = 0, lr = 0, xpsr = 0;
  std::uint32_t cfsr = 0, hfsr = 0, mmfar = 0, bfar = 0;
};

/// What begin_boot() found: how many boots since power-on (1 on a cold boot) and the fault
/// that ended the previous one (kind none after a power-on or a plain reset).
struct BootRecord {
  std::uint32_t boots = 0;
  FaultRecord previous_fault;
};

/// Counts this boot and takes the fault recorded before the reset. Call once, early in main.
/// O(1), allocates nothing.
BootRecord begin_boot() noexcept;

/// Stores the fault for the next boot (over any fault recorded since this one began) and
/// returns it. `frame` may be null (nothing stacked, or the stack pointer was bad). O(1).
const FaultRecord& record_fault(FaultKind kind, const ExceptionFrame* frame) noexcept;

/// Last words: run in the fault handler, with interrupts and the clock unusable. They may only
/// poll hardware, and must end (bound every wait).
using LastWords = void (*)() noexcept;
/// Installs the last words (nullptr: none). O(1).
void set_last_words(LastWords words) noexcept;
/// Runs them once; a fault inside them does not run them again. O(the words).
void say_last_words() noexcept;

/// Requests a system reset (AIRCR.SYSRESETREQ) and waits for it.
[[noreturn]] void system_reset() noexcept;

}  // namespace fastnav::mcu::cortex_m
