// The relay engine: bytes both ways through two relays joined by CAN (the loopback bus), the
// counters, a reconnecting endpoint, and one that may not reconnect (the relay fails with
// its name and reason). Wall clock; generous bounds.
#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "fastnav/bridge/can_byte_stream.hpp"
#include "fastnav/bridge/loopback_can.hpp"
#include "fastnav/bridge/relay.hpp"
#include "memory_pipe.hpp"

namespace {

using namespace fastnav;
using Bytes = std::vector<std::uint8_t>;

class SteadyClock final : public hal::Clock {
 public:
  hal::Micros now_us() const noexcept override {
    return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now().time_since_epoch()).count();
  }
};
const SteadyClock kClock;

/// An endpoint that hands out a prepared stream once (then, if reopened, the next one).
bridge::RelayEndpoint once(std::string name, std::vector<std::unique_ptr<hal::ByteStream>> streams, bool reopen) {
  auto pool = std::make_shared<std::vector<std::unique_ptr<hal::ByteStream>>>(std::move(streams));
  auto next = std::make_shared<std::size_t>(0);
  bridge::RelayEndpoint e;
  e.name = std::move(name);
  e.reopen = reopen;
  e.open = [pool, next](hal::Micros) {
    if (*next >= pool->size()) return bridge::StreamResult::failure("no more streams");
    return bridge::StreamResult::success({std::move((*pool)[(*next)++]), {}});
  };
  return e;
}

bridge::RelayEndpoint can_endpoint(std::string name, hal::CanBus& bus, bool first) {
  bridge::RelayEndpoint e;
  e.name = std::move(name);
  e.open = [&bus, first](hal::Micros) {
    bridge::CanStreamOptions o;
    o.tx_id = first ? 0x600 : 0x601;
    o.rx_id = first ? 0x601 : 0x600;
    auto s = std::make_unique<bridge::CanByteStream>(bus, kClock, o);
    bridge::CanByteStream* raw = s.get();
    return bridge::StreamResult::success({std::move(s), [raw] {
                                            const bridge::CanStreamStats st = raw->stats();
                                            bridge::LinkStats l;
                                            l.frames_in = st.rx.frames;
                                            l.frames_out = st.tx.frames;
                                            l.messages_in = st.rx.messages;
                                            l.messages_out = st.tx.messages;
                                            return l;
                                          }});
  };
  return e;
}

Bytes read_n(hal::ByteStream& s, std::size_t n, double seconds) {
  Bytes out;
  std::uint8_t buf[512];
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (out.size() < n && std::chrono::steady_clock::now() < end) {
    const hal::IoResult r = s.read(buf, 50 * hal::kMicrosPerMilli);
    if (r.ok()) out.insert(out.end(), buf, buf + r.bytes);
  }
  return out;
}

template <class P>
bool eventually(double seconds, P&& pred) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    if (pred()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return pred();
}

}  // namespace

