// Fuzz target: the Pioneer packet reader and every decoder. The first four bytes choose the
// reader's COUNT bound, two chunk sizes the rest is fed in, and the clock (how much time
// passes per chunk, and whether expire() is called after each). Every packet is decoded as a
// command, SIP, SYNC2 reply and CONFIG reply; the invariants callers rely on are checked and a
// broken one aborts, so the fuzzer keeps the input.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>

#include "fastnav/pioneer/packet.hpp"
#include "fastnav/pioneer/sip.hpp"

namespace {

namespace pn = fastnav::pioneer;
using Bytes = std::span<const std::uint8_t>;

void check(bool ok) {
  if (!ok) std::abort();
}

bool same(Bytes a, Bytes b) { return std::equal(a.begin(), a.end(), b.begin(), b.end()); }

// A frame re-read by a fresh reader gives back exactly its payload.
void check_reframes(const pn::Frame& f) {
  pn::PacketReader r;
  check(r.feed(f.view(), 0) == f.size);
  check(r.next() == pn::ReadEvent::packet);
  check(same(r.packet(), f.payload()));
  check(r.next() == pn::ReadEvent::none);
}

void fuzz_command(Bytes payload) {
  using A = pn::CommandPacket::Argument;
  const pn::CommandPacket c = pn::parse_command(payload);
  check(c.argument != A::malformed || payload.size() >= 2);
  pn::Frame f;
  switch (c.argument) {
    case A::none: f = pn::encode_command(c.command); break;
    case A::integer: f = pn::encode_command(c.command, c.value); break;
    case A::string: f = pn::encode_command(c.command, c.text); break;
    case A::malformed: return;
  }
  check(!f.empty());
  const pn::CommandPacket again = pn::parse_command(f.payload());
  check(again.command == c.command && again.argument == c.argument);
  if (c.argument == A::integer) {
    const std::int32_t saturated = std::clamp(c.value, -pn::kMaxArgMagnitude, pn::kMaxArgMagnitude);
    check(again.value == saturated);
  }
  if (c.argument == A::string) {
    check(again.text == c.text.substr(0, pn::kMaxArgString));
  }
  // A payload in ARIA's own form (in range, NUL after a string, no -0) re-encodes byte for byte.
  const bool aria_form =
      c.argument == A::none ||
      (c.argument == A::integer && payload[1] == (c.value < 0 ? pn::kArgNegative : pn::kArgPositive) &&
       c.value >= -pn::kMaxArgMagnitude && c.value <= pn::kMaxArgMagnitude) ||
      (c.argument == A::string && c.text.size() <= pn::kMaxArgString && payload.back() == 0 &&
       payload.size() == c.text.size() + 4);
  if (aria_form) check(same(f.payload(), payload));
}

void fuzz_sip(Bytes payload) {
  pn::Sip sip;
  const pn::SipError e = pn::decode_sip(payload, sip);
  check((e == pn::SipError::not_a_sip) == !pn::is_standard_sip(payload[0]));
  if (e != pn::SipError::ok) return;
  check(sip.sonar_count <= pn::kMaxSipSonars && sip.tail_fields <= pn::kSipTailFieldCount);
  const pn::Frame f = pn::encode_sip(sip);
  check(same(f.payload(), payload));  // the SIP codec is exact both ways
  check_reframes(f);
}

void fuzz_sync2(Bytes payload) {
  pn::Identity id;
  if (!pn::decode_sync2_reply(payload, id)) return;
  const pn::Frame f = pn::encode_sync2_reply(id);
  check(!f.empty() && f.payload().size() <= payload.size());
  pn::Identity again;
  check(pn::decode_sync2_reply(f.payload(), again));
  check(again.name == id.name && again.robot_class == id.robot_class && again.subclass == id.subclass);
}

void fuzz_config(Bytes payload) {
  pn::ConfigReply c;
  if (pn::decode_config_reply(payload, c) != pn::ConfigError::ok) return;
  const pn::Frame f = pn::encode_config_reply(c);
  // The encoder writes every optional field (17 bytes at most beyond what was read), so only
  // a short-tailed packet near the size limit can fail to re-encode.
  check(!f.empty() || payload.size() + 17 > pn::kMaxPayload);
  if (f.empty()) return;
  pn::ConfigReply again;
  check(pn::decode_config_reply(f.payload(), again) == pn::ConfigError::ok);
  check(again == c);
  check_reframes(f);
}

void on_packet(const pn::PacketReader& r) {
  const Bytes payload = r.packet();
  check(!payload.empty() && payload.size() <= pn::kMaxPayload && payload.size() + 2 <= r.max_count());
  check_reframes(pn::encode(payload));
  fuzz_command(payload);
  fuzz_sip(payload);
  fuzz_sync2(payload);
  fuzz_config(payload);
}

void drain(pn::PacketReader& r, std::uint32_t& packets) {
  // Each call yields at most one event; a bounded number of calls must reach none.
  for (int i = 0; i < 4 * static_cast<int>(pn::PacketReader::kInputCapacity + pn::kMaxFrame); ++i) {
    const pn::ReadEvent e = r.next();
    if (e == pn::ReadEvent::none) return;
    if (e == pn::ReadEvent::packet) {
      ++packets;
      on_packet(r);
    }
  }
  check(false);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 4) return 0;
  const std::size_t max_count = 3 + data[0] % 253;
  const std::size_t chunk_a = 1 + data[1];
  const std::size_t chunk_b = 1 + (data[2] % 16);
  const std::int64_t step_us = (data[3] & 0x7F) * 1000;
  const bool expire_each_chunk = (data[3] & 0x80) != 0;
  const Bytes stream(data + 4, size - 4);

  pn::PacketReader r(max_count, 100000);
  std::uint32_t packets = 0;
  std::int64_t now = 0;
  std::size_t at = 0;
  for (std::size_t i = 0; at < stream.size(); ++i) {
    const std::size_t want = std::min(i % 2 == 0 ? chunk_a : chunk_b, stream.size() - at);
    const std::size_t took = r.feed(stream.subspan(at, want), now);
    check(took <= want);
    at += took;
    drain(r, packets);
    now += step_us;
    if (expire_each_chunk && r.expire(now) == pn::ReadEvent::abandoned) drain(r, packets);
  }
  // End of input: every partial packet is abandoned and rescanned, until nothing is left.
  for (int i = 0; r.expire(now += 1000000) == pn::ReadEvent::abandoned; ++i) {
    check(i <= static_cast<int>(pn::kMaxFrame));
    drain(r, packets);
  }
  check(!r.partial());
  check(r.stats().packets == packets);
  return 0;
}
