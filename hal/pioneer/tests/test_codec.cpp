// The checksum, framing and command arguments (PROTOCOL.md, "Framing", "Command arguments").
#include <catch2/catch.hpp>

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "fastnav/pioneer/packet.hpp"
#include "reader_drain.hpp"

using namespace fastnav::pioneer;
using fastnav::pioneer::test::to_vector;
using Bytes = std::vector<std::uint8_t>;

TEST_CASE("checksum: known vectors from the recording and the rules", "[pioneer][codec]") {
  CHECK(checksum(Bytes{}) == 0x0000);
  CHECK(checksum(Bytes{0x00}) == 0x0000);                    // SYNC0: fa fb 03 00 00 00
  CHECK(checksum(Bytes{0x01}) == 0x0001);                    // SYNC1: odd, XORed into the low byte
  CHECK(checksum(Bytes{0x01, 0x3B, 0x01, 0x00}) == 0x023B);  // OPEN 1
  CHECK(checksum(Bytes{0x06, 0x3B, 0xB8, 0x0B}) == 0xBE46);  // SETV 3000
  CHECK(checksum(Bytes{0x12, 0x34, 0x56}) == 0x1262);        // odd: 0x1234 ^ 0x56
  CHECK(checksum(Bytes{0xFF, 0xFF, 0xFF, 0xFF}) == 0xFFFE);  // masked to 16 bits at each step
  CHECK(checksum(Bytes{0xFF, 0xFF, 0x00, 0x01, 0xFF}) == 0x00FF);  // wraps to 0, then XOR
  // The SYNC2 reply (21 bytes, odd): d7 bd on the wire.
  const std::string s2 = std::string("\x02" "AMRISim", 8) + std::string("\0Pioneer\0p2de\0", 14);
  CHECK(checksum(Bytes(s2.begin(), s2.end())) == 0xD7BD);
}

TEST_CASE("encode frames a payload: header, COUNT, payload, checksum high byte first", "[pioneer][codec]") {
  const Frame f = encode(Bytes{0x01, 0x3B, 0x01, 0x00});
  CHECK(to_vector(f.view()) == Bytes{0xFA, 0xFB, 0x06, 0x01, 0x3B, 0x01, 0x00, 0x02, 0x3B});
  CHECK(to_vector(f.payload()) == Bytes{0x01, 0x3B, 0x01, 0x00});
}

TEST_CASE("encode boundaries: empty, kMaxPayload, kMaxPayload + 1", "[pioneer][codec]") {
  CHECK(encode(Bytes{}).empty());
  CHECK(encode(Bytes{}).payload().empty());
  const Bytes max(kMaxPayload, 0x5A);
  const Frame f = encode(max);
  REQUIRE(f.size == kMaxFrame);
  CHECK(f.bytes[2] == 255);
  CHECK(to_vector(f.payload()) == max);
  CHECK(encode(Bytes(kMaxPayload + 1, 0x5A)).empty());
}

TEST_CASE("commands without argument", "[pioneer][codec]") {
  CHECK(to_vector(encode_command(Command::pulse).view()) == Bytes{0xFA, 0xFB, 0x03, 0x00, 0x00, 0x00});
  CHECK(to_vector(encode_command(static_cast<std::uint8_t>(Sync::sync2)).view()) ==
        Bytes{0xFA, 0xFB, 0x03, 0x02, 0x00, 0x02});
}

TEST_CASE("integer arguments: sign byte, little-endian magnitude, saturation", "[pioneer][codec]") {
  const auto arg = [](std::int32_t v) { return to_vector(encode_command(Command::vel, v).payload()); };
  CHECK(arg(0) == Bytes{11, 0x3B, 0x00, 0x00});
  CHECK(arg(1) == Bytes{11, 0x3B, 0x01, 0x00});
  CHECK(arg(-1) == Bytes{11, 0x1B, 0x01, 0x00});
  CHECK(arg(300) == Bytes{11, 0x3B, 0x2C, 0x01});
  CHECK(arg(-300) == Bytes{11, 0x1B, 0x2C, 0x01});
  CHECK(arg(32767) == Bytes{11, 0x3B, 0xFF, 0x7F});
  CHECK(arg(32768) == Bytes{11, 0x3B, 0xFF, 0x7F});
  CHECK(arg(-32767) == Bytes{11, 0x1B, 0xFF, 0x7F});
  CHECK(arg(-32768) == Bytes{11, 0x1B, 0xFF, 0x7F});
  CHECK(arg(std::numeric_limits<std::int32_t>::max()) == Bytes{11, 0x3B, 0xFF, 0x7F});
  CHECK(arg(std::numeric_limits<std::int32_t>::min()) == Bytes{11, 0x1B, 0xFF, 0x7F});
}

