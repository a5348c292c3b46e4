#include "fastnav/bridge/isotp.hpp"

#include <algorithm>

namespace fastnav::bridge::isotp {
namespace {

constexpr std::uint8_t pci_byte(Pci type, std::uint8_t low) noexcept {
  return static_cast<std::uint8_t>((static_cast<unsigned>(type) << 4U) | (low & 0x0FU));
}

Pdu padded(Pdu p, const Config& c) noexcept {
  if (c.padding) {
    for (std::size_t i = p.length; i < p.data.size(); ++i) p.data[i] = c.pad_byte;
    p.length = 8;
  }
  return p;
}

}  // namespace

Pdu make_flow_control(FlowStatus status, std::uint8_t block_size, std::uint8_t st_min, const Config& config) noexcept {
  Pdu p;
  p.data[0] = pci_byte(Pci::flow_control, static_cast<std::uint8_t>(status));
  p.data[1] = block_size;
  p.data[2] = st_min;
  p.length = 3;
  return padded(p, config);
}

// ---------------------------------------------------------------------------------- Sender

Sender::Start Sender::start(std::span<const std::uint8_t> message, hal::Micros now_us) noexcept {
  (void)now_us;
  if (busy()) return Start::busy;
  if (message.empty()) return Start::empty;
  if (message.size() > kMaxMessage) return Start::too_long;
  std::copy(message.begin(), message.end(), buffer_.begin());
  length_ = message.size();
  offset_ = 0;
  sequence_ = 0;
  waits_ = 0;
  failure_ = SendFailure::none;
  state_ = State::first;
  return Start::ok;
}

Pdu Sender::pad(Pdu p) const noexcept { return padded(p, config_); }

void Sender::fail(SendFailure f) noexcept {
  failure_ = f;
  state_ = State::failed;
  switch (f) {
    case SendFailure::fc_timeout: ++stats_.fc_timeouts; break;
    case SendFailure::overflow: ++stats_.overflows; break;
    case SendFailure::wait_limit: ++stats_.wait_limit; break;
    case SendFailure::aborted: ++stats_.aborted; break;
    case SendFailure::none: break;
  }
}

void Sender::abort() noexcept {
  if (busy()) fail(SendFailure::aborted);
}

SendStep Sender::next(hal::Micros now_us, Pdu& out, hal::Micros& wake_us) noexcept {
  switch (state_) {
    case State::idle: return SendStep::idle;
    case State::failed: return SendStep::failed;
    case State::first: {
      Pdu p;
      if (length_ <= kSingleMax) {
        p.data[0] = pci_byte(Pci::single, static_cast<std::uint8_t>(length_));
        std::copy_n(buffer_.begin(), length_, p.data.begin() + 1);
        p.length = static_cast<std::uint8_t>(1 + length_);
        ++stats_.messages;
        stats_.bytes += length_;
        state_ = State::idle;
      } else {
        p.data[0] = pci_byte(Pci::first, static_cast<std::uint8_t>(length_ >> 8U));
        p.data[1] = static_cast<std::uint8_t>(length_ & 0xFFU);
        std::copy_n(buffer_.begin(), kFirstData, p.data.begin() + 2);
        p.length = 8;
        offset_ = kFirstData;
        sequence_ = 1;
        state_ = State::wait_fc;
        deadline_us_ = now_us + config_.n_bs_us;
      }
      ++stats_.frames;
      out = pad(p);
      return SendStep::frame;
    }
    case State::wait_fc:
      if (now_us >= deadline_us_) {
        fail(SendFailure::fc_timeout);
        return SendStep::failed;
      }
      wake_us = deadline_us_;
      return SendStep::wait;
    case State::consecutive: {
      if (now_us < next_cf_us_) {
        wake_us = next_cf_us_;
        return SendStep::wait;
      }
      Pdu p;
      const std::size_t n = std::min(kConsecutiveData, length_ - offset_);
      p.data[0] = pci_byte(Pci::consecutive, sequence_);
      std::copy_n(buffer_.begin() + static_cast<std::ptrdiff_t>(offset_), n, p.data.begin() + 1);
      p.length = static_cast<std::uint8_t>(1 + n);
      offset_ += n;
      sequence_ = static_cast<std::uint8_t>((sequence_ + 1U) & 0x0FU);
      ++stats_.frames;
      if (offset_ == length_) {
        ++stats_.messages;
        stats_.bytes += length_;
        state_ = State::idle;
      } else {
        next_cf_us_ = now_us + separation_us_;
        if (!block_unbounded_ && --block_left_ == 0) {
          state_ = State::wait_fc;
          deadline_us_ = now_us + config_.n_bs_us;
        }
      }
      out = pad(p);
      return SendStep::frame;
    }
  }
  return SendStep::idle;
}

void Sender::on_flow_control(std::span<const std::uint8_t> payload, hal::Micros now_us) noexcept {
  if (state_ != State::wait_fc || payload.size() < 3 || (payload[0] >> 4U) != static_cast<unsigned>(Pci::flow_control)) {
    ++stats_.unexpected_fc;
    return;
  }
  switch (static_cast<FlowStatus>(payload[0] & 0x0FU)) {
    case FlowStatus::clear_to_send:
      ++stats_.flow_controls;
      block_unbounded_ = payload[1] == 0;
      block_left_ = payload[1];
      separation_us_ = std::max(st_min_us(payload[2]), config_.min_separation_us);
      next_cf_us_ = now_us;
      state_ = State::consecutive;
      return;
    case FlowStatus::wait:
      ++stats_.flow_controls;
      ++stats_.waits;
      if (++waits_ > config_.max_wait_frames) {
        fail(SendFailure::wait_limit);
      } else {
        deadline_us_ = now_us + config_.n_bs_us;
      }
      return;
    case FlowStatus::overflow:
      ++stats_.flow_controls;
      fail(SendFailure::overflow);
      return;
  }
  ++stats_.unexpected_fc;  // a reserved flow status: ignored, the FC timeout decides
}

// -------------------------------------------------------------------------------- Receiver

Pdu Receiver::flow(FlowStatus s) const noexcept {
  return make_flow_control(s, config_.block_size, config_.st_min, config_);
}

ReceiveOutput Receiver::grant(hal::Micros now_us) noexcept {
  state_ = State::consecutive;
  block_left_ = config_.block_size;
  deadline_us_ = now_us + config_.n_cr_us;
  ReceiveOutput out;
  out.reply = true;
  out.reply_pdu = flow(FlowStatus::clear_to_send);
  return out;
}

ReceiveOutput Receiver::accept_first(hal::Micros now_us, std::size_t room) noexcept {
  if (length_ <= room) return grant(now_us);
  state_ = State::waiting_room;
  waits_ = 1;
  ++stats_.waits_sent;
  deadline_us_ = now_us + config_.wait_interval_us;
  ReceiveOutput out;
  out.reply = true;
  out.reply_pdu = flow(FlowStatus::wait);
  return out;
}

ReceiveOutput Receiver::on_frame(std::span<const std::uint8_t> payload, hal::Micros now_us, std::size_t room) noexcept {
  ReceiveOutput out;
  if (payload.empty() || payload.size() > 8) {
    ++stats_.malformed;
    return out;
  }
  const unsigned type = payload[0] >> 4U;
  const unsigned low = payload[0] & 0x0FU;
  if (type == static_cast<unsigned>(Pci::single)) {
    if (low == 0 || low > kSingleMax || low > payload.size() - 1) {
      ++stats_.malformed;
      return out;
    }
    if (state_ != State::idle) ++stats_.interrupted;
    state_ = State::idle;
    ++stats_.frames;
    if (low > room) {
      ++stats_.overflows;
      return out;
    }
    std::copy_n(payload.begin() + 1, low, buffer_.begin());
    ++stats_.messages;
    stats_.bytes += low;
    out.message = std::span<const std::uint8_t>(buffer_.data(), low);
    return out;
  }
  if (type == static_cast<unsigned>(Pci::first)) {
    if (payload.size() < 8) {
      ++stats_.malformed;
      return out;
    }
    const std::size_t length = (static_cast<std::size_t>(low) << 8U) | payload[1];
    if (length != 0 && length <= kSingleMax) {  // would have fitted a single frame
      ++stats_.malformed;
      return out;
    }
    if (state_ != State::idle) ++stats_.interrupted;
    state_ = State::idle;
    ++stats_.frames;
    if (length == 0) {  // the escape for messages above 4095 bytes: not on classic CAN here
      ++stats_.overflows;
      out.reply = true;
      out.reply_pdu = flow(FlowStatus::overflow);
      return out;
    }
    std::copy_n(payload.begin() + 2, kFirstData, buffer_.begin());
    length_ = length;
    offset_ = kFirstData;
    expected_ = 1;
    return accept_first(now_us, room);
  }
  if (type == static_cast<unsigned>(Pci::consecutive)) {
    if (state_ != State::consecutive) {
      ++stats_.unexpected;
      return out;
    }
    ++stats_.frames;
    const std::uint8_t previous = static_cast<std::uint8_t>((expected_ + 15U) & 0x0FU);
    if (low != expected_) {
      if (low == previous && offset_ > kFirstData) {
        ++stats_.duplicates;
        return out;
      }
      ++stats_.lost;
      state_ = State::idle;
      return out;
    }
    const std::size_t n = std::min(kConsecutiveData, length_ - offset_);
    if (payload.size() - 1 < n) {  // a CF too short for the bytes still due: the message is broken
      ++stats_.lost;
      state_ = State::idle;
      return out;
    }
    std::copy_n(payload.begin() + 1, n, buffer_.begin() + static_cast<std::ptrdiff_t>(offset_));
    offset_ += n;
    expected_ = static_cast<std::uint8_t>((expected_ + 1U) & 0x0FU);
    if (offset_ == length_) {
      state_ = State::idle;
      ++stats_.messages;
      stats_.bytes += length_;
      out.message = std::span<const std::uint8_t>(buffer_.data(), length_);
      return out;
    }
    deadline_us_ = now_us + config_.n_cr_us;
    if (config_.block_size != 0 && --block_left_ == 0) {
      block_left_ = config_.block_size;
      out.reply = true;
      out.reply_pdu = flow(FlowStatus::clear_to_send);
    }
    return out;
  }
  ++stats_.malformed;  // a flow control (the Channel routes those) or a reserved PCI type
  return out;
}

ReceiveOutput Receiver::poll(hal::Micros now_us, std::size_t room) noexcept {
  ReceiveOutput out;
  if (state_ == State::consecutive && now_us >= deadline_us_) {
    ++stats_.timeouts;
    state_ = State::idle;
  } else if (state_ == State::waiting_room) {
    if (length_ <= room) return grant(now_us);
    if (now_us >= deadline_us_) {
      out.reply = true;
      if (++waits_ > config_.max_wait_frames) {
        ++stats_.overflows;
        state_ = State::idle;
        out.reply_pdu = flow(FlowStatus::overflow);
      } else {
        ++stats_.waits_sent;
        deadline_us_ = now_us + config_.wait_interval_us;
        out.reply_pdu = flow(FlowStatus::wait);
      }
    }
  }
  return out;
}

hal::Micros Receiver::next_deadline_us() const noexcept { return state_ == State::idle ? -1 : deadline_us_; }

// --------------------------------------------------------------------------------- Channel

ReceiveOutput Channel::on_frame(const hal::CanFrame& frame, hal::Micros now_us, std::size_t room) noexcept {
  if (!accepts(frame)) return {};
  const std::span<const std::uint8_t> payload(frame.data.data(), std::min<std::size_t>(frame.length, 8));
  if (!payload.empty() && (payload[0] >> 4U) == static_cast<unsigned>(Pci::flow_control)) {
    sender_.on_flow_control(payload, now_us);
    return {};
  }
  return receiver_.on_frame(payload, now_us, room);
}

hal::CanFrame Channel::frame(const Pdu& pdu) const noexcept {
  hal::CanFrame f;
  f.id = tx_id_;
  f.extended = extended_;
  f.length = pdu.length;
  f.data = pdu.data;
  return f;
}

}  // namespace fastnav::bridge::isotp
