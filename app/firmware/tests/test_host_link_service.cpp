// The board's end of the host link: map upload with its checks, starts and goals handed to the
// controller, every refusal with its code, status and telemetry, damaged input, and no heap.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "alloc_counter.hpp"
#include "fastnav/firmware/host_link_service.hpp"

namespace hl = fastnav::host_link;
namespace fw = fastnav::firmware;
namespace core = fastnav::core;
namespace hal = fastnav::hal;

namespace {

// One direction of an in-memory link in fixed storage (so the zero-allocation test sees only
// the service's own heap use).
class FixedPipe {
 public:
  void put(std::span<const std::uint8_t> b) {
    for (const std::uint8_t x : b) bytes_[(head_ + size_++) % bytes_.size()] = x;
  }
  std::size_t take(std::span<std::uint8_t> out) {
    std::size_t n = 0;
    while (n < out.size() && size_ > 0) {
      out[n++] = bytes_[head_];
      head_ = (head_ + 1) % bytes_.size();
      --size_;
    }
    return n;
  }
  std::size_t size() const { return size_; }

 private:
  std::array<std::uint8_t, 1 << 16> bytes_{};
  std::size_t head_ = 0, size_ = 0;
};

class BoardEnd final : public hal::ByteStream {
 public:
  FixedPipe to_board, to_host;
  hal::IoResult read(std::span<std::uint8_t> b, hal::Micros) noexcept override {
    const std::size_t n = to_board.take(b);
    return {n > 0 ? hal::IoStatus::ok : hal::IoStatus::timeout, n, 0};
  }
  hal::IoResult write(std::span<const std::uint8_t> d, hal::Micros) noexcept override {
    to_host.put(d);
    return {hal::IoStatus::ok, d.size(), 0};
  }
};

// A controller that records what it was asked.
class RecordingControl final : public fw::BoardControl {
 public:
  bool is_running = false;
  int runs = 0, stops = 0;
  core::GridView map{};
  core::GridFrame frame{};
  std::optional<core::Pose2> start;
  core::Vec2 goal = core::Vec2::Zero();
  std::optional<hl::ErrorCode> refuse;
  hl::Status state{};

  bool running() const noexcept override { return is_running; }
  std::optional<hl::ErrorCode> start_run(const core::GridView& m, const core::GridFrame& f,
                                         const std::optional<core::Pose2>& s, const core::Vec2& g) noexcept override {
    if (refuse) return refuse;
    ++runs;
    map = m;
    frame = f;
    start = s;
    goal = g;
    is_running = true;
    return std::nullopt;
  }
  void stop() noexcept override {
    ++stops;
    is_running = false;
  }
  hl::Status status() const noexcept override { return state; }
};

struct Reply {
  std::uint8_t type = 0;
  std::uint8_t sequence = 0;
  std::vector<std::uint8_t> payload;
};

struct Board {
  BoardEnd link;
  fw::GridMapStore<64> map;
  RecordingControl control;
  fw::HostLinkService service{link, map, control, 0x0102};
  hl::FrameReader host_reader;
  std::uint8_t seq = 0;
  hal::Micros now = 0;

