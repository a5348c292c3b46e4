#pragma once
// The planner's heuristics and weight rule, in the integer step units of cost.hpp. Public so
// that the peer planners fastnav is measured against compute exactly the same f values.
// Every call is O(1), allocates nothing.
#include <cmath>
#include <cstdint>

#include "fastnav/core/cost.hpp"

namespace fastnav::core {

enum class Connectivity : std::uint8_t { four = 4, eight = 8 };

enum class Heuristic : std::uint8_t {
  manhattan,          ///< |dx| + |dy|: admissible with 4-connectivity only
  chebyshev,          ///< max(|dx|, |dy|): admissible with both
  octile,             ///< max + (sqrt2 - 1) min: exact on a free 8-connected grid ("diagonal shortcut")
  euclidean,          ///< sqrt(dx^2 + dy^2): admissible with both
  squared_euclidean,  ///< dx^2 + dy^2 ("Euclidean without square"): not admissible; fast and greedy
};

/// True when `h` never overestimates with this connectivity (and cost levels only raise costs).
constexpr bool is_admissible(Heuristic h, Connectivity c) noexcept {
  switch (h) {
    case Heuristic::manhattan: return c == Connectivity::four;
    case Heuristic::chebyshev:
    case Heuristic::octile:
    case Heuristic::euclidean: return true;
    case Heuristic::squared_euclidean: return false;
  }
  return false;
}

/// |a - b| without signed overflow.
constexpr std::uint32_t abs_diff(std::int32_t a, std::int32_t b) noexcept {
  return a > b ? static_cast<std::uint32_t>(a - b) : static_cast<std::uint32_t>(b - a);
}

/// One type per heuristic, so the planner's search loop is compiled for each without a switch.
namespace heuristic {
struct Manhattan {
  static std::uint64_t h(std::uint32_t dx, std::uint32_t dy) noexcept {
    return std::uint64_t{step::straight} * (std::uint64_t{dx} + dy);
  }
};
struct Chebyshev {
  static std::uint64_t h(std::uint32_t dx, std::uint32_t dy) noexcept {
    return std::uint64_t{step::straight} * (dx > dy ? dx : dy);
  }
};
struct Octile {
  static std::uint64_t h(std::uint32_t dx, std::uint32_t dy) noexcept {
    const std::uint32_t lo = dx < dy ? dx : dy;
    const std::uint32_t hi = dx < dy ? dy : dx;
    return std::uint64_t{step::straight} * hi + std::uint64_t{step::diagonal - step::straight} * lo;
  }
};
struct Euclidean {  // truncated, in units that never exceed a diagonal run's cost
  static std::uint64_t h(std::uint32_t dx, std::uint32_t dy) noexcept {
    const double d = std::sqrt(static_cast<double>(dx) * dx + static_cast<double>(dy) * dy);
    return static_cast<std::uint64_t>(d * step::euclidean_units_per_cell);
  }
};
struct SquaredEuclidean {
  static std::uint64_t h(std::uint32_t dx, std::uint32_t dy) noexcept {
    return std::uint64_t{step::straight} * (std::uint64_t{dx} * dx + std::uint64_t{dy} * dy);
  }
};
}  // namespace heuristic

/// The unweighted heuristic for absolute cell differences dx, dy, chosen at run time.
inline std::uint64_t heuristic_units(Heuristic h, std::uint32_t dx, std::uint32_t dy) noexcept {
  switch (h) {
    case Heuristic::manhattan: return heuristic::Manhattan::h(dx, dy);
    case Heuristic::chebyshev: return heuristic::Chebyshev::h(dx, dy);
    case Heuristic::octile: return heuristic::Octile::h(dx, dy);
    case Heuristic::euclidean: return heuristic::Euclidean::h(dx, dy);
    case Heuristic::squared_euclidean: return heuristic::SquaredEuclidean::h(dx, dy);
  }
  return 0;
}

/// The weight rule: w is used as floor(256 w) / 256 (never above w, so w x optimal still
/// bounds the cost). Only for 0 <= w <= 255.
constexpr std::uint32_t weight_q8(float w) noexcept { return static_cast<std::uint32_t>(w * 256.0F); }
/// A heuristic value under a weight from weight_q8().
constexpr std::uint64_t weighted(std::uint64_t h, std::uint32_t wq) noexcept { return (h * wq) >> 8; }

}  // namespace fastnav::core
