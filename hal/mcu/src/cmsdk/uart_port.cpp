#include "fastnav/mcu/cmsdk/uart_port.hpp"

namespace fastnav::mcu::cmsdk {
namespace {

// ARM DDI 0479 table 4-9: DATA, STATE, CTRL, INTSTATUS (read) / INTCLEAR (write), BAUDDIV.
struct Registers {
  volatile std::uint32_t data, state, ctrl, intstatus, bauddiv;
};
constexpr std::uint32_t kStateTxFull = 1U << 0, kStateRxFull = 1U << 1, kStateTxOverrun = 1U << 2,
                        kStateRxOverrun = 1U << 3;
constexpr std::uint32_t kCtrlTxEnable = 1U << 0, kCtrlRxEnable = 1U << 1, kCtrlTxInterrupt = 1U << 2,
                        kCtrlRxInterrupt = 1U << 3;
constexpr std::uint32_t kIntTx = 1U << 0, kIntRx = 1U << 1, kIntTxOverrun = 1U << 2, kIntRxOverrun = 1U << 3;
constexpr std::uint32_t kMinDivisor = 16U, kMaxDivisor = 0xFFFFFU;

Registers& regs(std::uintptr_t base) noexcept { return *reinterpret_cast<Registers*>(base); }

}  // namespace

UartStart UartPort::start(std::uint32_t apb_clock_hz, std::uint32_t baud, bool rx_interrupt,
                          bool tx_interrupt) noexcept {
  auto& r = regs(base_);
  r.ctrl = 0;
  const std::uint32_t divisor = baud == 0 ? 0 : apb_clock_hz / baud;
  if (divisor < kMinDivisor || divisor > kMaxDivisor) return UartStart::bad_baud;
  r.bauddiv = divisor;
  r.state = kStateTxOverrun | kStateRxOverrun;  // write-one-to-clear: flags from before
  r.intstatus = kIntTx | kIntRx | kIntTxOverrun | kIntRxOverrun;
  r.ctrl = kCtrlTxEnable | kCtrlRxEnable | (rx_interrupt ? kCtrlRxInterrupt : 0U) | (tx_interrupt ? kCtrlTxInterrupt : 0U);
  return UartStart::ok;
}

bool UartPort::rx_full() const noexcept { return (regs(base_).state & kStateRxFull) != 0; }
std::uint8_t UartPort::read_data() const noexcept { return static_cast<std::uint8_t>(regs(base_).data); }
bool UartPort::tx_full() const noexcept { return (regs(base_).state & kStateTxFull) != 0; }
void UartPort::write_data(std::uint8_t byte) const noexcept { regs(base_).data = byte; }

bool UartPort::take_rx_overrun() const noexcept {
  auto& r = regs(base_);
  if ((r.state & kStateRxOverrun) == 0) return false;
  r.state = kStateRxOverrun;
  return true;
}

void UartPort::clear_rx_interrupt() const noexcept { regs(base_).intstatus = kIntRx; }
void UartPort::clear_tx_interrupt() const noexcept { regs(base_).intstatus = kIntTx; }

void UartPort::set_tx_interrupt(bool enabled) const noexcept {
  auto& r = regs(base_);
  r.ctrl = enabled ? (r.ctrl | kCtrlTxInterrupt) : (r.ctrl & ~kCtrlTxInterrupt);
}

std::size_t UartPort::write_polled(std::span<const std::uint8_t> bytes, std::uint32_t spins_per_byte) const noexcept {
  std::size_t sent = 0;
  for (const std::uint8_t byte : bytes) {
    std::uint32_t spins = 0;
    while (tx_full()) {
      if (++spins > spins_per_byte) return sent;
    }
    write_data(byte);
    ++sent;
  }
  return sent;
}

}  // namespace fastnav::mcu::cmsdk
