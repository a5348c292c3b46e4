#include "fastnav/core/sonar.hpp"

#include <algorithm>
#include <cmath>

namespace fastnav::core {
namespace {

// The corners of the cone's bounding box: the apex, both edge ends and every axis extreme of
// the arc that lies inside the cone.
void cone_bounds(const Pose2& sensor, const SonarParams& p, Vec2& lo, Vec2& hi) noexcept {
  lo = hi = sensor.position;
  auto grow = [&](float angle) {
    const Vec2 q = sensor.position + p.max_range_m * direction(angle);
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  };
  grow(sensor.heading - p.half_angle_rad);
  grow(sensor.heading + p.half_angle_rad);
  for (int k = 0; k < 4; ++k) {
    const float axis = static_cast<float>(k) * (kPi / 2.0F);
    if (std::fabs(wrap_angle(axis - sensor.heading)) <= p.half_angle_rad) grow(axis);
  }
}

}  // namespace

SonarReading cast_sonar(const GridView& world, const GridFrame& frame, const Pose2& sensor,
                        const SonarParams& p) noexcept {
  // A pose or a limit that is not a number hears nothing (and must not reach the float-to-int
  // conversions below); so does a sonar with no range.
  if (!sensor.position.allFinite() || !std::isfinite(sensor.heading) || !(p.max_range_m > 0.0F) ||
      !std::isfinite(p.max_range_m) || !(frame.resolution_m > 0.0F))
    return {std::isfinite(p.max_range_m) ? p.max_range_m : 0.0F, false};
  Vec2 lo, hi;
  cone_bounds(sensor, p, lo, hi);
  const CellXY c0 = frame.cell_of(lo), c1 = frame.cell_of(hi);
  const std::int32_t x0 = std::max(c0.x, 0), y0 = std::max(c0.y, 0);
  const std::int32_t x1 = std::min(c1.x, world.width - 1), y1 = std::min(c1.y, world.height - 1);
  const Vec2 axis = direction(sensor.heading);
  const float cos_half = std::cos(p.half_angle_rad);
  const float res = frame.resolution_m;
  float best = p.max_range_m;
  bool echo = false;
  for (std::int32_t y = y0; y <= y1; ++y) {
    for (std::int32_t x = x0; x <= x1; ++x) {
      if (world.cells[world.index({x, y})] != cost::lethal) continue;
      const Vec2 centre = frame.center_of({x, y});
      const Vec2 to_centre = centre - sensor.position;
      if (to_centre.dot(axis) < to_centre.norm() * cos_half) continue;  // centre outside the cone
      const Vec2 corner = frame.origin_m + res * Vec2{static_cast<float>(x), static_cast<float>(y)};
      const Vec2 nearest = sensor.position.cwiseMax(corner).cwiseMin(corner + Vec2{res, res});
      const float d = (nearest - sensor.position).norm();
      if (d <= best) {
        best = d;
        echo = true;
      }
    }
  }
  if (!echo) return {p.max_range_m, false};
  return {std::max(best, p.min_range_m), true};
}

SonarReading simulate_sonar(const GridView& world, const GridFrame& frame, const Pose2& sensor,
                            const SonarParams& p, Random& rng) noexcept {
  SonarReading r = cast_sonar(world, frame, sensor, p);
  // Draw both numbers every time, so one reading's outcome never shifts the next one's noise.
  const float lost = rng.uniform();
  const float noise = rng.normal() * p.noise_sigma_m;
  if (!r.echo) return r;
  if (lost < p.dropout_probability) return {p.max_range_m, false};
  r.range_m = std::clamp(r.range_m + noise, p.min_range_m, p.max_range_m);
  return r;
}

}  // namespace fastnav::core
