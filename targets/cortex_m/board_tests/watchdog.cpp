// Board test: the hardware watchdog resets a hung main loop, and the robot hears STOP first.
// Boot 1 arms the watchdog (200 ms), kicks it for 1 s (no reset may happen), then hangs. The
// watchdog's warning (the NMI, at 100 ms) records the fault and writes the Pioneer STOP to the
// robot UART by polling; its second expiry resets the board. Boot 2 reads the record the reset
// left and exits 0 if the reason is the watchdog. The driver (run_board_test.py watchdog)
// checks the lines, the STOP bytes on UART0 and the time from the hang to boot 2.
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

constexpr hal::Micros kTimeoutUs = 200 * hal::kMicrosPerMilli;
constexpr hal::Micros kKickEveryUs = 50 * hal::kMicrosPerMilli;
constexpr hal::Micros kKickForUs = hal::kMicrosPerSecond;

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
  if (boot.boots == 2) return boot.previous_fault.kind == cm::FaultKind::watchdog_warning ? 0 : 1;
  if (boot.boots != 1) return 1;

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
  Line().text("watchdog: kicked for 1 s every 50 ms, no reset; hanging now").emit();
  for (;;) asm volatile("");  // the hung main loop
}
