#include "board.hpp"

#include "fastnav/mcu/cortex_m/fault.hpp"
#include "fastnav/mcu/cortex_m/interrupts.hpp"
#include "mps2_an386_map.hpp"
#include "startup.hpp"

namespace fastnav::cortex_m {
namespace {

namespace map = mps2_an386;

// Status reads a byte of last words may wait for room: a byte takes ~1 ms at 9600 baud, far
// more than 200,000 reads of an APB register; the bound keeps a wedged UART from hanging us.
constexpr std::uint32_t kLastWordsSpinsPerByte = 200'000;

constexpr hal::Micros kWakeTickUs = hal::kMicrosPerMilli;

Board the_board;

}  // namespace

Board::Board() noexcept
    : wake_tick_(map::kTimer0Base),
      robot_uart_(clock_, map::kUart0Base, mcu::cortex_m::wait_for_interrupt),
      host_uart_(clock_, map::kUart1Base, mcu::cortex_m::wait_for_interrupt),
      watchdog_(map::kWatchdogBase, map::kSysclkHz) {}

BoardStart Board::start(std::uint32_t robot_baud, std::uint32_t host_baud) noexcept {
  if (clock_.start(map::kSysclkHz) != mcu::cortex_m::ClockStart::ok) return BoardStart::clock_failed;
  if (wake_tick_.start(map::kSysclkHz, kWakeTickUs) != mcu::cmsdk::TimerStart::ok) return BoardStart::wake_tick_failed;
  mcu::cortex_m::enable_irq(map::kTimer0Irq, map::kTimerIrqPriority);
  if (robot_uart_.start(map::kSysclkHz, robot_baud) != mcu::cmsdk::UartStart::ok) return BoardStart::robot_uart_failed;
  if (host_uart_.start(map::kSysclkHz, host_baud) != mcu::cmsdk::UartStart::ok) return BoardStart::host_uart_failed;
  for (const std::uint32_t irq : {map::kUart0RxIrq, map::kUart0TxIrq, map::kUart1RxIrq, map::kUart1TxIrq})
    mcu::cortex_m::enable_irq(irq, map::kUartIrqPriority);
  return BoardStart::ok;
}

void Board::set_robot_last_words(std::span<const std::uint8_t> bytes) noexcept {
  robot_last_words_ = bytes;
  mcu::cortex_m::set_last_words([]() noexcept { board().write_robot_last_words(); });
}

void Board::write_robot_last_words() noexcept {
  // Finish what was queued first: a command cut off mid-packet would swallow the STOP's bytes.
  (void)robot_uart_.flush_polled(kLastWordsSpinsPerByte);
  (void)robot_uart_.port().write_polled(robot_last_words_, kLastWordsSpinsPerByte);
}

Board& board() noexcept { return the_board; }

}  // namespace fastnav::cortex_m

using fastnav::cortex_m::board;

extern "C" {
void fastnav_isr_systick() noexcept { board().on_systick(); }
void fastnav_isr_timer0() noexcept { board().on_wake_tick(); }
void fastnav_isr_uart0_rx() noexcept { board().on_robot_rx(); }
void fastnav_isr_uart0_tx() noexcept { board().on_robot_tx(); }
void fastnav_isr_uart1_rx() noexcept { board().on_host_rx(); }
void fastnav_isr_uart1_tx() noexcept { board().on_host_tx(); }

// On this board the NMI is the watchdog's warning: the main loop stopped kicking it. Like any
// fault: record it, stop the robot, reset. Should the last words wedge, the watchdog's second
// expiry resets the board anyway.
void fastnav_on_fault(fastnav::mcu::cortex_m::FaultKind kind, const fastnav::mcu::cortex_m::ExceptionFrame* frame) noexcept {
  namespace cm = fastnav::mcu::cortex_m;
  (void)cm::record_fault(kind == cm::FaultKind::nmi ? cm::FaultKind::watchdog_warning : kind, frame);
  cm::say_last_words();
  cm::system_reset();
}
}
