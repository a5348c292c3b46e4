// Board test: the robot UART's interrupt-driven receive. The image asks the driver
// (run_board_test.py uart_burst) for a burst and does not read while it arrives (and a while
// after), then reads and echoes what the ring kept. First a burst below the ring's capacity
// (all of it must arrive), then one past it (the ring keeps the first kRxCapacity bytes and
// counts the rest as overflows, without crashing). Then read()'s time-out on a quiet line.
// Exit 0: every check held; the driver checks the echoed bytes.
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
constexpr std::size_t kLargeBurst = RobotUart::kRxCapacity + 188;
static_assert(kSmallBurst == 300 && kLargeBurst == 700, "the requests in fastnav_main name these sizes");
constexpr hal::Micros kQuietUs = 200 * hal::kMicrosPerMilli;
constexpr hal::Micros kMaxWaitUs = 10 * hal::kMicrosPerSecond;
constexpr hal::Micros kReadTimeoutUs = 50 * hal::kMicrosPerMilli;
// A wait wakes on the board's 1 ms tick; a loaded host may run QEMU's timers late by more.
constexpr hal::Micros kReadLatenessUs = 20 * hal::kMicrosPerMilli;

std::array<std::uint8_t, 1024> received;

void say(RobotUart& uart, const char* text) {
  std::size_t n = 0;
  while (text[n] != '\0') ++n;
  (void)uart.write({reinterpret_cast<const std::uint8_t*>(text), n}, hal::kMicrosPerSecond);
}

// Busy without reading, while the interrupt keeps taking bytes: until `expected` more have
// arrived, then kQuietUs longer (so a byte too many would be seen), or kMaxWaitUs in all.
void busy_until_received(RobotUart& uart, const hal::Clock& clock, std::uint32_t expected) {
  const hal::Micros start = clock.now_us();
  const std::uint32_t first = uart.counters().received;
  while (uart.counters().received - first < expected && clock.now_us() - start < kMaxWaitUs) {
  }
  const hal::Micros all_in = clock.now_us();
  while (clock.now_us() - all_in < kQuietUs) {
  }
}

// Reads what the ring holds, echoes it, and checks the counts. Returns the failures.
std::uint32_t burst(RobotUart& uart, const hal::Clock& clock, const char* request, std::size_t sent,
                    std::size_t expect_kept) {
  const mcu::cmsdk::UartCounters before = uart.counters();
  say(uart, request);
  busy_until_received(uart, clock, static_cast<std::uint32_t>(sent));
  std::size_t kept = 0;
  for (;;) {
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
  Line().text("uart_burst: sent ").number(static_cast<std::uint32_t>(sent)).text(", received ").number(got)
      .text(", kept ").number(static_cast<std::uint32_t>(kept)).text(" (expected ").number(static_cast<std::uint32_t>(expect_kept))
      .text("), ring overflows ").number(overflows).text(", hardware overruns ").number(after.hardware_overruns)
      .text(", echo ").text(hal::to_string(echo.status)).text(ok ? "" : "  FAILED").emit();
  return ok ? 0U : 1U;
}

}  // namespace

int fastnav_main() noexcept {
  Board& b = board();
  if (const BoardStart s = b.start(kBaud, kBaud); s != BoardStart::ok) {
    Line().text("uart_burst: board start failed: ").text(to_string(s)).emit();
    return 2;
  }
  RobotUart& uart = b.robot_uart();
  std::uint32_t failures = 0;
  failures += burst(uart, b.clock(), "send 300\n", kSmallBurst, kSmallBurst);
  failures += burst(uart, b.clock(), "send 700\n", kLargeBurst, RobotUart::kRxCapacity);

  // read() on a quiet line: timeout after kReadTimeoutUs, not before, not much after.
  std::array<std::uint8_t, 8> scratch{};
  const hal::Micros t0 = b.clock().now_us();
  const hal::IoResult quiet = uart.read(scratch, kReadTimeoutUs);
  const hal::Micros waited = b.clock().now_us() - t0;
  const bool timeout_ok = quiet.status == hal::IoStatus::timeout && quiet.bytes == 0 && waited >= kReadTimeoutUs &&
                          waited <= kReadTimeoutUs + kReadLatenessUs;
  Line().text("uart_burst: read on a quiet line: ").text(hal::to_string(quiet.status)).text(" after ")
      .number(static_cast<std::uint32_t>(waited)).text(" us (asked 50000)").text(timeout_ok ? "" : "  FAILED").emit();
  failures += timeout_ok ? 0U : 1U;

  say(uart, "done\n");
  Line().text("uart_burst: ").text(failures == 0 ? "PASS" : "FAIL").emit();
  return failures == 0 ? 0 : 1;
}
