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
  constexpr bool valid() const noexcept {
    return length <= 8 && id <= (extended ? kMaxExtendedId : kMaxStandardId);
  }
};

class CanBus {
 public:
  virtual ~CanBus() = default;
  /// Queues one frame, waiting at most `timeout_us` for room in the transmit queue. An invalid
  /// frame is refused with IoStatus::error. ok means bytes == 1 (one frame). Allocates nothing.
  virtual IoResult send(const CanFrame& frame, Micros timeout_us) noexcept = 0;
  /// Receives one frame, waiting at most `timeout_us`. ok means `frame` was written.
  virtual IoResult receive(CanFrame& frame, Micros timeout_us) noexcept = 0;
};

}  // namespace fastnav::hal
