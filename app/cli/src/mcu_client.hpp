#pragma once
// The host's end of the host link (`fastnav mcu`, hal/host_link's protocol version 1): each
// request with its own sequence number, its reply awaited with a time-out and the request
// sent again when none comes (the board answers a retry with the same reply, so nothing is
// applied twice), a map uploaded in chunks with its CRC. Host code: errors are hal::Result
// values naming what the board refused, or the silence.
#include <cstdint>
#include <vector>

#include "fastnav/core/geometry.hpp"
#include "fastnav/core/grid.hpp"
#include "fastnav/hal/byte_stream.hpp"
#include "fastnav/hal/result.hpp"
#include "fastnav/hal/time.hpp"
#include "fastnav/host_link/messages.hpp"

namespace fastnav::cli {

struct McuTiming {
  hal::Micros reply_timeout_us = 500 * hal::kMicrosPerMilli;  ///< per attempt
  int attempts = 4;
};

class McuClient {
 public:
  /// `first_sequence` numbers the first request (callers start at a varying number, so two
  /// runs of the tool do not reuse the same numbers back to back).
  McuClient(hal::ByteStream& link, const hal::Clock& clock, std::uint8_t first_sequence, McuTiming timing = {});

  hal::Result<host_link::HelloReply> hello();
  hal::Result<host_link::Status> status();
  hal::Result<host_link::Health> health();
  /// Uploads `map` (the frame places it; its cells as the core's costs): map_begin, chunks,
  /// map_end with the cells' CRC. The value is the number of chunks sent.
  hal::Result<std::size_t> upload(const core::GridView& map, const core::GridFrame& frame);
  hal::Result<bool> set_start(const core::Pose2& start);
  hal::Result<bool> set_goal(const core::Vec2& goal);
  hal::Result<bool> stop();
  hal::Result<bool> subscribe(std::uint16_t period_ms);
  /// The next telemetry message, waiting at most `timeout_us`.
  hal::Result<host_link::Status> next_telemetry(hal::Micros timeout_us);

 private:
  struct Reply {
    std::uint8_t type = 0;
    std::vector<std::uint8_t> payload;
  };
  /// Sends the request `encode(seq)` builds until a reply to it comes (one of `reply_types`),
  /// or every attempt timed out.
  template <class Encode>
  hal::Result<Reply> transact(host_link::MessageType request, Encode&& encode);
  /// A request answered with a message of type `answer`, decoded; `what` names it in the error.
  template <class T, class Encode, class Decode>
  hal::Result<T> query(host_link::MessageType request, host_link::MessageType answer, Encode&& encode, Decode&& decode,
                       const char* what);
  /// An acknowledged request: true, or the board's refusal.
  template <class Encode>
  hal::Result<bool> command(host_link::MessageType request, Encode&& encode);
  /// The next frame from the board within `timeout_us` (telemetry is kept aside).
  hal::Result<Reply> receive(hal::Micros deadline_us, std::uint8_t sequence, bool want_telemetry);

  hal::ByteStream& link_;
  const hal::Clock& clock_;
  std::uint8_t sequence_;
  McuTiming timing_;
  host_link::FrameReader reader_;
};

/// Millimetres from metres, refused (nullopt) beyond the wire's int32 range or non-finite.
std::optional<std::int32_t> to_mm(double metres);

}  // namespace fastnav::cli
