// The host link's framing: the CRC's published check value, exact bytes, and a reader that
// finds every good frame in damaged input and says what it dropped.
#include <catch2/catch.hpp>

#include <cstdint>
#include <span>
#include <vector>

#include "alloc_counter.hpp"
#include "fastnav/host_link/frame.hpp"

namespace hl = fastnav::host_link;
using Bytes = std::vector<std::uint8_t>;

namespace {
Bytes bytes_of(const hl::Frame& f) { return Bytes(f.bytes.begin(), f.bytes.begin() + static_cast<std::ptrdiff_t>(f.size)); }
Bytes payload_of(const hl::Received& r) { return Bytes(r.payload.begin(), r.payload.end()); }

// Feeds all of `input` in chunks of `chunk` bytes and collects every event and frame payload.
struct Collected {
  std::vector<hl::ReadEvent> events;
  std::vector<Bytes> payloads;
  std::vector<std::uint8_t> sequences;
};
Collected read_all(hl::FrameReader& r, const Bytes& input, std::size_t chunk) {
  Collected c;
  std::size_t at = 0;
  while (at < input.size()) {
    const std::size_t n = std::min(chunk, input.size() - at);
    at += r.feed(std::span<const std::uint8_t>(input.data() + at, n), 0);
    for (hl::ReadEvent e = r.next(); e != hl::ReadEvent::none; e = r.next()) {
      c.events.push_back(e);
      if (e == hl::ReadEvent::frame) {
        c.payloads.push_back(payload_of(r.frame()));
        c.sequences.push_back(r.frame().sequence);
      }
    }
  }
  return c;
}
}  // namespace

