// Cells <-> map-frame metres. Rows count down from the top, the map frame's y counts up from
// the origin, and the whole grid is turned by the origin's yaw.
#include <algorithm>
#include <cmath>
#include <limits>

#include "fastnav/maps/load.hpp"

namespace fastnav::maps {
namespace {

std::int32_t to_index(double v) noexcept {
  constexpr auto lo = static_cast<double>(std::numeric_limits<std::int32_t>::min());
  constexpr auto hi = static_cast<double>(std::numeric_limits<std::int32_t>::max());
  const double f = std::floor(v);
  if (f <= lo) return std::numeric_limits<std::int32_t>::min();
  if (f >= hi) return std::numeric_limits<std::int32_t>::max();
  return static_cast<std::int32_t>(f);
}

}  // namespace

PointM cell_centre_m(const MapFrame& frame, std::int32_t map_height, core::CellXY cell) noexcept {
  const double r = frame.resolution_m;
  const double u = (static_cast<double>(cell.x) + 0.5) * r;
  const double v = (static_cast<double>(map_height) - static_cast<double>(cell.y) - 0.5) * r;
  if (frame.origin_yaw_rad == 0.0) return {frame.origin_x_m + u, frame.origin_y_m + v};
  const double c = std::cos(frame.origin_yaw_rad);
  const double s = std::sin(frame.origin_yaw_rad);
  return {frame.origin_x_m + c * u - s * v, frame.origin_y_m + s * u + c * v};
}

core::CellXY cell_at_m(const MapFrame& frame, std::int32_t map_height, PointM p) noexcept {
  constexpr core::CellXY nowhere{std::numeric_limits<std::int32_t>::min(), std::numeric_limits<std::int32_t>::min()};
  const double r = frame.resolution_m;
  double dx = p.x - frame.origin_x_m;
  double dy = p.y - frame.origin_y_m;
  if (frame.origin_yaw_rad != 0.0) {
    const double c = std::cos(frame.origin_yaw_rad);
    const double s = std::sin(frame.origin_yaw_rad);
    const double u = c * dx + s * dy;
    dy = -s * dx + c * dy;
    dx = u;
  }
  const double column = dx / r;
  const double row_from_bottom = dy / r;
  if (!std::isfinite(column) || !std::isfinite(row_from_bottom) || !(r > 0.0)) return nowhere;
  const std::int32_t x = to_index(column);
  const std::int64_t y = static_cast<std::int64_t>(map_height) - 1 - to_index(row_from_bottom);
  const auto clamp32 = [](std::int64_t v) {
    return static_cast<std::int32_t>(
        std::clamp<std::int64_t>(v, std::numeric_limits<std::int32_t>::min(), std::numeric_limits<std::int32_t>::max()));
  };
  return {x, clamp32(y)};
}

}  // namespace fastnav::maps
