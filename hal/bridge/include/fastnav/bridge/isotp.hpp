#pragma once
// The segmentation codec of the host bridge: ISO 15765-2 (ISO-TP) on classic CAN, normal
// addressing, as pure code: no I/O, no clock of its own (times come in as arguments), no
// heap, no exceptions. A Channel joins one Sender and one Receiver on a CAN id pair, so both
// directions of a byte stream share the pair: each side sends its data frames and its flow
// control on its own TX id and reads the other side's on its RX id.
//
// Frames (byte 0 high nibble = the PCI type; see hal/bridge/README.md for the full spec):
//   single      0x0L  d1..dL                 L = 1..7 data bytes
//   first       0x1H  LL d1..d6              length (H<<8|LL) = 8..4095
//   consecutive 0x2N  d1..d7                 N = sequence 0..15, the first CF is 1
//   flow ctl    0x3S  BS STmin               S: 0 clear to send, 1 wait, 2 overflow
// The receiver's reaction to damage (ISO's, made exact, plus duplicate tolerance):
//   a CF with the previous sequence number is a duplicate: dropped, counted, reception goes on;
//   a CF with any other wrong number: the message is dropped and counted (lost), the receiver
//     waits for the next single or first frame (resync);
//   a single/first frame during a reception: the old message is dropped (interrupted);
//   no CF for n_cr_us: the message is dropped (timeout);
//   malformed frames and CFs outside a reception are dropped and counted.
// Every call is O(frame) or O(message) and allocates nothing.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "fastnav/hal/can_bus.hpp"
#include "fastnav/hal/time.hpp"

namespace fastnav::bridge::isotp {

inline constexpr std::size_t kMaxMessage = 4095;  ///< the 12-bit FF_DL
inline constexpr std::size_t kSingleMax = 7;
inline constexpr std::size_t kFirstData = 6;
inline constexpr std::size_t kConsecutiveData = 7;

enum class Pci : std::uint8_t { single = 0, first = 1, consecutive = 2, flow_control = 3 };
enum class FlowStatus : std::uint8_t { clear_to_send = 0, wait = 1, overflow = 2 };

/// The separation time an STmin byte asks for: 0x00..0x7F milliseconds, 0xF1..0xF9 100..900
/// microseconds; the reserved values mean the maximum, 127 ms (ISO 15765-2, 9.6.5.4). O(1).
constexpr hal::Micros st_min_us(std::uint8_t raw) noexcept {
  if (raw <= 0x7F) return static_cast<hal::Micros>(raw) * hal::kMicrosPerMilli;
  if (raw >= 0xF1 && raw <= 0xF9) return static_cast<hal::Micros>(raw - 0xF0) * 100;
  return 127 * hal::kMicrosPerMilli;
}

struct Config {
  std::uint8_t block_size = 8;   ///< BS this receiver grants (0: the whole message in one block)
  std::uint8_t st_min = 0;       ///< STmin this receiver asks for (raw byte)
  hal::Micros n_bs_us = 1000 * hal::kMicrosPerMilli;  ///< sender: longest wait for a flow control
  hal::Micros n_cr_us = 1000 * hal::kMicrosPerMilli;  ///< receiver: longest gap between CFs
  /// Receiver: while it has no room for a message it sends FC WAIT this often (< n_bs_us).
  hal::Micros wait_interval_us = 300 * hal::kMicrosPerMilli;
  std::uint8_t max_wait_frames = 20;  ///< N_WFTmax: WAITs a sender accepts, a receiver sends, per message
  /// Sender: the least time between two CFs, whatever the peer's STmin (0: as fast as it allows).
  hal::Micros min_separation_us = 0;
  bool padding = true;          ///< pad every frame to 8 bytes (receivers accept both)
  std::uint8_t pad_byte = 0xCC;
};

/// One frame's payload (the CAN data field).
struct Pdu {
  std::array<std::uint8_t, 8> data{};
  std::uint8_t length = 0;
  std::span<const std::uint8_t> view() const noexcept { return {data.data(), length}; }
};

/// The flow-control frame for `status`. O(1).
Pdu make_flow_control(FlowStatus status, std::uint8_t block_size, std::uint8_t st_min, const Config& config) noexcept;

struct SenderStats {
  std::uint64_t messages = 0;       ///< sent completely
  std::uint64_t bytes = 0;          ///< payload bytes of those
  std::uint64_t frames = 0;         ///< SF + FF + CF handed out
  std::uint64_t flow_controls = 0;  ///< FC frames taken while waiting for one
  std::uint64_t waits = 0;          ///< FC WAIT among them
  std::uint64_t fc_timeouts = 0;    ///< messages given up: no FC within n_bs_us
  std::uint64_t overflows = 0;      ///< messages the receiver refused (FC OVFLW)
  std::uint64_t wait_limit = 0;     ///< messages given up after max_wait_frames WAITs
  std::uint64_t aborted = 0;        ///< messages abort() cut short
  std::uint64_t unexpected_fc = 0;  ///< FC frames when none was awaited, or malformed
};

enum class SendStep : std::uint8_t {
  idle,    ///< nothing to send (the last message is complete, or none was started)
  frame,   ///< send `out` now, then call next() again
  wait,    ///< call next() again at `wake_us` or when a flow control arrives
  failed,  ///< the message was given up (see failure()); idle on the next start()
};
enum class SendFailure : std::uint8_t { none, fc_timeout, overflow, wait_limit, aborted };
constexpr const char* to_string(SendFailure f) noexcept {
  switch (f) {
    case SendFailure::none: return "none";
    case SendFailure::fc_timeout: return "no flow control from the receiver";
    case SendFailure::overflow: return "the receiver refused the message (overflow)";
    case SendFailure::wait_limit: return "the receiver kept asking to wait";
    case SendFailure::aborted: return "aborted";
  }
  return "?";
}

class Sender {
 public:
  explicit Sender(const Config& config = {}) noexcept : config_(config) {}

