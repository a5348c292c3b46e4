#pragma once
// A hal::CanBus over a hal::ByteStream (a TCP connection): each frame is one 16-byte record
// in SocketCAN's `struct can_frame` layout on a little-endian host:
//   [0..3] can_id, little endian: the 11- or 29-bit id, bit 31 CAN_EFF_FLAG (29-bit id),
//          bit 30 CAN_RTR_FLAG (remote), bit 29 CAN_ERR_FLAG (an error frame)
//   [4]    DLC 0..8   [5..7] zero   [8..15] data (unused bytes zero)
// The bridge's telemetry side channel uses it, and `fastnav telemetry` reads it. A record
// that is not well formed (DLC > 8, reserved bytes not zero) is dropped, counted, and the
// reader moves on by one byte until records line up again. Allocates nothing.
#include <array>
#include <cstddef>
#include <cstdint>

#include "fastnav/hal/byte_stream.hpp"
#include "fastnav/hal/can_bus.hpp"

namespace fastnav::bridge {

inline constexpr std::size_t kCanRecordSize = 16;
using CanRecord = std::array<std::uint8_t, kCanRecordSize>;

/// The record of `frame`. O(1).
CanRecord encode_can_record(const hal::CanFrame& frame) noexcept;
/// The frame in a record; false if the record is not well formed. O(1).
bool decode_can_record(const std::uint8_t* record, hal::CanFrame& frame) noexcept;

class StreamCanBus final : public hal::CanBus {
 public:
  explicit StreamCanBus(hal::ByteStream& stream) noexcept : stream_(stream) {}
  /// Writes one record (all 16 bytes or the stream's status).
  hal::IoResult send(const hal::CanFrame& frame, hal::Micros timeout_us) noexcept override;
  /// Reads until one whole, well-formed record is in, waiting at most `timeout_us`.
  hal::IoResult receive(hal::CanFrame& frame, hal::Micros timeout_us) noexcept override;
  std::uint64_t malformed() const noexcept { return malformed_; }

 private:
  hal::ByteStream& stream_;
  std::array<std::uint8_t, 4 * kCanRecordSize> buffer_{};
  std::size_t have_ = 0;
  std::uint64_t malformed_ = 0;
};

}  // namespace fastnav::bridge
