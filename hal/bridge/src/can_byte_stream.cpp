#include "fastnav/bridge/can_byte_stream.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>

namespace fastnav::bridge {
namespace {

using hal::IoResult;
using hal::IoStatus;

// The longest one receive call waits while the other side may want the bus too.
constexpr hal::Micros kSliceUs = 20 * hal::kMicrosPerMilli;
// Frames taken per pump without waiting, after the first.
constexpr int kBurst = 64;

CanStreamOptions sane(CanStreamOptions o) {
  o.max_message = std::clamp<std::size_t>(o.max_message, 1, isotp::kMaxMessage);
  o.rx_capacity = std::max(o.rx_capacity, o.max_message);
  o.rx_capacity = std::max(o.rx_capacity, isotp::kMaxMessage);  // a peer may send the largest
  return o;
}

}  // namespace

CanByteStream::CanByteStream(hal::CanBus& bus, const hal::Clock& clock, const CanStreamOptions& options)
    : bus_(bus),
      clock_(clock),
      options_(sane(options)),
      channel_(options_.tx_id, options_.rx_id, options_.extended, options_.isotp),
      ring_(options_.rx_capacity) {}

CanByteStream::CanByteStream(std::unique_ptr<hal::CanBus> bus, const hal::Clock& clock, const CanStreamOptions& options)
    : owned_bus_(std::move(bus)),
      bus_(*owned_bus_),
      clock_(clock),
      options_(sane(options)),
      channel_(options_.tx_id, options_.rx_id, options_.extended, options_.isotp),
      ring_(options_.rx_capacity) {}

CanStreamStats CanByteStream::stats() const {
  std::lock_guard lock(mutex_);
  CanStreamStats s = stats_;
  s.tx = channel_.sender().stats();
  s.rx = channel_.receiver().stats();
  return s;
}

void CanByteStream::discard_input() noexcept {
  std::lock_guard lock(mutex_);
  head_ = used_ = 0;
  service_receiver(clock_.now_us());
}

void CanByteStream::reply(const isotp::ReceiveOutput& out) noexcept {
  if (!out.reply) return;
  const IoResult r = bus_.send(channel_.frame(out.reply_pdu), options_.send_timeout_us);
  if (!r.ok()) ++stats_.bus_errors;
}

void CanByteStream::service_receiver(hal::Micros now_us) noexcept { reply(channel_.receiver().poll(now_us, room())); }

void CanByteStream::dispatch(const hal::CanFrame& frame, hal::Micros now_us) noexcept {
  if (frame.error) {
    ++stats_.error_frames;
    stats_.last_error_classes = hal::decode_can_error(frame).classes;
    return;
  }
  if (!channel_.accepts(frame)) {
    ++stats_.foreign_frames;
    return;
  }
  const isotp::ReceiveOutput out = channel_.on_frame(frame, now_us, room());
  if (out.has_message()) {
    // The receiver checked the room (a first frame waits for it, a single frame is dropped).
    std::size_t tail = (head_ + used_) % ring_.size();
    for (const std::uint8_t b : out.message) {
      ring_[tail] = b;
      tail = tail + 1 == ring_.size() ? 0 : tail + 1;
    }
    used_ += out.message.size();
  }
  reply(out);
}

hal::Micros CanByteStream::wake_limit(hal::Micros now_us, hal::Micros until_us) const noexcept {
  hal::Micros limit = std::min(until_us - now_us, kSliceUs);
  const hal::Micros rx_deadline = channel_.receiver().next_deadline_us();
  if (rx_deadline >= 0) limit = std::min(limit, rx_deadline - now_us);
  return std::max<hal::Micros>(limit, 0);
}

void CanByteStream::pump(hal::Micros slice_us) noexcept {
  std::unique_lock receiving(receive_mutex_, std::try_to_lock);
  if (!receiving.owns_lock()) {
    // The other thread is at the bus: it dispatches what arrives and tells us.
    std::unique_lock lock(mutex_);
    changed_.wait_for(lock, std::chrono::microseconds(std::max<hal::Micros>(slice_us, 100)));
    return;
  }
  hal::CanFrame frame;
  hal::Micros wait = slice_us;
  for (int i = 0; i < kBurst; ++i) {
    const IoResult r = bus_.receive(frame, wait);
    wait = 0;
    std::lock_guard lock(mutex_);
    const hal::Micros now = clock_.now_us();
    if (r.ok()) {
      dispatch(frame, now);
      continue;
    }
    if (r.status == IoStatus::closed) {
      closed_ = true;
      closed_errno_ = r.sys_errno;
    } else if (r.status == IoStatus::error) {
      ++stats_.bus_errors;
      if (r.sys_errno == ENETDOWN) network_down_ = true;  // the reader is told once
    }
    break;
  }
  {
    std::lock_guard lock(mutex_);
    service_receiver(clock_.now_us());
  }
  changed_.notify_all();
}

IoResult CanByteStream::read(std::span<std::uint8_t> buffer, hal::Micros timeout_us) noexcept {
  if (buffer.empty()) return IoResult{IoStatus::ok, 0, 0};
  const hal::Micros deadline = clock_.now_us() + std::max<hal::Micros>(timeout_us, 0);
  for (bool first = true;; first = false) {
    hal::Micros slice = 0;
    {
      std::lock_guard lock(mutex_);
      if (used_ > 0) {
        const std::size_t n = std::min(buffer.size(), used_);
        for (std::size_t i = 0; i < n; ++i) {
          buffer[i] = ring_[head_];
          head_ = head_ + 1 == ring_.size() ? 0 : head_ + 1;
        }
        used_ -= n;
        service_receiver(clock_.now_us());  // a first frame waiting for room may go on now
        return IoResult{IoStatus::ok, n, 0};
      }
      if (closed_) return IoResult{IoStatus::closed, 0, closed_errno_};
      if (network_down_) {
        network_down_ = false;
        return IoResult{IoStatus::error, 0, ENETDOWN};
      }
      const hal::Micros now = clock_.now_us();
      if (!first && now >= deadline) return IoResult{IoStatus::timeout, 0, 0};
      slice = wake_limit(now, deadline);
    }
    pump(slice);
  }
}

IoResult CanByteStream::write(std::span<const std::uint8_t> data, hal::Micros timeout_us) noexcept {
  std::lock_guard writing(write_mutex_);
  const hal::Micros deadline = clock_.now_us() + std::max<hal::Micros>(timeout_us, 0);
  std::size_t sent = 0;
  while (sent < data.size()) {
    const std::size_t chunk = std::min(options_.max_message, data.size() - sent);
    {
      std::lock_guard lock(mutex_);
      if (closed_) return IoResult{IoStatus::closed, sent, closed_errno_};
      if (channel_.sender().start(data.subspan(sent, chunk), clock_.now_us()) != isotp::Sender::Start::ok) {
        return IoResult{IoStatus::error, sent, EBUSY};  // cannot happen: this is the only writer
      }
    }
    for (;;) {
      isotp::Pdu pdu;
      hal::Micros wake = 0, slice = 0;
      isotp::SendStep step;
      hal::CanFrame frame;
      {
        std::lock_guard lock(mutex_);
        const hal::Micros now = clock_.now_us();
        step = channel_.sender().next(now, pdu, wake);
        if (step == isotp::SendStep::frame) frame = channel_.frame(pdu);
        if (step == isotp::SendStep::failed) {
          ++stats_.failed_writes;
          const bool refused = channel_.sender().failure() == isotp::SendFailure::overflow;
          return IoResult{refused ? IoStatus::error : IoStatus::timeout, sent, refused ? EMSGSIZE : 0};
        }
        if (step == isotp::SendStep::wait) {
          if (now >= deadline) {
            channel_.sender().abort();
            ++stats_.failed_writes;
            return IoResult{IoStatus::timeout, sent, 0};
          }
          if (closed_) {
            channel_.sender().abort();
            return IoResult{IoStatus::closed, sent, closed_errno_};
          }
          slice = wake_limit(now, std::min(wake, deadline));
        }
      }
      if (step == isotp::SendStep::idle) break;
      if (step == isotp::SendStep::frame) {
        const hal::Micros left = std::max<hal::Micros>(deadline - clock_.now_us(), 0);
        const IoResult r = bus_.send(frame, left);
        if (!r.ok()) {
          std::lock_guard lock(mutex_);
          channel_.sender().abort();
          ++stats_.failed_writes;
          if (r.status == IoStatus::closed) {
            closed_ = true;
            closed_errno_ = r.sys_errno;
          } else if (r.status == IoStatus::error) {
            ++stats_.bus_errors;
          }
          return IoResult{r.status, sent, r.sys_errno};
        }
        continue;
      }
      pump(slice);  // wait: a flow control, or the separation time
    }
    sent += chunk;
  }
  return IoResult{IoStatus::ok, sent, 0};
}

}  // namespace fastnav::bridge
