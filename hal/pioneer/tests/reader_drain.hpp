#pragma once
// Test helper: runs bytes through a PacketReader and collects what it produced.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "fastnav/pioneer/packet.hpp"

namespace fastnav::pioneer::test {

using Payloads = std::vector<std::vector<std::uint8_t>>;

struct Drained {
  Payloads packets;
  std::vector<ReadEvent> events;  ///< every event but none, in order
};

/// Calls next() until none, recording events and payloads.
inline void drain(PacketReader& r, Drained& out) {
  for (ReadEvent e = r.next(); e != ReadEvent::none; e = r.next()) {
    out.events.push_back(e);
    if (e == ReadEvent::packet) out.packets.emplace_back(r.packet().begin(), r.packet().end());
  }
}

/// Feeds `bytes` in chunks of `chunk` (all at time `now_us`), draining after each, then lets
/// the clock run out so that a partial packet at the end is abandoned and rescanned.
inline Drained read_all(PacketReader& r, std::span<const std::uint8_t> bytes, std::size_t chunk = 4096,
                        std::int64_t now_us = 0, bool expire_at_end = true) {
  Drained out;
  std::size_t at = 0;
  while (at < bytes.size()) {
    const std::size_t n = std::min(chunk, bytes.size() - at);
    at += r.feed(bytes.subspan(at, n), now_us);
    drain(r, out);
  }
  if (expire_at_end) {
    while (r.expire(now_us + 1000000) == ReadEvent::abandoned) {
      out.events.push_back(ReadEvent::abandoned);
      drain(r, out);
    }
  }
  return out;
}

inline std::vector<std::uint8_t> to_vector(std::span<const std::uint8_t> s) { return {s.begin(), s.end()}; }

}  // namespace fastnav::pioneer::test