  enum class Start : std::uint8_t { ok, busy, empty, too_long };
  /// Copies `message` (1..kMaxMessage bytes) to send it. busy while another is in flight. O(n).
  Start start(std::span<const std::uint8_t> message, hal::Micros now_us) noexcept;
  /// The next step of the message in flight (see SendStep). O(1).
  SendStep next(hal::Micros now_us, Pdu& out, hal::Micros& wake_us) noexcept;
  /// A flow-control frame from the peer (a payload whose PCI type is flow_control). O(1).
  void on_flow_control(std::span<const std::uint8_t> payload, hal::Micros now_us) noexcept;
  /// Gives the message in flight up (counted as aborted). O(1).
  void abort() noexcept;

  bool busy() const noexcept { return state_ != State::idle && state_ != State::failed; }
  SendFailure failure() const noexcept { return failure_; }
  const SenderStats& stats() const noexcept { return stats_; }

 private:
  enum class State : std::uint8_t { idle, first, wait_fc, consecutive, failed };
  void fail(SendFailure f) noexcept;
  Pdu pad(Pdu p) const noexcept;

  Config config_;
  State state_ = State::idle;
  SendFailure failure_ = SendFailure::none;
  std::array<std::uint8_t, kMaxMessage> buffer_{};
  std::size_t length_ = 0, offset_ = 0;
  std::uint8_t sequence_ = 0;
  std::uint8_t block_left_ = 0;    ///< CFs left in this block (0 with block_unbounded_)
  bool block_unbounded_ = false;
  std::uint8_t waits_ = 0;
  hal::Micros separation_us_ = 0;
  hal::Micros deadline_us_ = 0;     ///< wait_fc: give up at
  hal::Micros next_cf_us_ = 0;      ///< consecutive: not before
  SenderStats stats_{};
};

struct ReceiverStats {
  std::uint64_t messages = 0;       ///< delivered
  std::uint64_t bytes = 0;          ///< payload bytes delivered
  std::uint64_t frames = 0;         ///< data frames taken (SF, FF, CF)
  std::uint64_t duplicates = 0;     ///< CFs that repeated the previous one: dropped
  std::uint64_t lost = 0;           ///< messages dropped on a sequence gap
  std::uint64_t interrupted = 0;    ///< messages dropped for a new SF/FF
  std::uint64_t timeouts = 0;       ///< messages dropped: no CF within n_cr_us
  std::uint64_t overflows = 0;      ///< messages refused for want of room (FC OVFLW, or an SF dropped)
  std::uint64_t unexpected = 0;     ///< CFs outside a reception
  std::uint64_t malformed = 0;      ///< frames that are not ISO-TP (bad PCI, lengths)
  std::uint64_t waits_sent = 0;     ///< FC WAIT sent while the consumer had no room
  /// Messages dropped in all, for any reason (lost + interrupted + timeouts + overflows).
  std::uint64_t dropped() const noexcept { return lost + interrupted + timeouts + overflows; }
};

/// What one received frame (or the passing of time) produced.
struct ReceiveOutput {
  std::span<const std::uint8_t> message{};  ///< a complete message (valid until the next call)
  bool reply = false;                       ///< send `reply_pdu` (a flow control) now
  Pdu reply_pdu{};
  bool has_message() const noexcept { return !message.empty(); }
};

class Receiver {
 public:
  explicit Receiver(const Config& config = {}) noexcept : config_(config) {}

