#include "fastnav/core/compact_costmap.hpp"

#include <cmath>

namespace fastnav::core {

CostmapStatus CompactCostmapBase::reset_costs(const GridView& known, const GridFrame& frame, const CostmapParams& p) noexcept {
  // The same checks, in the same order, as CostmapBase::reset.
  if (known.cells == nullptr || known.width <= 0 || known.height <= 0) return CostmapStatus::empty;
  if (known.width > max_width_ || known.height > max_height_) return CostmapStatus::too_large;
  const float res = frame.resolution_m;
  if (!(res > 0.0F) || !(p.inscribed_radius_m >= 0.0F) || !(p.inflation_radius_m >= p.inscribed_radius_m) ||
      !std::isfinite(p.inflation_radius_m) || p.inflation_radius_m / res > 100.0F || !cost::is_level(p.inflated_level))
    return CostmapStatus::bad_params;

  known_ = known;
  width_ = known.width;
  height_ = known.height;
  const float ins = p.inscribed_radius_m / res, inf = p.inflation_radius_m / res;
  inscribed2_ = ins * ins;
  inflated2_ = inf * inf;
  reach_cells_ = static_cast<std::int32_t>(std::floor(inf));
  inflated_level_ = p.inflated_level;
  const GridView v = view();
  for (std::size_t i = 0; i < v.padded_cells(); ++i) planning_[i] = cost::lethal;
  const std::size_t cells = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
  for (std::size_t i = 0; i < (cells + 7) / 8; ++i) sensed_[i] = 0;
  for (std::int32_t y = 0; y < height_; ++y)
    for (std::int32_t x = 0; x < width_; ++x) refresh({x, y}, nullptr);
  return CostmapStatus::ok;
}

void CompactCostmapBase::set_sensed(std::size_t i, bool on) noexcept {
  const auto bit = static_cast<std::uint8_t>(1U << (i & 7U));
  sensed_[i >> 3] = static_cast<std::uint8_t>(on ? (sensed_[i >> 3] | bit) : (sensed_[i >> 3] & ~bit));
}

// Costmap's cost rule, with "some obstacle within the radius" looked up instead of counted.
Cost CompactCostmapBase::cost_of(CellXY c) const noexcept {
  if (obstacle(c)) return cost::lethal;
  const std::int32_t k = reach_cells_;
  bool inflated = false;
  for (std::int32_t dy = -k; dy <= k; ++dy) {
    const std::int32_t y = c.y + dy;
    if (y < 0 || y >= height_) continue;
    for (std::int32_t dx = -k; dx <= k; ++dx) {
      const std::int32_t x = c.x + dx;
      if (x < 0 || x >= width_) continue;
      const auto d2 = static_cast<float>(dx * dx + dy * dy);
      if (d2 > inflated2_ || !obstacle({x, y})) continue;
      if (d2 <= inscribed2_) return cost::inscribed;
      inflated = true;
    }
  }
  const Cost known = known_.at(c);
  if (known == cost::unknown || known == cost::inscribed) return known;  // the band claims no knowledge
  if (inflated && known < inflated_level_) return inflated_level_;
  return known;
}

void CompactCostmapBase::refresh(CellXY c, CellSpan* changes) noexcept {
  Cost& out = planning_[view().index(c)];
  const Cost now = cost_of(c);
  if (now == out) return;
  out = now;
  if (changes != nullptr) changes->push(c);
}

std::uint32_t CompactCostmapBase::update_costs(const OccupancyGridBase& occupancy, const CellSpan& occupancy_changes,
                                         CellSpan& cost_changes) noexcept {
  if (occupancy.width() != width_ || occupancy.height() != height_) return 0;
  std::uint32_t flips = 0;
  auto fold = [&](CellXY c) noexcept {
    if (c.x < 0 || c.y < 0 || c.x >= width_ || c.y >= height_) return;
    const std::size_t i = flat(c);
    const bool now = occupancy.state(c) == CellState::occupied;
    if (now == sensed(i)) return;
    const bool was = obstacle(c);
    set_sensed(i, now);
    if (was == obstacle(c)) {
      refresh(c, &cost_changes);  // a sensed flag under a known wall changes nothing
      return;
    }
    ++flips;
    // Only the cells within the inflation radius of c can have changed.
    const std::int32_t k = reach_cells_;
    for (std::int32_t dy = -k; dy <= k; ++dy) {
      const std::int32_t y = c.y + dy;
      if (y < 0 || y >= height_) continue;
      for (std::int32_t dx = -k; dx <= k; ++dx) {
        const std::int32_t x = c.x + dx;
        if (x < 0 || x >= width_) continue;
        if (static_cast<float>(dx * dx + dy * dy) > inflated2_) continue;
        refresh({x, y}, &cost_changes);
      }
    }
  };
  if (occupancy_changes.overflow) {
    for (std::int32_t y = 0; y < height_; ++y)
      for (std::int32_t x = 0; x < width_; ++x) fold({x, y});
  } else {
    for (std::uint32_t n = 0; n < occupancy_changes.size; ++n) fold(occupancy_changes.data[n]);
  }
  return flips;
}

}  // namespace fastnav::core
