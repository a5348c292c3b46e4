#pragma once
// Small helpers for the posix tests: byte patterns, reading a known count, waiting until a
// descriptor has data (without consuming it), and a scratch directory.
#include <poll.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "fastnav/hal/byte_stream.hpp"
#include "fastnav/posix/clock.hpp"

namespace fastnav::posix::test {

inline constexpr hal::Micros kGenerous = 5 * hal::kMicrosPerSecond;

inline std::vector<std::uint8_t> bytes_of(std::string_view text) {
  return {text.begin(), text.end()};
}

/// Every byte value, so the raw mode is checked too (no CR/LF mapping, no XON/XOFF, no ^C).
inline std::vector<std::uint8_t> every_byte_value() {
  std::vector<std::uint8_t> all(256);
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<std::uint8_t>(i);
  return all;
}

/// Reads until `count` bytes came, a read is not ok, or `timeout_us` passed in all.
inline std::vector<std::uint8_t> read_exactly(hal::ByteStream& stream, std::size_t count,
                                              hal::Micros timeout_us = kGenerous) {
  const MonotonicClock clock;
  const hal::Micros due = clock.now_us() + timeout_us;
  std::vector<std::uint8_t> received;
  std::vector<std::uint8_t> chunk(4096);
  while (received.size() < count && clock.now_us() < due) {
    const hal::IoResult r = stream.read(chunk, due - clock.now_us());
    if (!r.ok()) break;
    received.insert(received.end(), chunk.begin(), chunk.begin() + static_cast<std::ptrdiff_t>(r.bytes));
  }
  return received;
}

/// True once `fd` has something to read, within `timeout_ms`; consumes nothing.
inline bool wait_readable(int fd, int timeout_ms = 5000) {
  pollfd p{fd, POLLIN, 0};
  return ::poll(&p, 1, timeout_ms) == 1 && (p.revents & POLLIN) != 0;
}

/// A fresh directory under the temp dir, removed with everything in it.
class ScratchDir {
 public:
  ScratchDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "fastnav-posix-XXXXXX").string();
    path_ = ::mkdtemp(pattern.data());
  }
  ~ScratchDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  std::string file(std::string_view name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

}  // namespace fastnav::posix::test
