#pragma once
// A small deterministic random source (xoshiro128**), the same sequence on every target for a
// given seed, so simulated sonar noise is reproducible. O(1) per draw; allocates nothing.
#include <cstdint>

namespace fastnav::core {

class Random {
 public:
  explicit constexpr Random(std::uint64_t seed) noexcept {
    // splitmix64 spreads any seed, 0 included, over the four state words.
    for (std::uint32_t& word : s_) {
      seed += 0x9E3779B97F4A7C15ULL;
      std::uint64_t z = seed;
      z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
      z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
      word = static_cast<std::uint32_t>((z ^ (z >> 31)) >> 16);
    }
  }

  constexpr std::uint32_t next() noexcept {
    const std::uint32_t result = rotl(s_[1] * 5U, 7) * 9U;
    const std::uint32_t t = s_[1] << 9;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 11);
    return result;
  }
  /// Uniform in [0, 1).
  constexpr float uniform() noexcept { return static_cast<float>(next() >> 8) * 0x1p-24F; }
  /// Approximately standard normal: the Irwin-Hall sum of 12 uniforms (no libm, bounded by +-6).
  constexpr float normal() noexcept {
    float sum = 0.0F;
    for (int i = 0; i < 12; ++i) sum += uniform();
    return sum - 6.0F;
  }

 private:
  static constexpr std::uint32_t rotl(std::uint32_t x, int k) noexcept { return (x << k) | (x >> (32 - k)); }
  std::uint32_t s_[4]{};
};

}  // namespace fastnav::core
