// The resynchronising packet reader. A small state machine over one byte at a time: the
// pending buffer holds the frame being assembled (its size is the state), and bytes that must
// be looked at again go to the replay buffer, which is drained before new input. No recursion:
// each next() call scans until it has exactly one event to report.
#include <algorithm>
#include <cstring>

#include "fastnav/pioneer/packet.hpp"

namespace fastnav::pioneer {

PacketReader::PacketReader(std::size_t max_count, std::int64_t inter_byte_timeout_us) noexcept
    : max_count_(std::clamp(max_count, kMinCount, kMaxCount)), inter_byte_timeout_us_(inter_byte_timeout_us) {}

std::size_t PacketReader::feed(std::span<const std::uint8_t> bytes, std::int64_t now_us) noexcept {
  const std::size_t n = std::min(bytes.size(), input_.size() - input_size_);
  for (std::size_t i = 0; i < n; ++i) {
    input_[(input_head_ + input_size_ + i) % input_.size()] = bytes[i];
  }
  input_size_ += n;
  if (n > 0) last_byte_us_ = now_us;
  return n;
}

bool PacketReader::take_byte(std::uint8_t& b) noexcept {
  if (replay_head_ < replay_end_) {
    b = replay_[replay_head_++];
    return true;
  }
  if (input_size_ == 0) return false;
  b = input_[input_head_];
  input_head_ = (input_head_ + 1) % input_.size();
  --input_size_;
  return true;
}

// Puts pending_[1..) in front of the replay bytes not yet taken. It always fits: if the
// pending frame began in the replay buffer and did not exhaust it, its bytes are a prefix of
// what the buffer held; otherwise the replay buffer is empty and pending_ alone fits.
void PacketReader::replay_pending_after_header() noexcept {
  const std::size_t rescan = pending_size_ - 1;
  const std::size_t left = replay_end_ - replay_head_;
  std::memmove(replay_.data() + rescan, replay_.data() + replay_head_, left);
  std::memcpy(replay_.data(), pending_.data() + 1, rescan);
  replay_head_ = 0;
  replay_end_ = rescan + left;
  pending_size_ = 0;
}

ReadEvent PacketReader::scan(std::uint8_t b) noexcept {
  switch (pending_size_) {
    case 0:  // hunting for FA
      if (b == kHeader0) {
        pending_[pending_size_++] = b;
      } else {
        ++stats_.junk_bytes;
      }
      return ReadEvent::none;
    case 1:  // FA seen, want FB
      if (b == kHeader1) {
        pending_[pending_size_++] = b;
      } else {
        ++stats_.junk_bytes;  // the FA was not a header; b may itself start one
        if (b != kHeader0) {
          ++stats_.junk_bytes;
          pending_size_ = 0;
        }
      }
      return ReadEvent::none;
    case 2:  // COUNT
      if (b < kMinCount || b > max_count_) {
        ++stats_.bad_lengths;
        pending_size_ = 0;
        if (b == kHeader0) pending_[pending_size_++] = b;  // COUNT may be a real header's FA
        return ReadEvent::bad_length;
      }
      pending_[pending_size_++] = b;
      return ReadEvent::none;
    default:
      break;
  }
  pending_[pending_size_++] = b;
  const std::size_t frame_size = 3 + std::size_t{pending_[2]};
  if (pending_size_ < frame_size) return ReadEvent::none;

  const std::span<const std::uint8_t> payload(pending_.data() + 3, frame_size - 5);
  const auto received = static_cast<std::uint16_t>((pending_[frame_size - 2] << 8U) | pending_[frame_size - 1]);
  if (checksum(payload) != received) {
    ++stats_.bad_checksums;
    replay_pending_after_header();
    return ReadEvent::bad_checksum;
  }
  std::copy(payload.begin(), payload.end(), packet_.begin());
  packet_size_ = payload.size();
  pending_size_ = 0;
  ++stats_.packets;
  return ReadEvent::packet;
}

ReadEvent PacketReader::next() noexcept {
  std::uint8_t b = 0;
  while (take_byte(b)) {
    const ReadEvent e = scan(b);
    if (e != ReadEvent::none) return e;
  }
  return ReadEvent::none;
}

ReadEvent PacketReader::expire(std::int64_t now_us) noexcept {
  const bool all_scanned = input_size_ == 0 && replay_head_ == replay_end_;
  if (pending_size_ == 0 || !all_scanned || now_us - last_byte_us_ < inter_byte_timeout_us_) {
    return ReadEvent::none;
  }
  ++stats_.abandoned;
  replay_pending_after_header();
  return ReadEvent::abandoned;
}

void PacketReader::reset() noexcept {
  input_head_ = input_size_ = 0;
  replay_head_ = replay_end_ = 0;
  pending_size_ = 0;
  packet_size_ = 0;
}

}  // namespace fastnav::pioneer