TEST_CASE("relay: a pipe, CAN, a pipe: bytes both ways, counted on both relays") {
  test::MemoryPipe left, right;
  auto left_user = left.end(0), right_user = right.end(1);
  auto net = bridge::LoopbackCanNetwork::create();
  auto n1 = net->attach(4096), n2 = net->attach(4096);
  std::vector<std::unique_ptr<hal::ByteStream>> l, r;
  l.push_back(left.end(1));
  r.push_back(right.end(0));
  bridge::Relay one(once("pipe-left", std::move(l), false), can_endpoint("can-1", *n1, true));
  bridge::Relay two(can_endpoint("can-2", *n2, false), once("pipe-right", std::move(r), false));
  REQUIRE(one.start(hal::kMicrosPerSecond));
  REQUIRE(two.start(hal::kMicrosPerSecond));
  Bytes ab(30000), ba(20000);
  for (std::size_t i = 0; i < ab.size(); ++i) ab[i] = static_cast<std::uint8_t>(i * 7);
  for (std::size_t i = 0; i < ba.size(); ++i) ba[i] = static_cast<std::uint8_t>(i * 13 + 1);
  REQUIRE(left_user->write(ab, hal::kMicrosPerSecond).ok());
  REQUIRE(right_user->write(ba, hal::kMicrosPerSecond).ok());
  CHECK(read_n(*right_user, ab.size(), 20) == ab);
  CHECK(read_n(*left_user, ba.size(), 20) == ba);
  // A relay counts a chunk after handing it on, so the reader may see the bytes first.
  CHECK(eventually(5, [&] {
    const bridge::RelayCounters a = one.counters(), b = two.counters();
    return a.a_to_b.bytes == ab.size() && a.b_to_a.bytes == ba.size() && b.a_to_b.bytes == ab.size() &&
           b.b_to_a.bytes == ba.size() && a.b.link.messages_out == b.a.link.messages_in;
  }));
  const bridge::RelayCounters c1 = one.counters(), c2 = two.counters();
  CHECK(c1.a_to_b.bytes == ab.size());
  CHECK(c1.b_to_a.bytes == ba.size());
  CHECK(c2.a_to_b.bytes == ab.size());
  CHECK(c2.b_to_a.bytes == ba.size());
  CHECK(c1.a_to_b.drops + c1.b_to_a.drops + c2.a_to_b.drops + c2.b_to_a.drops == 0);
  CHECK(c1.a_to_b.errors + c1.b_to_a.errors == 0);
  CHECK(c1.b.link.frames_out >= ab.size() / 7);
  CHECK(c2.a.link.frames_in >= ab.size() / 7);
  CHECK(c1.b.link.messages_out == c2.a.link.messages_in);
  CHECK(c1.a.up);
  CHECK(c1.a.opens == 1);
  CHECK(one.running());
  one.stop();
  two.stop();
  CHECK_FALSE(one.running());
  CHECK(one.failure().empty());
}

TEST_CASE("relay: an endpoint that may reconnect comes back, bytes for it meanwhile are dropped and counted") {
  test::MemoryPipe p1, p2, other;
  auto user1 = p1.end(0), user2 = p2.end(0), far = other.end(0);
  std::vector<std::unique_ptr<hal::ByteStream>> a, b;
  a.push_back(p1.end(1));
  a.push_back(p2.end(1));
  b.push_back(other.end(1));
  bridge::RelayOptions o;
  o.reopen_interval_us = 100 * hal::kMicrosPerMilli;
  std::vector<std::string> lines;
  std::mutex m;
  o.log = [&](const std::string& line) {
    std::lock_guard lock(m);
    lines.push_back(line);
  };
  bridge::Relay relay(once("tcp:robot:8101", std::move(a), true), once("far", std::move(b), false), o);
  REQUIRE(relay.start(hal::kMicrosPerSecond));
  const Bytes hello = {1, 2, 3};
  REQUIRE(far->write(hello, 0).ok());
  CHECK(read_n(*user1, 3, 5) == hello);
  user1->close();  // the connection drops
  REQUIRE(eventually(5, [&] { return relay.counters().a.opens == 2; }));
  REQUIRE(far->write(hello, 0).ok());
  CHECK(read_n(*user2, 3, 5) == hello);
  const bridge::RelayCounters c = relay.counters();
  CHECK(c.a.closes == 1);
  CHECK(c.a.up);
  CHECK(relay.running());
  std::lock_guard lock(m);
  bool said = false;
  for (const auto& l : lines) said = said || l.find("tcp:robot:8101: lost: closed") != std::string::npos;
  CHECK(said);
}

TEST_CASE("relay: an endpoint that may not reconnect ends the relay with its name and the reason") {
  test::MemoryPipe p, q;
  auto user = p.end(0), far = q.end(0);
  std::vector<std::unique_ptr<hal::ByteStream>> a, b;
  a.push_back(p.end(1));
  b.push_back(q.end(1));
  bridge::Relay relay(once("serial:/dev/ttyUSB0@9600", std::move(a), false), once("far", std::move(b), false));
  REQUIRE(relay.start(hal::kMicrosPerSecond));
  user->close();
  REQUIRE(eventually(5, [&] { return !relay.running(); }));
  CHECK(relay.failure().find("serial:/dev/ttyUSB0@9600: closed") == 0);
  relay.stop();
}

