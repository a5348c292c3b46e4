// The host link's messages: every type round-trips, lengths are exact, out-of-range fields
// are refused, and the wire values are the ones the README documents.
#include <catch2/catch.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "alloc_counter.hpp"
#include "fastnav/host_link/messages.hpp"

namespace hl = fastnav::host_link;
using Bytes = std::vector<std::uint8_t>;

namespace {
// Reads one frame back through a fresh reader: its type and payload.
struct Back {
  std::uint8_t type = 0;
  std::uint8_t sequence = 0;
  Bytes payload;
};
Back read_back(const hl::Frame& f) {
  hl::FrameReader r;
  REQUIRE(r.feed(f.view(), 0) == f.size);
  REQUIRE(r.next() == hl::ReadEvent::frame);
  return {r.frame().type, r.frame().sequence, Bytes(r.frame().payload.begin(), r.frame().payload.end())};
}
}  // namespace

TEST_CASE("messages: the wire values of the types, states and error codes") {
  CHECK(static_cast<int>(hl::MessageType::hello) == 0x01);
  CHECK(static_cast<int>(hl::MessageType::subscribe) == 0x09);
  CHECK(static_cast<int>(hl::MessageType::status) == 0x88);
  CHECK(static_cast<int>(hl::MessageType::error) == 0x8F);
  CHECK(static_cast<int>(hl::BoardState::fault) == 7);
  CHECK(std::string(hl::to_string(hl::BoardState::recover)) == "recover");
  CHECK(std::string(hl::to_string(static_cast<hl::BoardState>(8))) == "unknown");
  CHECK(std::string(hl::to_string(hl::ErrorCode::map_crc)) == "map_crc");
  CHECK(std::string(hl::to_string(static_cast<hl::MessageType>(0x42))) == "unknown");
}

TEST_CASE("messages: every request and reply round-trips") {
  {
    const Back b = read_back(hl::encode_hello(3));
    CHECK(b.type == 0x01);
    CHECK(b.sequence == 3);
    CHECK(b.payload.empty());
  }
  {
    const Back b = read_back(hl::encode_hello_reply(3, {1, 0x0102, 128}));
    const auto m = hl::decode_hello_reply(b.payload);
    REQUIRE(m);
    CHECK(m->protocol_version == 1);
    CHECK(m->firmware_version == 0x0102);
    CHECK(m->max_map_side == 128);
  }
  {
    const Back b = read_back(hl::encode_map_begin(4, {120, 80, 50, -2500, 1000}));
    CHECK(b.payload == Bytes{120, 0, 80, 0, 50, 0, 0x3C, 0xF6, 0xFF, 0xFF, 0xE8, 0x03, 0, 0});
    const auto m = hl::decode_map_begin(b.payload);
    REQUIRE(m);
    CHECK(m->width == 120);
    CHECK(m->height == 80);
    CHECK(m->resolution_mm == 50);
    CHECK(m->origin_x_mm == -2500);
    CHECK(m->origin_y_mm == 1000);
  }
  {
    const Bytes cells{0, 1, 2, 254, 255};
    const Back b = read_back(hl::encode_map_data(5, 70000, cells));
    const auto m = hl::decode_map_data(b.payload);
    REQUIRE(m);
    CHECK(m->offset == 70000);
    CHECK(Bytes(m->cells.begin(), m->cells.end()) == cells);
  }
  {
    const auto m = hl::decode_map_end(read_back(hl::encode_map_end(6, 0xBEEF)).payload);
    REQUIRE(m);
    CHECK(*m == 0xBEEF);
  }
  {
    const auto m = hl::decode_set_start(read_back(hl::encode_set_start(7, {-1234, 5678, -9000})).payload);
    REQUIRE(m);
    CHECK(m->x_mm == -1234);
    CHECK(m->y_mm == 5678);
    CHECK(m->heading_cdeg == -9000);
  }
  {
    const auto m = hl::decode_set_goal(read_back(hl::encode_set_goal(8, {4200, -10})).payload);
    REQUIRE(m);
    CHECK(m->x_mm == 4200);
    CHECK(m->y_mm == -10);
  }
  {
    const auto m = hl::decode_subscribe(read_back(hl::encode_subscribe(9, 250)).payload);
    REQUIRE(m);
    CHECK(*m == 250);
  }
  {
    const auto m = hl::decode_ack(read_back(hl::encode_ack(10, hl::MessageType::set_goal)).payload);
    REQUIRE(m);
    CHECK(*m == hl::MessageType::set_goal);
  }
  {
    const auto m = hl::decode_error(
        read_back(hl::encode_error(11, {hl::MessageType::map_end, hl::ErrorCode::map_incomplete})).payload);
    REQUIRE(m);
    CHECK(m->request == hl::MessageType::map_end);
    CHECK(m->code == hl::ErrorCode::map_incomplete);
  }
}

