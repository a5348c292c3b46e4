// Fuzz target: the ISO-TP segmentation codec of the host bridge (hal/bridge isotp.hpp).
// Part 1 feeds the input as a stream of operations to a Receiver and a Sender: a frame (DLC
// and bytes taken from the input), time passing, the consumer's room changing, poll(). The
// invariants callers rely on are checked after each step; a broken one aborts, so the fuzzer
// keeps the input. Part 2 sends the input's tail as one message through a Sender and a
// Receiver joined by a wire that the head of the input damages (drops, duplicates), and
// checks that what arrives is either nothing or exactly the message.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>

#include "fastnav/bridge/isotp.hpp"

namespace {

namespace it = fastnav::bridge::isotp;

void check(bool ok) {
  if (!ok) std::abort();
}

class Input {
 public:
  Input(const std::uint8_t* d, std::size_t n) : d_(d), n_(n) {}
  bool empty() const { return at_ >= n_; }
  std::uint8_t byte() { return at_ < n_ ? d_[at_++] : 0; }
  std::span<const std::uint8_t> rest() const { return {d_ + std::min(at_, n_), n_ - std::min(at_, n_)}; }

 private:
  const std::uint8_t* d_;
  std::size_t n_;
  std::size_t at_ = 0;
};

void check_reply(const it::ReceiveOutput& out) {
  if (!out.reply) return;
  check(out.reply_pdu.length == 3 || out.reply_pdu.length == 8);
  check((out.reply_pdu.data[0] >> 4U) == 3 && (out.reply_pdu.data[0] & 0x0FU) <= 2);
}

void operations(Input& in) {
  it::Config config;
  config.block_size = in.byte() % 4;
  config.max_wait_frames = static_cast<std::uint8_t>(in.byte() % 5);
  config.padding = (in.byte() & 1U) != 0;
  it::Receiver rx(config);
  it::Sender tx(config);
  std::int64_t now = 0;
  std::size_t room = it::kMaxMessage;
  std::uint64_t delivered = 0;
  std::uint8_t message[32] = {};
  (void)tx.start(std::span<const std::uint8_t>(message, 1 + in.byte() % 32), now);
  for (int step = 0; step < 4096 && !in.empty(); ++step) {
    const std::uint8_t op = in.byte();
    switch (op % 6) {
      case 0:
      case 1: {  // a frame to the receiver
        std::uint8_t frame[8] = {};
        const std::size_t dlc = in.byte() % 9;
        for (std::size_t i = 0; i < dlc; ++i) frame[i] = in.byte();
        const it::ReceiveOutput out = rx.on_frame(std::span<const std::uint8_t>(frame, dlc), now, room);
        check_reply(out);
        if (out.has_message()) {
          ++delivered;
          check(out.message.size() <= it::kMaxMessage && out.message.size() <= room);
        }
        break;
      }
      case 2: now += static_cast<std::int64_t>(in.byte()) * 10000; break;
      case 3: {  // the consumer's room; it shrinks only between messages (a reception it granted
                 // is never cut short by the consumer: CanByteStream's buffer fills from this receiver only)
        const std::size_t r = static_cast<std::size_t>(in.byte()) * 17;
        if (r >= room || !rx.receiving()) room = r;
        break;
      }
      case 4: check_reply(rx.poll(now, room)); break;
      default: {  // a flow control (or junk) to the sender, then its next step
        std::uint8_t fc[3] = {static_cast<std::uint8_t>(0x30U | (in.byte() & 0x0FU)), in.byte(), in.byte()};
        tx.on_flow_control(std::span<const std::uint8_t>(fc, 1 + in.byte() % 3), now);
        it::Pdu pdu;
        std::int64_t wake = 0;
        const it::SendStep s = tx.next(now, pdu, wake);
        if (s == it::SendStep::frame) check(pdu.length >= 1 && pdu.length <= 8);
        if (s == it::SendStep::wait) check(wake >= now);
        break;
      }
    }
    const it::ReceiverStats& st = rx.stats();
    check(st.messages == delivered);
    check(st.bytes <= st.messages * it::kMaxMessage);
    check(rx.receiving() == (rx.next_deadline_us() >= 0));
  }
}

void round_trip(Input& in) {
  const std::uint8_t damage = in.byte();
  it::Config config;
  config.block_size = in.byte() % 5;
  const std::span<const std::uint8_t> message = in.rest().subspan(0, std::min(in.rest().size(), it::kMaxMessage));
  if (message.empty()) return;
  it::Sender tx(config);
  it::Receiver rx(config);
  check(tx.start(message, 0) == it::Sender::Start::ok);
  std::int64_t now = 0;
  std::size_t frame_no = 0, arrived = 0;
  bool doubled_single = false;  // a repeated single frame cannot be told from a new message
  for (int guard = 0; guard < 20000; ++guard) {
    it::Pdu pdu;
    std::int64_t wake = 0;
    const it::SendStep s = tx.next(now, pdu, wake);
    if (s == it::SendStep::idle || s == it::SendStep::failed) break;
    if (s == it::SendStep::wait) {
      now = std::max(now + 1, wake);
      continue;
    }
    ++frame_no;
    // The damage byte picks which frames the wire drops (bit 0..3) or doubles (4..7).
    const bool drop = damage != 0 && (frame_no % 16) == (damage & 0x0FU);
    const bool twice = damage != 0 && (frame_no % 16) == (damage >> 4U);
    if (twice && (pdu.data[0] >> 4U) == 0) doubled_single = true;
    for (int copy = 0; copy < (drop ? 0 : twice ? 2 : 1); ++copy) {
      const it::ReceiveOutput out = rx.on_frame(pdu.view(), now, it::kMaxMessage);
      if (out.has_message()) {
        ++arrived;
        check(out.message.size() == message.size() && std::equal(message.begin(), message.end(), out.message.begin()));
      }
      if (out.reply) tx.on_flow_control(out.reply_pdu.view(), now);
    }
  }
  check(arrived <= (doubled_single ? 2U : 1U));
  if (damage == 0) check(arrived == 1 && tx.stats().messages == 1);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  Input in(data + 1, size - 1);
  if ((data[0] & 1U) != 0) {
    operations(in);
  } else {
    round_trip(in);
  }
  return 0;
}