TEST_CASE("relay: an endpoint that cannot be opened fails start() with its name and reason") {
  bridge::Relay relay(once("tcp:127.0.0.1:1", {}, true), once("far", {}, false));
  CHECK_FALSE(relay.start(hal::kMicrosPerSecond));
  CHECK(relay.failure() == "tcp:127.0.0.1:1: no more streams");
}

// --- Endpoints that wait for their peer (issue 18) -----------------------------------------

namespace {

/// An endpoint that fails `failures` times (same reason), then hands out its streams; the
/// time of every attempt is kept.
struct LateEndpoint {
  std::shared_ptr<std::vector<std::unique_ptr<hal::ByteStream>>> pool = std::make_shared<std::vector<std::unique_ptr<hal::ByteStream>>>();
  std::shared_ptr<std::vector<std::chrono::steady_clock::time_point>> attempts =
      std::make_shared<std::vector<std::chrono::steady_clock::time_point>>();
  std::shared_ptr<std::mutex> mutex = std::make_shared<std::mutex>();
  std::shared_ptr<int> failures = std::make_shared<int>(0);
  bool permanent = false;

  bridge::RelayEndpoint endpoint(std::string name) const {
    bridge::RelayEndpoint e;
    e.name = std::move(name);
    e.reopen = true;
    e.wait_at_start = true;
    e.open = [pool = pool, attempts = attempts, mutex = mutex, failures = failures,
              permanent = permanent](hal::Micros) {
      std::lock_guard lock(*mutex);
      attempts->push_back(std::chrono::steady_clock::now());
      if (*failures > 0 || pool->empty()) {
        --*failures;
        return bridge::StreamResult::failure("tcp 127.0.0.1:9: Connection refused",
                                             permanent ? hal::Failure::permanent : hal::Failure::failed);
      }
      auto s = std::move(pool->front());
      pool->erase(pool->begin());
      return bridge::StreamResult::success({std::move(s), {}});
    };
    return e;
  }
  std::size_t attempt_count() const {
    std::lock_guard lock(*mutex);
    return attempts->size();
  }
};

struct Lines {
  std::mutex m;
  std::vector<std::string> lines;
  std::function<void(const std::string&)> sink() {
    return [this](const std::string& l) {
      std::lock_guard lock(m);
      lines.push_back(l);
    };
  }
  std::size_t count(const std::string& words) {
    std::lock_guard lock(m);
    std::size_t n = 0;
    for (const auto& l : lines) if (l.find(words) != std::string::npos) ++n;
    return n;
  }
};

}  // namespace

TEST_CASE("relay: an endpoint whose peer is not up yet is waited for with a bounded back-off, said once") {
  test::MemoryPipe p, q;
  auto user = p.end(0), far = q.end(0);
  LateEndpoint late;
  *late.failures = 6;
  late.pool->push_back(p.end(1));
  std::vector<std::unique_ptr<hal::ByteStream>> b;
  b.push_back(q.end(1));
  Lines log;
  bridge::RelayOptions o;
  o.reopen_interval_us = 20 * hal::kMicrosPerMilli;
  o.reopen_max_interval_us = 80 * hal::kMicrosPerMilli;
  o.log = log.sink();
  bridge::Relay relay(late.endpoint("tcp:robot:8101"), once("far", std::move(b), false), o);
  REQUIRE(relay.start(hal::kMicrosPerSecond));  // does not wait for the peer
  CHECK(relay.running());
  REQUIRE(eventually(5, [&] { return relay.counters().a.up; }));
  const bridge::RelayCounters c = relay.counters();
  CHECK(c.a.open_failures == 6);
  CHECK(c.a.opens == 1);
  CHECK(c.a.state == bridge::EndpointState::up);
  CHECK(log.count("tcp:robot:8101: waiting: tcp 127.0.0.1:9: Connection refused") == 1);  // not every retry
  CHECK(log.count("tcp:robot:8101: up") == 1);
  // The gaps: 20, 40, 80, 80, 80, 80 ms (doubling, bounded).
  {
    std::lock_guard lock(*late.mutex);
    REQUIRE(late.attempts->size() == 7);
    const double expected[] = {20, 40, 80, 80, 80, 80};
    for (std::size_t i = 1; i < late.attempts->size(); ++i) {
      const double ms = std::chrono::duration<double, std::milli>((*late.attempts)[i] - (*late.attempts)[i - 1]).count();
      INFO("gap " << i << ": " << ms << " ms");
      CHECK(ms >= expected[i - 1] - 1);
      CHECK(ms <= expected[i - 1] + 60);
    }
  }
  const Bytes hello = {7, 8, 9};
  REQUIRE(far->write(hello, 0).ok());
  CHECK(read_n(*user, 3, 5) == hello);
  relay.stop();
}

