// The ISO-TP codec alone: frame layouts byte by byte, flow control, separation times, the
// receiver's reactions to loss, duplication, interruption, time-outs and malformed frames,
// and random messages through a damaging wire. No I/O, simulated time.
#include <catch2/catch.hpp>

#include <cstdint>
#include <random>
#include <vector>

#include "fastnav/bridge/isotp.hpp"

namespace {

namespace it = fastnav::bridge::isotp;
using Bytes = std::vector<std::uint8_t>;

Bytes bytes(std::initializer_list<int> v) {
  Bytes b;
  for (int x : v) b.push_back(static_cast<std::uint8_t>(x));
  return b;
}
Bytes view(const it::Pdu& p) { return Bytes(p.data.begin(), p.data.begin() + p.length); }
Bytes pattern(std::size_t n, unsigned seed = 1) {
  Bytes b(n);
  for (std::size_t i = 0; i < n; ++i) b[i] = static_cast<std::uint8_t>((i * 31 + seed * 7) & 0xFF);
  return b;
}

/// Sends `message` from a Sender to a Receiver through a wire that may drop or double frames
/// (by frame number); returns the messages that arrived. Simulated time.
struct Transfer {
  std::vector<Bytes> arrived;
  it::SendStep last = it::SendStep::idle;
  std::vector<std::int64_t> cf_times;
};
Transfer transfer(it::Sender& tx, it::Receiver& rx, const Bytes& message, std::int64_t& now,
                  const std::function<int(std::size_t)>& copies = {}, std::size_t room = it::kMaxMessage) {
  Transfer t;
  REQUIRE(tx.start(message, now) == it::Sender::Start::ok);
  std::size_t n = 0;
  for (int guard = 0; guard < 100000; ++guard) {
    it::Pdu pdu;
    std::int64_t wake = 0;
    const it::SendStep s = tx.next(now, pdu, wake);
    t.last = s;
    if (s == it::SendStep::idle || s == it::SendStep::failed) break;
    if (s == it::SendStep::wait) {
      now = std::max(now + 1, wake);
      const it::ReceiveOutput out = rx.poll(now, room);
      if (out.reply) tx.on_flow_control(out.reply_pdu.view(), now);
      continue;
    }
    if ((pdu.data[0] >> 4) == 2) t.cf_times.push_back(now);
    const int k = copies ? copies(++n) : 1;
    for (int c = 0; c < k; ++c) {
      const it::ReceiveOutput out = rx.on_frame(pdu.view(), now, room);
      if (out.has_message()) t.arrived.emplace_back(out.message.begin(), out.message.end());
      if (out.reply) tx.on_flow_control(out.reply_pdu.view(), now);
    }
  }
  return t;
}

}  // namespace

TEST_CASE("isotp: STmin bytes mean milliseconds, 100 us steps, and the maximum for reserved values") {
  CHECK(it::st_min_us(0x00) == 0);
  CHECK(it::st_min_us(0x01) == 1000);
  CHECK(it::st_min_us(0x7F) == 127000);
  CHECK(it::st_min_us(0xF1) == 100);
  CHECK(it::st_min_us(0xF9) == 900);
  CHECK(it::st_min_us(0x80) == 127000);
  CHECK(it::st_min_us(0xF0) == 127000);
  CHECK(it::st_min_us(0xFA) == 127000);
}

