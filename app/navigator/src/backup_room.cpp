#include "backup_room.hpp"

#include <algorithm>
#include <cmath>

#include "fastnav/core/cost.hpp"

namespace fastnav::nav::detail {

namespace {

/// Whether the known map has no wall within the robot's radius plus the monitor's margin of
/// `at`. O((r / resolution)^2).
bool known_disc_free(const Cycle& cycle, const core::Vec2& at) {
  const core::GridFrame& f = cycle.frame;
  const float r = cycle.robot.body.radius_m + cycle.profile.monitor_margin_m;
  const core::CellXY lo = f.cell_of(at - core::Vec2{r, r}), hi = f.cell_of(at + core::Vec2{r, r});
  for (std::int32_t y = lo.y; y <= hi.y; ++y)
    for (std::int32_t x = lo.x; x <= hi.x; ++x) {
      const core::Vec2 c = f.center_of({x, y});
      const core::Vec2 near{std::clamp(at.x(), c.x() - 0.5F * f.resolution_m, c.x() + 0.5F * f.resolution_m),
                            std::clamp(at.y(), c.y() - 0.5F * f.resolution_m, c.y() + 0.5F * f.resolution_m)};
      if ((near - at).norm() <= r && cycle.known_map.at({x, y}) == core::cost::lethal) return false;
    }
  return true;
}

}  // namespace

float rear_free_m(const Cycle& cycle) {
  const core::SonarRing& ring = cycle.robot.sonars;
  const core::RobotBody& body = cycle.robot.body;
  const Profile& p = cycle.profile;
  const float half_width = 0.5F * body.width_m + p.monitor_margin_m;
  float free = p.sonar_max_range_m;
  bool heard = false;
  for (std::size_t i = 0; i < ring.count && i < cycle.state.sonar_count; ++i) {
    const core::SonarMount& m = ring.units[i];
    const hal::SonarSample& s = cycle.state.sonars[i];
    if (!ring.present[i] || std::fabs(m.heading_rad) <= core::deg_to_rad(91.0F)) continue;
    if (s.stamp_us < 0 || cycle.now() - s.stamp_us > kRearReadingAge) continue;
    heard = true;
    if (!(s.range_m < p.echo_below_m())) continue;  // nothing heard
    // An echo in the corridor the body sweeps backing up limits the way back.
    const core::Vec2 at = core::apply(m.pose(), core::Vec2{s.range_m, 0.0F});
    if (std::fabs(at.y()) <= half_width && at.x() < 0.0F)
      free = std::min(free, -at.x() - body.length_rear_m - p.monitor_margin_m);
  }
  return heard ? std::max(0.0F, free) : 0.0F;
}

float safe_backup_m(const Cycle& cycle) {
  const core::Pose2& pose = cycle.pose;
  const core::Vec2 back = -core::direction(pose.heading);
  const float step = cycle.frame.resolution_m * 0.5F;
  // With rear sonars, what they hear now bounds the way back (whatever the decision distance
  // let into the map); without, only ground the robot has just covered is known to be free.
  const bool rear_seen = cycle.robot.sonars.has_rear();
  const float rear_free = rear_seen ? rear_free_m(cycle) : 0.0F;
  // At the start there is no covered ground: the known map's free room is what there is.
  const bool at_start = cycle.starting();
  const std::span<const core::Vec2> trajectory = cycle.trajectory;
  float safe = 0.0F;
  for (float d = step; d <= cycle.profile.backup_distance_m + 1e-4F; d += step) {
    const core::Vec2 at = pose.position + d * back;
    if (cycle.costmap.at(cycle.frame.cell_of(at)) >= core::cost::inscribed) break;
    if (rear_seen) {
      if (d > rear_free) break;
      safe = d;
      continue;
    }
    if (at_start) {
      if (!known_disc_free(cycle, at)) break;
      safe = d;
      continue;
    }
    bool travelled = false;
    for (std::size_t i = 1; i < trajectory.size() && !travelled; ++i)
      travelled = (core::closest_on_segment(trajectory[i - 1], trajectory[i], at) - at).norm() <= kRetraceToleranceM;
    if (!travelled) break;
    safe = d;
  }
  return safe;
}

}  // namespace fastnav::nav::detail
