#include "fastnav/core/swept_disc.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fastnav::core {

namespace {

// The squared distance from p to cell c's square.
float square_distance2(const GridFrame& frame, CellXY c, const Vec2& p) noexcept {
  const float res = frame.resolution_m;
  const Vec2 lo = frame.origin_m + res * Vec2{static_cast<float>(c.x), static_cast<float>(c.y)};
  const float ex = std::max({lo.x() - p.x(), 0.0F, p.x() - (lo.x() + res)});
  const float ey = std::max({lo.y() - p.y(), 0.0F, p.y() - (lo.y() + res)});
  return ex * ex + ey * ey;
}

}  // namespace

float lethal_clearance(const GridView& grid, const GridFrame& frame, const Vec2& p, float reach_m) noexcept {
  const CellXY centre = frame.cell_of(p);
  const auto window = static_cast<std::int32_t>(std::ceil(reach_m / frame.resolution_m));
  float best2 = reach_m * reach_m;
  for (std::int32_t dy = -window; dy <= window; ++dy) {
    for (std::int32_t dx = -window; dx <= window; ++dx) {
      const CellXY c{centre.x + dx, centre.y + dy};
      if (grid.at(c) != cost::lethal) continue;
      best2 = std::min(best2, square_distance2(frame, c, p));
    }
  }
  return std::sqrt(best2);
}

namespace {

// The disc swept along (v, w) from `pose`: the length travelled before `clearance(at)` falls
// below radius + margin while getting closer (see free_travel_m).
template <class Clearance>
float sweep(const Pose2& pose, float v_mps, float w_radps, const SweptDiscParams& params, Clearance clearance) noexcept {
  const float speed = std::fabs(v_mps);
  if (!(speed > 1e-3F) || !(params.step_m > 0.0F)) return params.max_length_m;
  const float needed = params.robot_radius_m + params.margin_m;
  float previous = clearance(pose.position);
  const float sign = v_mps > 0.0F ? 1.0F : -1.0F;
  const float turn_per_m = w_radps / speed;
  Vec2 at = pose.position;
  float heading = pose.heading;
  for (float s = params.step_m; s <= params.max_length_m + 1e-6F; s += params.step_m) {
    heading += turn_per_m * params.step_m;
    at += sign * params.step_m * direction(heading);
    const float c = clearance(at);
    if (c < needed && c < previous - 1e-4F) return s - params.step_m;
    previous = std::min(previous, c);
  }
  return params.max_length_m;
}

}  // namespace

float free_travel_m(const GridView& grid, const GridFrame& frame, const Pose2& pose, float v_mps, float w_radps,
                    const SweptDiscParams& params) noexcept {
  const float reach = params.robot_radius_m + params.margin_m + frame.resolution_m;
  return sweep(pose, v_mps, w_radps, params, [&](const Vec2& at) { return lethal_clearance(grid, frame, at, reach); });
}

float free_travel_among_m(std::span<const Vec2> points, float v_mps, float w_radps, const SweptDiscParams& params) noexcept {
  if (points.empty()) return params.max_length_m;
  return sweep(Pose2{}, v_mps, w_radps, params, [&](const Vec2& at) {
    float best2 = std::numeric_limits<float>::infinity();
    for (const Vec2& q : points) best2 = std::min(best2, (q - at).squaredNorm());  // NaN points never win
    return std::sqrt(best2);
  });
}

float free_travel_among_cells_m(std::span<const CellXY> cells, const GridFrame& frame, const Pose2& pose, float v_mps,
                                float w_radps, const SweptDiscParams& params) noexcept {
  if (cells.empty()) return params.max_length_m;
  return sweep(pose, v_mps, w_radps, params, [&](const Vec2& at) {
    float best2 = std::numeric_limits<float>::infinity();
    for (const CellXY& c : cells) best2 = std::min(best2, square_distance2(frame, c, at));
    return std::sqrt(best2);
  });
}

float stoppable_speed(float free_m, const SweptDiscParams& params) noexcept {
  if (!(free_m > 0.0F)) return 0.0F;
  const float a = params.decel_mps2, tau = params.latency_s;
  return a * (-tau + std::sqrt(tau * tau + 2.0F * free_m / a));
}

}  // namespace fastnav::core