TEST_CASE("isotp: a single frame is 0L and the bytes, padded to 8 with 0xCC or not padded") {
  it::Config padded;
  it::Sender tx(padded);
  REQUIRE(tx.start(bytes({'h', 'e', 'l', 'l', 'o'}), 0) == it::Sender::Start::ok);
  it::Pdu p;
  std::int64_t wake = 0;
  REQUIRE(tx.next(0, p, wake) == it::SendStep::frame);
  CHECK(view(p) == bytes({0x05, 'h', 'e', 'l', 'l', 'o', 0xCC, 0xCC}));
  CHECK(tx.next(0, p, wake) == it::SendStep::idle);
  CHECK(tx.stats().messages == 1);

  it::Config bare;
  bare.padding = false;
  it::Sender tx2(bare);
  REQUIRE(tx2.start(bytes({1, 2, 3, 4, 5, 6, 7}), 0) == it::Sender::Start::ok);
  REQUIRE(tx2.next(0, p, wake) == it::SendStep::frame);
  CHECK(view(p) == bytes({0x07, 1, 2, 3, 4, 5, 6, 7}));

  it::Receiver rx;
  const it::ReceiveOutput out = rx.on_frame(bytes({0x03, 9, 8, 7}), 0, 100);
  REQUIRE(out.has_message());
  CHECK(Bytes(out.message.begin(), out.message.end()) == bytes({9, 8, 7}));
  CHECK_FALSE(out.reply);
}

TEST_CASE("isotp: first frame, flow control, consecutive frames: the layouts byte by byte") {
  it::Config c;
  c.block_size = 2;
  c.st_min = 0;
  it::Sender tx(c);
  it::Receiver rx(c);
  const Bytes m = pattern(20);
  REQUIRE(tx.start(m, 0) == it::Sender::Start::ok);
  it::Pdu p;
  std::int64_t wake = 0;
  REQUIRE(tx.next(0, p, wake) == it::SendStep::frame);
  CHECK(view(p) == Bytes{0x10, 20, m[0], m[1], m[2], m[3], m[4], m[5]});
  CHECK(tx.next(0, p, wake) == it::SendStep::wait);  // for the flow control
  CHECK(wake == c.n_bs_us);

  it::ReceiveOutput out = rx.on_frame(Bytes{0x10, 20, m[0], m[1], m[2], m[3], m[4], m[5]}, 0, 100);
  REQUIRE(out.reply);
  CHECK(view(out.reply_pdu) == bytes({0x30, 2, 0, 0xCC, 0xCC, 0xCC, 0xCC, 0xCC}));  // CTS, BS 2, STmin 0
  tx.on_flow_control(out.reply_pdu.view(), 0);

  REQUIRE(tx.next(0, p, wake) == it::SendStep::frame);
  CHECK(view(p) == Bytes{0x21, m[6], m[7], m[8], m[9], m[10], m[11], m[12]});
  out = rx.on_frame(view(p), 0, 100);
  CHECK_FALSE(out.reply);
  REQUIRE(tx.next(0, p, wake) == it::SendStep::frame);
  CHECK(view(p) == Bytes{0x22, m[13], m[14], m[15], m[16], m[17], m[18], m[19]});
  // Block of 2 done, but the message too: no more flow control, it is delivered.
  out = rx.on_frame(view(p), 0, 100);
  REQUIRE(out.has_message());
  CHECK(Bytes(out.message.begin(), out.message.end()) == m);
  CHECK(tx.next(0, p, wake) == it::SendStep::idle);
}

TEST_CASE("isotp: every length from 1 to 4095 arrives intact, for block sizes 0, 1 and 8 (sequence wraps)") {
  for (std::uint8_t bs : std::initializer_list<std::uint8_t>{0, 1, 8}) {
    it::Config c;
    c.block_size = bs;
    it::Sender tx(c);
    it::Receiver rx(c);
    std::int64_t now = 0;
    for (std::size_t n : std::initializer_list<std::size_t>{1, 6, 7, 8, 13, 14, 15, 62, 111, 112, 113, 120, 500, 1000, 4094, 4095}) {
      const Bytes m = pattern(n, static_cast<unsigned>(n));
      const Transfer t = transfer(tx, rx, m, now);
      REQUIRE(t.arrived.size() == 1);
      CHECK(t.arrived[0] == m);
    }
    CHECK(rx.stats().dropped() == 0);
    CHECK(rx.stats().duplicates == 0);
    CHECK(tx.stats().messages == 16);
  }
  it::Sender tx;
  CHECK(tx.start(Bytes{}, 0) == it::Sender::Start::empty);
  CHECK(tx.start(Bytes(4096), 0) == it::Sender::Start::too_long);
}