  // Sends one request, polls the board once and returns every frame it sent back.
  std::vector<Reply> exchange(const hl::Frame& request) {
    link.to_board.put(request.view());
    service.poll(now);
    return replies();
  }
  std::vector<Reply> replies() {
    std::vector<Reply> out;
    std::array<std::uint8_t, 256> buffer{};
    while (link.to_host.size() > 0) {
      const std::size_t n = link.to_host.take(buffer);
      host_reader.feed(std::span<const std::uint8_t>(buffer.data(), n), now);
      for (hl::ReadEvent e = host_reader.next(); e != hl::ReadEvent::none; e = host_reader.next()) {
        REQUIRE(e == hl::ReadEvent::frame);
        const hl::Received& r = host_reader.frame();
        out.push_back({r.type, r.sequence, std::vector<std::uint8_t>(r.payload.begin(), r.payload.end())});
      }
    }
    return out;
  }
  // The one reply to a request: an ack (nullopt) or the error code.
  std::optional<hl::ErrorCode> ask(const hl::Frame& request) {
    const std::vector<Reply> got = exchange(request);
    REQUIRE(got.size() == 1);
    REQUIRE(got[0].sequence == request.bytes[4]);
    if (got[0].type == static_cast<std::uint8_t>(hl::MessageType::ack)) {
      REQUIRE(hl::decode_ack(got[0].payload) == static_cast<hl::MessageType>(request.bytes[3]));
      return std::nullopt;
    }
    REQUIRE(got[0].type == static_cast<std::uint8_t>(hl::MessageType::error));
    const auto e = hl::decode_error(got[0].payload);
    REQUIRE(e);
    CHECK(static_cast<std::uint8_t>(e->request) == request.bytes[3]);
    return e->code;
  }
  // Uploads `cells` (row-major) as a width x height map in chunks of `chunk` cells.
  std::optional<hl::ErrorCode> upload(const std::vector<std::uint8_t>& cells, std::uint16_t width, std::uint16_t height,
                                      std::size_t chunk = 100, std::optional<std::uint16_t> crc = std::nullopt) {
    if (auto e = ask(hl::encode_map_begin(++seq, {width, height, 100, -1000, 500}))) return e;
    for (std::size_t at = 0; at < cells.size(); at += chunk) {
      const std::size_t n = std::min(chunk, cells.size() - at);
      if (auto e = ask(hl::encode_map_data(++seq, static_cast<std::uint32_t>(at),
                                           std::span<const std::uint8_t>(cells.data() + at, n)))) {
        return e;
      }
    }
    return ask(hl::encode_map_end(++seq, crc ? *crc : hl::crc16(cells)));
  }
};

// A 30 x 20 map with a wall at column 10 (rows 0..14) and a grey tile.
std::vector<std::uint8_t> room() {
  std::vector<std::uint8_t> cells(30 * 20, core::cost::free_space);
  for (int y = 0; y < 15; ++y) cells[static_cast<std::size_t>(y * 30 + 10)] = core::cost::lethal;
  cells[5 * 30 + 20] = 40;
  return cells;
}

}  // namespace

TEST_CASE("host link service: hello tells the protocol, the firmware version and the map capacity") {
  Board b;
  const std::vector<Reply> got = b.exchange(hl::encode_hello(7));
  REQUIRE(got.size() == 1);
  CHECK(got[0].type == static_cast<std::uint8_t>(hl::MessageType::hello_reply));
  CHECK(got[0].sequence == 7);
  const auto m = hl::decode_hello_reply(got[0].payload);
  REQUIRE(m);
  CHECK(m->protocol_version == 1);
  CHECK(m->firmware_version == 0x0102);
  CHECK(m->max_map_side == 64);
}

TEST_CASE("host link service: an uploaded map, a start and a goal become a run on exactly that map") {
  Board b;
  const std::vector<std::uint8_t> cells = room();
  REQUIRE_FALSE(b.upload(cells, 30, 20, 77));
  REQUIRE(b.service.has_map());
  CHECK_FALSE(b.ask(hl::encode_set_start(++b.seq, {-850, 650, 9000})));  // cell (1, 1), facing +y
  CHECK_FALSE(b.ask(hl::encode_set_goal(++b.seq, {1550, 650})));          // cell (25, 1)
  REQUIRE(b.control.runs == 1);
  CHECK(b.control.map.width == 30);
  CHECK(b.control.map.height == 20);
  for (int y = 0; y < 20; ++y) {
    for (int x = 0; x < 30; ++x) CHECK(b.control.map.at({x, y}) == cells[static_cast<std::size_t>(y * 30 + x)]);
  }
  CHECK(b.control.frame.resolution_m == Approx(0.1F));
  CHECK(b.control.frame.origin_m.x() == Approx(-1.0F));
  CHECK(b.control.frame.origin_m.y() == Approx(0.5F));
  REQUIRE(b.control.start);
  CHECK(b.control.start->position.x() == Approx(-0.85F));
  CHECK(b.control.start->position.y() == Approx(0.65F));
  CHECK(b.control.start->heading == Approx(1.5707963F));
  CHECK(b.control.goal.x() == Approx(1.55F));
  CHECK(b.control.goal.y() == Approx(0.65F));
}

TEST_CASE("host link service: while a run goes, a new map, start or goal is refused as busy; stop ends it") {
  Board b;
  REQUIRE_FALSE(b.upload(room(), 30, 20));
  REQUIRE_FALSE(b.ask(hl::encode_set_start(++b.seq, {-850, 650, 0})));
  REQUIRE_FALSE(b.ask(hl::encode_set_goal(++b.seq, {1550, 650})));
  CHECK(b.ask(hl::encode_map_begin(++b.seq, {10, 10, 100, 0, 0})) == hl::ErrorCode::busy);
  CHECK(b.ask(hl::encode_set_start(++b.seq, {-850, 650, 0})) == hl::ErrorCode::busy);
  CHECK(b.ask(hl::encode_set_goal(++b.seq, {1550, 650})) == hl::ErrorCode::busy);
  CHECK(b.service.has_map());  // the refused map_begin left the map in use alone
  CHECK_FALSE(b.ask(hl::encode_stop(++b.seq)));
  CHECK(b.control.stops == 1);
  // The next goal goes on from where the run left the robot: no start is passed.
  CHECK_FALSE(b.ask(hl::encode_set_goal(++b.seq, {0, 1500})));
  CHECK(b.control.runs == 2);
  CHECK_FALSE(b.control.start);
}

