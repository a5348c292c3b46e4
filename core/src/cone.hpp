#pragma once
// The cells a sonar cone can touch: the in-map part of the bounding box of the sector with
// apex at the sensor, half-angle `half_angle` and radius `range` (the apex, both edge ends and
// every axis extreme of the arc inside the cone). Shared by the forward and inverse models.
#include <algorithm>
#include <cmath>

#include "fastnav/core/geometry.hpp"

namespace fastnav::core::detail {

struct CellBox {
  std::int32_t x0, y0, x1, y1;  // inclusive; empty when x0 > x1 or y0 > y1
};

inline CellBox cone_box(const GridFrame& frame, std::int32_t width, std::int32_t height, const Pose2& sensor,
                        float half_angle, float range) noexcept {
  Vec2 lo = sensor.position, hi = sensor.position;
  auto grow = [&](float angle) {
    const Vec2 q = sensor.position + range * direction(angle);
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  };
  grow(sensor.heading - half_angle);
  grow(sensor.heading + half_angle);
  for (int k = 0; k < 4; ++k) {
    const float axis = static_cast<float>(k) * (kPi / 2.0F);
    if (std::fabs(wrap_angle(axis - sensor.heading)) <= half_angle) grow(axis);
  }
  const CellXY c0 = frame.cell_of(lo), c1 = frame.cell_of(hi);
  return {std::max(c0.x, std::int32_t{0}), std::max(c0.y, std::int32_t{0}), std::min(c1.x, width - 1), std::min(c1.y, height - 1)};
}

/// A pose, a frame and a range the models can work with (finite, positive).
inline bool usable(const GridFrame& frame, const Pose2& sensor, float range) noexcept {
  return sensor.position.allFinite() && std::isfinite(sensor.heading) && std::isfinite(range) && range > 0.0F &&
         frame.resolution_m > 0.0F && frame.origin_m.allFinite();
}

}  // namespace fastnav::core::detail
