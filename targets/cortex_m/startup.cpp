// Reset and fault handling of the image: the vector table (initial stack pointer, reset
// handler, the fault handlers), and a reset handler that turns the FPU on, copies .data from
// flash, zeroes .bss, paints the stack (so the image can report its high-water mark), runs the
// static constructors and calls fastnav_main. Symbols come from mps2_an386.ld.
#include <cstdint>

#include "semihosting.hpp"
#include "startup.hpp"

extern "C" {
extern std::uint32_t __data_start, __data_end, __data_load, __bss_start, __bss_end, __stack_bottom, __stack_top;
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();
[[noreturn]] void fastnav_reset() noexcept;
[[noreturn]] void fastnav_fault() noexcept;
}

namespace {

using Handler = void (*)();

struct VectorTable {
  const void* initial_stack;
  Handler handlers[15];
};

void unused_interrupt() { fastnav_fault(); }

}  // namespace

// The first words of the image: QEMU (and the core on a real board) loads SP from word 0 and
// PC from word 1. NMI, HardFault, MemManage, BusFault and UsageFault report and stop.
[[gnu::section(".vectors"), gnu::used]] const VectorTable fastnav_vectors{
    &__stack_top,
    {fastnav_reset, fastnav_fault, fastnav_fault, fastnav_fault, fastnav_fault, fastnav_fault, nullptr, nullptr,
     nullptr, nullptr, unused_interrupt, unused_interrupt, nullptr, unused_interrupt, unused_interrupt}};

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

extern "C" void fastnav_fault() noexcept {
  const auto cfsr = *reinterpret_cast<volatile std::uint32_t*>(0xE000ED28U);
  const auto hfsr = *reinterpret_cast<volatile std::uint32_t*>(0xE000ED2CU);
  fastnav::cortex_m::Line().text("fastnav cortex-m: FAULT, CFSR ").hex(cfsr).text(" HFSR ").hex(hfsr).emit();
  fastnav::cortex_m::semihost_exit(3);
}