TEST_CASE("crc16: CRC-16/CCITT-FALSE's check value and continuation") {
  const Bytes digits{'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  CHECK(hl::crc16(digits) == 0x29B1);
  const std::uint16_t first = hl::crc16(std::span<const std::uint8_t>(digits.data(), 4));
  CHECK(hl::crc16(std::span<const std::uint8_t>(digits.data() + 4, 5), first) == 0x29B1);
  CHECK(hl::crc16({}) == 0xFFFF);
}

TEST_CASE("frame: exact bytes of an empty and of a full frame, and an oversized payload refused") {
  // CRC over 01 01 07 00 00 is 0x4879 (computed apart, in Python).
  CHECK(bytes_of(hl::encode_frame(0x01, 7, {})) == Bytes{0x46, 0x4E, 0x01, 0x01, 0x07, 0x00, 0x00, 0x79, 0x48});
  const Bytes full(hl::kMaxPayload, 0xAB);
  const hl::Frame f = hl::encode_frame(0x03, 1, full);
  REQUIRE(f.size == hl::kMaxFrame);
  CHECK(f.bytes[5] == 0x00);
  CHECK(f.bytes[6] == 0x01);  // 256, little-endian
  const Bytes too_long(hl::kMaxPayload + 1, 0);
  CHECK(hl::encode_frame(0x03, 1, too_long).empty());
}

TEST_CASE("reader: frames byte by byte and all at once give the same payloads") {
  Bytes stream;
  for (std::uint8_t i = 0; i < 20; ++i) {
    const Bytes payload(i * 13U % 200U, i);
    const Bytes f = bytes_of(hl::encode_frame(0x03, i, payload));
    stream.insert(stream.end(), f.begin(), f.end());
  }
  for (const std::size_t chunk : {std::size_t{1}, std::size_t{7}, std::size_t{64}, std::size_t{4096}}) {
    hl::FrameReader r;
    const Collected c = read_all(r, stream, chunk);
    REQUIRE(c.payloads.size() == 20);
    for (std::uint8_t i = 0; i < 20; ++i) {
      CHECK(c.sequences[i] == i);
      CHECK(c.payloads[i] == Bytes(i * 13U % 200U, i));
    }
    CHECK(r.stats().frames == 20);
    CHECK(r.stats().junk_bytes == 0);
  }
}

TEST_CASE("reader: junk, a flipped bit and a false sync cost only the frames they touch") {
  const Bytes a = bytes_of(hl::encode_frame(0x08, 1, {}));
  const Bytes b = bytes_of(hl::encode_frame(0x06, 2, Bytes{1, 2, 3, 4, 5, 6, 7, 8}));
  const Bytes c = bytes_of(hl::encode_frame(0x07, 3, {}));
  Bytes damaged_b = b;
  damaged_b[9] ^= 0x10;  // a payload bit
  Bytes stream{0x00, 0x46, 0x13, 0xFF};  // junk with a lone first sync byte
  stream.insert(stream.end(), a.begin(), a.end());
  stream.insert(stream.end(), damaged_b.begin(), damaged_b.end());
  stream.insert(stream.end(), c.begin(), c.end());
  hl::FrameReader r;
  const Collected got = read_all(r, stream, 3);
  CHECK(got.sequences == std::vector<std::uint8_t>{1, 3});
  CHECK(r.stats().bad_crcs == 1);
  CHECK(r.stats().frames == 2);
  CHECK(r.stats().junk_bytes >= 4);
}

TEST_CASE("reader: a frame that starts inside a false frame's span is still found") {
  // A false header claims 40 payload bytes; a real frame follows right after it. The reader
  // waits for the false frame's 49 bytes, fails its CRC, and rescans from its second byte.
  const Bytes real = bytes_of(hl::encode_frame(0x01, 9, {}));
  Bytes stream{0x46, 0x4E, 0x01, 0x03, 0x00, 40, 0x00};
  stream.insert(stream.end(), real.begin(), real.end());
  stream.resize(stream.size() + 40, 0x00);
  hl::FrameReader r;
  const Collected got = read_all(r, stream, 5);
  CHECK(got.events.front() == hl::ReadEvent::bad_crc);
  CHECK(got.sequences == std::vector<std::uint8_t>{9});
}

TEST_CASE("reader: a length above the bound is refused at once, then the stream recovers") {
  Bytes stream{0x46, 0x4E, 0x01, 0x03, 0x00, 0xFF, 0xFF};  // 65535 bytes claimed
  const Bytes good = bytes_of(hl::encode_frame(0x07, 5, {}));
  stream.insert(stream.end(), good.begin(), good.end());
  hl::FrameReader r;
  const Collected got = read_all(r, stream, stream.size());
  CHECK(got.events.front() == hl::ReadEvent::bad_length);
  CHECK(got.sequences == std::vector<std::uint8_t>{5});
  CHECK(r.stats().bad_lengths == 1);
}

TEST_CASE("reader: a cut frame is abandoned after the inter-byte time-out, and the next one is read") {
  const Bytes cut = bytes_of(hl::encode_frame(0x06, 1, Bytes{1, 2, 3, 4, 5, 6, 7, 8}));
  const Bytes next = bytes_of(hl::encode_frame(0x07, 2, {}));
  hl::FrameReader r(100000);
  r.feed(std::span<const std::uint8_t>(cut.data(), 10), 0);
  CHECK(r.next() == hl::ReadEvent::none);
  CHECK_FALSE(r.expire(50000));        // not yet quiet long enough
  CHECK(r.expire(100000));
  CHECK(r.next() == hl::ReadEvent::abandoned);
  r.feed(next, 200000);
  hl::ReadEvent e = r.next();
  while (e != hl::ReadEvent::none && e != hl::ReadEvent::frame) e = r.next();
  REQUIRE(e == hl::ReadEvent::frame);
  CHECK(r.frame().sequence == 2);
  CHECK(r.stats().abandoned == 1);
}

TEST_CASE("reader: it holds at most its capacity and says how much it took") {
  hl::FrameReader r;
  const Bytes junk(hl::FrameReader::kCapacity + 100, 0x46);  // a run of would-be syncs
  CHECK(r.feed(junk, 0) == hl::FrameReader::kCapacity);
  CHECK(r.next() == hl::ReadEvent::none);
  // Scanning left at most one byte (a possible sync start): room for a whole frame again.
  const Bytes good = bytes_of(hl::encode_frame(0x07, 4, {}));
  CHECK(r.feed(good, 0) == good.size());
  hl::ReadEvent e = r.next();
  while (e != hl::ReadEvent::none && e != hl::ReadEvent::frame) e = r.next();
  REQUIRE(e == hl::ReadEvent::frame);
  CHECK(r.frame().sequence == 4);
}

TEST_CASE("frame and reader allocate nothing") {
  const Bytes payload(200, 0x5A);
  hl::FrameReader r;
  fastnav::test::start_counting();
  std::size_t frames = 0;
  for (std::uint8_t i = 0; i < 50; ++i) {
    const hl::Frame f = hl::encode_frame(0x03, i, payload);
    r.feed(f.view(), i);
    for (hl::ReadEvent e = r.next(); e != hl::ReadEvent::none; e = r.next()) frames += e == hl::ReadEvent::frame;
  }
  const fastnav::test::AllocCounts counts = fastnav::test::stop_counting();
  CHECK(frames == 50);
  CHECK(counts.total() == 0);
}
