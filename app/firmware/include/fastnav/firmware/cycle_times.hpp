#pragma once
// Control-cycle compute times in fixed memory: a histogram with exact bins below 16 us and 8
// bins an octave above (each 12.5 % wide) up to 2^24 us, so a board can say its median and
// p99 over every cycle since boot in 704 bytes. Allocates nothing; every call is O(1) but the
// quantile, O(bins).
#include <array>
#include <bit>
#include <cstdint>

#include "fastnav/hal/time.hpp"

namespace fastnav::firmware {

class CycleTimes {
 public:
  static constexpr std::uint32_t kExactBins = 16;
  static constexpr std::uint32_t kBinsPerOctave = 8;
  static constexpr std::uint32_t kBins = kExactBins + kBinsPerOctave * 20;  ///< octaves 2^4 .. 2^24
  static constexpr std::uint32_t kMaxUs = (1U << 24) - 1;                   ///< larger times count here

  void add(hal::Micros us) noexcept {
    const std::uint32_t v = us <= 0 ? 0U : us >= kMaxUs ? kMaxUs : static_cast<std::uint32_t>(us);
    ++bins_[bin_of(v)];
    ++count_;
    if (v > max_) max_ = v;
  }
  std::uint32_t count() const noexcept { return count_; }
  std::uint32_t max_us() const noexcept { return max_; }
  /// The largest time the bin holding the q-quantile (0 < q <= 1) can hold: an upper bound,
  /// at most 12.5 % above the true quantile, and never above max_us(). 0 with no cycles.
  std::uint32_t quantile_upper_us(double q) const noexcept {
    if (count_ == 0) return 0;
    const double wanted = q * static_cast<double>(count_);
    std::uint64_t seen = 0;
    for (std::uint32_t i = 0; i < kBins; ++i) {
      seen += bins_[i];
      if (static_cast<double>(seen) >= wanted && bins_[i] > 0) return upper_of(i) < max_ ? upper_of(i) : max_;
    }
    return max_;
  }

  /// The bin of a time, and the largest time a bin holds. O(1).
  static constexpr std::uint32_t bin_of(std::uint32_t v) noexcept {
    if (v < kExactBins) return v;
    const auto width = static_cast<std::uint32_t>(std::bit_width(v));  // 5 .. 24
    return kExactBins + (width - 5) * kBinsPerOctave + ((v >> (width - 4)) & 7U);
  }
  static constexpr std::uint32_t upper_of(std::uint32_t bin) noexcept {
    if (bin < kExactBins) return bin;
    const std::uint32_t shift = (bin - kExactBins) / kBinsPerOctave + 1;  // width - 4
    const std::uint32_t sub = (bin - kExactBins) % kBinsPerOctave;
    return ((8U + sub + 1U) << shift) - 1U;
  }

 private:
  std::array<std::uint32_t, kBins> bins_{};
  std::uint32_t count_ = 0;
  std::uint32_t max_ = 0;
};

}  // namespace fastnav::firmware
