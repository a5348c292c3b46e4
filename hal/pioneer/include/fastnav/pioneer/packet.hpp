#pragma once
// The Pioneer packet codec: framing (FA FB COUNT payload CHK), the checksum, command
// arguments, and a resynchronising reader. Fixed capacity, no heap, no exceptions: it is the
// same code on both sides of the link (the client in hal/pioneer, the emulator in host_sim).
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
inline constexpr std::size_t kMaxPayload = kMaxCount - 2;
inline constexpr std::size_t kMaxFrame = 3 + kMaxCount;

/// The checksum of a payload: 16-bit big-endian word sum, an odd last byte XORed into the low
/// byte. O(n), allocates nothing.
std::uint16_t checksum(std::span<const std::uint8_t> payload) noexcept;

/// One encoded packet, header to checksum. `size == 0` means it could not be built (too long).
struct Frame {
  std::array<std::uint8_t, kMaxFrame> bytes{};
  std::size_t size = 0;
  std::span<const std::uint8_t> view() const noexcept { return {bytes.data(), size}; }
  bool empty() const noexcept { return size == 0; }
};

/// Frames a payload (type/command byte first). Empty frame if payload is empty or longer than
/// kMaxPayload. O(n).
Frame encode(std::span<const std::uint8_t> payload) noexcept;
/// A command without argument (PULSE, STOP, E_STOP, SYNCn, ...).
Frame encode_command(std::uint8_t command) noexcept;
inline Frame encode_command(Command c) noexcept { return encode_command(static_cast<std::uint8_t>(c)); }
/// A command with an integer argument; the magnitude saturates at 32767.
Frame encode_command(Command c, std::int32_t value) noexcept;
/// A command with a string argument (length byte, characters, NUL as ARIA sends it); strings
/// longer than 200 characters are cut.
Frame encode_command(Command c, std::string_view text) noexcept;

/// A decoded command (client to robot) with its argument, if any.
struct CommandPacket {
  enum class Argument : std::uint8_t { none, integer, string, malformed };
  std::uint8_t command = 0;
  Argument argument = Argument::none;
  std::int32_t value = 0;        ///< for integer (signed)
  std::string_view text{};       ///< for string: a view into the payload it was parsed from
};
/// Parses a command payload. An unknown argument type byte, or a truncated argument, gives
/// Argument::malformed (VEL2's packed bytes are the one command whose 0x3B argument is read as
/// two signed bytes by the caller). O(n).
CommandPacket parse_command(std::span<const std::uint8_t> payload) noexcept;

/// What the reader produced from its input.
enum class ReadEvent : std::uint8_t {
  none,          ///< needs more bytes
  packet,        ///< packet() holds a payload with a good checksum
  bad_checksum,  ///< a framed packet failed its checksum; its bytes after FA are rescanned
  bad_length,    ///< COUNT was below 3 or above the bound; the header is skipped
  abandoned,     ///< a partial packet timed out (no byte for the inter-byte time-out)
};

struct ReaderStats {
  std::uint32_t packets = 0;
  std::uint32_t bad_checksums = 0;
  std::uint32_t bad_lengths = 0;
  std::uint32_t abandoned = 0;
  std::uint64_t junk_bytes = 0;  ///< bytes skipped while looking for a header
};

/// A streaming reader that finds packets in a byte stream with garbage, bit flips and cuts.
/// After a bad checksum it rescans every byte after the false header, so a real packet that
/// started inside the false one's span is still found. Holds at most kMaxFrame bytes of
/// pending packet plus a replay buffer of the same size; allocates nothing.
///
/// Use: feed() bytes, then call next() until it returns none; feed() takes only what fits and
/// says how much it took.
class PacketReader {
 public:
  /// `max_count` bounds COUNT (3..255): 200 for P2OS, 249 for AROS, 255 as ARIA.
  /// `inter_byte_timeout_us` abandons a partial packet after that much silence (ARIA: 100 ms).
  explicit PacketReader(std::size_t max_count = kMaxCount,
                        std::int64_t inter_byte_timeout_us = 100000) noexcept;

  /// Takes up to all of `bytes` (received at `now_us`); returns how many it took. O(n).
  std::size_t feed(std::span<const std::uint8_t> bytes, std::int64_t now_us) noexcept;
  /// The next event from the bytes fed so far. O(bytes consumed); amortised O(1) per byte,
  /// O(kMaxFrame) per bad checksum.
  ReadEvent next() noexcept;
  /// Abandons a partial packet if nothing arrived since `now_us - inter_byte_timeout`.
  /// Returns abandoned if it did. O(1).
  ReadEvent expire(std::int64_t now_us) noexcept;
  /// The payload of the last `packet` event; valid until the next call to feed/next/expire.
  std::span<const std::uint8_t> packet() const noexcept;
  const ReaderStats& stats() const noexcept { return stats_; }
  /// Forgets everything pending (after a reconnect).
  void reset() noexcept;

 private:
  // implementation-defined fixed buffers (see packet.cpp)
  std::size_t max_count_;
  std::int64_t inter_byte_timeout_us_;
  std::int64_t last_byte_us_ = 0;
  std::array<std::uint8_t, 2 * kMaxFrame> input_{};  ///< bytes fed, not yet scanned (a ring)
  std::size_t input_head_ = 0, input_size_ = 0;
  std::array<std::uint8_t, kMaxFrame> pending_{};    ///< the packet being assembled
  std::size_t pending_size_ = 0;
  std::array<std::uint8_t, kMaxPayload> packet_{};   ///< the last good payload
  std::size_t packet_size_ = 0;
  ReaderStats stats_{};
};

}  // namespace fastnav::pioneer
