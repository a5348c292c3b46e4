// The resynchronising reader: garbage, false headers, hidden packets, bounds, time-outs and
// how bytes are fed.
#include <catch2/catch.hpp>

#include <cstdint>
#include <vector>

#include "fastnav/pioneer/packet.hpp"
#include "hexlog.hpp"
#include "reader_drain.hpp"

using namespace fastnav::pioneer;
using namespace fastnav::pioneer::test;

namespace {

const Bytes kPulse = to_vector(encode_command(Command::pulse).view());        // fa fb 03 00 00 00
const Bytes kOpen = to_vector(encode_command(Command::open, 1).view());       // 9 bytes
const Bytes kSetv = to_vector(encode_command(Command::setv, 3000).view());

Bytes cat(std::initializer_list<Bytes> parts) {
  Bytes out;
  for (const Bytes& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

Bytes payload_of(const Bytes& frame) { return {frame.begin() + 3, frame.end() - 2}; }

}  // namespace

TEST_CASE("reader: garbage before and between packets, with stray FA bytes", "[pioneer][reader]") {
  // "WMS2\r" (ARIA's radio-modem string), a lone FA, FA FA before a header, FA 00 FB.
  const Bytes stream = cat({{'W', 'M', 'S', '2', '\r'}, {0xFA}, kPulse, {0xFA, 0xFA}, kOpen, {0xFA, 0x00, 0xFB}, kSetv});
  PacketReader r;
  const Drained d = read_all(r, stream);
  CHECK(d.packets == Payloads{payload_of(kPulse), payload_of(kOpen), payload_of(kSetv)});
  CHECK(d.events == std::vector<ReadEvent>{ReadEvent::packet, ReadEvent::packet, ReadEvent::packet});
  CHECK(r.stats().junk_bytes == 5 + 1 + 2 + 3);
  CHECK(r.stats().bad_checksums == 0);
}

TEST_CASE("reader: a false FA FB header fails its checksum and the real packet is found", "[pioneer][reader]") {
  // The false frame (COUNT 5) ends inside the pulse; its bytes after FA are rescanned.
  const Bytes stream = cat({{0xFA, 0xFB, 0x05, 0x01, 0x02}, kPulse});
  PacketReader r;
  const Drained d = read_all(r, stream);
  CHECK(d.events == std::vector<ReadEvent>{ReadEvent::bad_checksum, ReadEvent::packet});
  CHECK(d.packets == Payloads{payload_of(kPulse)});
  CHECK(r.stats().bad_checksums == 1);
  CHECK(r.stats().junk_bytes == 4);  // FB 05 01 02 on the rescan
}

TEST_CASE("reader: packets hidden inside a false header's span are all found", "[pioneer][reader]") {
  // COUNT 0x20 spans 35 bytes: both real packets sit inside it, then 20 bytes of filler.
  const Bytes stream = cat({{0xFA, 0xFB, 0x20}, kPulse, kOpen, Bytes(20, 0x11), kSetv});
  PacketReader r;
  const Drained d = read_all(r, stream);
  CHECK(d.events ==
        std::vector<ReadEvent>{ReadEvent::bad_checksum, ReadEvent::packet, ReadEvent::packet, ReadEvent::packet});
  CHECK(d.packets == Payloads{payload_of(kPulse), payload_of(kOpen), payload_of(kSetv)});
}

TEST_CASE("reader: nested false headers rescan without losing a packet", "[pioneer][reader]") {
  // A false header inside a false header: the replayed bytes hold another false frame whose
  // span reaches past the replay into new input.
  const Bytes stream = cat({{0xFA, 0xFB, 0x0A, 0x01, 0xFA, 0xFB, 0x10, 0x02}, kPulse, kOpen, kSetv, Bytes(30, 0x22)});
  for (const std::size_t chunk : {std::size_t{1}, std::size_t{3}, std::size_t{4096}}) {
    PacketReader r;
    const Drained d = read_all(r, stream, chunk);
    CHECK(d.packets == Payloads{payload_of(kPulse), payload_of(kOpen), payload_of(kSetv)});
    CHECK(r.stats().bad_checksums == 2);
  }
}

TEST_CASE("reader: a payload may hold FA FB", "[pioneer][reader]") {
  const Bytes frame = to_vector(encode(Bytes{0x32, 0xFA, 0xFB, 0x03, 0x00, 0x00, 0x00}).view());
  PacketReader r;
  CHECK(read_all(r, cat({frame, kPulse})).packets == Payloads{payload_of(frame), payload_of(kPulse)});
}

TEST_CASE("reader: COUNT out of bounds skips the header", "[pioneer][reader]") {
  SECTION("below 3") {
    PacketReader r;
    const Drained d = read_all(r, cat({{0xFA, 0xFB, 0x02}, {0xFA, 0xFB, 0x00}, kPulse}));
    CHECK(d.events == std::vector<ReadEvent>{ReadEvent::bad_length, ReadEvent::bad_length, ReadEvent::packet});
    CHECK(r.stats().bad_lengths == 2);
  }
  SECTION("above max_count") {
    PacketReader r(200);
    CHECK(r.max_count() == 200);
    const Drained d = read_all(r, cat({{0xFA, 0xFB, 201}, kPulse}));
    CHECK(d.events == std::vector<ReadEvent>{ReadEvent::bad_length, ReadEvent::packet});
  }
  SECTION("a COUNT byte that is FA starts the next header") {
    PacketReader r(200);
    const Drained d = read_all(r, cat({{0xFA, 0xFB}, kPulse}));  // FA FB FA FB 03 00 00 00
    CHECK(d.events == std::vector<ReadEvent>{ReadEvent::bad_length, ReadEvent::packet});
    CHECK(d.packets == Payloads{payload_of(kPulse)});
  }
  SECTION("max_count is clamped to 3..255") {
    CHECK(PacketReader(0).max_count() == 3);
    CHECK(PacketReader(1000).max_count() == 255);
  }
}

TEST_CASE("reader: a truncated packet is abandoned after the inter-byte time-out", "[pioneer][reader]") {
  PacketReader r(kMaxCount, 100000);
  const Bytes half(kOpen.begin(), kOpen.begin() + 5);
  CHECK(r.feed(half, 1000) == half.size());
  CHECK(r.next() == ReadEvent::none);
  CHECK(r.partial());
  CHECK(r.expire(1000 + 99999) == ReadEvent::none);
  CHECK(r.expire(1000 + 100000) == ReadEvent::abandoned);
  CHECK(r.stats().abandoned == 1);
  Drained d;
  drain(r, d);  // the abandoned bytes after FA are rescanned: junk
  CHECK(d.packets.empty());
  CHECK_FALSE(r.partial());
  r.feed(kPulse, 300000);
  drain(r, d);
  CHECK(d.packets == Payloads{payload_of(kPulse)});
}

TEST_CASE("reader: expire() waits until every fed byte is scanned", "[pioneer][reader]") {
  PacketReader r;
  r.feed(Bytes(kOpen.begin(), kOpen.begin() + 4), 0);
  CHECK(r.next() == ReadEvent::none);
  r.feed(Bytes(kOpen.begin() + 4, kOpen.end()), 10);  // the rest, not yet scanned
  CHECK(r.expire(10000000) == ReadEvent::none);
  CHECK(r.next() == ReadEvent::packet);
}

TEST_CASE("reader: a packet inside an abandoned partial one is found on the rescan", "[pioneer][reader]") {
  // A COUNT bit flip (0x03 -> 0x43) makes a frame that waits for bytes that never come.
  PacketReader r;
  r.feed(cat({{0xFA, 0xFB, 0x43, 0x00}, kPulse}), 0);
  Drained d;
  drain(r, d);
  CHECK(d.events.empty());
  CHECK(r.expire(200000) == ReadEvent::abandoned);
  drain(r, d);
  CHECK(d.packets == Payloads{payload_of(kPulse)});
}

TEST_CASE("reader: byte by byte, in odd chunks and in one go give the same events", "[pioneer][reader]") {
  const Session& s = load_hexlog(kRecordedSession);
  REQUIRE(s.error == "");
  // The robot's packets with garbage and false headers spliced in between every other pair.
  PacketReader clean;
  const Payloads recorded = read_all(clean, s.robot_to_client).packets;
  Bytes stream;
  for (std::size_t i = 0; i < recorded.size(); ++i) {
    if (i % 2 == 0) stream.insert(stream.end(), {0xFA, 0xFB, 0x30, 0xFA, 0x00, 0xFA});
    const Frame f = encode(recorded[i]);
    stream.insert(stream.end(), f.view().begin(), f.view().end());
  }
  PacketReader one_go;
  const Drained whole = read_all(one_go, stream);
  CHECK(whole.packets == recorded);
  for (const std::size_t chunk : {std::size_t{1}, std::size_t{2}, std::size_t{7}, std::size_t{89}, std::size_t{600}}) {
    PacketReader r;
    const Drained d = read_all(r, stream, chunk);
    CHECK(d.events == whole.events);
    CHECK(d.packets == whole.packets);
    CHECK(r.stats().junk_bytes == one_go.stats().junk_bytes);
  }
}

TEST_CASE("reader: feed() takes only what fits", "[pioneer][reader]") {
  PacketReader r;
  Bytes many;
  for (int i = 0; i < 200; ++i) many.insert(many.end(), kPulse.begin(), kPulse.end());  // 1200 bytes
  const std::size_t taken = r.feed(many, 0);
  CHECK(taken == PacketReader::kInputCapacity);
  CHECK(r.feed(many, 0) == 0);
  CHECK(r.next() == ReadEvent::packet);  // one packet scanned frees its 6 bytes
  CHECK(r.feed(many, 0) == kPulse.size());
  CHECK(r.feed(Bytes{}, 0) == 0);
}

TEST_CASE("reader: reset() forgets a partial packet and keeps the stats", "[pioneer][reader]") {
  PacketReader r;
  r.feed(kPulse, 0);
  CHECK(r.next() == ReadEvent::packet);
  r.feed(Bytes(kOpen.begin(), kOpen.begin() + 4), 0);
  CHECK(r.next() == ReadEvent::none);
  r.reset();
  CHECK_FALSE(r.partial());
  CHECK(r.packet().empty());
  CHECK(r.stats().packets == 1);
  Drained d = read_all(r, Bytes(kOpen.begin() + 4, kOpen.end()));
  CHECK(d.packets.empty());  // the tail of the forgotten packet is junk
}
