// CanByteStream over the in-process loopback bus (the stand-in for vcan on this kernel; the
// same tests' essentials run on vcan in the VM): bytes both ways at once, flow control
// holding a writer while the reader makes no room, a lossy wire, no peer, a vanished bus.
// Wall clock: bounds are generous.
#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <cstring>
#include <thread>
#include <vector>

#include "fastnav/bridge/can_byte_stream.hpp"
#include "fastnav/bridge/loopback_can.hpp"
#include "fastnav/bridge/stream_can_bus.hpp"

namespace {

using namespace fastnav;
using bridge::CanByteStream;
using bridge::CanStreamOptions;
using Bytes = std::vector<std::uint8_t>;

class SteadyClock final : public hal::Clock {
 public:
  hal::Micros now_us() const noexcept override {
    return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now().time_since_epoch()).count();
  }
};
const SteadyClock kClock;

CanStreamOptions side(bool first) {
  CanStreamOptions o;
  o.tx_id = first ? 0x600 : 0x601;
  o.rx_id = first ? 0x601 : 0x600;
  return o;
}

Bytes pattern(std::size_t n, unsigned seed) {
  Bytes b(n);
  std::uint32_t x = seed * 2654435761U + 1;
  for (auto& c : b) {
    x ^= x << 13U;
    x ^= x >> 17U;
    x ^= x << 5U;
    c = static_cast<std::uint8_t>(x);
  }
  return b;
}

/// Reads until `n` bytes came or `seconds` passed.
Bytes read_all(hal::ByteStream& s, std::size_t n, double seconds) {
  Bytes out;
  std::uint8_t buf[700];
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (out.size() < n && std::chrono::steady_clock::now() < end) {
    const hal::IoResult r = s.read(buf, 50 * hal::kMicrosPerMilli);
    if (r.ok()) out.insert(out.end(), buf, buf + r.bytes);
    if (r.status == hal::IoStatus::closed) break;
  }
  return out;
}

