#include "fastnav/core/costmap.hpp"

#include <cmath>

namespace fastnav::core {

CostmapStatus CostmapBase::reset_costs(const GridView& known, const GridFrame& frame, const CostmapParams& p) noexcept {
  if (known.cells == nullptr || known.width <= 0 || known.height <= 0) return CostmapStatus::empty;
  if (known.width > s_.max_width || known.height > s_.max_height) return CostmapStatus::too_large;
  const float res = frame.resolution_m;
  if (!(res > 0.0F) || !(p.inscribed_radius_m >= 0.0F) || !(p.inflation_radius_m >= p.inscribed_radius_m) ||
      !std::isfinite(p.inflation_radius_m) || p.inflation_radius_m / res > 100.0F || !cost::is_level(p.inflated_level))
    return CostmapStatus::bad_params;

  width_ = known.width;
  height_ = known.height;
  const float ins = p.inscribed_radius_m / res, inf = p.inflation_radius_m / res;
  inscribed2_ = ins * ins;
  inflated2_ = inf * inf;
  reach_cells_ = static_cast<std::int32_t>(std::floor(inf));
  inflated_level_ = p.inflated_level;
  // The planning grid keeps the Grid layout: a lethal border around the map.
  const GridView v = view();
  for (std::size_t i = 0; i < v.padded_cells(); ++i) planning_[i] = cost::lethal;
  for (std::int32_t y = 0; y < height_; ++y) {
    for (std::int32_t x = 0; x < width_; ++x) {
      const std::size_t i = flat({x, y});
      s_.known[i] = known.cells[known.index({x, y})];
      s_.sensed[i] = 0;
      s_.inscribed[i] = 0;
      s_.inflated[i] = 0;
    }
  }
  for (std::int32_t y = 0; y < height_; ++y)
    for (std::int32_t x = 0; x < width_; ++x)
      if (obstacle(flat({x, y}))) spread({x, y}, +1, nullptr);
  for (std::int32_t y = 0; y < height_; ++y)
    for (std::int32_t x = 0; x < width_; ++x) refresh({x, y}, nullptr);
  return CostmapStatus::ok;
}

Cost CostmapBase::cost_of(std::size_t i) const noexcept {
  const Cost k = s_.known[i];
  if (obstacle(i)) return cost::lethal;
  if (s_.inscribed[i] > 0) return cost::inscribed;
  if (k == cost::unknown || k == cost::inscribed) return k;  // the band claims no knowledge
  if (s_.inflated[i] > 0 && k < inflated_level_) return inflated_level_;
  return k;
}

void CostmapBase::refresh(CellXY c, CellSpan* changes) noexcept {
  const GridView v = view();
  Cost& out = planning_[v.index(c)];
  const Cost now = cost_of(flat(c));
  if (now == out) return;
  out = now;
  if (changes != nullptr) changes->push(c);
}

void CostmapBase::spread(CellXY c, int sign, CellSpan* changes) noexcept {
  const std::int32_t k = reach_cells_;
  for (std::int32_t dy = -k; dy <= k; ++dy) {
    const std::int32_t y = c.y + dy;
    if (y < 0 || y >= height_) continue;
    for (std::int32_t dx = -k; dx <= k; ++dx) {
      const std::int32_t x = c.x + dx;
      if (x < 0 || x >= width_) continue;
      const auto d2 = static_cast<float>(dx * dx + dy * dy);
      if (d2 > inflated2_) continue;
      const std::size_t i = flat({x, y});
      s_.inflated[i] = static_cast<std::uint16_t>(s_.inflated[i] + sign);
      if (d2 <= inscribed2_) s_.inscribed[i] = static_cast<std::uint16_t>(s_.inscribed[i] + sign);
      if (changes != nullptr) refresh({x, y}, changes);
    }
  }
}

std::uint32_t CostmapBase::update_costs(const OccupancyGridBase& occupancy, const CellSpan& occupancy_changes,
                                  CellSpan& cost_changes) noexcept {
  if (occupancy.width() != width_ || occupancy.height() != height_) return 0;
  std::uint32_t flips = 0;
  auto fold = [&](CellXY c) noexcept {
    if (c.x < 0 || c.y < 0 || c.x >= width_ || c.y >= height_) return;
    const std::size_t i = flat(c);
    const std::uint8_t sensed = occupancy.state(c) == CellState::occupied ? 1 : 0;
    if (sensed == s_.sensed[i]) return;
    const bool was = obstacle(i);
    s_.sensed[i] = sensed;
    const bool is = obstacle(i);
    if (was != is) {
      spread(c, is ? +1 : -1, &cost_changes);
      ++flips;
    } else {
      refresh(c, &cost_changes);  // a sensed flag under a known wall changes nothing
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
