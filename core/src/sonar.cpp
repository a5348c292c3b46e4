#include "fastnav/core/sonar.hpp"

#include <algorithm>
#include <cmath>

#include "cone.hpp"

namespace fastnav::core {

SonarReading cast_sonar(const GridView& world, const GridFrame& frame, const Pose2& sensor,
                        const SonarParams& p) noexcept {
  // A pose or a limit that is not a number hears nothing (and must not reach the float-to-int
  // conversions below); so does a sonar with no range.
  if (!detail::usable(frame, sensor, p.max_range_m)) return {std::isfinite(p.max_range_m) ? p.max_range_m : 0.0F, false};
  const detail::CellBox box = detail::cone_box(frame, world.width, world.height, sensor, p.half_angle_rad, p.max_range_m);
  const Vec2 axis = direction(sensor.heading);
  const float cos_half = std::cos(p.half_angle_rad);
  const float res = frame.resolution_m;
  float best = p.max_range_m;
  bool echo = false;
  for (std::int32_t y = box.y0; y <= box.y1; ++y) {
    for (std::int32_t x = box.x0; x <= box.x1; ++x) {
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
