// Fuzz target: the host link's frame reader and every message decoder (hal/host_link). The
// first two bytes choose the chunk size the rest is fed in and how often time jumps past the
// inter-byte time-out. Every frame found is decoded as each message type; whatever decodes is
// encoded again and must read back to the same payload. A broken invariant aborts, so the
// fuzzer keeps the input.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>

#include "fastnav/host_link/messages.hpp"

namespace {

namespace hl = fastnav::host_link;
using Bytes = std::span<const std::uint8_t>;

void check(bool ok) {
  if (!ok) std::abort();
}

bool same(Bytes a, Bytes b) { return std::equal(a.begin(), a.end(), b.begin(), b.end()); }

Bytes payload_of(const hl::Frame& f) {
  return f.size < hl::kHeaderSize + hl::kCrcSize ? Bytes{} : Bytes(f.bytes.data() + hl::kHeaderSize, f.size - hl::kHeaderSize - hl::kCrcSize);
}

// A frame re-read by a fresh reader gives back its type, sequence and payload.
void check_reads_back(const hl::Frame& f, std::uint8_t type, std::uint8_t seq, Bytes payload) {
  check(!f.empty());
  hl::FrameReader r;
  check(r.feed(f.view(), 0) == f.size);
  check(r.next() == hl::ReadEvent::frame);
  check(r.frame().type == type && r.frame().sequence == seq && same(r.frame().payload, payload));
  check(r.next() == hl::ReadEvent::none);
}

void decode_every_way(const hl::Received& got) {
  const Bytes p = got.payload;
  const std::uint8_t s = got.sequence;
  if (const auto m = hl::decode_hello_reply(p)) check(same(payload_of(hl::encode_hello_reply(s, *m)), p));
  if (const auto m = hl::decode_map_begin(p)) check(same(payload_of(hl::encode_map_begin(s, *m)), p));
  if (const auto m = hl::decode_map_data(p)) {
    check(m->cells.size() + 4 == p.size() && m->cells.size() <= hl::kMaxChunkCells);
    check(same(payload_of(hl::encode_map_data(s, m->offset, m->cells)), p));
  }
  if (const auto m = hl::decode_map_end(p)) check(same(payload_of(hl::encode_map_end(s, *m)), p));
  if (const auto m = hl::decode_set_start(p)) {
    check(m->heading_cdeg >= -18000 && m->heading_cdeg <= 18000);
    check(same(payload_of(hl::encode_set_start(s, *m)), p));
  }
  if (const auto m = hl::decode_set_goal(p)) check(same(payload_of(hl::encode_set_goal(s, *m)), p));
  if (const auto m = hl::decode_subscribe(p)) check(same(payload_of(hl::encode_subscribe(s, *m)), p));
  if (const auto m = hl::decode_ack(p)) check(same(payload_of(hl::encode_ack(s, *m)), p));
  if (const auto m = hl::decode_error(p)) check(same(payload_of(hl::encode_error(s, *m)), p));
  if (const auto m = hl::decode_health(p)) check(same(payload_of(hl::encode_health(s, *m)), p));
  if (const auto m = hl::decode_status(p)) {
    check(m->reason_length <= hl::kMaxReason);
    check(static_cast<std::uint8_t>(m->state) <= static_cast<std::uint8_t>(hl::BoardState::fault));
    const hl::Frame f = hl::encode_status(s, *m);
    check(same(payload_of(f), p));
    check_reads_back(f, static_cast<std::uint8_t>(hl::MessageType::status), s, p);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  const std::size_t chunk = 1 + data[0] % 64U;
  const unsigned quiet_every = data[1] % 8U;  // 0: never
  const Bytes input(data + 2, size - 2);
  hl::FrameReader reader(100000);
  std::int64_t now = 0;
  std::size_t at = 0;
  std::size_t step = 0;
  std::uint64_t frames = 0;
  while (at < input.size()) {
    const std::size_t n = std::min(chunk, input.size() - at);
    const std::size_t taken = reader.feed(input.subspan(at, n), now);
    check(taken <= n);
    at += taken;
    for (hl::ReadEvent e = reader.next(); e != hl::ReadEvent::none; e = reader.next()) {
      if (e == hl::ReadEvent::frame) {
        ++frames;
        check(reader.frame().payload.size() <= hl::kMaxPayload);
        decode_every_way(reader.frame());
        check_reads_back(hl::encode_frame(reader.frame().type, reader.frame().sequence, reader.frame().payload),
                         reader.frame().type, reader.frame().sequence, reader.frame().payload);
      }
    }
    ++step;
    now += (quiet_every != 0 && step % quiet_every == 0) ? 200000 : 1000;
    if (reader.expire(now)) check(reader.next() == hl::ReadEvent::abandoned);
    check(taken > 0 || n == 0);  // after next() drained it, the reader always has room again
  }
  check(reader.stats().frames == frames);
  return 0;
}
