// Board test: a HardFault records itself for the next boot, finishes what was queued for the
// robot UART, writes the Pioneer STOP after it by polling, and resets the board (SYSRESETREQ).
// Boot 1 queues a line with interrupts masked (so it is still in the transmit ring) and
// executes an undefined instruction (a UsageFault, escalated to HardFault: the fault handlers
// are not enabled); boot 2 exits 0 if it reads a hard_fault with CFSR.UNDEFINSTR and the
// faulting PC. The driver checks UART0 holds exactly the line, then the STOP.
#include <cstdint>

#include "board.hpp"
#include "fastnav/mcu/cortex_m/fault.hpp"
#include "fastnav/mcu/cortex_m/interrupts.hpp"
#include "pioneer_stop.hpp"
#include "semihosting.hpp"
#include "startup.hpp"

namespace {

using namespace fastnav;
using namespace fastnav::cortex_m;
namespace cm = fastnav::mcu::cortex_m;

constexpr char kQueuedLine[] = "queued before the fault: the handler sends all of this, then the STOP\n";
constexpr std::uint32_t kCfsrUndefinedInstruction = 1U << 16;  // ARM DDI 0403 B3.2.15, UFSR bit 0

extern "C" [[gnu::noinline]] void fastnav_test_undefined_instruction() { asm volatile("udf #0"); }

}  // namespace

int fastnav_main() noexcept {
  const cm::BootRecord boot = cm::begin_boot();
  Board& b = board();
  if (const BoardStart s = b.start(9600, 115200); s != BoardStart::ok) {
    Line().text("fault: board start failed: ").text(to_string(s)).emit();
    return 2;
  }
  b.set_robot_last_words(kPioneerStop);
  const cm::FaultRecord& f = boot.previous_fault;
  Line().text("fault: boot ").number(boot.boots).text(", previous fault ").text(to_string(f.kind)).text(" PC ")
      .hex(f.pc).text(" CFSR ").hex(f.cfsr).text(" HFSR ").hex(f.hfsr).emit();
  if (boot.boots == 2) {
    const auto where = reinterpret_cast<std::uintptr_t>(&fastnav_test_undefined_instruction) & ~std::uintptr_t{1};
    const bool in_function = f.pc >= where && f.pc < where + 16;
    const bool ok = f.kind == cm::FaultKind::hard_fault && (f.cfsr & kCfsrUndefinedInstruction) != 0 && in_function;
    Line().text("fault: ").text(ok ? "PASS" : "FAIL").text(", the fault was recorded at PC ").hex(f.pc)
        .text(" (the undefined instruction is at ").hex(static_cast<std::uint32_t>(where)).text(")").emit();
    return ok ? 0 : 1;
  }
  if (boot.boots != 1) return 1;
  Line().text("fault: queueing a line for UART0, then executing an undefined instruction").emit();
  {
    const cm::InterruptLock lock;  // the transmit interrupt cannot drain the ring before the fault
    const std::span<const std::uint8_t> line{reinterpret_cast<const std::uint8_t*>(kQueuedLine), sizeof(kQueuedLine) - 1};
    if (b.robot_uart().write(line, 0).bytes != line.size()) return 1;
    fastnav_test_undefined_instruction();
  }
  Line().text("fault: the undefined instruction returned  FAILED").emit();
  return 1;
}
