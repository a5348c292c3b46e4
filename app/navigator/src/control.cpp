#include "fastnav/navigator/detail/control.hpp"

#include <algorithm>
#include <cmath>

#include "fastnav/core/action_limiter.hpp"
#include "fastnav/core/follower.hpp"

namespace fastnav::nav::detail {
namespace {

// Sonar ranges older than this are not "current readings" for the limiters.
constexpr hal::Micros kCurrentReading = 500 * hal::kMicrosPerMilli;

core::FollowerParams follower_params(const Profile& p) {
  core::FollowerParams f;
  f.lookahead_m = p.lookahead_m;
  f.goal_tolerance_m = p.goal_tolerance_m;
  f.max_speed_mps = p.max_speed_mps;
  f.max_turn_rate_radps = core::deg_to_rad(p.max_turn_rate_deg_s);
  f.max_accel_mps2 = p.accel_mps2;
  f.max_rot_accel_radps2 = core::deg_to_rad(p.rot_accel_deg_s2);
  return f;
}

core::LimiterParams limiter_params(const Profile& p, const core::RobotBody& body) {
  core::LimiterParams l = core::LimiterParams::for_body(body);  // the disc model, as the planner's
  l.stop_distance_m = p.stop_distance_m;
  l.slow_distance_m = p.slow_distance_m;
  l.slow_speed_mps = p.slow_speed_mps;
  l.avoid_distance_m = p.avoid_distance_m;
  l.avoid_speed_mps = p.avoid_speed_mps;
  l.avoid_turn_rad = core::deg_to_rad(p.avoid_turn_deg);
  return l;
}

}  // namespace

Control::Control(const Profile& profile, const core::RobotDescription& robot) : profile_(profile), robot_(robot) {}

void Control::reset_path() { progress_ = 0; }

Command Control::follow(const core::Pose2& pose, std::span<const core::Vec2> path, const hal::RobotState& state,
                        float dt_s, bool starting) {
  const core::Velocity current{0.5F * (state.left_wheel_mps + state.right_wheel_mps),
                               state.turn_rate_radps};
  core::FollowerParams params = follower_params(profile_);
  if (starting) params.rotate_in_place_rad = std::min(params.rotate_in_place_rad, core::deg_to_rad(profile_.start_align_deg));
  const core::FollowResult r = core::follow_path(pose, path, progress_, current, dt_s, params);
  progress_ = r.progress;
  return Command{r.command.v_mps, r.command.w_radps, r.arrived(), r.distance_to_goal_m};
}

Command Control::limit(const Command& wanted, const hal::RobotState& state, hal::Micros now_us,
                       float distance_to_goal_m) {
  if (!profile_.action_limiters) return wanted;
  std::array<core::SonarReading, core::kMaxSonars> readings{};
  const core::SonarRing& ring = robot_.sonars;
  const std::size_t n = std::min<std::size_t>(state.sonar_count, ring.count);
  for (std::size_t i = 0; i < n; ++i) {
    const hal::SonarSample& s = state.sonars[i];
    const bool current = ring.present[i] && s.stamp_us >= 0 && now_us - s.stamp_us <= kCurrentReading;
    readings[i] = core::SonarReading{s.range_m, current && s.range_m < profile_.echo_below_m()};
  }
  const core::EchoPoints echoes = core::ring_echoes(ring.mounts(), std::span<const core::SonarReading>{readings.data(), n});
  core::LimiterParams params = limiter_params(profile_, robot_.body);
  if (distance_to_goal_m < params.slow_distance_m)
    params.stop_distance_m = std::min(params.stop_distance_m, std::max(0.05F, 0.5F * distance_to_goal_m));
  Command out = wanted;
  out.v_mps = core::forward_speed_limit(echoes.span(), wanted.v_mps, params);
  if (!profile_.avoid_front) return out;
  const core::AvoidFront avoid = core::avoid_front(echoes.span(), params, static_cast<core::Turn>(avoid_turn_));
  avoid_turn_ = static_cast<std::int8_t>(avoid.active ? avoid.turn : core::Turn::none);
  if (avoid.active) {
    out.v_mps = std::min(out.v_mps, avoid.max_speed_mps);
    // ARIA asks for a 15 degree heading change each cycle; here it is a turn-rate bias of 15
    // degrees per second, so the planner's path, not the reflex, does most of the steering.
    const float max_w = core::deg_to_rad(profile_.max_turn_rate_deg_s);
    out.w_radps = std::clamp(out.w_radps + avoid.turn_rad, -max_w, max_w);
  }
  return out;
}

}  // namespace fastnav::nav::detail