TEST_CASE("isotp: the sender keeps the receiver's STmin between consecutive frames") {
  for (auto [raw, us] : {std::pair<std::uint8_t, std::int64_t>{10, 10000}, {0xF3, 300}}) {
    it::Config c;
    c.block_size = 0;
    c.st_min = raw;
    it::Sender tx(c);
    it::Receiver rx(c);
    std::int64_t now = 1000;
    const Transfer t = transfer(tx, rx, pattern(100), now);
    REQUIRE(t.arrived.size() == 1);
    REQUIRE(t.cf_times.size() == 14);
    for (std::size_t i = 1; i < t.cf_times.size(); ++i) CHECK(t.cf_times[i] - t.cf_times[i - 1] >= us);
  }
}

TEST_CASE("isotp: a sender without flow control gives up after n_bs, WAIT extends it, OVFLW refuses") {
  it::Config c;
  c.n_bs_us = 50000;
  c.max_wait_frames = 2;
  it::Pdu p;
  std::int64_t wake = 0;
  {
    it::Sender tx(c);
    REQUIRE(tx.start(pattern(30), 0) == it::Sender::Start::ok);
    REQUIRE(tx.next(0, p, wake) == it::SendStep::frame);
    CHECK(tx.next(49999, p, wake) == it::SendStep::wait);
    CHECK(tx.next(50000, p, wake) == it::SendStep::failed);
    CHECK(tx.failure() == it::SendFailure::fc_timeout);
    CHECK(tx.stats().fc_timeouts == 1);
    CHECK_FALSE(tx.busy());
    CHECK(tx.start(pattern(3), 0) == it::Sender::Start::ok);  // usable again
  }
  {
    it::Sender tx(c);
    REQUIRE(tx.start(pattern(30), 0) == it::Sender::Start::ok);
    REQUIRE(tx.next(0, p, wake) == it::SendStep::frame);
    const it::Pdu wait = it::make_flow_control(it::FlowStatus::wait, 0, 0, c);
    tx.on_flow_control(wait.view(), 40000);
    CHECK(tx.next(80000, p, wake) == it::SendStep::wait);  // the WAIT restarted the timer
    tx.on_flow_control(wait.view(), 80000);
    tx.on_flow_control(wait.view(), 90000);  // the third: past max_wait_frames
    CHECK(tx.next(90000, p, wake) == it::SendStep::failed);
    CHECK(tx.failure() == it::SendFailure::wait_limit);
  }
  {
    it::Sender tx(c);
    REQUIRE(tx.start(pattern(30), 0) == it::Sender::Start::ok);
    REQUIRE(tx.next(0, p, wake) == it::SendStep::frame);
    tx.on_flow_control(it::make_flow_control(it::FlowStatus::overflow, 0, 0, c).view(), 10);
    CHECK(tx.next(10, p, wake) == it::SendStep::failed);
    CHECK(tx.failure() == it::SendFailure::overflow);
  }
  {
    it::Sender tx(c);  // a flow control nobody asked for is counted and ignored
    tx.on_flow_control(it::make_flow_control(it::FlowStatus::clear_to_send, 0, 0, c).view(), 0);
    CHECK(tx.stats().unexpected_fc == 1);
    CHECK(tx.next(0, p, wake) == it::SendStep::idle);
  }
}

