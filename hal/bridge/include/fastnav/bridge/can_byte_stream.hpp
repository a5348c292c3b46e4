#pragma once
// A hal::ByteStream tunnelled over a hal::CanBus with the ISO-TP codec (isotp.hpp): each
// write is cut into messages of at most `max_message` bytes, each message goes out as ISO-TP
// frames on the TX id, and the messages that arrive on the RX id are joined into the byte
// stream read() returns. So the unchanged Pioneer client (or any protocol over ByteStream)
// reaches a robot behind a CAN gateway. Flow control is real: a message that does not fit in
// the receive buffer is held with FC WAIT until read() makes room.
//
// Threads: one thread may read while another writes (as PioneerBase does); both take turns at
// receiving from the bus, so neither misses the other's frames. The bus must allow one sender
// and one receiver at a time (every CanBus here does). Allocates only in the constructor.
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include "fastnav/bridge/isotp.hpp"
#include "fastnav/hal/byte_stream.hpp"
#include "fastnav/hal/can_bus.hpp"
#include "fastnav/hal/time.hpp"

namespace fastnav::bridge {

struct CanStreamOptions {
  std::uint32_t tx_id = 0x600;
  std::uint32_t rx_id = 0x601;
  bool extended = false;
  isotp::Config isotp{};
  std::size_t max_message = isotp::kMaxMessage;  ///< bytes per ISO-TP message (1..4095)
  std::size_t rx_capacity = 4 * isotp::kMaxMessage;  ///< received bytes held for read() (>= max_message)
  hal::Micros send_timeout_us = 100 * hal::kMicrosPerMilli;  ///< per flow-control frame we send
};

struct CanStreamStats {
  isotp::SenderStats tx{};
  isotp::ReceiverStats rx{};
  std::uint64_t error_frames = 0;    ///< error frames the bus reported
  std::uint32_t last_error_classes = 0;  ///< hal::CanErrorClass bits of the newest one
  std::uint64_t foreign_frames = 0;  ///< frames for other ids (on a bus without filters)
  std::uint64_t bus_errors = 0;      ///< send/receive calls that failed (not time-outs)
  std::uint64_t failed_writes = 0;   ///< messages given up (no flow control, refused, bus failure)
};

class CanByteStream final : public hal::ByteStream {
 public:
  CanByteStream(hal::CanBus& bus, const hal::Clock& clock, const CanStreamOptions& options = {});
  /// The same over a bus it owns (closed with the stream).
  CanByteStream(std::unique_ptr<hal::CanBus> bus, const hal::Clock& clock, const CanStreamOptions& options = {});
  ~CanByteStream() override = default;
  CanByteStream(const CanByteStream&) = delete;
  CanByteStream& operator=(const CanByteStream&) = delete;

  /// See hal::ByteStream::read: the bytes of the messages received, waiting at most
  /// `timeout_us`. closed once the bus reports closed (the interface went away).
  hal::IoResult read(std::span<std::uint8_t> buffer, hal::Micros timeout_us) noexcept override;
  /// See hal::ByteStream::write. A message the peer does not take (no flow control within
  /// n_bs_us, FC WAIT past the limit) ends the write with timeout and the bytes of the
  /// messages before it; a refused one (FC OVFLW) with error (EMSGSIZE). The message cut off
  /// is abandoned, and its receiver drops it. Blocks at most `timeout_us`.
  hal::IoResult write(std::span<const std::uint8_t> data, hal::Micros timeout_us) noexcept override;
  /// Drops the bytes received and not yet read. O(1).
  void discard_input() noexcept override;

  CanStreamStats stats() const;
  const CanStreamOptions& options() const noexcept { return options_; }

 private:
  void pump(hal::Micros slice_us) noexcept;
  void dispatch(const hal::CanFrame& frame, hal::Micros now_us) noexcept;  // mutex_ held
  void service_receiver(hal::Micros now_us) noexcept;                       // mutex_ held
  void reply(const isotp::ReceiveOutput& out) noexcept;                     // mutex_ held
  std::size_t room() const noexcept { return ring_.size() - used_; }
  hal::Micros wake_limit(hal::Micros now_us, hal::Micros until_us) const noexcept;  // mutex_ held

  std::unique_ptr<hal::CanBus> owned_bus_;  // before bus_: it may be what bus_ refers to
  hal::CanBus& bus_;
  const hal::Clock& clock_;
  CanStreamOptions options_;

  mutable std::mutex mutex_;  // the channel, the ring, the stats
  std::condition_variable changed_;
  std::mutex receive_mutex_;  // who is receiving from the bus
  std::mutex write_mutex_;    // one write at a time
  isotp::Channel channel_;
  std::vector<std::uint8_t> ring_;
  std::size_t head_ = 0, used_ = 0;
  bool closed_ = false;
  int closed_errno_ = 0;
  bool network_down_ = false;  ///< the bus said ENETDOWN: the next read() returns it (once)
  CanStreamStats stats_{};
};

}  // namespace fastnav::bridge
