// Reset and exception handling of the image: the vector table (initial stack pointer, the
// system exceptions, the 32 external interrupts of mps2-an386), and a reset handler that turns
// the FPU on, copies .data from flash, zeroes .bss, paints the stack (so the image can report
// its high-water mark), runs the static constructors and calls fastnav_main. Symbols come from
// mps2_an386.ld.
// Every handler is a weak name an image may define (board/board.cpp does); faults and
// interrupts nobody installed end in fastnav_on_fault, whose default reports and exits.
#include <cstdint>

#include "fastnav/mcu/cortex_m/fault.hpp"
#include "semihosting.hpp"
#include "startup.hpp"

using fastnav::mcu::cortex_m::ExceptionFrame;
using fastnav::mcu::cortex_m::FaultKind;

extern "C" {
extern std::uint32_t __data_start, __data_end, __data_load, __bss_start, __bss_end, __stack_bottom, __stack_top;
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();
[[noreturn]] void fastnav_reset() noexcept;

// Fault entries: each passes its kind and the stacked frame (from the stack the exception
// used, EXC_RETURN bit 2) to fastnav_on_fault.
#define FASTNAV_FAULT_ENTRY(name, kind)                                                     \
  [[gnu::naked]] void name() {                                                              \
    asm volatile("movs r0, %0\n\ttst lr, #4\n\tite eq\n\tmrseq r1, msp\n\tmrsne r1, psp\n\t" \
                 "b fastnav_on_fault" ::"i"(static_cast<int>(kind)));                       \
  }
FASTNAV_FAULT_ENTRY(fastnav_entry_nmi, FaultKind::nmi)
FASTNAV_FAULT_ENTRY(fastnav_entry_hard_fault, FaultKind::hard_fault)
FASTNAV_FAULT_ENTRY(fastnav_entry_mem_manage, FaultKind::mem_manage)
FASTNAV_FAULT_ENTRY(fastnav_entry_bus_fault, FaultKind::bus_fault)
FASTNAV_FAULT_ENTRY(fastnav_entry_usage_fault, FaultKind::usage_fault)
FASTNAV_FAULT_ENTRY(fastnav_entry_unexpected, FaultKind::unexpected_interrupt)
#undef FASTNAV_FAULT_ENTRY

// The handlers an image may define; until it does, the vector is unexpected.
#define FASTNAV_WEAK_HANDLER(name) void name() noexcept __attribute__((weak, alias("fastnav_entry_unexpected")));
FASTNAV_WEAK_HANDLER(fastnav_isr_svcall)
FASTNAV_WEAK_HANDLER(fastnav_isr_pendsv)
FASTNAV_WEAK_HANDLER(fastnav_isr_systick)
// mps2-an386's external interrupts (QEMU hw/arm/mps2.c; AN386 table 4-2).
FASTNAV_WEAK_HANDLER(fastnav_isr_uart0_rx)
FASTNAV_WEAK_HANDLER(fastnav_isr_uart0_tx)
FASTNAV_WEAK_HANDLER(fastnav_isr_uart1_rx)
FASTNAV_WEAK_HANDLER(fastnav_isr_uart1_tx)
FASTNAV_WEAK_HANDLER(fastnav_isr_uart2_rx)
FASTNAV_WEAK_HANDLER(fastnav_isr_uart2_tx)
FASTNAV_WEAK_HANDLER(fastnav_isr_timer0)
FASTNAV_WEAK_HANDLER(fastnav_isr_timer1)
FASTNAV_WEAK_HANDLER(fastnav_isr_dualtimer)
FASTNAV_WEAK_HANDLER(fastnav_isr_uart_overflow)
#undef FASTNAV_WEAK_HANDLER
}