  /// One data frame's payload (PCI single, first or consecutive; a flow control is refused
  /// as malformed: the Channel routes those to its Sender). `room` is how many bytes the
  /// consumer can take now: a first frame longer than `room` gets FC WAIT until poll() sees
  /// enough room (or FC OVFLW beyond kMaxMessage or after max_wait_frames), a single frame
  /// longer than `room` is dropped. O(frame), or O(message) to copy a completed one out.
  ReceiveOutput on_frame(std::span<const std::uint8_t> payload, hal::Micros now_us, std::size_t room) noexcept;
  /// The passing of time and of room: the CF timeout, and the answer to a first frame that
  /// is waiting for room. O(1).
  ReceiveOutput poll(hal::Micros now_us, std::size_t room) noexcept;
  /// When poll() has something to do next (the CF deadline or the next WAIT); -1 if never.
  hal::Micros next_deadline_us() const noexcept;

  bool receiving() const noexcept { return state_ != State::idle; }
  const ReceiverStats& stats() const noexcept { return stats_; }

 private:
  enum class State : std::uint8_t { idle, waiting_room, consecutive };
  ReceiveOutput accept_first(hal::Micros now_us, std::size_t room) noexcept;
  ReceiveOutput grant(hal::Micros now_us) noexcept;
  Pdu flow(FlowStatus s) const noexcept;

  Config config_;
  State state_ = State::idle;
  std::array<std::uint8_t, kMaxMessage> buffer_{};
  std::size_t length_ = 0, offset_ = 0;
  std::uint8_t expected_ = 0;   ///< sequence number of the next CF
  std::uint8_t block_left_ = 0; ///< CFs until the next FC (0 and block_size 0: no more FC)
  std::uint8_t waits_ = 0;
  hal::Micros deadline_us_ = 0;
  ReceiverStats stats_{};
};

/// Both directions on one id pair. O(frame) per call; allocates nothing.
class Channel {
 public:
  Channel(std::uint32_t tx_id, std::uint32_t rx_id, bool extended, const Config& config = {}) noexcept
      : tx_id_(tx_id), rx_id_(rx_id), extended_(extended), sender_(config), receiver_(config) {}

  /// Whether `frame` belongs to this channel (data frame, the RX id and format).
  bool accepts(const hal::CanFrame& frame) const noexcept {
    return !frame.error && !frame.remote && frame.extended == extended_ && frame.id == rx_id_;
  }
  /// A frame of the peer: flow controls go to the sender, everything else to the receiver.
  /// Frames that accepts() refuses are ignored (an empty output). O(frame).
  ReceiveOutput on_frame(const hal::CanFrame& frame, hal::Micros now_us, std::size_t room) noexcept;
  /// A CAN frame on the TX id carrying `pdu`. O(1).
  hal::CanFrame frame(const Pdu& pdu) const noexcept;

  Sender& sender() noexcept { return sender_; }
  Receiver& receiver() noexcept { return receiver_; }
  const Sender& sender() const noexcept { return sender_; }
  const Receiver& receiver() const noexcept { return receiver_; }
  std::uint32_t tx_id() const noexcept { return tx_id_; }
  std::uint32_t rx_id() const noexcept { return rx_id_; }
  bool extended() const noexcept { return extended_; }

 private:
  std::uint32_t tx_id_, rx_id_;
  bool extended_;
  Sender sender_;
  Receiver receiver_;
};

}  // namespace fastnav::bridge::isotp
