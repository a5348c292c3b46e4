// Pure pursuit (see follower.hpp for the contract): place on the path, lookahead point,
// arc, then speed targets and acceleration limits, in that order.
#include "fastnav/core/follower.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fastnav::core {
namespace {

bool finite(const Vec2& p) noexcept { return std::isfinite(p.x()) && std::isfinite(p.y()); }
float cross(const Vec2& a, const Vec2& b) noexcept { return a.x() * b.y() - a.y() * b.x(); }

/// The fastest speed from which braking at `accel`, `dt` at a time, stops within `distance`:
/// the largest v with v dt + v^2 / (2 accel) <= distance, the discrete form of sqrt(2 a d).
float braking_speed(float distance, float accel, float dt) noexcept {
  if (!(distance > 0.0F)) return 0.0F;
  const float a_dt = accel * dt;
  return -a_dt + std::sqrt(a_dt * a_dt + 2.0F * accel * distance);
}

struct Closest {
  std::size_t segment = 0;
  Vec2 point = Vec2::Zero();
  float distance = std::numeric_limits<float>::max();
};

/// Forward-only search from segment `first`, over the segments that start within `window`
/// of the end of segment `first` (along the path).
Closest find_closest(std::span<const Vec2> path, std::size_t first, const Vec2& r, float window) noexcept {
  Closest best;
  float beyond = 0.0F;  // path length from the end of segment `first` to the start of segment i
  for (std::size_t i = first; i + 1 < path.size(); ++i) {
    if (i > first && beyond > window) break;
    const Vec2 c = closest_on_segment(path[i], path[i + 1], r);
    const float d = (r - c).norm();
    if (d < best.distance) best = Closest{i, c, d};  // strict: ties keep the earlier segment
    if (i > first) beyond += (path[i + 1] - path[i]).norm();
  }
  return best;
}

/// The first point past `from` (on segment `segment`) where the path leaves the circle of
/// radius `radius` around `r`; `from` itself when it is already outside; the goal when the
/// path ends inside the circle.
Vec2 find_lookahead(std::span<const Vec2> path, std::size_t segment, const Vec2& from, const Vec2& r,
                    float radius) noexcept {
  if ((from - r).norm() >= radius) return from;
  Vec2 a = from;
  for (std::size_t i = segment; i + 1 < path.size(); ++i) {
    const Vec2& b = path[i + 1];
    if ((b - r).norm() >= radius) {
      // |a + t (b - a) - r| = radius with |a - r| < radius <= |b - r|: one root in (0, 1].
      const Vec2 d = b - a;
      const Vec2 f = a - r;
      const float qa = d.squaredNorm();
      const float qb = f.dot(d);
      const float qc = f.squaredNorm() - radius * radius;
      const float t = std::clamp((-qb + std::sqrt(std::max(qb * qb - qa * qc, 0.0F))) / qa, 0.0F, 1.0F);
      return a + t * d;
    }
    a = b;
  }
  return path.back();
}

FollowResult stop(FollowStatus why, std::size_t progress) noexcept {
  FollowResult r;
  r.status = why;
  r.progress = progress;
  return r;
}

}  // namespace

const char* to_string(FollowStatus s) noexcept {
  switch (s) {
    case FollowStatus::following: return "following";
    case FollowStatus::rotating: return "rotating";
    case FollowStatus::arrived: return "arrived";
    case FollowStatus::empty_path: return "empty_path";
    case FollowStatus::single_point_path: return "single_point_path";
    case FollowStatus::bad_path: return "bad_path";
    case FollowStatus::bad_pose: return "bad_pose";
    case FollowStatus::bad_velocity: return "bad_velocity";
    case FollowStatus::bad_dt: return "bad_dt";
    case FollowStatus::bad_params: return "bad_params";
  }
  return "unknown";
}

bool valid(const FollowerParams& p) noexcept {
  const auto positive = [](float x) { return std::isfinite(x) && x > 0.0F; };
  return positive(p.lookahead_m) && std::isfinite(p.lookahead_time_s) && p.lookahead_time_s >= 0.0F &&
         positive(p.min_lookahead_m) && positive(p.max_lookahead_m) && p.min_lookahead_m <= p.max_lookahead_m &&
         positive(p.goal_tolerance_m) && positive(p.rotate_in_place_rad) && positive(p.max_speed_mps) &&
         positive(p.max_turn_rate_radps) && positive(p.max_accel_mps2) && positive(p.max_rot_accel_radps2) &&
         positive(p.max_lateral_accel_mps2) && std::isfinite(p.progress_window_m) && p.progress_window_m >= 0.0F;
}

