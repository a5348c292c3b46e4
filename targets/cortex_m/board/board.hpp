#pragma once
// The board of the Cortex-M images (one class per platform family, as ArduPilot's AP_HAL
// boards): QEMU's mps2-an386, built from hal/mcu's backends. It owns the clock, the robot's
// UART (UART0, the Pioneer link), the host's UART (UART1, the host link), the watchdog and a
// 1 ms wake-up tick (timer 0: the UARTs' waits sleep between interrupts, and the clock's own
// interrupt comes only every 671 ms), and routes their interrupts (board.cpp defines the
// vectors startup.cpp leaves weak).
#include <cstdint>
#include <span>

#include "fastnav/mcu/cmsdk/timer.hpp"
#include "fastnav/mcu/cmsdk/uart.hpp"
#include "fastnav/mcu/cmsdk/watchdog.hpp"
#include "fastnav/mcu/cortex_m/systick_clock.hpp"

namespace fastnav::cortex_m {

enum class BoardStart : std::uint8_t { ok, clock_failed, wake_tick_failed, robot_uart_failed, host_uart_failed };
constexpr const char* to_string(BoardStart s) noexcept {
  switch (s) {
    case BoardStart::ok: return "ok";
    case BoardStart::clock_failed: return "clock_failed";
    case BoardStart::wake_tick_failed: return "wake_tick_failed";
    case BoardStart::robot_uart_failed: return "robot_uart_failed";
    case BoardStart::host_uart_failed: return "host_uart_failed";
  }
  return "?";
}

/// Receive rings hold 0.5 s of the robot's SIPs at 9600 baud and a map upload's frame from the
/// host; transmit rings the longest command and a telemetry burst.
using RobotUart = mcu::cmsdk::Uart<512, 128>;
using HostUart = mcu::cmsdk::Uart<1024, 512>;

class Board {
 public:
  Board() noexcept;

  /// Starts the clock and the wake-up tick, then both UARTs (8N1 at the bauds given) with their interrupts. The
  /// watchdog is left to the firmware (watchdog().start), since it cannot be stopped again.
  /// O(1), allocates nothing.
  BoardStart start(std::uint32_t robot_baud, std::uint32_t host_baud) noexcept;

  const mcu::cortex_m::SysTickClock& clock() const noexcept { return clock_; }
  RobotUart& robot_uart() noexcept { return robot_uart_; }
  HostUart& host_uart() noexcept { return host_uart_; }
  mcu::cmsdk::Watchdog& watchdog() noexcept { return watchdog_; }

  /// The bytes a fault or a watchdog warning writes to the robot's UART by polling before the
  /// board resets (a prepared Pioneer STOP), after the bytes still queued for it. They must
  /// outlive the board. O(1).
  void set_robot_last_words(std::span<const std::uint8_t> bytes) noexcept;

  // The vectors' bodies (board.cpp).
  void on_systick() noexcept { clock_.on_tick(); }
  void on_wake_tick() noexcept { wake_tick_.on_interrupt(); }
  void on_robot_rx() noexcept { robot_uart_.on_rx_interrupt(); }
  void on_robot_tx() noexcept { robot_uart_.on_tx_interrupt(); }
  void on_host_rx() noexcept { host_uart_.on_rx_interrupt(); }
  void on_host_tx() noexcept { host_uart_.on_tx_interrupt(); }
  void write_robot_last_words() noexcept;

 private:
  mcu::cortex_m::SysTickClock clock_;
  mcu::cmsdk::PeriodicTimer wake_tick_;
  RobotUart robot_uart_;
  HostUart host_uart_;
  mcu::cmsdk::Watchdog watchdog_;
  std::span<const std::uint8_t> robot_last_words_;
};

/// The one board of the image.
Board& board() noexcept;

}  // namespace fastnav::cortex_m
