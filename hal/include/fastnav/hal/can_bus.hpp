#pragma once
// A classic CAN bus (11- or 29-bit identifiers, up to 8 data bytes). The SocketCAN backend
// and the host bridge implement it; nothing here depends on Linux.
#include <array>
#include <cstdint>

#include "fastnav/hal/io_result.hpp"
#include "fastnav/hal/time.hpp"

namespace fastnav::hal {

struct CanFrame {
  static constexpr std::uint32_t kMaxStandardId = 0x7FF;
  static constexpr std::uint32_t kMaxExtendedId = 0x1FFFFFFF;
  std::uint32_t id = 0;
  bool extended = false;  ///< a 29-bit identifier
  std::uint8_t length = 0;  ///< 0..8 data bytes
  std::array<std::uint8_t, 8> data{};
  /// A remote transmission request (no data; `length` is the requested length).
  bool remote = false;
  /// An error frame, reported by the controller, never sent on the wire: `id` holds the
  /// error classes (CanErrorClass bits), `data` the details (decode_can_error). Received only
  /// from a bus opened with error reporting; a bus refuses to send one.
  bool error = false;
  constexpr bool valid() const noexcept {
    return length <= 8 && id <= (extended ? kMaxExtendedId : kMaxStandardId);
  }
};

/// The error classes of an error frame: Linux's CAN_ERR_* bits (linux/can/error.h), which
/// are the kernel's ABI, so they are spelled out here without a Linux header.
enum class CanErrorClass : std::uint32_t {
  tx_timeout = 0x001,   ///< the transmission timed out
  arbitration = 0x002,  ///< lost arbitration (data[0]: the bit)
  controller = 0x004,   ///< controller problems (data[1]: CanControllerError bits)
  protocol = 0x008,     ///< protocol violation (data[2]: type, data[3]: location)
  transceiver = 0x010,  ///< transceiver status (data[4])
  no_ack = 0x020,       ///< nobody acknowledged the frame
  bus_off = 0x040,      ///< the controller went bus-off
  bus_error = 0x080,    ///< a bus error (may flood)
  restarted = 0x100,    ///< the controller was restarted
  counters = 0x200,     ///< data[6]/data[7] hold the TX/RX error counters
};

/// data[1] of an error frame with CanErrorClass::controller.
enum class CanControllerError : std::uint8_t {
  rx_overflow = 0x01,
  tx_overflow = 0x02,
  rx_warning = 0x04,
  tx_warning = 0x08,
  rx_passive = 0x10,
  tx_passive = 0x20,
  active = 0x40,  ///< back to error-active
};

/// An error frame taken apart. O(1), allocates nothing.
struct CanError {
  std::uint32_t classes = 0;           ///< CanErrorClass bits
  std::uint8_t controller = 0;         ///< CanControllerError bits (with controller)
  std::uint8_t protocol_type = 0;      ///< data[2] (with protocol)
  std::uint8_t protocol_location = 0;  ///< data[3] (with protocol)
  std::uint8_t tx_error_count = 0;     ///< data[6] (with counters)
  std::uint8_t rx_error_count = 0;     ///< data[7] (with counters)
  constexpr bool has(CanErrorClass c) const noexcept { return (classes & static_cast<std::uint32_t>(c)) != 0; }
  constexpr bool has(CanControllerError c) const noexcept {
    return (controller & static_cast<std::uint8_t>(c)) != 0;
  }
};

constexpr CanError decode_can_error(const CanFrame& frame) noexcept {
  CanError e;
  if (!frame.error) return e;
  e.classes = frame.id & 0x1FFFFFFFU;
  e.controller = frame.data[1];
  e.protocol_type = frame.data[2];
  e.protocol_location = frame.data[3];
  e.tx_error_count = frame.data[6];
  e.rx_error_count = frame.data[7];
  return e;
}

/// The name of one error class ("bus-off", "no ACK", ...); "?" for a value that is not one
/// class. O(1).
constexpr const char* to_string(CanErrorClass c) noexcept {
  switch (c) {
    case CanErrorClass::tx_timeout: return "TX timeout";
    case CanErrorClass::arbitration: return "lost arbitration";
    case CanErrorClass::controller: return "controller problem";
    case CanErrorClass::protocol: return "protocol violation";
    case CanErrorClass::transceiver: return "transceiver status";
    case CanErrorClass::no_ack: return "no ACK";
    case CanErrorClass::bus_off: return "bus-off";
    case CanErrorClass::bus_error: return "bus error";
    case CanErrorClass::restarted: return "controller restarted";
    case CanErrorClass::counters: return "error counters";
  }
  return "?";
}

/// A receive filter with SocketCAN's CAN_RAW_FILTER meaning: a frame passes when
/// (frame id & mask) == (id & mask); the frame format (11/29 bit) must equal `extended`
/// unless `any_format`; remote frames pass only with `remote_too`; `invert` negates it.
/// A bus with several filters passes a frame that any of them passes.
struct CanFilter {
  std::uint32_t id = 0;
  std::uint32_t mask = 0;  ///< 0 passes every id
  bool extended = false;
  bool any_format = false;
  bool remote_too = false;
  bool invert = false;

  /// Exactly one identifier of one format, data frames only.
  static constexpr CanFilter exact(std::uint32_t id, bool extended = false) noexcept {
    return CanFilter{id, extended ? CanFrame::kMaxExtendedId : CanFrame::kMaxStandardId, extended, false, false, false};
  }
  /// Whether `frame` passes (error frames are not filtered by id filters). O(1).
  constexpr bool passes(const CanFrame& frame) const noexcept {
    const bool format_ok = any_format || frame.extended == extended;
    const bool kind_ok = remote_too || !frame.remote;
    const bool id_ok = (frame.id & mask) == (id & mask);
    return (format_ok && kind_ok && id_ok) != invert;
  }
};

class CanBus {
 public:
  virtual ~CanBus() = default;
  /// Queues one frame, waiting at most `timeout_us` for room in the transmit queue. An invalid
  /// frame is refused with IoStatus::error. ok means bytes == 1 (one frame). Allocates nothing.
  virtual IoResult send(const CanFrame& frame, Micros timeout_us) noexcept = 0;
  /// Receives one frame, waiting at most `timeout_us`. ok means `frame` was written; it may be
  /// an error frame (`frame.error`, see decode_can_error) on a bus opened to report them.
  /// Implementations allow one thread sending while another receives.
  virtual IoResult receive(CanFrame& frame, Micros timeout_us) noexcept = 0;
};

}  // namespace fastnav::hal