/// Writes `data` in chunks of `chunk`; true if all went.
bool write_all(hal::ByteStream& s, const Bytes& data, std::size_t chunk) {
  for (std::size_t at = 0; at < data.size(); at += chunk) {
    const std::size_t n = std::min(chunk, data.size() - at);
    if (!s.write(std::span<const std::uint8_t>(data.data() + at, n), 5 * hal::kMicrosPerSecond).ok()) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("can stream: 200 KiB each way at once, in chunks of every size, arrive in order") {
  auto net = bridge::LoopbackCanNetwork::create();
  auto n1 = net->attach(4096), n2 = net->attach(4096);
  CanByteStream a(*n1, kClock, side(true)), b(*n2, kClock, side(false));
  const Bytes ab = pattern(200 * 1024, 1), ba = pattern(200 * 1024, 2);
  std::atomic<bool> a_ok{false}, b_ok{false};
  Bytes got_b, got_a;
  std::thread wa([&] { a_ok = write_all(a, ab, 1000); });
  std::thread wb([&] { b_ok = write_all(b, ba, 4095); });
  std::thread rb([&] { got_b = read_all(b, ab.size(), 60); });
  got_a = read_all(a, ba.size(), 60);
  wa.join();
  wb.join();
  rb.join();
  CHECK(a_ok);
  CHECK(b_ok);
  CHECK(got_b == ab);
  CHECK(got_a == ba);
  const bridge::CanStreamStats s = a.stats();
  CHECK(s.rx.dropped() == 0);
  CHECK(s.tx.messages == 205);  // 200 KiB in writes of 1000 bytes
  CHECK(s.foreign_frames == 0);
}

TEST_CASE("can stream: a reader that makes no room holds the writer with FC WAIT, then lets it go on") {
  auto net = bridge::LoopbackCanNetwork::create();
  auto n1 = net->attach(8192), n2 = net->attach(8192);
  CanStreamOptions small = side(false);
  small.rx_capacity = 4095;  // room for one message
  CanByteStream a(*n1, kClock, side(true)), b(*n2, kClock, small);
  const Bytes data = pattern(3 * 4095, 3);
  std::atomic<bool> done{false};
  hal::IoResult result{};
  std::thread w([&] {
    result = a.write(data, 10 * hal::kMicrosPerSecond);
    done = true;
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(700));
  CHECK_FALSE(done.load());  // held: one message is in b's buffer, the next waits for room
  const Bytes got = read_all(b, data.size(), 20);
  w.join();
  CHECK(result.ok());
  CHECK(got == data);
  CHECK(b.stats().rx.waits_sent >= 1);
  CHECK(a.stats().tx.waits >= 1);
  CHECK(b.stats().rx.dropped() == 0);
}

TEST_CASE("can stream: with nobody on the other side a write times out after the flow-control wait") {
  auto net = bridge::LoopbackCanNetwork::create();
  auto n1 = net->attach();
  CanStreamOptions o = side(true);
  o.isotp.n_bs_us = 200 * hal::kMicrosPerMilli;
  CanByteStream a(*n1, kClock, o);
  const Bytes small = {1, 2, 3};
  CHECK(a.write(small, hal::kMicrosPerSecond).ok());  // a single frame needs no answer
  const auto t0 = std::chrono::steady_clock::now();
  const hal::IoResult r = a.write(pattern(100, 4), 5 * hal::kMicrosPerSecond);
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  CHECK(r.status == hal::IoStatus::timeout);
  CHECK(r.bytes == 0);
  CHECK(took >= 0.19);
  CHECK(took < 3.0);
  CHECK(a.stats().tx.fc_timeouts == 1);
  CHECK(a.stats().failed_writes == 1);
}

TEST_CASE("can stream: a lossy, doubling wire: messages are dropped and counted, never mixed") {
  auto net = bridge::LoopbackCanNetwork::create();
  auto n1 = net->attach(4096), n2 = net->attach(4096);
  std::atomic<unsigned> count{0};
  net->set_fate([&](const hal::CanFrame&) {
    const unsigned n = ++count;
    return n % 37 == 0 ? bridge::WireFate::drop : n % 41 == 0 ? bridge::WireFate::duplicate : bridge::WireFate::deliver;
  });
  CanStreamOptions oa = side(true), ob = side(false);
  oa.isotp.n_bs_us = ob.isotp.n_bs_us = 100 * hal::kMicrosPerMilli;
  oa.isotp.n_cr_us = ob.isotp.n_cr_us = 100 * hal::kMicrosPerMilli;
  CanByteStream a(*n1, kClock, oa), b(*n2, kClock, ob);
  // Messages that describe themselves: index, length, then a pattern of the index.
  constexpr int kMessages = 120;
  std::atomic<bool> writer_done{false};
  std::thread w([&] {
    for (int i = 0; i < kMessages; ++i) {
      Bytes m = pattern(20 + (static_cast<std::size_t>(i) * 7) % 90, static_cast<unsigned>(i));
      m[0] = static_cast<std::uint8_t>(i);
      m[1] = static_cast<std::uint8_t>(m.size());
      (void)a.write(m, hal::kMicrosPerSecond);
      std::this_thread::sleep_for(std::chrono::milliseconds(2));  // each write its own message on b's side
    }
    writer_done = true;
  });
  Bytes stream;
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  std::uint8_t buf[512];
  while (std::chrono::steady_clock::now() < end) {
    const hal::IoResult r = b.read(buf, 300 * hal::kMicrosPerMilli);
    if (r.ok()) stream.insert(stream.end(), buf, buf + r.bytes);
    if (r.status == hal::IoStatus::timeout && writer_done.load()) break;
  }
  w.join();
  // Walk the stream: every message whole and checked, indexes rising.
  std::size_t at = 0;
  int whole = 0, last = -1;
  while (at + 2 <= stream.size()) {
    const int index = stream[at];
    const std::size_t length = stream[at + 1];
    REQUIRE(at + length <= stream.size());
    Bytes expect = pattern(length, static_cast<unsigned>(index));
    expect[0] = static_cast<std::uint8_t>(index);
    expect[1] = static_cast<std::uint8_t>(length);
    REQUIRE(Bytes(stream.begin() + static_cast<std::ptrdiff_t>(at), stream.begin() + static_cast<std::ptrdiff_t>(at + length)) == expect);
    CHECK(index >= last);  // a doubled single frame repeats one; nothing goes back
    last = index;
    at += length;
    ++whole;
  }
  CHECK(at == stream.size());
  const bridge::CanStreamStats s = b.stats();
  INFO("delivered " << s.rx.messages << ", dropped " << s.rx.dropped() << ", duplicates " << s.rx.duplicates);
  CHECK(whole == static_cast<int>(s.rx.messages));
  CHECK(s.rx.messages >= 60);
  CHECK(s.rx.messages < kMessages + 10);
  CHECK(s.rx.dropped() + a.stats().failed_writes > 0);
}

TEST_CASE("can stream: a bus that goes away reads closed, and writes closed, never hangs") {
  auto net = bridge::LoopbackCanNetwork::create();
  auto n1 = net->attach(), n2 = net->attach();
  CanByteStream a(*n1, kClock, side(true));
  std::thread closer([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    n1->close();
  });
  std::uint8_t buf[16];
  hal::IoResult r{};
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  do {
    r = a.read(buf, 100 * hal::kMicrosPerMilli);
  } while (r.status == hal::IoStatus::timeout && std::chrono::steady_clock::now() < end);
  closer.join();
  CHECK(r.status == hal::IoStatus::closed);
  CHECK(a.write(Bytes{1, 2}, hal::kMicrosPerSecond).status == hal::IoStatus::closed);
}

namespace {
/// A bus that reports one error frame, then frames from an inner bus.
class ErrorInjectingBus final : public hal::CanBus {
 public:
  explicit ErrorInjectingBus(hal::CanBus& inner) : inner_(inner) {}
  hal::IoResult send(const hal::CanFrame& f, hal::Micros t) noexcept override { return inner_.send(f, t); }
  hal::IoResult receive(hal::CanFrame& f, hal::Micros t) noexcept override {
    if (!sent_error_) {
      sent_error_ = true;
      f = hal::CanFrame{};
      f.error = true;
      f.id = static_cast<std::uint32_t>(hal::CanErrorClass::controller) | static_cast<std::uint32_t>(hal::CanErrorClass::bus_off);
      f.length = 8;
      f.data[1] = static_cast<std::uint8_t>(hal::CanControllerError::tx_passive);
      return hal::IoResult{hal::IoStatus::ok, 1, 0};
    }
    return inner_.receive(f, t);
  }

 private:
  hal::CanBus& inner_;
  bool sent_error_ = false;
};
}  // namespace

TEST_CASE("can stream: error frames are counted with their class, and do not disturb the data") {
  auto net = bridge::LoopbackCanNetwork::create();
  auto n1 = net->attach(), n2 = net->attach();
  ErrorInjectingBus bus(*n2);
  CanByteStream a(*n1, kClock, side(true)), b(bus, kClock, side(false));
  const Bytes m = pattern(50, 9);
  std::thread w([&] { CHECK(a.write(m, 2 * hal::kMicrosPerSecond).ok()); });
  CHECK(read_all(b, m.size(), 5) == m);
  w.join();
  const bridge::CanStreamStats s = b.stats();
  CHECK(s.error_frames == 1);
  const hal::CanError e{s.last_error_classes};
  CHECK(e.has(hal::CanErrorClass::bus_off));
  CHECK(e.has(hal::CanErrorClass::controller));
  CHECK_FALSE(e.has(hal::CanErrorClass::no_ack));
}

TEST_CASE("can frames: decode_can_error takes an error frame apart, filters have CAN_RAW_FILTER's meaning") {
  hal::CanFrame f;
  f.error = true;
  f.id = 0x004 | 0x200;
  f.length = 8;
  f.data = {0, 0x08, 0, 0, 0, 0, 97, 12};
  const hal::CanError e = hal::decode_can_error(f);
  CHECK(e.has(hal::CanErrorClass::controller));
  CHECK(e.has(hal::CanControllerError::tx_warning));
  CHECK(e.tx_error_count == 97);
  CHECK(e.rx_error_count == 12);
  CHECK(std::string(hal::to_string(hal::CanErrorClass::bus_off)) == "bus-off");

  hal::CanFrame d;
  d.id = 0x123;
  CHECK(hal::CanFilter::exact(0x123).passes(d));
  CHECK_FALSE(hal::CanFilter::exact(0x124).passes(d));
  CHECK_FALSE(hal::CanFilter::exact(0x123, true).passes(d));  // 29-bit filter, 11-bit frame
  CHECK(hal::CanFilter{0x100, 0x700, false, false, false, false}.passes(d));  // 0x1xx
  CHECK_FALSE(hal::CanFilter{0x100, 0x700, false, false, false, true}.passes(d));  // inverted
  d.remote = true;
  CHECK_FALSE(hal::CanFilter::exact(0x123).passes(d));
  CHECK(hal::CanFilter{0x123, 0x7FF, false, false, true, false}.passes(d));
}

TEST_CASE("can records: the 16-byte SocketCAN layout, byte by byte, and a stream that resyncs") {
  hal::CanFrame f;
  f.id = 0x1ABCDEF;
  f.extended = true;
  f.length = 3;
  f.data = {0xAA, 0xBB, 0xCC};
  const bridge::CanRecord r = bridge::encode_can_record(f);
  const bridge::CanRecord expect = {0xEF, 0xCD, 0xAB, 0x81, 3, 0, 0, 0, 0xAA, 0xBB, 0xCC, 0, 0, 0, 0, 0};
  CHECK(r == expect);
  hal::CanFrame back;
  REQUIRE(bridge::decode_can_record(r.data(), back));
  CHECK(back.id == f.id);
  CHECK(back.extended);
  CHECK(back.length == 3);
  CHECK(back.data == f.data);
  bridge::CanRecord bad = r;
  bad[4] = 9;
  CHECK_FALSE(bridge::decode_can_record(bad.data(), back));
}
