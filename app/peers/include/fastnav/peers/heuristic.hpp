#pragma once
// The peers use the core's heuristics and weight rule (fastnav/core/heuristics.hpp), so their
// f values -- and therefore their costs at w = 1 and their bound at w > 1 -- match fastnav's.
#include <cstdint>
#include <optional>

#include "fastnav/core/heuristics.hpp"

namespace fastnav::peers {

using core::abs_diff;
using core::heuristic_units;
using core::weighted;

/// The core's weight_q8, or nothing when w is negative, above 255 or not a number. O(1).
inline std::optional<std::uint32_t> weight_q8(double w) noexcept {
  if (!(w >= 0.0 && w <= 255.0)) return std::nullopt;
  return core::weight_q8(static_cast<float>(w));
}

}  // namespace fastnav::peers