namespace {

using Handler = void (*)();
constexpr int kExternalInterrupts = 32;  // QEMU's mps2-an386 NVIC: num-irq 32

struct VectorTable {
  const void* initial_stack;
  Handler system[15];
  Handler external[kExternalInterrupts];
};

constexpr VectorTable make_vectors() {
  VectorTable t{&__stack_top,
                {fastnav_reset, fastnav_entry_nmi, fastnav_entry_hard_fault, fastnav_entry_mem_manage,
                 fastnav_entry_bus_fault, fastnav_entry_usage_fault, nullptr, nullptr, nullptr, nullptr,
                 fastnav_isr_svcall, fastnav_entry_unexpected, nullptr, fastnav_isr_pendsv, fastnav_isr_systick},
                {}};
  for (auto& h : t.external) h = fastnav_entry_unexpected;
  t.external[0] = fastnav_isr_uart0_rx;
  t.external[1] = fastnav_isr_uart0_tx;
  t.external[2] = fastnav_isr_uart1_rx;
  t.external[3] = fastnav_isr_uart1_tx;
  t.external[4] = fastnav_isr_uart2_rx;
  t.external[5] = fastnav_isr_uart2_tx;
  t.external[8] = fastnav_isr_timer0;
  t.external[9] = fastnav_isr_timer1;
  t.external[10] = fastnav_isr_dualtimer;
  t.external[12] = fastnav_isr_uart_overflow;
  return t;
}

}  // namespace

// The first words of the image: QEMU (and the core on a real board) loads SP from word 0 and
// PC from word 1.
[[gnu::section(".vectors"), gnu::used]] const VectorTable fastnav_vectors = make_vectors();

namespace fastnav::cortex_m {

std::uint32_t stack_bytes_used() noexcept {
  const auto* p = &__stack_bottom;
  while (p < &__stack_top && *p == kStackPaint) ++p;
  return static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(&__stack_top) - reinterpret_cast<std::uintptr_t>(p));
}

RamFigures ram_figures() noexcept {
  auto span = [](const std::uint32_t* a, const std::uint32_t* b) {
    return static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(b) - reinterpret_cast<std::uintptr_t>(a));
  };
  return RamFigures{span(&__data_start, &__data_end), span(&__bss_start, &__bss_end),
                    span(&__stack_bottom, &__stack_top), stack_bytes_used(), span(&__data_start, &__stack_top)};
}

}  // namespace fastnav::cortex_m

extern "C" void fastnav_reset() noexcept {
  // CP10 and CP11 (the FPU) to full access before any floating-point instruction runs.
  auto* const cpacr = reinterpret_cast<volatile std::uint32_t*>(0xE000ED88U);
  *cpacr = *cpacr | (0xFU << 20);
  asm volatile("dsb\n\tisb" ::: "memory");

  volatile std::uint32_t* dst = &__data_start;
  const volatile std::uint32_t* src = &__data_load;
  while (dst < &__data_end) *dst++ = *src++;
  for (volatile std::uint32_t* p = &__bss_start; p < &__bss_end; ++p) *p = 0;
  // Paint the stack below the reset handler's own frame.
  std::uintptr_t sp = 0;
  asm volatile("mov %0, sp" : "=r"(sp));
  for (volatile std::uint32_t* p = &__stack_bottom; reinterpret_cast<std::uintptr_t>(p) + 64 < sp; ++p)
    *p = fastnav::cortex_m::kStackPaint;

  for (void (**init)() = __init_array_start; init < __init_array_end; ++init) (*init)();
  fastnav::cortex_m::semihost_exit(static_cast<std::uint32_t>(fastnav_main()));
}

// The image's default: record the fault (hal/mcu), report it through semihosting, exit 3.
extern "C" [[gnu::weak]] void fastnav_on_fault(FaultKind kind, const ExceptionFrame* frame) noexcept {
  const auto& fault = fastnav::mcu::cortex_m::record_fault(kind, frame);
  fastnav::cortex_m::Line()
      .text("fastnav cortex-m: FAULT ").text(to_string(kind)).text(", PC ").hex(fault.pc)
      .text(" CFSR ").hex(fault.cfsr).text(" HFSR ").hex(fault.hfsr).emit();
  fastnav::cortex_m::semihost_exit(3);
}
