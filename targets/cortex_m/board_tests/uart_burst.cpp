// Board test: both UARTs' interrupt-driven receive (UART0 the robot's, UART1 the host's). On
// each, the image asks the driver (run_board_test.py uart_burst) for a burst and does not read
// while it arrives (and a while after), then reads and echoes what the ring kept. First a
// burst below the ring's capacity (all of it must arrive), then one past it (the ring keeps
// the first kRxCapacity bytes and counts the rest as overflows, without crashing). Then read()'s
// time-out on a quiet line. Exit 0: every check held; the driver checks the echoed bytes.
#include <array>
#include <cstdint>

#include "board.hpp"
#include "semihosting.hpp"
#include "startup.hpp"

namespace {

using namespace fastnav;
using namespace fastnav::cortex_m;

constexpr std::uint32_t kBaud = 115200;
constexpr std::size_t kSmallBurst = 300;  // well over the UART's one-byte holding register
constexpr std::size_t kPastCapacity = 188;
constexpr hal::Micros kQuietUs = 200 * hal::kMicrosPerMilli;
constexpr hal::Micros kMaxWaitUs = 10 * hal::kMicrosPerSecond;
constexpr hal::Micros kReadTimeoutUs = 50 * hal::kMicrosPerMilli;
// A wait wakes on the board's 1 ms tick; a loaded host may run QEMU's timers late by more.
constexpr hal::Micros kReadLatenessUs = 20 * hal::kMicrosPerMilli;
constexpr hal::Micros kReadNeverPastUs = hal::kMicrosPerSecond;
constexpr int kQuietReads = 5;

std::array<std::uint8_t, HostUart::kRxCapacity> received;
static_assert(RobotUart::kRxCapacity <= HostUart::kRxCapacity, "received holds what either ring keeps");

template <class Uart>
void say(Uart& uart, const char* text) {
  std::size_t n = 0;
  while (text[n] != '\0') ++n;
  (void)uart.write({reinterpret_cast<const std::uint8_t*>(text), n}, hal::kMicrosPerSecond);
}

// "send N\n", the driver's cue.
template <class Uart>
void request(Uart& uart, std::size_t n) {
  std::array<char, 24> text{};
  std::size_t at = text.size() - 1;
  text[--at] = '\n';
  do {
    text[--at] = static_cast<char>('0' + n % 10);
    n /= 10;
  } while (n != 0);
  for (const char c : {' ', 'd', 'n', 'e', 's'}) text[--at] = c;
  say(uart, &text[at]);
}

// Busy without reading, while the interrupt keeps taking bytes: until `expected` more have
// arrived, then kQuietUs longer (so a byte too many would be seen), or kMaxWaitUs in all.
template <class Uart>
void busy_until_received(Uart& uart, const hal::Clock& clock, std::uint32_t expected) {
  const hal::Micros start = clock.now_us();
  const std::uint32_t first = uart.counters().received;
  while (uart.counters().received - first < expected && clock.now_us() - start < kMaxWaitUs) {
  }
  const hal::Micros all_in = clock.now_us();
  while (clock.now_us() - all_in < kQuietUs) {
  }
}

// Asks for `sent` bytes, reads what the ring holds, echoes it, and checks the counts.
template <class Uart>
std::uint32_t burst(Uart& uart, const hal::Clock& clock, const char* name, std::size_t sent, std::size_t expect_kept) {
  const mcu::cmsdk::UartCounters before = uart.counters();
  request(uart, sent);
  busy_until_received(uart, clock, static_cast<std::uint32_t>(sent));
  std::size_t kept = 0;
  while (kept < received.size()) {
    const hal::IoResult r = uart.read(std::span(received).subspan(kept), 0);
    if (!r.ok()) break;
    kept += r.bytes;
  }
  const hal::IoResult echo = uart.write(std::span(received).first(kept), 5 * hal::kMicrosPerSecond);
  const mcu::cmsdk::UartCounters after = uart.counters();
  const std::uint32_t got = after.received - before.received;
  const std::uint32_t overflows = after.ring_overflows - before.ring_overflows;
  const bool ok = got == sent && kept == expect_kept && overflows == sent - expect_kept && echo.ok() &&
                  after.hardware_overruns == 0;
  Line().text("uart_burst: ").text(name).text(" sent ").number(static_cast<std::uint32_t>(sent)).text(", received ").number(got)
      .text(", kept ").number(static_cast<std::uint32_t>(kept)).text(" (expected ").number(static_cast<std::uint32_t>(expect_kept))
      .text("), ring overflows ").number(overflows).text(", hardware overruns ").number(after.hardware_overruns)
      .text(", echo ").text(hal::to_string(echo.status)).text(ok ? "" : "  FAILED").emit();
  return ok ? 0U : 1U;
}

// Both bursts on one UART, then read() on its quiet line: kQuietReads times, each must time
// out, never early and never past kReadNeverPastUs; the closest must end within
// kReadLatenessUs of the time-out (a late wake-up on a loaded host is sporadic; a missing wake
// tick would make every one late, by up to the clock's 671 ms period).
template <class Uart>
std::uint32_t exercise(Uart& uart, const hal::Clock& clock, const char* name) {
  std::uint32_t failures = burst(uart, clock, name, kSmallBurst, kSmallBurst);
  failures += burst(uart, clock, name, Uart::kRxCapacity + kPastCapacity, Uart::kRxCapacity);
  std::array<std::uint8_t, 8> scratch{};
  bool every_ok = true;
  hal::Micros closest = kReadNeverPastUs, furthest = 0;
  for (int i = 0; i < kQuietReads; ++i) {
    const hal::Micros t0 = clock.now_us();
    const hal::IoResult quiet = uart.read(scratch, kReadTimeoutUs);
    const hal::Micros waited = clock.now_us() - t0;
    every_ok = every_ok && quiet.status == hal::IoStatus::timeout && quiet.bytes == 0 && waited >= kReadTimeoutUs &&
               waited <= kReadNeverPastUs;
    closest = waited < closest ? waited : closest;
    furthest = waited > furthest ? waited : furthest;
  }
  const bool timeout_ok = every_ok && closest <= kReadTimeoutUs + kReadLatenessUs;
  Line().text("uart_burst: ").text(name).text(" read on a quiet line, 5 times: timeout after ")
      .number(static_cast<std::uint32_t>(closest)).text("..").number(static_cast<std::uint32_t>(furthest))
      .text(" us (asked 50000)").text(timeout_ok ? "" : "  FAILED").emit();
  say(uart, "done\n");
  return failures + (timeout_ok ? 0U : 1U);
}

}  // namespace

int fastnav_main() noexcept {
  Board& b = board();
  if (const BoardStart s = b.start(kBaud, kBaud); s != BoardStart::ok) {
    Line().text("uart_burst: board start failed: ").text(to_string(s)).emit();
    return 2;
  }
  std::uint32_t failures = exercise(b.robot_uart(), b.clock(), "UART0 (robot)");
  failures += exercise(b.host_uart(), b.clock(), "UART1 (host)");
  Line().text("uart_burst: ").text(failures == 0 ? "PASS" : "FAIL").emit();
  return failures == 0 ? 0 : 1;
}
