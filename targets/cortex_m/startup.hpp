#pragma once
// What the startup code (startup.cpp) offers the image's main, and what it calls.
#include <cstdint>

#include "fastnav/mcu/cortex_m/fault.hpp"

/// The image's entry after reset; its return value is the semihosting exit status.
int fastnav_main() noexcept;

/// Every fault, NMI and unexpected interrupt ends here, with the frame the core stacked. The
/// startup's weak default records it, reports it through semihosting and exits 3; a board
/// defines its own (board/board.cpp: last words, then reset). Must not return.
extern "C" [[noreturn]] void fastnav_on_fault(fastnav::mcu::cortex_m::FaultKind kind,
                                             const fastnav::mcu::cortex_m::ExceptionFrame* frame) noexcept;

namespace fastnav::cortex_m {

inline constexpr std::uint32_t kStackPaint = 0xDEADBEEFU;

/// RAM as linked (mps2_an386.ld), and the stack's high-water mark so far (painted at reset).
struct RamFigures {
  std::uint32_t data_bytes;
  std::uint32_t bss_bytes;
  std::uint32_t stack_bytes;       ///< reserved
  std::uint32_t stack_used_bytes;  ///< touched since reset
  std::uint32_t total_bytes;       ///< from the start of RAM to the top of the stack, alignment gaps included
};
RamFigures ram_figures() noexcept;

}  // namespace fastnav::cortex_m