FollowResult follow_path(const Pose2& pose, std::span<const Vec2> path, std::size_t progress,
                         const Velocity& current, float dt_s, const FollowerParams& params) noexcept {
  if (!valid(params)) return stop(FollowStatus::bad_params, progress);
  if (path.empty()) return stop(FollowStatus::empty_path, progress);
  if (!finite(pose.position) || !std::isfinite(pose.heading)) return stop(FollowStatus::bad_pose, progress);
  if (!std::isfinite(current.v_mps) || !std::isfinite(current.w_radps)) return stop(FollowStatus::bad_velocity, progress);
  if (!std::isfinite(dt_s) || dt_s <= 0.0F) return stop(FollowStatus::bad_dt, progress);
  for (const Vec2& p : path) {
    if (!finite(p)) return stop(FollowStatus::bad_path, progress);
  }
  const Vec2& robot = pose.position;
  const Vec2& goal = path.back();
  const float to_goal = (goal - robot).norm();
  if (path.size() == 1) {
    FollowResult r = stop(FollowStatus::single_point_path, progress);
    r.distance_to_goal_m = to_goal;
    r.lookahead = goal;
    return r;
  }

  // Where the robot is along the path: forward only, so progress never goes back.
  FollowResult out;
  const Closest here = find_closest(path, std::min(progress, path.size() - 2), robot, params.progress_window_m);
  out.progress = here.segment;
  const Vec2 seg = path[here.segment + 1] - path[here.segment];
  const float seg_len = seg.norm();
  out.cross_track_m = seg_len > 0.0F ? cross(seg, robot - path[here.segment]) / seg_len : here.distance;
  float along = (path[here.segment + 1] - here.point).norm();
  for (std::size_t i = here.segment + 1; i + 1 < path.size(); ++i) along += (path[i + 1] - path[i]).norm();
  out.distance_to_goal_m = along;

  const float lookahead_m =
      params.lookahead_time_s > 0.0F
          ? std::clamp(params.lookahead_m + params.lookahead_time_s * std::fabs(current.v_mps), params.min_lookahead_m,
                       params.max_lookahead_m)
          : params.lookahead_m;
  out.lookahead = find_lookahead(path, here.segment, here.point, robot, lookahead_m);

  if (to_goal <= params.goal_tolerance_m) {
    out.status = FollowStatus::arrived;
    return out;
  }

  // The lookahead point in the robot frame.
  const float c = std::cos(pose.heading), s = std::sin(pose.heading);
  const Vec2 world = out.lookahead - robot;
  const Vec2 local{c * world.x() + s * world.y(), -s * world.x() + c * world.y()};
  const float heading_error = std::atan2(local.y(), local.x());

  const float v_step = params.max_accel_mps2 * dt_s;
  const float w_step = params.max_rot_accel_radps2 * dt_s;
  float v_target = 0.0F;
  float w_target = 0.0F;
  float curvature = 0.0F;
  const bool rotate = std::fabs(heading_error) > params.rotate_in_place_rad;
  if (rotate) {
    // Brake to a stand and turn on the spot, shaped to stop turning at the heading.
    out.status = FollowStatus::rotating;
    const float w = std::min(params.max_turn_rate_radps,
                             braking_speed(std::fabs(heading_error), params.max_rot_accel_radps2, dt_s));
    w_target = std::copysign(w, heading_error);
  } else {
    out.status = FollowStatus::following;
    const float dist2 = local.squaredNorm();
    curvature = dist2 > 0.0F ? 2.0F * local.y() / dist2 : 0.0F;
    const float k = std::fabs(curvature);
    v_target = params.max_speed_mps;
    if (k > 0.0F) {
      v_target = std::min({v_target, params.max_turn_rate_radps / k, std::sqrt(params.max_lateral_accel_mps2 / k)});
    }
    // Stop at the edge of the goal tolerance; creep at one step's braking so it gets there.
    const float braking_distance = std::max(along, to_goal) - params.goal_tolerance_m;
    v_target = std::min(v_target, std::max(v_step, braking_speed(braking_distance, params.max_accel_mps2, dt_s)));
  }
  out.command.v_mps = std::clamp(std::clamp(v_target, current.v_mps - v_step, current.v_mps + v_step),
                                 -params.max_speed_mps, params.max_speed_mps);
  if (!rotate) w_target = curvature * std::max(out.command.v_mps, 0.0F);  // the arc at the speed commanded
  const float w_capped = std::clamp(w_target, -params.max_turn_rate_radps, params.max_turn_rate_radps);
  out.command.w_radps = std::clamp(std::clamp(w_capped, current.w_radps - w_step, current.w_radps + w_step),
                                   -params.max_turn_rate_radps, params.max_turn_rate_radps);
  return out;
}

}  // namespace fastnav::core
