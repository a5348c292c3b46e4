// Property: one flipped bit in a stream of valid packets costs at most the damaged packet.
//
// For each seed: a stream of 6..20 random packets (payload bytes never 0xFA, so the only false
// headers the reader meets are ones the flip or a checksum byte creates), one bit flipped in
// one packet's frame, fed in random chunks, with expire() at the end. Asserted:
//  1. every undamaged packet is decoded, once, in order;
//  2. if the bit is outside COUNT, nothing else is decoded: the damaged packet never decodes,
//     because a one-bit change of a payload or checksum byte always changes the 16-bit sum
//     (a word changes by ±2^k mod 2^16, never 0), and a flipped header byte is no header;
//  3. if the bit is in COUNT, the damaged packet is reframed with a wrong length; its checksum
//     is then checked against other bytes and passes by chance with probability ~2^-16, which
//     would yield one packet that was never sent: at most one extra packet is allowed, and
//     none occurs for these fixed seeds (the test is deterministic);
//  4. the damage is visible in the stats (a bad checksum, length, abandon, or junk).
// A false header inside rescanned bytes could likewise pass by chance (~2^-16 each); with the
// fixed seeds it does not, and 1-2 assert it.
#include <catch2/catch.hpp>

#include <cstdint>
#include <random>
#include <vector>

#include "fastnav/pioneer/packet.hpp"
#include "reader_drain.hpp"

using namespace fastnav::pioneer;
using namespace fastnav::pioneer::test;

namespace {

struct Stream {
  Payloads payloads;
  std::vector<std::size_t> starts;  ///< offset of each frame in bytes
  std::vector<std::uint8_t> bytes;
};

Stream random_stream(std::mt19937& rng) {
  Stream s;
  const std::size_t n = std::uniform_int_distribution<std::size_t>(6, 20)(rng);
  for (std::size_t i = 0; i < n; ++i) {
    const bool long_one = std::uniform_int_distribution<int>(0, 9)(rng) == 0;
    const std::size_t len = std::uniform_int_distribution<std::size_t>(1, long_one ? kMaxPayload : 40)(rng);
    std::vector<std::uint8_t> p(len);
    for (auto& b : p) {
      b = static_cast<std::uint8_t>(std::uniform_int_distribution<int>(0, 255)(rng));
      if (b == kHeader0) b = 0x00;
    }
    const Frame f = encode(p);
    s.starts.push_back(s.bytes.size());
    s.bytes.insert(s.bytes.end(), f.view().begin(), f.view().end());
    s.payloads.push_back(std::move(p));
  }
  return s;
}

bool is_subsequence(const Payloads& small, const Payloads& big) {
  std::size_t j = 0;
  for (const auto& p : big) {
    if (j < small.size() && p == small[j]) ++j;
  }
  return j == small.size();
}

}  // namespace

TEST_CASE("property: one flipped bit loses at most the damaged packet", "[pioneer][reader][property]") {
  std::size_t count_flips = 0;
  for (std::uint32_t seed = 1; seed <= 2000; ++seed) {
    std::mt19937 rng(seed);
    Stream s = random_stream(rng);
    const std::size_t k = std::uniform_int_distribution<std::size_t>(0, s.payloads.size() - 1)(rng);
    const std::size_t frame_size = s.payloads[k].size() + 5;
    // A quarter of the flips hit COUNT, the rarest and most harmful case; the rest anywhere.
    const bool aim_at_count = std::uniform_int_distribution<int>(0, 3)(rng) == 0;
    const std::size_t offset = aim_at_count ? 2 : std::uniform_int_distribution<std::size_t>(0, frame_size - 1)(rng);
    const int bit = std::uniform_int_distribution<int>(0, 7)(rng);
    s.bytes[s.starts[k] + offset] ^= static_cast<std::uint8_t>(1U << bit);
    const bool in_count = offset == 2;
    count_flips += in_count ? 1 : 0;

    Payloads others = s.payloads;
    others.erase(others.begin() + static_cast<std::ptrdiff_t>(k));

    PacketReader r;
    const std::size_t chunk = std::uniform_int_distribution<std::size_t>(1, 300)(rng);
    const Drained d = read_all(r, s.bytes, chunk);
    INFO("seed " << seed << " packet " << k << " byte " << offset << " bit " << bit << " chunk " << chunk);
    REQUIRE(is_subsequence(others, d.packets));                  // 1
    if (!in_count) REQUIRE(d.packets == others);                 // 2
    if (in_count) REQUIRE(d.packets.size() <= others.size() + 1);  // 3 (allowed)
    if (in_count) REQUIRE(d.packets == others);                  // 3 (observed for these seeds)
    const ReaderStats& st = r.stats();
    REQUIRE(st.bad_checksums + st.bad_lengths + st.abandoned + st.junk_bytes > 0);  // 4
  }
  CHECK(count_flips > 400);  // the COUNT case is exercised, not only the payload
}

TEST_CASE("property: an undamaged random stream decodes exactly, in any chunking", "[pioneer][reader][property]") {
  for (std::uint32_t seed = 1; seed <= 300; ++seed) {
    std::mt19937 rng(seed);
    const Stream s = random_stream(rng);
    PacketReader r;
    const Drained d = read_all(r, s.bytes, std::uniform_int_distribution<std::size_t>(1, 600)(rng));
    INFO("seed " << seed);
    REQUIRE(d.packets == s.payloads);
    REQUIRE(r.stats().junk_bytes == 0);
    REQUIRE(r.stats().bad_checksums == 0);
  }
}
