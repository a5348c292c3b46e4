#pragma once
// The board's end of the host link (hal/host_link's protocol version 1): reads requests from
// the host-link UART, keeps the map being uploaded, hands runs to the controller, answers
// status and sends telemetry. Called from the firmware's main loop; no thread, no heap, no
// exceptions, and a bounded amount of work per call.
#include <cstdint>

#include "fastnav/core/geometry.hpp"
#include "fastnav/firmware/board_control.hpp"
#include "fastnav/firmware/board_health.hpp"
#include "fastnav/firmware/map_store.hpp"
#include "fastnav/hal/byte_stream.hpp"
#include "fastnav/hal/time.hpp"
#include "fastnav/host_link/frame.hpp"
#include "fastnav/host_link/messages.hpp"

namespace fastnav::firmware {

struct HostLinkStats {
  std::uint32_t requests = 0;      ///< frames handled
  std::uint32_t errors_sent = 0;   ///< requests refused with an `error` reply
  std::uint32_t telemetry_sent = 0;
  std::uint32_t send_failures = 0; ///< replies the UART did not take in time
  std::uint32_t retries = 0;       ///< requests received again, answered with the same reply
  /// Requests that change the map, the start or the run (map_*, set_start, set_goal, stop),
  /// applied or refused; hello, status and subscribe do not count.
  std::uint32_t commands = 0;
};

class HostLinkService {
 public:
  /// Bytes read from the link per poll() at most: a flood cannot hold up the control loop.
  static constexpr std::size_t kMaxBytesPerPoll = 512;
  /// How long a reply may wait for room in the UART's transmitter.
  static constexpr hal::Micros kSendTimeoutUs = 50 * hal::kMicrosPerMilli;
  /// A request received again (same type, sequence and CRC) within this long is a retry whose
  /// reply was lost: it gets the same reply again and is not applied twice (a goal resent
  /// after a lost ack must not meet `busy` from the run it started).
  static constexpr hal::Micros kRetryWindowUs = 2 * hal::kMicrosPerSecond;

  /// `firmware_version` goes in the hello reply; `health` answers health_request (null: the
  /// request is refused as unknown_type). The references must outlive the service.
  HostLinkService(hal::ByteStream& link, MapStore& map, BoardControl& control, std::uint16_t firmware_version,
                  const BoardHealth* health = nullptr) noexcept;

  /// Loads a map the image carries (its compiled-in default) as if uploaded, with a start.
  /// False if it does not fit the store. O(cells).
  bool load_map(const core::GridView& map, const core::GridFrame& frame, const core::Pose2& start) noexcept;

  /// Starts a run to `goal` on the map held, as a set_goal request does (the image's
  /// compiled-in run): nullopt when it started, else the error the request would be refused
  /// with. O(1) plus the controller's start.
  std::optional<host_link::ErrorCode> start_run(const core::Vec2& goal) noexcept;

  /// Reads what the host sent (never waits), answers every complete request, and sends
  /// telemetry when it is due. O(kMaxBytesPerPoll + cells of the map chunks received).
  void poll(hal::Micros now_us) noexcept;

  /// Whether a complete map is held (uploaded and checked, or loaded). O(1).
  bool has_map() const noexcept { return map_complete_; }
  core::GridFrame frame() const noexcept { return frame_; }
  const HostLinkStats& stats() const noexcept { return stats_; }
  const host_link::ReaderStats& reader_stats() const noexcept { return reader_.stats(); }

 private:
  void handle(const host_link::Received& request, hal::Micros now_us) noexcept;
  /// The reply to one request: nullopt for an ack, else the error to send.
  std::optional<host_link::ErrorCode> apply(host_link::MessageType type, std::span<const std::uint8_t> payload,
                                            hal::Micros now_us) noexcept;
  std::optional<host_link::ErrorCode> map_begin(std::span<const std::uint8_t> payload) noexcept;
  std::optional<host_link::ErrorCode> map_data(std::span<const std::uint8_t> payload) noexcept;
  std::optional<host_link::ErrorCode> map_end(std::span<const std::uint8_t> payload) noexcept;
  std::optional<host_link::ErrorCode> set_start(std::span<const std::uint8_t> payload) noexcept;
  std::optional<host_link::ErrorCode> set_goal(std::span<const std::uint8_t> payload) noexcept;
  /// Whether the cells from `offset` on are `cells` already (a chunk sent twice). O(cells).
  bool holds(std::uint32_t offset, std::span<const std::uint8_t> cells) const noexcept;
  void send(const host_link::Frame& frame) noexcept;
  /// Sends `reply` and keeps it as the answer to a retry of `request`.
  void answer(const host_link::Received& request, const host_link::Frame& reply, hal::Micros now_us) noexcept;

  hal::ByteStream& link_;
  MapStore& map_;
  BoardControl& control_;
  std::uint16_t firmware_version_;
  const BoardHealth* health_;
  host_link::FrameReader reader_;
  // The upload in progress, and the map it gives.
  bool uploading_ = false;
  bool map_complete_ = false;
  std::uint32_t cells_expected_ = 0;
  std::uint32_t cells_received_ = 0;
  std::uint16_t cells_crc_ = 0xFFFF;
  core::GridFrame frame_{};
  bool fresh_start_ = false;  ///< a start set since the last run began
  bool ran_on_map_ = false;   ///< a run began on this map: the next may go on from its end
  core::Pose2 start_{};
  // The last request that changed something, and its reply (for retries).
  bool has_last_ = false;
  std::uint8_t last_type_ = 0;
  std::uint8_t last_sequence_ = 0;
  std::uint16_t last_crc_ = 0;
  hal::Micros last_at_us_ = 0;
  host_link::Frame last_reply_{};
  // Telemetry.
  hal::Micros telemetry_period_us_ = 0;
  hal::Micros next_telemetry_us_ = 0;
  std::uint8_t telemetry_sequence_ = 0;
  HostLinkStats stats_{};
};

}  // namespace fastnav::firmware
