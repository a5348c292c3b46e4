// Board test: the SysTick clock. It never goes back (over many readings, and inside windows
// with interrupts masked across a SysTick wrap, where a reading must count the pending period
// itself), and it runs at the rate of QEMU's clock: 2 s of it against
// semihosting's SYS_ELAPSED (the host's monotonic clock). Not run under -icount: without it
// QEMU's virtual clock, which SysTick counts, follows the host's.
// Also: settings the backends cannot honour are refused as values and change nothing.
// Exit 0: every check held.
#include <cstdint>

#include "board.hpp"
#include "fastnav/mcu/cmsdk/timer.hpp"
#include "fastnav/mcu/cmsdk/uart_port.hpp"
#include "fastnav/mcu/cortex_m/interrupts.hpp"
#include "mps2_an386_map.hpp"
#include "semihosting.hpp"
#include "startup.hpp"

namespace {

using namespace fastnav;
using namespace fastnav::cortex_m;

constexpr std::uint32_t kReadings = 300'000;
constexpr std::uint32_t kMaskedWindows = 3;
constexpr std::uint32_t kMaskedAttempts = 10;  // a loaded host may start a window after the wrap
constexpr hal::Micros kMaskedWindowUs = 800;
constexpr hal::Micros kMaskBeforeWrapUs = 400;  // the window starts this long before a wrap
constexpr hal::Micros kRateSpanUs = 2 * hal::kMicrosPerSecond;
constexpr std::uint64_t kRateToleranceUs = 100 * hal::kMicrosPerMilli;  // 5 %: a shared host's scheduling

}  // namespace

int fastnav_main() noexcept {
  Board& b = board();
  if (const BoardStart s = b.start(115200, 115200); s != BoardStart::ok) {
    Line().text("clock: board start failed: ").text(to_string(s)).emit();
    return 2;
  }
  const hal::Clock& clock = b.clock();
  std::uint32_t failures = 0;

  // Plain readings, interrupts running.
  std::uint32_t backwards = 0, advances = 0;
  hal::Micros previous = clock.now_us(), largest_step = 0;
  const hal::Micros first = previous;
  for (std::uint32_t i = 0; i < kReadings; ++i) {
    const hal::Micros now = clock.now_us();
    if (now < previous) ++backwards;
    if (now > previous) ++advances;
    if (now - previous > largest_step) largest_step = now - previous;
    previous = now;
  }
  const hal::Micros span = previous - first;
  const bool plain_ok = backwards == 0 && span > 10 * hal::kMicrosPerMilli && advances > 1000;
  Line().text("clock: ").number(kReadings).text(" readings over ").number(static_cast<std::uint32_t>(span))
      .text(" us, ").number(backwards).text(" backwards, largest step ").number(static_cast<std::uint32_t>(largest_step))
      .text(" us").text(plain_ok ? "" : "  FAILED").emit();
  failures += plain_ok ? 0U : 1U;

  // Interrupts masked across a wrap: the tick cannot run, so a reading must count it itself.
  const hal::Micros period = b.clock().period_us();
  std::uint32_t masked_backwards = 0, windows_across_a_wrap = 0;
  std::uint32_t attempts = 0;
  for (; attempts < kMaskedAttempts && windows_across_a_wrap < kMaskedWindows; ++attempts) {
    while (period - clock.now_us() % period > kMaskBeforeWrapUs) {
    }
    const mcu::cortex_m::InterruptLock lock;
    const hal::Micros start = clock.now_us();
    hal::Micros last = start;
    while (last - start < kMaskedWindowUs) {
      const hal::Micros now = clock.now_us();
      if (now < last) ++masked_backwards;
      last = now;
    }
    if (start / period != last / period) ++windows_across_a_wrap;
  }
  const hal::Micros after_unmask = clock.now_us();
  const bool masked_ok = masked_backwards == 0 && windows_across_a_wrap == kMaskedWindows && after_unmask >= previous;
  Line().text("clock: ").number(attempts).text(" windows of 800 us with interrupts masked, ")
      .number(windows_across_a_wrap).text(" across a SysTick wrap (every ").number(static_cast<std::uint32_t>(period))
      .text(" us), ").number(masked_backwards).text(" backwards").text(masked_ok ? "" : "  FAILED").emit();
  failures += masked_ok ? 0U : 1U;

  // Rate against the host's time.
  std::uint64_t host0 = 0, host1 = 0;
  std::uint32_t host_hz = 0;
  const bool have_host_clock = semihost_elapsed(host0, host_hz);
  const hal::Micros t0 = clock.now_us();
  while (clock.now_us() - t0 < kRateSpanUs) mcu::cortex_m::wait_for_interrupt();
  const hal::Micros board_us = clock.now_us() - t0;
  const bool have_host_clock_again = semihost_elapsed(host1, host_hz);
  const std::uint64_t host_us = have_host_clock && have_host_clock_again ? (host1 - host0) * 1000000U / host_hz : 0;
  const std::uint64_t span_us = static_cast<std::uint64_t>(board_us);
  const bool rate_ok = host_us + kRateToleranceUs >= span_us && host_us <= span_us + kRateToleranceUs;
  Line().text("clock: ").number(static_cast<std::uint32_t>(board_us)).text(" us of the board clock took ")
      .number(static_cast<std::uint32_t>(host_us)).text(" us of host time (+- 100000)").text(rate_ok ? "" : "  FAILED").emit();
  failures += rate_ok ? 0U : 1U;

  // Refusals: a core clock of no whole MHz, a baud the divisor cannot reach, a period of zero
  // (on a spare SysTick object, the unused UART2 and timer 1), and the board clock unharmed.
  namespace map = mps2_an386;
  mcu::cortex_m::SysTickClock spare_clock;
  mcu::cmsdk::UartPort spare_uart(map::kUart2Base);
  mcu::cmsdk::PeriodicTimer spare_timer(map::kTimer1Base);
  const hal::Micros before_refusals = clock.now_us();
  const bool refused = spare_clock.start(1'500'000) == mcu::cortex_m::ClockStart::bad_frequency &&
                       spare_clock.start(0) == mcu::cortex_m::ClockStart::bad_frequency &&
                       spare_uart.start(map::kSysclkHz, 2'000'000, false, false) == mcu::cmsdk::UartStart::bad_baud &&
                       spare_uart.start(map::kSysclkHz, 0, false, false) == mcu::cmsdk::UartStart::bad_baud &&
                       spare_timer.start(map::kSysclkHz, 0) == mcu::cmsdk::TimerStart::bad_period &&
                       spare_timer.start(map::kSysclkHz, -5) == mcu::cmsdk::TimerStart::bad_period;
  const bool unharmed = clock.now_us() >= before_refusals && b.clock().period_us() == period;
  Line().text("clock: bad settings ").text(refused ? "refused" : "ACCEPTED").text(", the board clock ")
      .text(unharmed ? "unharmed" : "DISTURBED").text(refused && unharmed ? "" : "  FAILED").emit();
  failures += refused && unharmed ? 0U : 1U;

  Line().text("clock: ").text(failures == 0 ? "PASS" : "FAIL").emit();
  return failures == 0 ? 0 : 1;
}
