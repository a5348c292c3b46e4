#pragma once
// The Pioneer packet codec: framing (FA FB COUNT payload CHK), the checksum, command
// arguments, and a resynchronising reader. Fixed capacity, no heap, no exceptions: it is the
// same code on both sides of the link (the client in hal/pioneer, the emulator in host_sim).
// Every function here allocates nothing and never throws.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "fastnav/pioneer/commands.hpp"

namespace fastnav::pioneer {

inline constexpr std::uint8_t kHeader0 = 0xFA;
inline constexpr std::uint8_t kHeader1 = 0xFB;
/// COUNT is one byte: payload + 2 checksum bytes. ARIA accepts up to 255.
inline constexpr std::size_t kMaxCount = 255;
inline constexpr std::size_t kMinCount = 3;  ///< a type/command byte and the checksum
inline constexpr std::size_t kMaxPayload = kMaxCount - 2;
inline constexpr std::size_t kMaxFrame = 3 + kMaxCount;
/// Integer arguments are a sign byte and a 16-bit magnitude; encoding saturates here.
inline constexpr std::int32_t kMaxArgMagnitude = 32767;
/// String arguments longer than this are cut when encoded.
inline constexpr std::size_t kMaxArgString = 200;

/// The checksum of a payload: 16-bit big-endian word sum, an odd last byte XORed into the low
/// byte. O(n), allocates nothing.
std::uint16_t checksum(std::span<const std::uint8_t> payload) noexcept;

/// One encoded packet, header to checksum. `size == 0` means it could not be built.
struct Frame {
  std::array<std::uint8_t, kMaxFrame> bytes{};
  std::size_t size = 0;
  std::span<const std::uint8_t> view() const noexcept { return {bytes.data(), size}; }
  /// The payload inside the frame (type/command byte first), empty for an empty frame.
  std::span<const std::uint8_t> payload() const noexcept {
    return size < 5 ? std::span<const std::uint8_t>{} : std::span<const std::uint8_t>{bytes.data() + 3, size - 5};
  }
  bool empty() const noexcept { return size == 0; }
};

/// Frames a payload (type/command byte first). Empty frame if payload is empty or longer than
/// kMaxPayload. O(n), allocates nothing.
Frame encode(std::span<const std::uint8_t> payload) noexcept;
/// A command without argument (PULSE, STOP, E_STOP, SYNCn, ...). O(1), allocates nothing.
Frame encode_command(std::uint8_t command) noexcept;
inline Frame encode_command(Command c) noexcept { return encode_command(static_cast<std::uint8_t>(c)); }
/// A command with an integer argument: 0x3B for value >= 0, 0x1B and the magnitude for
/// value < 0; the magnitude saturates at kMaxArgMagnitude. O(1), allocates nothing.
Frame encode_command(Command c, std::int32_t value) noexcept;
Frame encode_command(std::uint8_t command, std::int32_t value) noexcept;
/// A command with a string argument: 0x2B, a length byte, the characters and a NUL (as ARIA
/// sends it; the length does not count the NUL). Strings longer than kMaxArgString are cut.
/// O(n), allocates nothing.
Frame encode_command(Command c, std::string_view text) noexcept;
Frame encode_command(std::uint8_t command, std::string_view text) noexcept;

/// A decoded command (client to robot) with its argument, if any.
struct CommandPacket {
  enum class Argument : std::uint8_t { none, integer, string, malformed };
  std::uint8_t command = 0;
  Argument argument = Argument::none;
  std::int32_t value = 0;        ///< for integer (signed, -65535..65535 as received)
  std::string_view text{};       ///< for string: a view into the payload it was parsed from
};
/// Parses a command payload. Argument::malformed for: an empty payload, an unknown argument
/// type byte, a truncated argument, or bytes after the argument (a string may be followed by
/// one NUL, as ARIA sends it, or by none, as the manuals show). VEL2's packed bytes are the one
/// command whose 0x3B argument the caller reads as two signed bytes. O(n), allocates nothing.
CommandPacket parse_command(std::span<const std::uint8_t> payload) noexcept;

/// What the reader produced from its input.
enum class ReadEvent : std::uint8_t {
  none,          ///< needs more bytes
  packet,        ///< packet() holds a payload with a good checksum
  bad_checksum,  ///< a framed packet failed its checksum; its bytes after FA are rescanned
  bad_length,    ///< COUNT was below 3 or above the bound; the header is skipped
  abandoned,     ///< a partial packet timed out; its bytes after FA are rescanned
};

struct ReaderStats {
  std::uint32_t packets = 0;
  std::uint32_t bad_checksums = 0;
  std::uint32_t bad_lengths = 0;
  std::uint32_t abandoned = 0;
  /// Bytes skipped while looking for a header. Not junk: the FA FB of a bad_length header and
  /// the FA of a bad_checksum/abandoned frame; the bytes after that FA are rescanned, and one
  /// counts as junk each time a scan skips it (so the false frame's FB always does).
  std::uint64_t junk_bytes = 0;
};

/// A streaming reader that finds packets in a byte stream with garbage, bit flips and cuts.
/// After a bad checksum (or an abandoned partial packet) it rescans every byte after the false
/// header's FA, so a real packet that started inside the false one's span is still found: those
/// bytes go to a replay buffer that next() drains before new input, one event per call.
/// Holds at most kInputCapacity fed bytes, kMaxFrame bytes of pending packet and kMaxFrame
/// bytes of replay; allocates nothing (about 1.3 KiB inline).
///
/// Use: feed() bytes, call next() until it returns none, then expire(now) when idle (and
/// next() again if it returned abandoned). feed() takes only what fits and says how much.
class PacketReader {
 public:
  static constexpr std::size_t kInputCapacity = 2 * kMaxFrame;

