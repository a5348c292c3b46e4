#include "fastnav/host_link/frame.hpp"

#include <algorithm>

namespace fastnav::host_link {

std::uint16_t crc16(std::span<const std::uint8_t> bytes, std::uint16_t crc) noexcept {
  for (const std::uint8_t b : bytes) {
    crc = static_cast<std::uint16_t>(crc ^ (static_cast<unsigned>(b) << 8U));
    for (int bit = 0; bit < 8; ++bit) {
      const bool top = (crc & 0x8000U) != 0;
      crc = static_cast<std::uint16_t>(crc << 1U);
      if (top) crc = static_cast<std::uint16_t>(crc ^ 0x1021U);
    }
  }
  return crc;
}

Frame encode_frame(std::uint8_t type, std::uint8_t sequence, std::span<const std::uint8_t> payload) noexcept {
  Frame f;
  if (payload.size() > kMaxPayload) return f;
  auto& b = f.bytes;
  b[0] = kSync0;
  b[1] = kSync1;
  b[2] = kProtocolVersion;
  b[3] = type;
  b[4] = sequence;
  b[5] = static_cast<std::uint8_t>(payload.size() & 0xFFU);
  b[6] = static_cast<std::uint8_t>(payload.size() >> 8U);
  std::copy(payload.begin(), payload.end(), b.begin() + kHeaderSize);
  const std::size_t end = kHeaderSize + payload.size();
  const std::uint16_t crc = crc16(std::span<const std::uint8_t>(b.data() + 2, end - 2));
  b[end] = static_cast<std::uint8_t>(crc & 0xFFU);
  b[end + 1] = static_cast<std::uint8_t>(crc >> 8U);
  f.size = end + kCrcSize;
  return f;
}

FrameReader::FrameReader(std::int64_t inter_byte_timeout_us) noexcept : timeout_us_(inter_byte_timeout_us) {}

std::size_t FrameReader::feed(std::span<const std::uint8_t> bytes, std::int64_t now_us) noexcept {
  drop_front(consumed_);
  consumed_ = 0;
  const std::size_t n = std::min(bytes.size(), kCapacity - held_);
  std::copy_n(bytes.begin(), n, buffer_.begin() + static_cast<std::ptrdiff_t>(held_));
  held_ += n;
  if (n > 0) last_byte_us_ = now_us;
  return n;
}

void FrameReader::drop_front(std::size_t n) noexcept {
  n = std::min(n, held_);
  std::copy(buffer_.begin() + static_cast<std::ptrdiff_t>(n), buffer_.begin() + static_cast<std::ptrdiff_t>(held_),
            buffer_.begin());
  held_ -= n;
}

ReadEvent FrameReader::next() noexcept {
  drop_front(consumed_);
  consumed_ = 0;
  if (abandon_pending_) {
    abandon_pending_ = false;
    drop_front(1);  // the abandoned frame's first sync byte; the rest is scanned again
    ++stats_.abandoned;
    return ReadEvent::abandoned;
  }
  // Skip to the next sync pair (a lone last 0x46 may be the start of one).
  std::size_t skip = 0;
  while (skip < held_ && !(buffer_[skip] == kSync0 && (skip + 1 == held_ || buffer_[skip + 1] == kSync1))) ++skip;
  if (skip > 0) {
    stats_.junk_bytes += skip;
    drop_front(skip);
  }
  if (held_ < kHeaderSize) return ReadEvent::none;
  const std::size_t length = static_cast<std::size_t>(buffer_[5]) | (static_cast<std::size_t>(buffer_[6]) << 8U);
  if (length > kMaxPayload) {
    ++stats_.bad_lengths;
    drop_front(1);
    return ReadEvent::bad_length;
  }
  const std::size_t total = kHeaderSize + length + kCrcSize;
  if (held_ < total) return ReadEvent::none;
  const std::size_t end = kHeaderSize + length;
  const std::uint16_t crc = crc16(std::span<const std::uint8_t>(buffer_.data() + 2, end - 2));
  const std::uint16_t sent =
      static_cast<std::uint16_t>(buffer_[end] | static_cast<std::uint16_t>(buffer_[end + 1] << 8U));
  if (crc != sent) {
    ++stats_.bad_crcs;
    drop_front(1);
    return ReadEvent::bad_crc;
  }
  frame_ = Received{buffer_[2], buffer_[3], buffer_[4], std::span<const std::uint8_t>(buffer_.data() + kHeaderSize, length)};
  consumed_ = total;
  ++stats_.frames;
  return ReadEvent::frame;
}

bool FrameReader::expire(std::int64_t now_us) noexcept {
  drop_front(consumed_);
  consumed_ = 0;
  if (held_ == 0 || abandon_pending_ || now_us - last_byte_us_ < timeout_us_) return false;
  // Only a frame that has begun can be abandoned: junk is skipped by next() anyway.
  if (buffer_[0] != kSync0) return false;
  abandon_pending_ = true;
  return true;
}

void FrameReader::reset() noexcept {
  held_ = 0;
  consumed_ = 0;
  abandon_pending_ = false;
}

}  // namespace fastnav::host_link
