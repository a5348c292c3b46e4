#pragma once
// One Arm CMSDK APB UART (Cortex-M System Design Kit TRM, ARM DDI 0479, 4.3), register by
// register: 8N1, a one-byte holding register each way (no FIFO), a 20-bit baud divisor, and
// separate receive and transmit interrupts. The operations a driver builds on; CmsdkUart is
// the byte stream. Base addresses and IRQ numbers are the board's (targets/cortex_m/board).
#include <cstdint>
#include <span>

namespace fastnav::mcu::cmsdk {

enum class UartStart : std::uint8_t {
  ok,
  bad_baud,  ///< the divisor clock/baud is outside 16..2^20-1 (what the UART accepts)
};
constexpr const char* to_string(UartStart s) noexcept {
  switch (s) {
    case UartStart::ok: return "ok";
    case UartStart::bad_baud: return "bad_baud";
  }
  return "?";
}

class UartPort {
 public:
  explicit constexpr UartPort(std::uintptr_t base) noexcept : base_(base) {}

  /// Sets the divisor for `baud` from the APB clock, then enables transmit and receive, with
  /// the receive interrupt if `rx_interrupt` and the transmit one if `tx_interrupt`. On
  /// bad_baud the UART is left disabled. O(1), allocates nothing.
  UartStart start(std::uint32_t apb_clock_hz, std::uint32_t baud, bool rx_interrupt, bool tx_interrupt) noexcept;

  bool rx_full() const noexcept;
  /// The received byte; reading it empties the holding register. Call when rx_full().
  std::uint8_t read_data() const noexcept;
  bool tx_full() const noexcept;
  /// Starts sending `byte`. Call when !tx_full() (else the UART counts a transmit overrun).
  void write_data(std::uint8_t byte) const noexcept;

  /// True once if a byte arrived while the last one was unread (that byte is lost); clears it.
  bool take_rx_overrun() const noexcept;
  void clear_rx_interrupt() const noexcept;
  void clear_tx_interrupt() const noexcept;
  void set_tx_interrupt(bool enabled) const noexcept;

  /// Fault context: sends `bytes` by polling, each byte waiting at most `spins_per_byte`
  /// status reads for room; no interrupt, no clock. Returns the bytes sent. O(n * spins).
  std::size_t write_polled(std::span<const std::uint8_t> bytes, std::uint32_t spins_per_byte) const noexcept;

  std::uintptr_t base() const noexcept { return base_; }

 private:
  std::uintptr_t base_;
};

}  // namespace fastnav::mcu::cmsdk
