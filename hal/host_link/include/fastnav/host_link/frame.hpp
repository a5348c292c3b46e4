#pragma once
// The host link's framing (fastnav host link protocol, version 1): how a Linux host and the
// firmware exchange commands and status over the board's second UART (or through
// `fastnav bridge`). Pure code for both sides: fixed capacity, no heap, no exceptions, and
// every function here allocates nothing.
//
//   offset  size  field
//   0       2     sync: 0x46 0x4E ("FN")
//   2       1     protocol version (kProtocolVersion)
//   3       1     message type (messages.hpp)
//   4       1     sequence number: a reply carries its request's
//   5       2     payload length N, little-endian, 0..kMaxPayload
//   7       N     payload (little-endian fields)
//   7+N     2     CRC-16/CCITT-FALSE of bytes 2 .. 6+N, little-endian
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

namespace fastnav::host_link {

inline constexpr std::uint8_t kSync0 = 0x46;
inline constexpr std::uint8_t kSync1 = 0x4E;
inline constexpr std::uint8_t kProtocolVersion = 1;
inline constexpr std::size_t kHeaderSize = 7;
inline constexpr std::size_t kCrcSize = 2;
/// Bounds every payload (a map chunk carries up to kMaxPayload - 4 cells).
inline constexpr std::size_t kMaxPayload = 256;
inline constexpr std::size_t kMaxFrame = kHeaderSize + kMaxPayload + kCrcSize;

/// CRC-16/CCITT-FALSE (polynomial 0x1021, initial 0xFFFF, no reflection, no final XOR; the
/// check value of "123456789" is 0x29B1), continued from `crc`. O(n), allocates nothing.
std::uint16_t crc16(std::span<const std::uint8_t> bytes, std::uint16_t crc = 0xFFFF) noexcept;

/// One frame, sync to CRC. `size == 0` means it could not be built.
struct Frame {
  std::array<std::uint8_t, kMaxFrame> bytes{};
  std::size_t size = 0;
  std::span<const std::uint8_t> view() const noexcept { return {bytes.data(), size}; }
  bool empty() const noexcept { return size == 0; }
};

/// Frames a payload. Empty frame if the payload is longer than kMaxPayload. O(n), allocates
/// nothing.
Frame encode_frame(std::uint8_t type, std::uint8_t sequence, std::span<const std::uint8_t> payload) noexcept;

/// A frame the reader accepted: its fields and a view of its payload (valid until the next
/// feed() or next() call).
struct Received {
  std::uint8_t version = 0;
  std::uint8_t type = 0;
  std::uint8_t sequence = 0;
  std::span<const std::uint8_t> payload{};
};

enum class ReadEvent : std::uint8_t {
  none,         ///< needs more bytes
  frame,        ///< frame() holds a frame with a good CRC (of any version: the caller decides)
  bad_crc,      ///< a frame failed its CRC; the bytes after its sync are rescanned
  bad_length,   ///< a header gave a length above kMaxPayload; the bytes after its sync are rescanned
  abandoned,    ///< a partial frame timed out (expire()); the bytes after its sync are rescanned
};

struct ReaderStats {
  std::uint32_t frames = 0;
  std::uint32_t bad_crcs = 0;
  std::uint32_t bad_lengths = 0;
  std::uint32_t abandoned = 0;
  std::uint64_t junk_bytes = 0;  ///< bytes skipped while looking for a sync
};

/// A streaming reader that finds frames in a byte stream with garbage, bit flips and cuts.
/// After a bad CRC, a bad length or an abandoned partial frame it drops only the first sync
/// byte and scans again, so a real frame that began inside the false one is still found.
/// Holds at most kCapacity bytes (about 0.5 KiB inline); allocates nothing.
///
/// Use: feed() bytes, call next() until it returns none; call expire(now) when the line is
/// quiet, then next() again.
class FrameReader {
 public:
  static constexpr std::size_t kCapacity = 2 * kMaxFrame;

  /// `inter_byte_timeout_us`: a partial frame is abandoned after this much silence. O(1).
  explicit FrameReader(std::int64_t inter_byte_timeout_us = 100000) noexcept;

  /// Takes as many of `bytes` as fit (kCapacity minus what is held) and says how many.
  /// O(bytes taken), allocates nothing.
  std::size_t feed(std::span<const std::uint8_t> bytes, std::int64_t now_us) noexcept;
  /// The next event from the bytes held. O(kCapacity) per call at most; amortised O(1) per
  /// byte fed plus O(kMaxFrame) per bad frame. Allocates nothing.
  ReadEvent next() noexcept;
  /// The frame of the last `frame` event. O(1).
  const Received& frame() const noexcept { return frame_; }
  /// Abandons a partial frame when nothing arrived for the time-out; true if it did (next()
  /// then reports `abandoned` once). O(1).
  bool expire(std::int64_t now_us) noexcept;
  /// Forgets every byte held (after a reconnect). O(1).
  void reset() noexcept;
  const ReaderStats& stats() const noexcept { return stats_; }

 private:
  void drop_front(std::size_t n) noexcept;

  std::array<std::uint8_t, kCapacity> buffer_{};
  std::size_t held_ = 0;
  std::size_t consumed_ = 0;  ///< bytes of the last frame returned, dropped on the next call
  std::int64_t timeout_us_;
  std::int64_t last_byte_us_ = 0;
  bool abandon_pending_ = false;
  Received frame_{};
  ReaderStats stats_{};
};

}  // namespace fastnav::host_link