TEST_CASE("messages: a health reply round-trips every field, and only its exact length decodes") {
  const hl::Health h{123456, 180, 2900, 41000, 38000, 131000, 8192, 3100, 7, 9};
  const Back b = read_back(hl::encode_health(12, h));
  CHECK(b.type == 0x8A);
  CHECK(b.sequence == 12);
  REQUIRE(b.payload.size() == 37);
  const auto m = hl::decode_health(b.payload);
  REQUIRE(m);
  CHECK(m->cycles == 123456);
  CHECK(m->cycle_p50_us == 180);
  CHECK(m->cycle_p99_us == 2900);
  CHECK(m->cycle_max_us == 41000);
  CHECK(m->plan_max_us == 38000);
  CHECK(m->ram_bytes == 131000);
  CHECK(m->stack_bytes == 8192);
  CHECK(m->stack_used_bytes == 3100);
  CHECK(m->boots == 7);
  CHECK(m->last_fault == 9);
  std::vector<std::uint8_t> longer(b.payload.begin(), b.payload.end());
  longer.push_back(0);
  CHECK_FALSE(hl::decode_health(longer));
  CHECK_FALSE(hl::decode_health(std::span<const std::uint8_t>(b.payload.data(), 36)));
  CHECK(read_back(hl::encode_health_request(13)).type == 0x0A);
}

TEST_CASE("messages: a status round-trips with its reason, as status and as telemetry") {
  hl::Status s;
  s.state = hl::BoardState::unreachable;
  s.pose = {3100, -450, 17999};
  s.goal = {5000, 2500};
  s.path_length_mm = 4321;
  s.cycles = 987654;
  s.replans = 12;
  s.recoveries = 3;
  s.time_ms = 65000;
  s.set_reason("goal_blocked");
  for (const bool telemetry : {false, true}) {
    const Back b = read_back(hl::encode_status(1, s, telemetry));
    CHECK(b.type == (telemetry ? 0x89 : 0x88));
    const auto m = hl::decode_status(b.payload);
    REQUIRE(m);
    CHECK(m->state == hl::BoardState::unreachable);
    CHECK(m->pose.x_mm == 3100);
    CHECK(m->pose.y_mm == -450);
    CHECK(m->pose.heading_cdeg == 17999);
    CHECK(m->goal.x_mm == 5000);
    CHECK(m->goal.y_mm == 2500);
    CHECK(m->path_length_mm == 4321);
    CHECK(m->cycles == 987654);
    CHECK(m->replans == 12);
    CHECK(m->recoveries == 3);
    CHECK(m->time_ms == 65000);
    CHECK(m->reason_text() == "goal_blocked");
  }
  hl::Status long_reason;
  long_reason.set_reason(std::string(100, 'x'));
  CHECK(long_reason.reason_length == hl::kMaxReason);
  const auto m = hl::decode_status(read_back(hl::encode_status(1, long_reason)).payload);
  REQUIRE(m);
  CHECK(m->reason_text() == std::string(hl::kMaxReason, 'x'));
}

TEST_CASE("messages: wrong lengths and out-of-range fields are malformed") {
  CHECK_FALSE(hl::decode_hello_reply(Bytes(4, 0)));
  CHECK_FALSE(hl::decode_map_begin(Bytes(13, 1)));
  CHECK_FALSE(hl::decode_map_begin(Bytes{0, 0, 1, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0}));  // width 0
  CHECK_FALSE(hl::decode_map_begin(Bytes{1, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}));  // resolution 0
  CHECK_FALSE(hl::decode_map_data(Bytes(4, 0)));  // an offset and no cell
  CHECK_FALSE(hl::decode_map_end(Bytes(3, 0)));
  CHECK_FALSE(hl::decode_set_start(Bytes(9, 0)));
  CHECK_FALSE(hl::decode_set_start(Bytes{0, 0, 0, 0, 0, 0, 0, 0, 0x51, 0x46}));  // heading 18001 cdeg
  CHECK_FALSE(hl::decode_set_goal(Bytes(9, 0)));
  CHECK_FALSE(hl::decode_subscribe(Bytes(1, 0)));
  CHECK_FALSE(hl::decode_ack(Bytes{}));
  CHECK_FALSE(hl::decode_error(Bytes(3, 0)));
  hl::Status s;
  s.set_reason("x");
  const hl::Frame f = hl::encode_status(1, s);
  Bytes payload(f.bytes.begin() + hl::kHeaderSize, f.bytes.begin() + static_cast<std::ptrdiff_t>(f.size - hl::kCrcSize));
  CHECK(hl::decode_status(payload));
  Bytes bad_state = payload;
  bad_state[0] = 8;
  CHECK_FALSE(hl::decode_status(bad_state));
  Bytes short_reason = payload;
  short_reason.pop_back();  // the reason says 1 character, none follows
  CHECK_FALSE(hl::decode_status(short_reason));
  Bytes long_reason = payload;
  long_reason.push_back('y');
  CHECK_FALSE(hl::decode_status(long_reason));
  CHECK_FALSE(hl::encode_map_data(1, 0, Bytes(hl::kMaxChunkCells + 1, 0)).size);
}

TEST_CASE("messages: encoding and decoding allocate nothing") {
  const Bytes cells(hl::kMaxChunkCells, 3);
  fastnav::test::start_counting();
  std::size_t ok = 0;
  hl::Status s;
  s.set_reason("link_lost");
  for (int i = 0; i < 20; ++i) {
    const hl::Frame f = hl::encode_map_data(1, static_cast<std::uint32_t>(i), cells);
    ok += f.size == hl::kMaxFrame;
    const hl::Frame g = hl::encode_status(2, s);
    ok += hl::decode_status(std::span<const std::uint8_t>(g.bytes.data() + hl::kHeaderSize, g.size - hl::kHeaderSize - hl::kCrcSize))
              .has_value();
  }
  const fastnav::test::AllocCounts counts = fastnav::test::stop_counting();
  CHECK(ok == 40);
  CHECK(counts.total() == 0);
}
