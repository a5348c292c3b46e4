#pragma once
// hal::ByteStream on a CMSDK APB UART, interrupt-driven both ways.
// Receive: the UART holds one byte, so its receive interrupt moves every byte into a ring of
// RxCapacity at once; nothing is lost while the main loop plans, as long as it reads before
// the ring fills. Transmit: write() queues into a ring of TxCapacity and the transmit interrupt
// sends it, so a Pioneer command (up to ~20 bytes, ~21 ms at 9600 baud) never stalls the
// control cycle the way polling it out would.
// Counted: bytes dropped because the ring was full (the reader was late), and hardware
// overruns (a byte lost in the UART because the interrupt was late).
#include <cstddef>
#include <cstdint>
#include <span>

#include "fastnav/hal/byte_stream.hpp"
#include "fastnav/hal/time.hpp"
#include "fastnav/mcu/byte_ring.hpp"
#include "fastnav/mcu/cmsdk/uart_port.hpp"
#include "fastnav/mcu/cortex_m/interrupts.hpp"

namespace fastnav::mcu::cmsdk {

struct UartCounters {
  std::uint32_t received = 0;           ///< bytes taken from the UART by the interrupt
  std::uint32_t ring_overflows = 0;     ///< of them, dropped: the receive ring was full
  std::uint32_t hardware_overruns = 0;  ///< times the UART lost a byte before the interrupt ran
};

/// How a read or write waits for the next byte or for room: nullptr polls; the board passes
/// cortex_m::wait_for_interrupt when it runs a periodic wake-up interrupt, which bounds how
/// late a time-out can end to one period of it.
using Idle = void (*)() noexcept;

template <std::size_t RxCapacity, std::size_t TxCapacity>
class Uart final : public hal::ByteStream {
 public:
  static constexpr std::size_t kRxCapacity = RxCapacity;
  static constexpr std::size_t kTxCapacity = TxCapacity;

  /// `clock` times read/write time-outs; `base` is the UART's address on the board.
  Uart(const hal::Clock& clock, std::uintptr_t base, Idle wait) noexcept : clock_(clock), port_(base), idle_(wait) {}

  /// Programs the UART for `baud` (8N1) and enables both interrupts in the UART; the board
  /// enables them in the NVIC and routes its vectors to on_rx_interrupt/on_tx_interrupt.
  /// O(1), allocates nothing.
  UartStart start(std::uint32_t apb_clock_hz, std::uint32_t baud) noexcept {
    return port_.start(apb_clock_hz, baud, true, true);
  }

  /// ByteStream::read: bytes the interrupt has queued, waiting (see Idle) at most `timeout_us`
  /// for the first. Never closed. O(buffer.size()).
  hal::IoResult read(std::span<std::uint8_t> buffer, hal::Micros timeout_us) noexcept override {
    if (buffer.empty()) return {hal::IoStatus::ok, 0, 0};
    const hal::Micros deadline = deadline_after(timeout_us);
    for (;;) {
      if (const std::size_t n = rx_.pop(buffer); n > 0) return {hal::IoStatus::ok, n, 0};
      if (clock_.now_us() >= deadline) return {hal::IoStatus::timeout, 0, 0};
      idle();
    }
  }

  /// ByteStream::write: queues all of `data`, waiting at most `timeout_us` in all for room;
  /// a partial write reports timeout with the bytes queued. O(data.size()).
  hal::IoResult write(std::span<const std::uint8_t> data, hal::Micros timeout_us) noexcept override {
    const hal::Micros deadline = deadline_after(timeout_us);
    std::size_t queued = 0;
    for (;;) {
      queued += tx_.push(data.subspan(queued));
      start_sending();
      if (queued == data.size()) return {hal::IoStatus::ok, queued, 0};
      if (clock_.now_us() >= deadline) return {hal::IoStatus::timeout, queued, 0};
      idle();
    }
  }

  /// Drops bytes received and not read. O(1).
  void discard_input() noexcept override { rx_.clear(); }

  /// The receive vector's body: empties the UART into the ring. O(bytes waiting), in practice 1.
  void on_rx_interrupt() noexcept {
    // Clear first, then drain: a byte that lands after the last check raises it again.
    port_.clear_rx_interrupt();
    if (port_.take_rx_overrun()) ++counters_.hardware_overruns;
    while (port_.rx_full()) {
      ++counters_.received;
      if (!rx_.push(port_.read_data())) ++counters_.ring_overflows;
    }
  }

  /// The transmit vector's body: the UART took its byte; hand it the next one. O(1).
  void on_tx_interrupt() noexcept {
    port_.clear_tx_interrupt();
    std::uint8_t byte = 0;
    if (tx_.pop(byte)) {
      port_.write_data(byte);
    } else {
      sending_ = false;
    }
  }

  /// Fault context (no interrupt can run): sends what the transmit ring still holds by
  /// polling, each byte waiting at most `spins_per_byte` status reads, so the last words that
  /// follow start after the packet in flight instead of inside it. Returns the bytes sent.
  /// O(ring size x spins).
  std::size_t flush_polled(std::uint32_t spins_per_byte) noexcept {
    std::size_t sent = 0;
    std::uint8_t byte = 0;
    while (tx_.pop(byte)) {
      if (port_.write_polled({&byte, 1}, spins_per_byte) == 0) break;
      ++sent;
    }
    return sent;
  }

  /// Bytes waiting to be read. O(1).
  std::size_t available() const noexcept { return rx_.size(); }
  /// A snapshot of the counters. O(1).
  UartCounters counters() const noexcept {
    const cortex_m::InterruptLock lock;
    return counters_;
  }
  /// The UART's registers, for the fault handler's polled last words.
  const UartPort& port() const noexcept { return port_; }

 private:
  // A negative time-out polls; a huge one is capped (2^62 us, 146,000 years) so the sum cannot overflow.
  hal::Micros deadline_after(hal::Micros timeout_us) const noexcept {
    constexpr hal::Micros kLongest = hal::Micros{1} << 62;
    const hal::Micros wait = timeout_us <= 0 ? 0 : (timeout_us < kLongest ? timeout_us : kLongest);
    return clock_.now_us() + wait;
  }

  void idle() const noexcept {
    if (idle_ != nullptr) idle_();
  }

  // The transmit ring's consumer is the interrupt, or this with it masked: one at a time.
  void start_sending() noexcept {
    const cortex_m::InterruptLock lock;
    std::uint8_t byte = 0;
    if (!sending_ && tx_.pop(byte)) {
      sending_ = true;
      port_.write_data(byte);
    }
  }

  const hal::Clock& clock_;
  UartPort port_;
  Idle idle_;
  ByteRing<RxCapacity> rx_;
  ByteRing<TxCapacity> tx_;
  UartCounters counters_;      // written by on_rx_interrupt only
  volatile bool sending_ = false;  // a byte is in the UART and its interrupt will follow
};

}  // namespace fastnav::mcu::cmsdk
