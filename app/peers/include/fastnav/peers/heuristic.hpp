#pragma once
// fastnav's heuristics and weight rule, in the core's integer units, for the peer planners.
// core/src/planner.cpp keeps its own copy private; these are the same formulas, so a peer's
// f values (and therefore its costs at w = 1, and its bound at w > 1) match fastnav's.
#include <cmath>
#include <cstdint>
#include <optional>

#include "fastnav/core/cost.hpp"
#include "fastnav/core/planner.hpp"

namespace fastnav::peers {

/// |a - b| without signed overflow. O(1).
constexpr std::uint32_t abs_diff(std::int32_t a, std::int32_t b) noexcept {
  return a > b ? static_cast<std::uint32_t>(a - b) : static_cast<std::uint32_t>(b - a);
}

/// Unweighted heuristic for absolute cell differences dx, dy, in step units. O(1).
inline std::uint64_t heuristic_units(core::Heuristic h, std::uint32_t dx, std::uint32_t dy) noexcept {
  constexpr std::uint64_t straight = core::step::straight;
  constexpr std::uint64_t diagonal_extra = core::step::diagonal - core::step::straight;
  const std::uint32_t lo = dx < dy ? dx : dy;
  const std::uint32_t hi = dx < dy ? dy : dx;
  switch (h) {
    case core::Heuristic::manhattan: return straight * (std::uint64_t{dx} + dy);
    case core::Heuristic::chebyshev: return straight * hi;
    case core::Heuristic::octile: return straight * hi + diagonal_extra * lo;
    case core::Heuristic::euclidean: {
      // Truncated, as in the core: never above the true distance, so still admissible.
      const double d = std::sqrt(static_cast<double>(dx) * dx + static_cast<double>(dy) * dy);
      return static_cast<std::uint64_t>(d * core::step::euclidean_units_per_cell);
    }
    case core::Heuristic::squared_euclidean: return straight * (std::uint64_t{dx} * dx + std::uint64_t{dy} * dy);
  }
  return 0;
}

/// The core's weight rule: w is used as floor(w * 256) / 256, so w x optimal still bounds the
/// cost. Returns floor(w * 256), or nothing when w is negative, above 255 or not a number. O(1).
inline std::optional<std::uint32_t> weight_q8(double w) noexcept {
  if (!(w >= 0.0 && w <= 255.0)) return std::nullopt;
  return static_cast<std::uint32_t>(w * 256.0);
}

/// A heuristic value scaled by a weight from weight_q8(), as the core does: (h * wq) >> 8. O(1).
constexpr std::uint64_t weighted(std::uint64_t h, std::uint32_t wq) noexcept { return (h * wq) >> 8; }

}  // namespace fastnav::peers
