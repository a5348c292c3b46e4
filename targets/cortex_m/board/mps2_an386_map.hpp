#pragma once
// QEMU's mps2-an386 (Arm MPS2 with the AN386 Cortex-M4 FPGA image) as the backends need it,
// checked against QEMU's hw/arm/mps2.c (QEMU 7.2, as Debian 12 ships it): the one home of
// these numbers.
#include <cstdint>

namespace fastnav::cortex_m::mps2_an386 {

/// SYSCLK: the core, SysTick (CLKSOURCE = core), the APB peripherals and the watchdog clock.
inline constexpr std::uint32_t kSysclkHz = 25'000'000;

/// CMSDK APB UARTs 0..2 (3 and 4 at 0x40007000 and 0x40009000 are unused here). QEMU's -serial
/// options connect them in order: the first is UART0.
inline constexpr std::uintptr_t kUart0Base = 0x40004000U;
inline constexpr std::uintptr_t kUart1Base = 0x40005000U;
inline constexpr std::uintptr_t kUart2Base = 0x40006000U;
/// External interrupt numbers: RX n, TX n + 1 (UART0 0/1, UART1 2/3, UART2 4/5); 12 is the
/// three UARTs' overrun interrupts ORed (not used: the receive handler reads the overrun flag).
inline constexpr std::uint32_t kUart0RxIrq = 0, kUart0TxIrq = 1, kUart1RxIrq = 2, kUart1TxIrq = 3;

/// CMSDK APB timers 0 and 1 (interrupts 8 and 9); timer 0 is the board's wake-up tick.
inline constexpr std::uintptr_t kTimer0Base = 0x40000000U;
inline constexpr std::uintptr_t kTimer1Base = 0x40001000U;
inline constexpr std::uint32_t kTimer0Irq = 8;

/// CMSDK APB watchdog; its interrupt is wired to the NMI, its reset to a system reset.
inline constexpr std::uintptr_t kWatchdogBase = 0x40008000U;

/// NVIC priority of the UART and timer interrupts (the top 3 bits count, as QEMU models it).
inline constexpr std::uint8_t kUartIrqPriority = 0x40;
inline constexpr std::uint8_t kTimerIrqPriority = 0x80;

}  // namespace fastnav::cortex_m::mps2_an386
