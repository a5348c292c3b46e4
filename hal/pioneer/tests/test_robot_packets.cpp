// The robot's packets: SIP (fixed part, sonar list, optional tail), SYNC2 and CONFIG replies.
#include <catch2/catch.hpp>

#include <cstdint>
#include <random>
#include <vector>

#include "fastnav/pioneer/sip.hpp"
#include "reader_drain.hpp"

using namespace fastnav::pioneer;
using fastnav::pioneer::test::to_vector;
using Bytes = std::vector<std::uint8_t>;

namespace {

Sip sample_sip() {
  Sip s;
  s.moving = true;
  s.xpos = 0x7FFF;
  s.ypos = 0x1234;
  s.thpos = -2048;
  s.left_vel = -300;
  s.right_vel = 310;
  s.battery = 125;
  s.stall_bumpers = Sip::kRightStall | (0x05U << 9U);
  s.control = 1024;
  s.flags = Sip::kMotorsEnabled | 0x02U;
  s.compass = 90;
  s.sonar_count = 3;
  s.sonars[0] = {0, 1000};
  s.sonars[1] = {3, 18657};
  s.sonars[2] = {7, 1};
  return s;
}

Bytes payload_of(const Sip& s) { return to_vector(encode_sip(s).payload()); }

}  // namespace

TEST_CASE("SIP: the wire layout of the fixed part", "[pioneer][sip]") {
  Sip s = sample_sip();
  s.sonar_count = 1;
  const Bytes p = payload_of(s);
  CHECK(p == Bytes{0x33, 0xFF, 0x7F, 0x34, 0x12, 0x00, 0xF8, 0xD4, 0xFE, 0x36, 0x01, 125, 0x00, 0x0B, 0x00, 0x04,
                   0x03, 0x00, 90, 1, 0, 0xE8, 0x03});
  CHECK(s.front_bumpers() == 5);
  CHECK(s.rear_bumpers() == 0);
}

TEST_CASE("SIP: decode inverts encode for every tail length", "[pioneer][sip]") {
  Sip s = sample_sip();
  s.tail = {1, 2, 3, 4, 5, 131, 6, -45, 0xBEEF};
  for (std::uint8_t fields = 0; fields <= kSipTailFieldCount; ++fields) {
    s.tail_fields = fields;
    const Bytes p = payload_of(s);
    REQUIRE_FALSE(p.empty());
    Sip d;
    REQUIRE(decode_sip(p, d) == SipError::ok);
    CHECK(d.tail_fields == fields);
    CHECK(payload_of(d) == p);
  }
  Sip d;
  REQUIRE(decode_sip(payload_of(s), d) == SipError::ok);
  CHECK(d.tail.rot_vel == -45);
  CHECK(d.tail.fault_flags == 0xBEEF);
  CHECK(d.thpos == -2048);
  CHECK(d.left_vel == -300);
  CHECK(d.sonars[1].range == 18657);
}

TEST_CASE("SIP: bytes after the named tail are kept raw", "[pioneer][sip]") {
  Sip s = sample_sip();
  s.tail_fields = 9;
  Bytes p = payload_of(s);
  p.insert(p.end(), {0x00, 0x00, 0x81, 0x00});
  Sip d;
  REQUIRE(decode_sip(p, d) == SipError::ok);
  CHECK(d.tail_extra_size == 4);
  CHECK(payload_of(d) == p);
}

TEST_CASE("SIP: errors are values and leave the output untouched", "[pioneer][sip]") {
  Sip s = sample_sip();
  s.tail_fields = 9;
  const Bytes full = payload_of(s);
  Sip out;
  out.xpos = 4242;
  CHECK(decode_sip(Bytes{}, out) == SipError::not_a_sip);
  CHECK(decode_sip(Bytes{0x20, 0x00}, out) == SipError::not_a_sip);
  for (std::size_t len = 1; len < kSipFixedSize; ++len) {
    CHECK(decode_sip(std::span(full).first(len), out) == SipError::truncated);
  }
  const std::size_t sonar_end = kSipFixedSize + 3 * 3;
  for (std::size_t len = kSipFixedSize; len < sonar_end; ++len) {
    CHECK(decode_sip(std::span(full).first(len), out) == SipError::truncated);
  }
  // A tail field cut in half: BATTERYX10 is the 6th field, at 5 bytes into the tail.
  CHECK(decode_sip(std::span(full).first(sonar_end + 6), out) == SipError::truncated);
  CHECK(decode_sip(std::span(full).first(sonar_end + 5), out) == SipError::ok);
  CHECK(out.tail_fields == 5);
  out.xpos = 4242;
  Bytes many = full;
  many[kSipFixedSize - 1] = 33;
  CHECK(decode_sip(many, out) == SipError::too_many_sonars);
  CHECK(out.xpos == 4242);
}

TEST_CASE("SIP: encode refuses what it cannot frame", "[pioneer][sip]") {
  Sip s = sample_sip();
  s.sonar_count = 33;
  CHECK(encode_sip(s).empty());
  s = sample_sip();
  s.tail_fields = 10;
  CHECK(encode_sip(s).empty());
  s = sample_sip();
  s.tail_fields = 8;
  s.tail_extra_size = 1;  // extra bytes only follow a full tail
  CHECK(encode_sip(s).empty());
  s.sonar_count = 32;  // 20 + 96 + 12 = 128 bytes: room for 125 extra bytes
  s.tail_fields = 9;
  s.tail_extra_size = 125;
  CHECK(encode_sip(s).payload().size() == kMaxPayload);
  s.tail_extra_size = 126;
  CHECK(encode_sip(s).empty());
}