TEST_CASE("isotp: a lost consecutive frame drops the message, the next one arrives (resync)") {
  it::Config c;
  c.block_size = 0;
  it::Sender tx(c);
  it::Receiver rx(c);
  std::int64_t now = 0;
  const Bytes a = pattern(40, 1), b = pattern(40, 2);
  // Frame 3 is the second CF of the first message.
  Transfer t = transfer(tx, rx, a, now, [](std::size_t n) { return n == 3 ? 0 : 1; });
  CHECK(t.arrived.empty());
  CHECK(rx.stats().lost == 1);
  t = transfer(tx, rx, b, now);
  REQUIRE(t.arrived.size() == 1);
  CHECK(t.arrived[0] == b);
  CHECK(rx.stats().unexpected > 0);  // the first message's later CFs, after the gap
}

TEST_CASE("isotp: a duplicated consecutive frame is dropped and counted, the message arrives intact") {
  it::Config c;
  c.block_size = 0;
  it::Sender tx(c);
  it::Receiver rx(c);
  std::int64_t now = 0;
  const Bytes m = pattern(200);
  const Transfer t = transfer(tx, rx, m, now, [](std::size_t n) { return n == 4 || n == 20 ? 2 : 1; });
  REQUIRE(t.arrived.size() == 1);
  CHECK(t.arrived[0] == m);
  CHECK(rx.stats().duplicates == 2);
  CHECK(rx.stats().dropped() == 0);
}

TEST_CASE("isotp: a new first or single frame interrupts a reception, a silent sender times out") {
  it::Config c;
  c.n_cr_us = 1000;
  it::Receiver rx(c);
  const Bytes first = {0x10, 30, 1, 2, 3, 4, 5, 6};
  REQUIRE(rx.on_frame(first, 0, 100).reply);
  const it::ReceiveOutput single = rx.on_frame(bytes({0x02, 7, 7}), 10, 100);
  CHECK(single.has_message());
  CHECK(rx.stats().interrupted == 1);
  REQUIRE(rx.on_frame(first, 20, 100).reply);
  REQUIRE(rx.on_frame(first, 30, 100).reply);
  CHECK(rx.stats().interrupted == 2);
  CHECK(rx.receiving());
  CHECK(rx.next_deadline_us() == 30 + 1000);
  (void)rx.poll(1029, 100);
  CHECK(rx.receiving());
  (void)rx.poll(1030, 100);
  CHECK_FALSE(rx.receiving());
  CHECK(rx.stats().timeouts == 1);
  CHECK(rx.on_frame(bytes({0x21, 1, 2, 3, 4, 5, 6, 7}), 2000, 100).message.empty());
  CHECK(rx.stats().unexpected == 1);
}

TEST_CASE("isotp: malformed frames are counted and change nothing") {
  it::Receiver rx;
  for (const Bytes& f : {Bytes{}, bytes({0x00}), bytes({0x08, 1, 2, 3, 4, 5, 6, 7}), bytes({0x05, 1, 2}),
                         bytes({0x10, 0x05, 1, 2, 3, 4, 5, 6}), bytes({0x10, 20, 1, 2}), bytes({0x40, 1}),
                         bytes({0xF0, 1, 2, 3}), bytes({0x30, 0, 0})}) {
    const it::ReceiveOutput out = rx.on_frame(f, 0, 100);
    CHECK_FALSE(out.has_message());
    CHECK_FALSE(out.reply);
  }
  CHECK(rx.stats().malformed == 9);
  CHECK_FALSE(rx.receiving());
  CHECK(rx.stats().messages == 0);
}