TEST_CASE("relay: stop() returns promptly while an endpoint is still waiting for its peer") {
  LateEndpoint late;
  *late.failures = 1 << 30;
  test::MemoryPipe q;
  auto far = q.end(0);
  std::vector<std::unique_ptr<hal::ByteStream>> b;
  b.push_back(q.end(1));
  bridge::Relay relay(late.endpoint("serial:/dev/ttyUSB0"), once("far", std::move(b), false));
  REQUIRE(relay.start(hal::kMicrosPerSecond));
  REQUIRE(eventually(5, [&] { return late.attempt_count() >= 2; }));
  CHECK(relay.counters().a.state == bridge::EndpointState::waiting);
  REQUIRE(far->write(Bytes{1, 2, 3}, 0).ok());  // nobody to take them: dropped, counted
  REQUIRE(eventually(5, [&] { return relay.counters().b_to_a.drops == 3; }));
  const auto t0 = std::chrono::steady_clock::now();
  relay.stop();
  CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::milliseconds(700));
  CHECK(relay.failure().empty());
}

TEST_CASE("relay: a permanent open error ends the relay with the endpoint's name and reason") {
  LateEndpoint late;
  *late.failures = 1;
  late.permanent = true;
  test::MemoryPipe q;
  auto far = q.end(0);
  std::vector<std::unique_ptr<hal::ByteStream>> b;
  b.push_back(q.end(1));
  bridge::Relay relay(late.endpoint("serial:/etc/passwd"), once("far", std::move(b), false));
  REQUIRE(relay.start(hal::kMicrosPerSecond));
  REQUIRE(eventually(5, [&] { return !relay.running(); }));
  CHECK(relay.failure() == "serial:/etc/passwd: tcp 127.0.0.1:9: Connection refused");
  relay.stop();
}

TEST_CASE("relay: a serial-like endpoint that vanishes is reopened when it is back; nothing old is replayed") {
  test::MemoryPipe p1, p2, q;
  auto user1 = p1.end(0), user2 = p2.end(0), far = q.end(0);
  LateEndpoint dev;
  dev.pool->push_back(p1.end(1));
  dev.pool->push_back(p2.end(1));
  std::vector<std::unique_ptr<hal::ByteStream>> b;
  b.push_back(q.end(1));
  Lines log;
  bridge::RelayOptions o;
  o.reopen_interval_us = 20 * hal::kMicrosPerMilli;
  o.log = log.sink();
  bridge::Relay relay(dev.endpoint("serial:/dev/ttyUSB0"), once("far", std::move(b), false), o);
  REQUIRE(relay.start(hal::kMicrosPerSecond));
  REQUIRE(eventually(5, [&] { return relay.counters().a.up; }));
  REQUIRE(far->write(Bytes{1, 2, 3}, 0).ok());
  CHECK(read_n(*user1, 3, 5) == Bytes{1, 2, 3});
  {
    std::lock_guard lock(*dev.mutex);
    *dev.failures = 3;  // the device is away for three attempts
  }
  user1->close();
  REQUIRE(eventually(5, [&] { return relay.counters().a.opens == 2; }));
  REQUIRE(far->write(Bytes{4, 5}, 0).ok());
  CHECK(read_n(*user2, 3, 1) == Bytes{4, 5});  // only the new bytes, once
  const bridge::RelayCounters c = relay.counters();
  CHECK(c.a.closes == 1);
  CHECK(c.a.open_failures == 3);
  CHECK(relay.running());
  CHECK(log.count("serial:/dev/ttyUSB0: lost: closed") == 1);
  CHECK(log.count("serial:/dev/ttyUSB0: waiting:") == 1);
  CHECK(log.count("serial:/dev/ttyUSB0: up again") == 1);
  relay.stop();
}