  /// `max_count` bounds COUNT; it is clamped to 3..255 (200 for P2OS, 249 for AROS, 255 as
  /// ARIA). `inter_byte_timeout_us` abandons a partial packet after that much silence (ARIA:
  /// 100 ms). O(1).
  explicit PacketReader(std::size_t max_count = kMaxCount,
                        std::int64_t inter_byte_timeout_us = 100000) noexcept;

  /// Takes up to all of `bytes` (received at `now_us`), at most the free input space
  /// (kInputCapacity minus bytes fed but not yet scanned); returns how many it took.
  /// O(bytes taken), allocates nothing.
  std::size_t feed(std::span<const std::uint8_t> bytes, std::int64_t now_us) noexcept;
  /// The next event from the bytes fed so far: scans replayed bytes first, then fed bytes,
  /// until one event. O(bytes scanned) <= O(kInputCapacity + kMaxFrame) per call; amortised
  /// O(1) per byte fed, plus O(kMaxFrame) per bad checksum. Allocates nothing.
  ReadEvent next() noexcept;
  /// Abandons a partial packet if nothing was fed since `now_us - inter_byte_timeout` and
  /// every fed byte has been scanned (call next() until none first). Returns abandoned if it
  /// did (its bytes after FA then wait in the replay buffer for next()), else none.
  /// O(kMaxFrame), allocates nothing.
  ReadEvent expire(std::int64_t now_us) noexcept;
  /// The payload of the last `packet` event (type/command byte first); valid until the next
  /// call to next() or reset(). O(1).
  std::span<const std::uint8_t> packet() const noexcept { return {packet_.data(), packet_size_}; }
  const ReaderStats& stats() const noexcept { return stats_; }
  std::size_t max_count() const noexcept { return max_count_; }
  /// True while a packet is partly assembled (expire() may abandon it).
  bool partial() const noexcept { return pending_size_ != 0; }
  /// Forgets every byte held (after a reconnect); keeps the stats. O(1).
  void reset() noexcept;

 private:
  bool take_byte(std::uint8_t& b) noexcept;
  void replay_pending_after_header() noexcept;
  ReadEvent scan(std::uint8_t b) noexcept;

  std::size_t max_count_;
  std::int64_t inter_byte_timeout_us_;
  std::int64_t last_byte_us_ = 0;
  std::array<std::uint8_t, kInputCapacity> input_{};  ///< bytes fed, not yet scanned (a ring)
  std::size_t input_head_ = 0, input_size_ = 0;
  std::array<std::uint8_t, kMaxFrame> replay_{};     ///< bytes to rescan before new input
  std::size_t replay_head_ = 0, replay_end_ = 0;
  std::array<std::uint8_t, kMaxFrame> pending_{};    ///< the packet being assembled
  std::size_t pending_size_ = 0;
  std::array<std::uint8_t, kMaxPayload> packet_{};   ///< the last good payload
  std::size_t packet_size_ = 0;
  ReaderStats stats_{};
};

}  // namespace fastnav::pioneer
