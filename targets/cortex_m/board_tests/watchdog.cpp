// Board test: the hardware watchdog resets a hung main loop, and the robot hears STOP first.
// Boot 1 arms the watchdog (200 ms), kicks it for 1 s (no reset may happen), then hangs: the
// watchdog's warning (the NMI, 200 ms after the last kick) records the fault, writes the
// Pioneer STOP to the robot UART by polling and resets the board. Boot 2 does the same with
// last words that write the STOP and then wedge: the watchdog's own second expiry must reset
// the board (200 ms later still). Boot 3 exits 0 if both resets were recorded as the watchdog.
// The driver (run_board_test.py watchdog) checks the lines, the STOP bytes on UART0 and the
// time from each hang to the next boot.
#include <cstdint>

#include "board.hpp"
#include "fastnav/mcu/cortex_m/fault.hpp"
#include "pioneer_stop.hpp"
#include "semihosting.hpp"
#include "startup.hpp"

namespace {

using namespace fastnav;
using namespace fastnav::cortex_m;
namespace cm = fastnav::mcu::cortex_m;

constexpr hal::Micros kTimeoutUs = 200 * hal::kMicrosPerMilli;  // run_board_test.py WATCHDOG_TIMEOUT_S
constexpr hal::Micros kKickEveryUs = 50 * hal::kMicrosPerMilli;
constexpr hal::Micros kKickForUs = hal::kMicrosPerSecond;

void wedged_last_words() noexcept {
  board().write_robot_last_words();
  for (;;) asm volatile("");
}

}  // namespace

int fastnav_main() noexcept {
  const cm::BootRecord boot = cm::begin_boot();
  Board& b = board();
  if (const BoardStart s = b.start(9600, 115200); s != BoardStart::ok) {
    Line().text("watchdog: board start failed: ").text(to_string(s)).emit();
    return 2;
  }
  b.set_robot_last_words(kPioneerStop);
  Line().text("watchdog: boot ").number(boot.boots).text(", previous fault ").text(to_string(boot.previous_fault.kind)).emit();
  if (boot.boots > 1 && boot.previous_fault.kind != cm::FaultKind::watchdog_warning) return 1;
  if (boot.boots == 3) return 0;
  if (boot.boots != 1 && boot.boots != 2) return 1;
  if (boot.boots == 2) cm::set_last_words(wedged_last_words);

  if (b.watchdog().start(0) != mcu::cmsdk::WatchdogStart::bad_timeout) {
    Line().text("watchdog: a zero time-out was accepted  FAILED").emit();
    return 1;
  }
  if (b.watchdog().start(kTimeoutUs) != mcu::cmsdk::WatchdogStart::ok) return 1;
  const hal::Micros t0 = b.clock().now_us();
  hal::Micros last_kick = t0;
  while (b.clock().now_us() - t0 < kKickForUs) {
    if (b.clock().now_us() - last_kick >= kKickEveryUs) {
      b.watchdog().kick();
      last_kick = b.clock().now_us();
    }
  }
  b.watchdog().kick();
  Line().text("watchdog: boot ").number(boot.boots).text(" kicked for 1 s every 50 ms, no reset; hanging now")
      .text(boot.boots == 2 ? " (with last words that wedge)" : "").emit();
  for (;;) asm volatile("");  // the hung main loop
}
