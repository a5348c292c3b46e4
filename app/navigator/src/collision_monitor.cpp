#include "collision_monitor.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "fastnav/core/action_limiter.hpp"
#include "fastnav/core/swept_disc.hpp"

namespace fastnav::nav::detail {
namespace {

// The echoes of the last monitor_echo_age_s in the robot's frame now, three points each (the
// axis and +-monitor_echo_arc_deg), moved back by the present motion (v, w) held over the
// echo's age, as the robot has moved since it was heard.
struct EchoArcs {  // three points an echo: its arc's ends and middle
  std::array<core::Vec2, 3 * core::kMaxSonars> points{};
  std::size_t count = 0;
  std::span<const core::Vec2> span() const noexcept { return {points.data(), count}; }
};

EchoArcs recent_echoes(const Cycle& cycle) {
  const Profile& p = cycle.profile;
  const core::SonarRing& ring = cycle.robot.sonars;
  const hal::RobotState& state = cycle.state;
  const std::size_t n = std::min<std::size_t>(state.sonar_count, ring.count);
  std::array<core::SonarReading, core::kMaxSonars> readings{};
  const auto max_age_us = static_cast<hal::Micros>(p.monitor_echo_age_s * 1e6F);
  for (std::size_t i = 0; i < n; ++i) {
    const hal::SonarSample& s = state.sonars[i];
    const bool recent = ring.present[i] && s.stamp_us >= 0 && cycle.now() - s.stamp_us <= max_age_us;
    readings[i] = core::SonarReading{s.range_m, recent && s.range_m < p.echo_below_m()};
  }
  const core::EchoPoints axis = core::ring_echoes(ring.mounts(), std::span<const core::SonarReading>{readings.data(), n});
  const float v = 0.5F * (state.left_wheel_mps + state.right_wheel_mps);
  const float w = state.turn_rate_radps;
  const float half = core::deg_to_rad(p.monitor_echo_arc_deg);
  EchoArcs echoes;
  for (std::size_t k = 0; k < axis.count; ++k) {
    const std::uint8_t i = axis.sonar[k];
    const float age = 1e-6F * static_cast<float>(cycle.now() - state.sonars[i].stamp_us);
    const float turned = w * age;
    const core::Pose2 moved{v * age * core::direction(0.5F * turned), turned};
    const core::Pose2 sensor = ring.units[i].pose();
    for (const float a : {-half, 0.0F, half}) {
      const core::Vec2 at = sensor.position + state.sonars[i].range_m * core::direction(sensor.heading + a);
      echoes.points[echoes.count++] = core::relative(moved, core::Pose2{at, 0.0F}).position;
    }
  }
  return echoes;
}

// The cells within kSuspectReachM of the robot the sonars have some evidence of (log-odds at or
// above the profile's threshold) that are not yet occupied, away from the known map's
// obstacles; ring by ring outwards, so that the nearest are kept when there are more than fit.
// The reach: the disc's radius, its margin and the braking distance from full speed (0.4 m/s
// brakes in 0.35 m) with room to spare.
constexpr float kSuspectReachM = 0.8F;
constexpr std::size_t kMaxSuspects = 64;

struct Suspects {
  std::array<core::CellXY, kMaxSuspects> cells{};
  std::size_t count = 0;
  std::span<const core::CellXY> span() const noexcept { return {cells.data(), count}; }
};

Suspects suspect_cells(const Cycle& cycle) {
  Suspects out;
  const int threshold = cycle.profile.monitor_suspect_log_odds;
  if (cycle.occupancy == nullptr || threshold <= 0) return out;
  const core::OccupancyGridBase& occ = *cycle.occupancy;
  const core::CellXY c = cycle.frame.cell_of(cycle.pose.position);
  auto consider = [&](core::CellXY q) {
    if (out.count == out.cells.size() || occ.log_odds(q) < threshold || occ.state(q) == core::CellState::occupied) return;
    for (std::int32_t ky = -1; ky <= 1; ++ky)
      for (std::int32_t kx = -1; kx <= 1; ++kx)
        if (cycle.known_map.at(core::CellXY{q.x + kx, q.y + ky}) == core::cost::lethal) return;
    out.cells[out.count++] = q;
  };
  const auto reach = static_cast<std::int32_t>(std::ceil(kSuspectReachM / cycle.frame.resolution_m));
  consider(c);
  for (std::int32_t k = 1; k <= reach; ++k) {
    for (std::int32_t d = -k; d <= k; ++d) {
      consider({c.x + d, c.y - k});
      consider({c.x + d, c.y + k});
    }
    for (std::int32_t d = -k + 1; d <= k - 1; ++d) {
      consider({c.x - k, c.y + d});
      consider({c.x + k, c.y + d});
    }
  }
  return out;
}

}  // namespace

Motion monitored(const Cycle& cycle, float v, float w, bool may_creep, bool* held) {
  const Profile& p = cycle.profile;
  if (held != nullptr) *held = false;
  if (!p.collision_monitor) return {v, w};
  core::SweptDiscParams params = core::SweptDiscParams::for_body(cycle.robot.body);
  params.margin_m = p.monitor_margin_m;
  params.decel_mps2 = p.accel_mps2;
  // The wheels still carry the speed they have: a new turn rate swings that motion, so the
  // arc is checked at the larger of the wanted and the present speed.
  const hal::RobotState& state = cycle.state;
  const float v_now = 0.5F * (state.left_wheel_mps + state.right_wheel_mps);
  const float v_check = std::fabs(v_now) > std::fabs(v) ? v_now : v;
  const EchoArcs echoes = p.monitor_echoes ? recent_echoes(cycle) : EchoArcs{};
  const Suspects suspects = suspect_cells(cycle);
  core::SweptDiscParams suspect_zone = params;
  suspect_zone.margin_m = p.monitor_suspect_margin_m;
  auto free_within = [&](float turn, const core::SweptDiscParams& zone) {
    return std::min({core::free_travel_m(cycle.costmap, cycle.frame, cycle.pose, v_check, turn, zone),
                     core::free_travel_among_m(echoes.span(), v_check, turn, params),
                     core::free_travel_among_cells_m(suspects.span(), cycle.frame, cycle.pose, v_check, turn, suspect_zone)});
  };
  auto free_with = [&](float turn) { return free_within(turn, params); };
  Motion out{v, w};
  float free = free_with(w);
  // Braking from the present speed needs this much room: if the wanted turn leaves less, keep
  // the turn that leaves the most (straight on, or the present turn rate).
  const float braking = std::fabs(v_now) * params.latency_s + v_now * v_now / (2.0F * params.decel_mps2);
  if (free < braking + params.step_m) {
    const float w_now = state.turn_rate_radps;
    for (const float turn : {w_now, 0.0F, 0.5F * w}) {
      const float f = free_with(turn);
      if (f > free) {
        free = f;
        out.w_radps = turn;
      }
    }
  }
  float cap = core::stoppable_speed(free, params);
  if (held != nullptr) *held = std::fabs(v) > kHeldSpeedMps && cap <= kHeldSpeedMps;
  if (may_creep && cap < p.monitor_creep_mps && p.monitor_stop_margin_m < params.margin_m) {
    core::SweptDiscParams stop_zone = params;
    stop_zone.margin_m = p.monitor_stop_margin_m;
    cap = std::max(cap, std::min(p.monitor_creep_mps, core::stoppable_speed(free_within(out.w_radps, stop_zone), stop_zone)));
  }
  if (p.band_speed_mps > 0.0F) {
    const core::CellXY at = cycle.frame.cell_of(cycle.pose.position);
    // The band's level or above: in the band, the inscribed zone, unknown or as costly terrain.
    if (cycle.costmap.contains(at) && cycle.costmap.at(at) >= p.costmap.inflated_level) cap = std::min(cap, p.band_speed_mps);
  }
  out.v_mps = v >= 0.0F ? std::min(v, cap) : std::max(v, -cap);
  return out;
}

}  // namespace fastnav::nav::detail
