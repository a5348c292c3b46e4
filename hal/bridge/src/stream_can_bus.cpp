#include "fastnav/bridge/stream_can_bus.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>

namespace fastnav::bridge {
namespace {

constexpr std::uint32_t kEff = 0x80000000U, kRtr = 0x40000000U, kErr = 0x20000000U;

hal::Micros now_us() noexcept {
  return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

CanRecord encode_can_record(const hal::CanFrame& f) noexcept {
  CanRecord r{};
  const std::uint32_t id = f.id | (f.extended ? kEff : 0U) | (f.remote ? kRtr : 0U) | (f.error ? kErr : 0U);
  for (unsigned i = 0; i < 4; ++i) r[i] = static_cast<std::uint8_t>((id >> (8U * i)) & 0xFFU);
  r[4] = std::min<std::uint8_t>(f.length, 8);
  if (!f.remote) std::copy_n(f.data.begin(), r[4], r.begin() + 8);
  return r;
}

bool decode_can_record(const std::uint8_t* r, hal::CanFrame& f) noexcept {
  if (r[4] > 8 || r[5] != 0 || r[6] != 0 || r[7] != 0) return false;
  std::uint32_t id = 0;
  for (unsigned i = 0; i < 4; ++i) id |= static_cast<std::uint32_t>(r[i]) << (8U * i);
  hal::CanFrame out;
  out.error = (id & kErr) != 0;
  out.extended = !out.error && (id & kEff) != 0;
  out.remote = !out.error && (id & kRtr) != 0;
  out.id = id & (out.error || out.extended ? hal::CanFrame::kMaxExtendedId : hal::CanFrame::kMaxStandardId);
  if ((id & ~(kEff | kRtr | kErr)) != out.id) return false;  // id bits beyond the format
  out.length = r[4];
  if (!out.remote) std::copy_n(r + 8, out.length, out.data.begin());
  f = out;
  return true;
}

hal::IoResult StreamCanBus::send(const hal::CanFrame& frame, hal::Micros timeout_us) noexcept {
  if (!frame.valid()) return hal::IoResult{hal::IoStatus::error, 0, EINVAL};
  const CanRecord r = encode_can_record(frame);
  const hal::IoResult w = stream_.write(r, timeout_us);
  if (w.ok()) return hal::IoResult{hal::IoStatus::ok, 1, 0};
  return hal::IoResult{w.status, 0, w.sys_errno};
}

hal::IoResult StreamCanBus::receive(hal::CanFrame& frame, hal::Micros timeout_us) noexcept {
  const hal::Micros deadline = now_us() + std::max<hal::Micros>(timeout_us, 0);
  for (bool first = true;; first = false) {
    while (have_ >= kCanRecordSize) {
      if (decode_can_record(buffer_.data(), frame)) {
        std::memmove(buffer_.data(), buffer_.data() + kCanRecordSize, have_ - kCanRecordSize);
        have_ -= kCanRecordSize;
        return hal::IoResult{hal::IoStatus::ok, 1, 0};
      }
      ++malformed_;
      std::memmove(buffer_.data(), buffer_.data() + 1, have_ - 1);  // resync by one byte
      --have_;
    }
    const hal::Micros left = deadline - now_us();
    if (!first && left <= 0) return hal::IoResult{hal::IoStatus::timeout, 0, 0};
    const hal::IoResult r = stream_.read(std::span<std::uint8_t>(buffer_.data() + have_, buffer_.size() - have_),
                                         std::max<hal::Micros>(left, 0));
    if (r.ok()) {
      have_ += r.bytes;
    } else if (r.status != hal::IoStatus::timeout) {
      return hal::IoResult{r.status, 0, r.sys_errno};
    }
  }
}

}  // namespace fastnav::bridge