TEST_CASE("host link service: a request sent again after a lost reply gets the same reply, applied once") {
  Board b;
  REQUIRE_FALSE(b.upload(room(), 30, 20));
  REQUIRE_FALSE(b.ask(hl::encode_set_start(++b.seq, {-850, 650, 0})));
  const hl::Frame goal = hl::encode_set_goal(++b.seq, {1550, 650});
  CHECK_FALSE(b.ask(goal));
  CHECK_FALSE(b.ask(goal));  // the retry: acked again, not `busy`
  CHECK(b.control.runs == 1);
  CHECK(b.service.stats().retries == 1);
  // Another goal under the same number is a new request.
  CHECK(b.ask(hl::encode_set_goal(b.seq, {1450, 650})) == hl::ErrorCode::busy);
  // So is the same frame once the retry window has passed.
  b.control.stop();
  CHECK_FALSE(b.ask(hl::encode_set_goal(++b.seq, {1350, 650})));
  const hl::Frame again = hl::encode_set_goal(++b.seq, {1250, 650});
  b.control.stop();
  CHECK_FALSE(b.ask(again));
  b.now += fw::HostLinkService::kRetryWindowUs + 1;
  CHECK(b.ask(again) == hl::ErrorCode::busy);
  CHECK(b.control.runs == 3);
}

TEST_CASE("host link service: uploads out of order, incomplete, oversized or with a wrong CRC are refused") {
  Board b;
  const std::vector<std::uint8_t> cells = room();
  CHECK(b.ask(hl::encode_map_data(++b.seq, 0, std::span<const std::uint8_t>(cells.data(), 10))) ==
        hl::ErrorCode::map_out_of_order);
  CHECK(b.ask(hl::encode_map_end(++b.seq, 0)) == hl::ErrorCode::map_out_of_order);
  CHECK(b.ask(hl::encode_map_begin(++b.seq, {65, 10, 100, 0, 0})) == hl::ErrorCode::map_too_large);
  REQUIRE_FALSE(b.ask(hl::encode_map_begin(++b.seq, {30, 20, 100, 0, 0})));
  const std::span<const std::uint8_t> all(cells);
  REQUIRE_FALSE(b.ask(hl::encode_map_data(++b.seq, 0, all.subspan(0, 100))));
  CHECK_FALSE(b.ask(hl::encode_map_data(++b.seq, 0, all.subspan(0, 100))));   // sent again: acked, no change
  std::vector<std::uint8_t> other(all.begin(), all.begin() + 100);
  other[3] ^= 1;
  CHECK(b.ask(hl::encode_map_data(++b.seq, 0, other)) == hl::ErrorCode::map_out_of_order);  // not a repeat
  CHECK(b.ask(hl::encode_map_data(++b.seq, 150, all.subspan(150, 10))) == hl::ErrorCode::map_out_of_order);
  CHECK(b.ask(hl::encode_map_end(++b.seq, hl::crc16(cells))) == hl::ErrorCode::map_incomplete);
  // After map_incomplete the upload is still open: send the rest, then a wrong CRC.
  REQUIRE_FALSE(b.ask(hl::encode_map_data(++b.seq, 100, all.subspan(100, 250))));
  REQUIRE_FALSE(b.ask(hl::encode_map_data(++b.seq, 350, all.subspan(350, 250))));
  CHECK(b.ask(hl::encode_map_data(++b.seq, 600, all.subspan(0, 1))) == hl::ErrorCode::malformed);  // past the end
  CHECK(b.ask(hl::encode_map_end(++b.seq, static_cast<std::uint16_t>(hl::crc16(cells) ^ 1U))) == hl::ErrorCode::map_crc);
  CHECK_FALSE(b.service.has_map());
  CHECK(b.ask(hl::encode_set_start(++b.seq, {100, 100, 0})) == hl::ErrorCode::no_map);
  CHECK(b.ask(hl::encode_set_goal(++b.seq, {100, 100})) == hl::ErrorCode::no_map);
  // A chunk past the map's end is malformed.
  REQUIRE_FALSE(b.ask(hl::encode_map_begin(++b.seq, {2, 2, 100, 0, 0})));
  CHECK(b.ask(hl::encode_map_data(++b.seq, 0, all.subspan(0, 5))) == hl::ErrorCode::malformed);
  CHECK(b.control.runs == 0);
}

