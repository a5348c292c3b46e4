#include "fastnav/core/swept_disc.hpp"

#include <algorithm>
#include <cmath>

namespace fastnav::core {

float lethal_clearance(const GridView& grid, const GridFrame& frame, const Vec2& p, float reach_m) noexcept {
  const float res = frame.resolution_m;
  const CellXY centre = frame.cell_of(p);
  const auto window = static_cast<std::int32_t>(std::ceil(reach_m / res));
  float best2 = reach_m * reach_m;
  for (std::int32_t dy = -window; dy <= window; ++dy) {
    for (std::int32_t dx = -window; dx <= window; ++dx) {
      const CellXY c{centre.x + dx, centre.y + dy};
      if (grid.at(c) != cost::lethal) continue;
      // Distance from p to the cell's square.
      const Vec2 lo = frame.origin_m + res * Vec2{static_cast<float>(c.x), static_cast<float>(c.y)};
      const float ex = std::max({lo.x() - p.x(), 0.0F, p.x() - (lo.x() + res)});
      const float ey = std::max({lo.y() - p.y(), 0.0F, p.y() - (lo.y() + res)});
      best2 = std::min(best2, ex * ex + ey * ey);
    }
  }
  return std::sqrt(best2);
}

float free_travel_m(const GridView& grid, const GridFrame& frame, const Pose2& pose, float v_mps, float w_radps,
                    const SweptDiscParams& params) noexcept {
  const float speed = std::fabs(v_mps);
  if (!(speed > 1e-3F) || !(params.step_m > 0.0F)) return params.max_length_m;
  const float needed = params.robot_radius_m + params.margin_m;
  const float reach = needed + frame.resolution_m;
  float previous = lethal_clearance(grid, frame, pose.position, reach);
  const float sign = v_mps > 0.0F ? 1.0F : -1.0F;
  const float turn_per_m = w_radps / speed;
  Vec2 at = pose.position;
  float heading = pose.heading;
  for (float s = params.step_m; s <= params.max_length_m + 1e-6F; s += params.step_m) {
    heading += turn_per_m * params.step_m;
    at += sign * params.step_m * direction(heading);
    const float clearance = lethal_clearance(grid, frame, at, reach);
    if (clearance < needed && clearance < previous - 1e-4F) return s - params.step_m;
    previous = std::min(previous, clearance);
  }
  return params.max_length_m;
}

float stoppable_speed(float free_m, const SweptDiscParams& params) noexcept {
  if (!(free_m > 0.0F)) return 0.0F;
  const float a = params.decel_mps2, tau = params.latency_s;
  return a * (-tau + std::sqrt(tau * tau + 2.0F * free_m / a));
}

}  // namespace fastnav::core
