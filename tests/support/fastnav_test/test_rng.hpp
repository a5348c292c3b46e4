#pragma once
// A small deterministic generator for property tests (splitmix64), identical on every platform
// and standard library, so a failing seed reproduces anywhere.
#include <cstdint>

namespace fastnav::test {

struct Rng {
  std::uint64_t state;
  std::uint64_t next() noexcept {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  std::uint32_t below(std::uint32_t n) noexcept { return static_cast<std::uint32_t>(next() % n); }
  std::int32_t range(std::int32_t lo, std::int32_t hi) noexcept {  // inclusive
    return lo + static_cast<std::int32_t>(below(static_cast<std::uint32_t>(hi - lo + 1)));
  }
  bool chance(std::uint32_t percent) noexcept { return below(100) < percent; }
};

}  // namespace fastnav::test