TEST_CASE("host link service: starts and goals outside the map, a start in a wall, a goal with no start") {
  Board b;
  REQUIRE_FALSE(b.upload(room(), 30, 20));
  CHECK(b.ask(hl::encode_set_goal(++b.seq, {1550, 650})) == hl::ErrorCode::no_start);
  CHECK(b.ask(hl::encode_set_start(++b.seq, {-1050, 650, 0})) == hl::ErrorCode::outside_map);  // x below the origin
  CHECK(b.ask(hl::encode_set_start(++b.seq, {50, 650, 0})) == hl::ErrorCode::outside_map);     // cell (10, 1): the wall
  REQUIRE_FALSE(b.ask(hl::encode_set_start(++b.seq, {-850, 650, 0})));
  CHECK(b.ask(hl::encode_set_goal(++b.seq, {2050, 650})) == hl::ErrorCode::outside_map);       // x = 30 cells
  b.control.refuse = hl::ErrorCode::outside_map;  // the controller may refuse too: its reason goes back
  CHECK(b.ask(hl::encode_set_goal(++b.seq, {1550, 650})) == hl::ErrorCode::outside_map);
  b.control.refuse.reset();
  CHECK_FALSE(b.ask(hl::encode_set_goal(++b.seq, {1550, 650})));
  // A new upload forgets the start.
  b.control.stop();
  REQUIRE_FALSE(b.upload(room(), 30, 20));
  CHECK(b.ask(hl::encode_set_goal(++b.seq, {1550, 650})) == hl::ErrorCode::no_start);
}

TEST_CASE("host link service: unknown types, replies sent to the board, other versions and bad lengths") {
  Board b;
  CHECK(b.ask(hl::encode_frame(0x42, ++b.seq, {})) == hl::ErrorCode::unknown_type);
  CHECK(b.ask(hl::encode_ack(++b.seq, hl::MessageType::hello)) == hl::ErrorCode::unknown_type);
  hl::Frame v2 = hl::encode_hello(++b.seq);
  v2.bytes[2] = 2;  // version 2, CRC made good again
  const std::uint16_t crc = hl::crc16(std::span<const std::uint8_t>(v2.bytes.data() + 2, v2.size - 4));
  v2.bytes[v2.size - 2] = static_cast<std::uint8_t>(crc & 0xFFU);
  v2.bytes[v2.size - 1] = static_cast<std::uint8_t>(crc >> 8U);
  CHECK(b.ask(v2) == hl::ErrorCode::version);
  const std::array<std::uint8_t, 3> junk{1, 2, 3};
  for (const auto type : {hl::MessageType::hello, hl::MessageType::map_begin, hl::MessageType::map_end,
                          hl::MessageType::set_start, hl::MessageType::set_goal, hl::MessageType::stop,
                          hl::MessageType::status_request, hl::MessageType::subscribe}) {
    CHECK(b.ask(hl::encode_frame(static_cast<std::uint8_t>(type), ++b.seq, junk)) == hl::ErrorCode::malformed);
  }
  CHECK(b.service.stats().errors_sent == 11);
}

TEST_CASE("host link service: status on request, telemetry at the subscribed period, then off") {
  Board b;
  b.control.state.state = hl::BoardState::follow;
  b.control.state.pose = {1200, -300, 4500};
  b.control.state.set_reason("");
  const std::vector<Reply> got = b.exchange(hl::encode_status_request(9));
  REQUIRE(got.size() == 1);
  CHECK(got[0].type == static_cast<std::uint8_t>(hl::MessageType::status));
  const auto s = hl::decode_status(got[0].payload);
  REQUIRE(s);
  CHECK(s->state == hl::BoardState::follow);
  CHECK(s->pose.x_mm == 1200);
  CHECK(s->pose.heading_cdeg == 4500);

  REQUIRE_FALSE(b.ask(hl::encode_subscribe(++b.seq, 100)));
  int telemetry = 0;
  for (b.now = 0; b.now <= 1000 * hal::kMicrosPerMilli; b.now += 10 * hal::kMicrosPerMilli) {
    b.service.poll(b.now);
    for (const Reply& r : b.replies()) {
      CHECK(r.type == static_cast<std::uint8_t>(hl::MessageType::telemetry));
      ++telemetry;
    }
  }
  CHECK(telemetry == 10);  // at 100, 200, ... 1000 ms
  REQUIRE_FALSE(b.ask(hl::encode_subscribe(++b.seq, 0)));
  for (int i = 0; i < 50; ++i) {
    b.now += 10 * hal::kMicrosPerMilli;
    b.service.poll(b.now);
  }
  CHECK(b.replies().empty());
}