TEST_CASE("string arguments: 0x2B, length, characters, NUL, cut at 200", "[pioneer][codec]") {
  CHECK(to_vector(encode_command(Command::say, "hi").payload()) == Bytes{15, 0x2B, 2, 'h', 'i', 0});
  CHECK(to_vector(encode_command(Command::say, "").payload()) == Bytes{15, 0x2B, 0, 0});
  const std::string s200(kMaxArgString, 'x');
  const Frame f200 = encode_command(Command::say, s200);
  REQUIRE(f200.payload().size() == 3 + 200 + 1);
  CHECK(f200.payload()[2] == 200);
  const Frame f201 = encode_command(Command::say, s200 + "y");
  CHECK(to_vector(f201.view()) == to_vector(f200.view()));
}

TEST_CASE("parse_command reads every argument form", "[pioneer][codec]") {
  using A = CommandPacket::Argument;
  const auto p = [](Bytes b) { return parse_command(b); };

  CHECK(p({29}).argument == A::none);
  CHECK(p({29}).command == 29);
  CHECK(p({4, 0x3B, 0x01, 0x00}).argument == A::integer);
  CHECK(p({4, 0x3B, 0x01, 0x00}).value == 1);
  CHECK(p({5, 0x1B, 0x2C, 0x01}).value == -300);
  CHECK(p({5, 0x3B, 0xFF, 0xFF}).value == 65535);  // as received; encoding would saturate
  CHECK(p({5, 0x1B, 0x00, 0x00}).value == 0);

  // text is a view into the payload: keep the buffers alive.
  const Bytes aria_form{15, 0x2B, 2, 'h', 'i', 0};
  const CommandPacket with_nul = parse_command(aria_form);
  CHECK(with_nul.argument == A::string);
  CHECK(with_nul.text == "hi");
  const Bytes manual_form{15, 0x2B, 2, 'h', 'i'};  // as the manuals show it
  const CommandPacket no_nul = parse_command(manual_form);
  CHECK(no_nul.argument == A::string);
  CHECK(no_nul.text == "hi");
  CHECK(p({15, 0x2B, 0}).argument == A::string);
}

TEST_CASE("parse_command reports malformed arguments", "[pioneer][codec]") {
  using A = CommandPacket::Argument;
  const auto arg = [](Bytes b) { return parse_command(b).argument; };
  CHECK(arg({}) == A::malformed);
  CHECK(arg({4, 0x3B}) == A::malformed);
  CHECK(arg({4, 0x3B, 0x01}) == A::malformed);
  CHECK(arg({4, 0x3B, 0x01, 0x00, 0x00}) == A::malformed);  // bytes after the argument
  CHECK(arg({4, 0x99, 0x01, 0x00}) == A::malformed);        // unknown type byte
  CHECK(arg({15, 0x2B}) == A::malformed);
  CHECK(arg({15, 0x2B, 3, 'h', 'i'}) == A::malformed);      // shorter than its length
  CHECK(arg({15, 0x2B, 2, 'h', 'i', 0, 0}) == A::malformed);
  CHECK(arg({15, 0x2B, 2, 'h', 'i', 'x'}) == A::malformed);
  CHECK(parse_command(Bytes{4, 0x3B, 0x01}).command == 4);  // the command is still known
}

TEST_CASE("parse then encode round-trips every integer in range", "[pioneer][codec]") {
  for (std::int32_t v = -kMaxArgMagnitude; v <= kMaxArgMagnitude; v += 7) {
    const Frame f = encode_command(Command::rvel, v);
    const CommandPacket c = parse_command(f.payload());
    REQUIRE(c.argument == CommandPacket::Argument::integer);
    REQUIRE(c.value == v);
  }
}