TEST_CASE("isotp: no room: FC WAIT until room, then CTS, past the wait limit FC OVFLW, the escape is refused") {
  it::Config c;
  c.wait_interval_us = 100;
  c.max_wait_frames = 3;
  it::Receiver rx(c);
  const Bytes first = {0x10, 50, 1, 2, 3, 4, 5, 6};
  it::ReceiveOutput out = rx.on_frame(first, 0, 10);
  REQUIRE(out.reply);
  CHECK(out.reply_pdu.data[0] == 0x31);  // WAIT
  out = rx.poll(50, 10);
  CHECK_FALSE(out.reply);  // not yet time for the next WAIT
  out = rx.poll(100, 10);
  REQUIRE(out.reply);
  CHECK(out.reply_pdu.data[0] == 0x31);
  out = rx.poll(120, 60);  // room now
  REQUIRE(out.reply);
  CHECK(out.reply_pdu.data[0] == 0x30);
  CHECK(rx.stats().waits_sent == 2);

  it::Receiver rx2(c);
  out = rx2.on_frame(first, 0, 10);
  for (std::int64_t t = 100; t <= 300; t += 100) out = rx2.poll(t, 10);
  REQUIRE(out.reply);
  CHECK(out.reply_pdu.data[0] == 0x32);  // OVFLW after 3 WAITs
  CHECK(rx2.stats().overflows == 1);
  CHECK_FALSE(rx2.receiving());

  out = rx2.on_frame(bytes({0x10, 0x00, 0, 0, 0x20, 0, 1, 2}), 0, 100000);  // FF_DL 0: the > 4095 escape
  REQUIRE(out.reply);
  CHECK(out.reply_pdu.data[0] == 0x32);
  // A single frame without room is dropped (it has no flow control).
  CHECK_FALSE(rx2.on_frame(bytes({0x03, 1, 2, 3}), 0, 2).has_message());
  CHECK(rx2.stats().overflows == 3);
}

TEST_CASE("isotp: the channel routes flow control to its sender and data to its receiver, on its ids only") {
  it::Channel a(0x600, 0x601, false), b(0x601, 0x600, false);
  const Bytes m = pattern(100);
  REQUIRE(a.sender().start(m, 0) == it::Sender::Start::ok);
  std::int64_t now = 0;
  Bytes got;
  for (int guard = 0; guard < 1000 && got.empty(); ++guard) {
    it::Pdu p;
    std::int64_t wake = 0;
    const it::SendStep s = a.sender().next(now, p, wake);
    if (s != it::SendStep::frame) break;
    const fastnav::hal::CanFrame f = a.frame(p);
    CHECK(f.id == 0x600);
    CHECK_FALSE(a.accepts(f));
    const it::ReceiveOutput out = b.on_frame(f, now, 4095);
    if (out.has_message()) got.assign(out.message.begin(), out.message.end());
    if (out.reply) (void)a.on_frame(b.frame(out.reply_pdu), now, 4095);
  }
  CHECK(got == m);
  fastnav::hal::CanFrame other;
  other.id = 0x601;
  other.extended = true;
  other.length = 2;
  CHECK_FALSE(b.accepts(other));
}

TEST_CASE("isotp: random messages through a wire that drops and doubles frames: what arrives is whole and in order") {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 40; ++trial) {
    it::Config c;
    c.block_size = static_cast<std::uint8_t>(rng() % 4);
    c.n_bs_us = 2000;
    c.n_cr_us = 2000;
    it::Sender tx(c);
    it::Receiver rx(c);
    std::int64_t now = 0;
    std::size_t sent = 0, arrived = 0, last_index = 0;
    for (int k = 1; k <= 30; ++k) {
      Bytes m = pattern(1 + rng() % 300, static_cast<unsigned>(k));
      m[0] = static_cast<std::uint8_t>(k);  // which message it is
      const auto fate = [&](std::size_t) {
        const auto r = static_cast<unsigned>(rng() % 100);
        return r < 3 ? 0 : r < 6 ? 2 : 1;
      };
      const Transfer t = transfer(tx, rx, m, now, fate);
      ++sent;
      for (const Bytes& got : t.arrived) {
        ++arrived;
        CHECK(got == m);  // whole: never a mix of two messages
        CHECK(static_cast<std::size_t>(got[0]) >= last_index);
        last_index = got[0];
      }
    }
    CHECK(arrived <= sent + 30);  // only a doubled single frame can arrive twice
    CHECK(rx.stats().messages == arrived);
  }
}