TEST_CASE("host link service: junk and a damaged frame between requests cost only the damaged one") {
  Board b;
  const std::array<std::uint8_t, 5> junk{0x00, 0x46, 0x99, 0x4E, 0xFF};
  b.link.to_board.put(junk);
  hl::Frame damaged = hl::encode_set_goal(1, {1, 2});
  damaged.bytes[9] ^= 0x40;
  b.link.to_board.put(damaged.view());
  b.link.to_board.put(hl::encode_hello(2).view());
  b.link.to_board.put(junk);
  b.link.to_board.put(hl::encode_status_request(3).view());
  b.service.poll(0);
  const std::vector<Reply> got = b.replies();
  REQUIRE(got.size() == 2);
  CHECK(got[0].sequence == 2);
  CHECK(got[1].sequence == 3);
  CHECK(b.service.reader_stats().bad_crcs == 1);
  CHECK(b.control.runs == 0);
}

TEST_CASE("host link service: a flood is read kMaxBytesPerPoll bytes per poll, every request answered") {
  Board b;
  const hl::Frame hello = hl::encode_hello(1);
  const std::size_t frames = 3 * fw::HostLinkService::kMaxBytesPerPoll / hello.size;
  for (std::size_t i = 0; i < frames; ++i) b.link.to_board.put(hello.view());
  b.service.poll(0);
  const std::size_t first = b.replies().size();
  CHECK(first < frames);
  CHECK(first * hello.size <= fw::HostLinkService::kMaxBytesPerPoll + 128);
  std::size_t total = first;
  for (int i = 0; i < 10; ++i) {
    b.service.poll(0);
    total += b.replies().size();
  }
  CHECK(total == frames);
}

TEST_CASE("host link service: a compiled-in map is loaded as if uploaded, with its start") {
  Board b;
  core::Grid<40, 40> grid;
  REQUIRE(grid.resize(12, 8) == core::GridStatus::ok);
  grid.set({4, 4}, core::cost::lethal);
  const core::GridFrame frame{0.1F, core::Vec2{0.0F, 0.0F}};
  REQUIRE(b.service.load_map(grid.view(), frame, core::Pose2{core::Vec2{0.25F, 0.25F}, 0.0F}));
  CHECK(b.service.has_map());
  CHECK_FALSE(b.ask(hl::encode_set_goal(++b.seq, {1050, 650})));
  REQUIRE(b.control.start);
  CHECK(b.control.start->position.x() == Approx(0.25F));
  CHECK(b.control.map.at({4, 4}) == core::cost::lethal);
  core::Grid<80, 80> big;
  REQUIRE(big.resize(65, 10) == core::GridStatus::ok);
  CHECK_FALSE(b.service.load_map(big.view(), frame, core::Pose2{}));
}

TEST_CASE("host link service: an upload, a run, status and telemetry allocate nothing") {
  static Board b;  // static: its 128 KiB of pipes stay off the stack
  const std::vector<std::uint8_t> cells = room();
  std::vector<hl::Frame> requests;
  requests.push_back(hl::encode_map_begin(1, {30, 20, 100, -1000, 500}));
  for (std::size_t at = 0; at < cells.size(); at += 200) {
    requests.push_back(hl::encode_map_data(2, static_cast<std::uint32_t>(at), std::span<const std::uint8_t>(cells.data() + at, 200)));
  }
  requests.push_back(hl::encode_map_end(3, hl::crc16(cells)));
  requests.push_back(hl::encode_set_start(4, {-850, 650, 0}));
  requests.push_back(hl::encode_subscribe(5, 10));
  requests.push_back(hl::encode_set_goal(6, {1550, 650}));
  requests.push_back(hl::encode_status_request(7));
  std::array<std::uint8_t, 512> sink{};
  fastnav::test::start_counting();
  for (std::size_t i = 0; i < requests.size(); ++i) {
    b.link.to_board.put(requests[i].view());
    b.service.poll(static_cast<hal::Micros>(i) * 20000);
    while (b.link.to_host.take(sink) > 0) {
    }
  }
  const fastnav::test::AllocCounts counts = fastnav::test::stop_counting();
  CHECK(b.control.runs == 1);
  CHECK(b.service.stats().errors_sent == 0);
  CHECK(b.service.stats().telemetry_sent > 0);
  CHECK(counts.total() == 0);
}
