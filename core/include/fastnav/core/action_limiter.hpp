#pragma once
// ARIA-style safety actions on the front sonar echoes (pioneer/PROTOCOL.md, "ARIA's safety
// actions"), and the paper's sonar decision distance of its modes M1 and M2.
//  - ring_echoes: a sonar ring's readings as echo points in the robot frame;
//  - forward_speed_limit: ArActionLimiterForwards (stop / slow-down box in front);
//  - avoid_front: ArActionAvoidFront (slow down and turn away from a near obstacle);
//  - within_decision_distance: which echoes count for obstacle decisions.
// Robot frame: +x forward, +y left, metres. Pure functions, O(points); nothing allocates.
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>

#include "fastnav/core/geometry.hpp"
#include "fastnav/core/robot.hpp"
#include "fastnav/core/sonar.hpp"

namespace fastnav::core {

/// "No limit" for speeds and "nothing seen" for distances.
inline constexpr float kNoLimit = std::numeric_limits<float>::infinity();

/// The paper's sensor decision distances (beyond the robot's radius): mode M1 50 mm, M2 225 mm.
inline constexpr float kDecisionDistanceM1 = 0.050F;
inline constexpr float kDecisionDistanceM2 = 0.225F;

/// Defaults: ARIA's for the Pioneer 2DX (PROTOCOL.md); the geometry comes from the robot's body.
struct LimiterParams {
  /// The disc model of `body` (front = radius, as the planner's), the rest at ARIA's defaults.
  /// O(1).
  static LimiterParams for_body(const RobotBody& body) noexcept {
    LimiterParams p;
    p.robot_radius_m = body.radius_m;
    p.robot_width_m = body.width_m;
    p.robot_front_m = body.radius_m;
    return p;
  }
  // The robot's geometry (RobotBody): no robot has a default.
  float robot_radius_m = 0.0F;
  float robot_width_m = 0.0F;
  float robot_front_m = 0.0F;        ///< x of the robot's front (the disc's radius)
  float box_side_margin_m = 0.0F;    ///< added on each side of the box (ARIA: width ratio 1, none)
  float stop_distance_m = 0.25F;     ///< ArActionLimiterForwards, from the front
  float slow_distance_m = 1.0F;
  float slow_speed_mps = 0.2F;
  float avoid_distance_m = 0.45F;    ///< ArActionAvoidFront, beyond the robot's radius
  float avoid_speed_mps = 0.2F;
  float avoid_turn_rad = deg_to_rad(15.0F);
  float avoid_half_angle_rad = deg_to_rad(70.0F);  ///< "in front": bearing within +-70 deg (ARIA)
};

/// Up to kMaxSonars echo points in the robot frame, and the sonar each came from.
struct EchoPoints {
  static constexpr std::size_t kCapacity = kMaxSonars;
  std::array<Vec2, kCapacity> points{};
  std::array<std::uint8_t, kCapacity> sonar{};  ///< the sonar's number in its ring
  std::size_t count = 0;
  std::span<const Vec2> span() const noexcept { return {points.data(), count}; }
};

/// The echo point of every sonar that heard one: reading i is mount i, its range applied along
/// the mount's heading from the mount's pose (readings beyond the mounts, or beyond
/// kMaxSonars, are ignored). Non-echoes (max range: nothing heard) and ranges that are
/// negative or not finite give no point. The box and fan tests below keep only what lies in
/// front, so a rear ring's echoes never limit forward motion. O(readings); allocates nothing.
EchoPoints ring_echoes(std::span<const SonarMount> mounts, std::span<const SonarReading> readings) noexcept;

/// ArActionLimiterForwards' distance: the nearest echo's x minus robot_front over the echoes
/// in the box x in [0, robot_front + slow_distance], |y| <= robot_width / 2 + box_side_margin.
/// The box starts at the robot's centre, so an echo already beside or inside the front gives a
/// negative distance (stop). kNoLimit when no echo lies in the box. NaN points are skipped.
/// O(echoes.size()); allocates nothing.
float front_box_distance(std::span<const Vec2> echoes, const LimiterParams& params) noexcept;

/// The forward speed ArActionLimiterForwards allows for the box distance d:
/// d < stop: 0; stop <= d < slow: slow_speed x (d - stop) / (slow - stop); else kNoLimit.
/// O(1); allocates nothing.
float forward_speed_cap(float box_distance_m, const LimiterParams& params) noexcept;

/// The requested forward speed, limited: min(requested, forward_speed_cap(front_box_distance)).
/// Backing up (requested < 0) is never limited by the front. NaN requested gives 0.
/// O(echoes.size()); allocates nothing.
float forward_speed_limit(std::span<const Vec2> echoes, float requested_v_mps, const LimiterParams& params) noexcept;

/// Turn direction: +1 left (counter-clockwise), -1 right, 0 none.
enum class Turn : std::int8_t { right = -1, none = 0, left = 1 };

struct AvoidFront {
  bool active = false;
  float max_speed_mps = kNoLimit;  ///< forward speed cap while active
  Turn turn = Turn::none;
  float turn_rad = 0.0F;           ///< signed heading change to ask for: + left
  float distance_m = kNoLimit;     ///< nearest front echo beyond the robot's radius
};

/// ArActionAvoidFront: the nearest echo with bearing within +-avoid_half_angle, at distance
/// d = |p| - robot_radius. d <= avoid_distance: active, turn avoid_turn away from the nearer
/// side (echo on the right, y < 0: turn left; otherwise right), speed cap
/// avoid_speed x d / avoid_distance while d > avoid_distance / 2, else 0 (as ARIA).
/// `keep_turning`: the previous call's turn; while avoiding, ARIA keeps turning the same way so
/// a wall met head-on does not make it dither; pass Turn::none to choose afresh.
/// O(echoes.size()); allocates nothing.
AvoidFront avoid_front(std::span<const Vec2> echoes, const LimiterParams& params,
                       Turn keep_turning = Turn::none) noexcept;

/// The paper's sonar decision distance: an echo counts for obstacle decisions only if it lies
/// within robot_radius + decision_distance of the robot's centre (inclusive). False for NaN.
/// O(1); allocates nothing.
inline bool within_decision_distance(const Vec2& point_robot_frame, float decision_distance_m,
                                     float robot_radius_m) noexcept {
  const float reach = robot_radius_m + decision_distance_m;
  return point_robot_frame.norm() <= reach;  // NaN compares false
}

}  // namespace fastnav::core