TEST_CASE("SIP: random SIPs round-trip", "[pioneer][sip][property]") {
  std::mt19937 rng(7);
  const auto u16 = [&] { return static_cast<std::uint16_t>(rng()); };
  for (int i = 0; i < 500; ++i) {
    Sip s;
    s.moving = (rng() & 1U) != 0;
    s.xpos = u16();
    s.thpos = static_cast<std::int16_t>(u16());
    s.flags = u16();
    s.sonar_count = static_cast<std::uint8_t>(rng() % 33);
    for (auto& f : s.sonars) f = {static_cast<std::uint8_t>(rng()), u16()};
    s.tail_fields = static_cast<std::uint8_t>(rng() % 10);
    s.tail.battery_x10 = u16();
    const Bytes p = payload_of(s);
    Sip d;
    REQUIRE(decode_sip(p, d) == SipError::ok);
    REQUIRE(payload_of(d) == p);
    REQUIRE(d.sonar_count == s.sonar_count);
  }
}

TEST_CASE("SYNC2 reply: encode, decode and refusals", "[pioneer][sync2]") {
  const Identity id{"fastnav-sim", "Pioneer", "p2dx"};
  const Frame f = encode_sync2_reply(id);
  Identity d;
  REQUIRE(decode_sync2_reply(f.payload(), d));
  CHECK(d.name == "fastnav-sim");
  CHECK(d.robot_class == "Pioneer");
  CHECK(d.subclass == "p2dx");

  CHECK_FALSE(decode_sync2_reply(Bytes{}, d));
  CHECK_FALSE(decode_sync2_reply(Bytes{0x03, 'a', 0, 'b', 0, 'c', 0}, d));
  CHECK_FALSE(decode_sync2_reply(Bytes{0x02, 'a', 0, 'b', 0, 'c'}, d));  // no last NUL
  CHECK(decode_sync2_reply(Bytes{0x02, 0, 0, 0}, d));                    // three empty strings
  const Bytes trailing{0x02, 'a', 0, 'b', 0, 'c', 0, 'x'};  // the views point into it
  CHECK(decode_sync2_reply(trailing, d));                    // trailing bytes ignored
  CHECK(d.subclass == "c");

  CHECK(encode_sync2_reply({std::string_view("a\0b", 3), "P", "p"}).empty());
  const std::string long_name(kMaxPayload, 'n');
  CHECK(encode_sync2_reply({long_name, "P", "p"}).empty());
}

TEST_CASE("CONFIG reply: defaults round-trip and strings are NUL-terminated", "[pioneer][config]") {
  const ConfigReply c;
  const Frame f = encode_config_reply(c);
  REQUIRE_FALSE(f.empty());
  CHECK(f.payload()[0] == kConfigReply);
  ConfigReply d;
  d.name = "changed";
  REQUIRE(decode_config_reply(f.payload(), d) == ConfigError::ok);
  CHECK(d == c);
  CHECK(d.subtype == "p2dx");
}

TEST_CASE("CONFIG reply: required, optional and cut fields", "[pioneer][config]") {
  ConfigReply c;
  c.firmware_version = "1.0";
  c.powerbot_charge_threshold = 0x1234;
  c.kinematics_delay = 9;
  const Bytes full = to_vector(encode_config_reply(c).payload());
  // Everything up to the firmware string's NUL is required; 17 optional bytes follow.
  const std::size_t required = full.size() - 17;
  ConfigReply d;
  CHECK(decode_config_reply(Bytes{}, d) == ConfigError::not_a_config);
  CHECK(decode_config_reply(Bytes{0x32}, d) == ConfigError::not_a_config);
  for (std::size_t len = 1; len < required; ++len) {
    INFO(len);
    CHECK(decode_config_reply(std::span(full).first(len), d) == ConfigError::truncated);
  }
  REQUIRE(decode_config_reply(std::span(full).first(required), d) == ConfigError::ok);
  CHECK(d.firmware_version == "1.0");
  CHECK(d.kinematics_delay == 0);  // absent optional fields read as 0
  CHECK(d.powerbot_charge_threshold == 0);
  CHECK(decode_config_reply(std::span(full).first(required + 1), d) == ConfigError::truncated);  // GyroCW cut
  REQUIRE(decode_config_reply(std::span(full).first(required + 5), d) == ConfigError::ok);
  CHECK(d.kinematics_delay == 9);
  Bytes longer = full;
  longer.insert(longer.end(), {1, 2, 3});  // later firmware's fields: ignored
  REQUIRE(decode_config_reply(longer, d) == ConfigError::ok);
  CHECK(d == c);
}

TEST_CASE("CONFIG reply: encode refuses a string with a NUL or an oversized packet", "[pioneer][config]") {
  ConfigReply c;
  c.name = std::string_view("a\0b", 3);
  CHECK(encode_config_reply(c).empty());
  const std::string big(150, 'x');
  c = ConfigReply{};
  c.name = big;
  CHECK(encode_config_reply(c).empty());
}
