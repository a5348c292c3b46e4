#include "fastnav/navigator/detail/sensed_map.hpp"

#include <algorithm>
#include <cmath>

#include "fastnav/core/sonar.hpp"

namespace fastnav::nav::detail {

bool SensedMap::reset(const core::GridView& known, const core::GridFrame& frame, const core::CostmapParams& costs,
                      const Profile& profile) {
  profile_ = &profile;
  frame_ = frame;
  known_ = known;
  mem_.occupancy.reset(known.width, known.height);
  mem_.occupancy.set_model(profile.sonar_model);
  if (mem_.costmap.reset(known, frame, costs) != core::CostmapStatus::ok) return false;
  pending_ = empty_list(mem_.pending);
  pending_.overflow = true;  // the first plan starts from scratch
  contact_count_ = 0;
  doubt_count_ = 0;
  stuck_count_ = stuck_next_ = 0;
  return true;
}

core::CellSpan SensedMap::fold(const core::CellSpan& occupancy_changes) {
  core::CellSpan costs = empty_list(mem_.cost_changes);
  if (occupancy_changes.size == 0 && !occupancy_changes.overflow) return costs;
  mem_.costmap.update(mem_.occupancy, occupancy_changes, costs);
  for (std::uint32_t i = 0; i < costs.size; ++i) pending_.push(costs.data[i]);
  if (costs.overflow) pending_.overflow = true;
  return costs;
}

core::CellSpan SensedMap::sense(const core::Pose2& pose, const hal::RobotState& state, const core::RobotDescription& robot) {
  const Profile& p = *profile_;
  core::SonarParams sonar;
  sonar.max_range_m = p.sonar_max_range_m;
  sonar.half_angle_rad = core::deg_to_rad(p.sonar_half_angle_deg);
  core::CellSpan occ = empty_list(mem_.occupancy_changes);
  const core::SonarRing& ring = robot.sonars;
  const std::size_t n = std::min<std::size_t>(state.sonar_count, ring.count);
  for (std::size_t i = 0; i < n; ++i) {
    const hal::SonarSample& sample = state.sonars[i];
    if (!sample.fresh || !ring.present[i]) continue;
    const core::Pose2 sensor = core::compose(pose, ring.units[i].pose());
    core::SonarReading reading{sample.range_m, sample.range_m < p.echo_below_m()};
    core::SonarParams cone = sonar;
    if (reading.echo) {
      const core::Vec2 point = sensor.position + sample.range_m * core::direction(sensor.heading);
      // Beyond the decision distance an echo is not acted on: it only clears the way to it
      // (a no-echo reading whose range ends just before the echo).
      if ((point - pose.position).norm() > robot.body.radius_m + p.decision_distance_m || in_doubt(point, sample.range_m)) {
        reading.echo = false;
        cone.max_range_m = std::max(0.0F, sample.range_m - frame_.resolution_m);
      }
    }
    // An echo the known map alone explains (a known wall in the cone at about its range) is
    // that wall: it clears the way to it but marks nothing. Seen obliquely, a wall's echo comes
    // from the cone's edge while the arc lies in the free space before the wall, where its
    // marks would inflate over a goal or a doorway beside the wall (issue 15: seeds 1594, 1838).
    if (reading.echo && explained_by_known(sensor, sample.range_m, cone)) {
      reading.echo = false;
      cone.max_range_m = std::max(0.0F, sample.range_m - frame_.resolution_m);
    }
    core::InverseSonarModel model = p.sonar_model;
    if (reading.echo && sample.range_m < p.near_echo_m) model.hit_fraction = p.near_hit_fraction;
    if (sample.range_m >= p.echo_below_m()) model.miss = p.no_echo_miss;
    mem_.occupancy.set_model(model);
    mem_.occupancy.integrate(frame_, sensor, reading, cone, occ);
  }
  keep_stuck(occ);
  // Where the robot stands is free by definition: an echo inside its own footprint (a sonar
  // too close to a wall to measure, a cone that grazes the body) must not close its start.
  // Cells whose centre lies under the body: what the robot touches has its face outside it.
  // (A bumper's contact cells lie beyond the body's edge: untouched.)
  mem_.occupancy.forget_disc(frame_, pose.position, robot.body.radius_m, occ);
  return fold(occ);
}

bool SensedMap::explained_by_known(const core::Pose2& sensor, float range_m, const core::SonarParams& sonar) const {
  const float tolerance = profile_->known_echo_tolerance_m;
  if (!(tolerance > 0.0F)) return false;
  core::SonarParams cast = sonar;
  cast.max_range_m = std::min(sonar.max_range_m, range_m + tolerance + frame_.resolution_m);
  const core::SonarReading expected = core::cast_sonar(known_, frame_, sensor, cast);
  return expected.echo && std::fabs(expected.range_m - range_m) <= tolerance;
}

void SensedMap::keep_contact(core::CellXY c) noexcept {
  const std::span<const core::CellXY> kept = mem_.contacts.first(contact_count_);
  const bool known = std::any_of(kept.begin(), kept.end(), [&](core::CellXY k) { return k.x == c.x && k.y == c.y; });
  if (!known && contact_count_ < mem_.contacts.size()) mem_.contacts[contact_count_++] = c;
}

void SensedMap::mark_contact(const core::Pose2& pose, const hal::RobotState& state, float radius_m) {
  // The contact lies on the bumper side, at the robot's edge: mark the cells there.
  core::CellSpan occ = empty_list(mem_.occupancy_changes);
  const bool front = state.front_bumpers != 0 || (state.rear_bumpers == 0 && state.left_wheel_mps + state.right_wheel_mps >= 0.0F);
  // The bumper ring spans +-90 degrees; mark the arc in front of the pressed side, one cell
  // deep past the robot's edge (the obstacle's face).
  for (int k = -4; k <= 4; ++k) {
    const float a = pose.heading + (front ? 0.0F : core::kPi) + core::deg_to_rad(15.0F * static_cast<float>(k));
    for (const float depth : {0.04F, 0.12F}) {
      const core::Vec2 at = pose.position + (radius_m + depth) * core::direction(a);
      const core::CellXY c = frame_.cell_of(at);
      mem_.occupancy.mark_occupied(c, occ);
      keep_contact(c);
    }
  }
  (void)fold(occ);
}

void SensedMap::mark_stuck(const core::Vec2& position, const core::Vec2& towards, float radius_m) {
  const core::Vec2 d = towards - position;
  if (!(d.squaredNorm() > 1e-6F)) return;
  const float heading = std::atan2(d.y(), d.x());
  core::CellSpan occ = empty_list(mem_.occupancy_changes);
  for (int k = -2; k <= 2; ++k) {
    const float a = heading + core::deg_to_rad(15.0F * static_cast<float>(k));
    for (const float depth : {0.04F, 0.12F}) {
      const core::CellXY c = frame_.cell_of(position + (radius_m + depth) * core::direction(a));
      if (!mem_.occupancy.mark_occupied(c, occ)) continue;
      stuck_[stuck_next_] = c;
      stuck_next_ = (stuck_next_ + 1) % stuck_.size();
      stuck_count_ = std::min(stuck_count_ + 1, stuck_.size());
    }
  }
  (void)fold(occ);
}

void SensedMap::keep_stuck(core::CellSpan& occ) noexcept {
  for (const core::CellXY c : std::span<const core::CellXY>(stuck_).first(stuck_count_)) (void)mem_.occupancy.mark_occupied(c, occ);
}

bool SensedMap::forget_stuck() {
  const bool any = stuck_count_ > 0;
  core::CellSpan occ = empty_list(mem_.occupancy_changes);
  for (const core::CellXY c : std::span<const core::CellXY>(stuck_).first(stuck_count_))
    (void)mem_.occupancy.forget_disc(frame_, frame_.center_of(c), 0.25F * frame_.resolution_m, occ);
  stuck_count_ = stuck_next_ = 0;
  (void)fold(occ);
  return any;
}

void SensedMap::forget_around(const core::Vec2& centre, float radius_m) {
  core::CellSpan occ = empty_list(mem_.occupancy_changes);
  mem_.occupancy.forget_disc(frame_, centre, radius_m, occ);
  // What a bumper touched is no sonar's guess: it stays (a cell marked twice changes once).
  for (const core::CellXY c : mem_.contacts.first(contact_count_)) mem_.occupancy.mark_occupied(c, occ);
  keep_stuck(occ);  // nor what the robot could not pass
  (void)fold(occ);
}

bool SensedMap::in_doubt(const core::Vec2& point, float range_m) const {
  if (range_m <= profile_->closer_look_range_m) return false;
  const auto zones = std::span<const DoubtZone>(doubt_zones_).first(doubt_count_);
  return std::any_of(zones.begin(), zones.end(), [&](const DoubtZone& z) {
    return (point - z.centre).squaredNorm() <= z.radius_m * z.radius_m;
  });
}

}  // namespace fastnav::nav::detail
