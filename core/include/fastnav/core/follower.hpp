#pragma once
// A pure-pursuit path follower for a differential drive (the Pioneer 2DX).
// Each call: find the robot's place on the path (forward only), pick the lookahead point on a
// circle around the robot, steer on the arc through it, and shape the speed so that the turn
// rate, the curvature, the approach to the goal and the acceleration limits all hold.
// Paths are metric waypoints, start first, typically the grid-cell centres the planner returns
// (staircase corners are fine: the lookahead circle cuts them).
// Pure math: no state beyond what the caller passes in; nothing allocates.
#include <cstddef>
#include <cstdint>
#include <span>

#include "fastnav/core/geometry.hpp"

namespace fastnav::core {

/// Defaults: ARIA's Pioneer 2DX motion limits (translational 300 mm/s^2, rotational
/// 100 deg/s^2), a slow 0.5 m/s and 100 deg/s for indoor navigation on 10 cm cells.
struct FollowerParams {
  float lookahead_m = 0.45F;           ///< lookahead distance at standstill
  float lookahead_time_s = 0.0F;       ///< adds |v| x this to the lookahead (0: fixed lookahead)
  float min_lookahead_m = 0.25F;       ///< the speed-scaled lookahead stays in [min, max]
  float max_lookahead_m = 1.0F;
  float goal_tolerance_m = 0.10F;      ///< arrived within this (Euclidean) of the last waypoint
  float rotate_in_place_rad = deg_to_rad(60.0F);  ///< heading error to the lookahead point above
                                                  ///< which the robot turns on the spot first
  float max_speed_mps = 0.5F;
  float max_turn_rate_radps = deg_to_rad(100.0F);
  float max_accel_mps2 = 0.3F;                    ///< translational, both speeding up and braking
  float max_rot_accel_radps2 = deg_to_rad(100.0F);
  float max_lateral_accel_mps2 = 0.3F;            ///< v^2 x |curvature| stays below this
  float progress_window_m = 1.0F;  ///< how far along the path past the current segment the
                                   ///< robot's place is searched: bounds the work, and a path that
                                   ///< folds back near itself cannot make progress jump ahead
};

/// A velocity: forward speed (m/s, + ahead) and turn rate (rad/s, + counter-clockwise / left).
struct Velocity {
  float v_mps = 0.0F;
  float w_radps = 0.0F;
};

enum class FollowStatus : std::uint8_t {
  following,          ///< driving along the arc to the lookahead point
  rotating,           ///< turning on the spot toward the lookahead point (heading error too large)
  arrived,            ///< within goal tolerance of the last waypoint; command is zero
  empty_path,         ///< no waypoints: stop
  single_point_path,  ///< one waypoint is no path (start == goal): stop; `distance_to_goal_m` is set
  bad_path,           ///< a waypoint is not finite: stop
  bad_pose,           ///< pose not finite: stop
  bad_velocity,       ///< current v or w not finite: stop
  bad_dt,             ///< dt not finite or <= 0: stop
  bad_params,         ///< see valid(FollowerParams): stop
};

/// Names for logs and telemetry. O(1); static strings, nothing allocated.
const char* to_string(FollowStatus s) noexcept;

/// True when every limit and distance is finite and positive (lookahead_time_s >= 0,
/// min_lookahead <= max_lookahead). O(1); allocates nothing.
bool valid(const FollowerParams& p) noexcept;

struct FollowResult {
  FollowStatus status = FollowStatus::empty_path;
  Velocity command{};              ///< zero unless following or rotating
  float distance_to_goal_m = 0.0F; ///< along the path from the robot's closest point to the goal
  float cross_track_m = 0.0F;      ///< signed distance to the path, + when the robot is left of it
  std::size_t progress = 0;        ///< segment [progress, progress + 1] holds the closest point;
                                   ///< never below the progress passed in
  Vec2 lookahead = Vec2::Zero();   ///< the point steered at (world frame)

  bool arrived() const noexcept { return status == FollowStatus::arrived; }
  /// following or rotating: the command is a real motion command.
  bool moving() const noexcept { return status == FollowStatus::following || status == FollowStatus::rotating; }
};

/// One control step. `path` holds the waypoints (world frame, metres), `progress` the value the
/// previous call returned (0 for a new path; values past the last segment are clamped),
/// `current` the robot's present velocity, `dt_s` the control period.
///
/// The command obeys, relative to `current` over `dt_s`: |v| <= max_speed, |w| <= max_turn_rate,
/// |v - current.v| <= max_accel x dt, |w - current.w| <= max_rot_accel x dt (the speed limits
/// below are targets; the acceleration limits always win). Speed targets: curvature
/// (w = v x curvature within max_turn_rate, v^2 x curvature within max_lateral_accel) and the
/// goal: v <= sqrt(2 a d') with d' = distance to goal - goal tolerance, in its exact discrete
/// form v <= -a dt + sqrt((a dt)^2 + 2 a d') so one step's braking always suffices; the target
/// never falls below a dt, so the robot creeps the last millimetres and arrives at a speed it
/// can stop from in one step. A heading error to the lookahead point above rotate_in_place
/// brakes v to zero and turns on the spot (w shaped the same way to stop at the heading).
/// On arrival and on every error status the command is zero at once (a fault stop).
///
/// Time: O(segments searched + segments to the goal) = O(path.size()). Allocates nothing.
FollowResult follow_path(const Pose2& pose, std::span<const Vec2> path, std::size_t progress,
                         const Velocity& current, float dt_s, const FollowerParams& params) noexcept;

/// follow_path with the progress kept between calls. Call reset() when the path changes.
/// Every call O(1) except step(): O(follow_path). Allocates nothing.
class PurePursuitFollower {
 public:
  explicit PurePursuitFollower(const FollowerParams& params = FollowerParams{}) noexcept : params_(params) {}

  FollowResult step(const Pose2& pose, std::span<const Vec2> path, const Velocity& current, float dt_s) noexcept {
    const FollowResult r = follow_path(pose, path, progress_, current, dt_s, params_);
    progress_ = r.progress;
    return r;
  }
  /// Starts over at the first segment (a new path).
  void reset() noexcept { progress_ = 0; }
  std::size_t progress() const noexcept { return progress_; }
  const FollowerParams& params() const noexcept { return params_; }
  void set_params(const FollowerParams& params) noexcept { params_ = params; }

 private:
  FollowerParams params_;
  std::size_t progress_ = 0;
};

}  // namespace fastnav::core
