// ARIA's front safety actions on echo points (see action_limiter.hpp for the behaviour).
#include "fastnav/core/action_limiter.hpp"

#include <algorithm>
#include <cmath>

namespace fastnav::core {

EchoPoints ring_echoes(std::span<const SonarMount> mounts, std::span<const SonarReading> readings) noexcept {
  EchoPoints out;
  const std::size_t n = std::min({mounts.size(), readings.size(), EchoPoints::kCapacity});
  for (std::size_t i = 0; i < n; ++i) {
    const SonarReading& r = readings[i];
    if (!r.echo || !std::isfinite(r.range_m) || r.range_m < 0.0F) continue;  // nothing heard
    out.points[out.count] = apply(mounts[i].pose(), Vec2{r.range_m, 0.0F});
    out.sonar[out.count] = static_cast<std::uint8_t>(i);
    ++out.count;
  }
  return out;
}

float front_box_distance(std::span<const Vec2> echoes, const LimiterParams& params) noexcept {
  const float half_width = 0.5F * params.robot_width_m + params.box_side_margin_m;
  const float box_end = params.robot_front_m + params.slow_distance_m;
  float nearest_x = kNoLimit;
  for (const Vec2& p : echoes) {
    // Written so that NaN coordinates fail every test and are skipped.
    const bool in_box = p.x() >= 0.0F && p.x() <= box_end && std::fabs(p.y()) <= half_width;
    if (in_box && p.x() < nearest_x) nearest_x = p.x();
  }
  return nearest_x == kNoLimit ? kNoLimit : nearest_x - params.robot_front_m;
}

float forward_speed_cap(float box_distance_m, const LimiterParams& params) noexcept {
  const float d = box_distance_m;
  if (!(d >= params.stop_distance_m)) return 0.0F;  // NaN stops too
  if (d < params.slow_distance_m) {
    return params.slow_speed_mps * (d - params.stop_distance_m) / (params.slow_distance_m - params.stop_distance_m);
  }
  return kNoLimit;
}

float forward_speed_limit(std::span<const Vec2> echoes, float requested_v_mps, const LimiterParams& params) noexcept {
  if (std::isnan(requested_v_mps)) return 0.0F;
  if (requested_v_mps <= 0.0F) return requested_v_mps;  // backing up: the front does not matter
  const float cap = forward_speed_cap(front_box_distance(echoes, params), params);
  return requested_v_mps < cap ? requested_v_mps : cap;
}

AvoidFront avoid_front(std::span<const Vec2> echoes, const LimiterParams& params, Turn keep_turning) noexcept {
  AvoidFront out;
  const Vec2* nearest = nullptr;
  float nearest_range = kNoLimit;
  for (const Vec2& p : echoes) {
    const float range = p.norm();
    const float bearing = std::atan2(p.y(), p.x());
    if (std::fabs(bearing) <= params.avoid_half_angle_rad && range < nearest_range) {
      nearest_range = range;
      nearest = &p;
    }
  }
  if (nearest == nullptr) return out;
  out.distance_m = nearest_range - params.robot_radius_m;
  if (!(out.distance_m <= params.avoid_distance_m)) return out;

  out.active = true;
  // Away from the nearer side: an echo on the right (y < 0) turns the robot left.
  out.turn = keep_turning != Turn::none ? keep_turning : (nearest->y() < 0.0F ? Turn::left : Turn::right);
  out.turn_rad = static_cast<float>(static_cast<int>(out.turn)) * params.avoid_turn_rad;
  // As ARIA: the cap shrinks with the distance, and below half of it the robot only turns.
  out.max_speed_mps = out.distance_m > 0.5F * params.avoid_distance_m
                          ? params.avoid_speed_mps * out.distance_m / params.avoid_distance_m
                          : 0.0F;
  return out;
}

}  // namespace fastnav::core
