#include "fastnav/navigator/detail/pose_belief.hpp"

#include <algorithm>
#include <array>

#include "fastnav/navigator/storage.hpp"

namespace fastnav::nav::detail {

namespace {
constexpr std::uint64_t kParticleSeed = 0x6C6F63616CULL;  // the same cloud every run of a set-up
}

BeliefStart PoseBelief::reset(const core::GridView& known, const core::GridFrame& frame, const core::Pose2& start,
                              const Profile& profile, const core::RobotDescription& robot) noexcept {
  profile_ = &profile;
  start_ = start;
  frame_ = frame;
  dead_reckoned_ = start;
  estimate_ = core::PoseEstimate{start, 0.0F, 0.0F};
  started_ = false;
  jumped_ = false;
  localizing_ = profile.localization;
  if (!localizing_) return BeliefStart::ok;
  if (mem_.field == nullptr || mem_.localizer == nullptr) return BeliefStart::no_localizer;
  if (!mem_.field->build(known, frame)) return BeliefStart::field_refused;
  core::LocalizerParams params = profile.localizer;
  params.max_range_m = std::min(params.max_range_m, profile.echo_below_m());
  params.arc_half_angle_rad = core::deg_to_rad(profile.sonar_half_angle_deg);
  params.body_clearance_m = std::min(params.body_clearance_m, robot.body.radius_m);
  mem_.localizer->start(start, profile.start_sigma_m, core::deg_to_rad(profile.start_sigma_deg), params, kParticleSeed);
  estimate_ = mem_.localizer->estimate();
  return BeliefStart::ok;
}

void PoseBelief::update(const hal::RobotState& state, const core::SonarRing& ring, const SensedMap& sensed) noexcept {
  jumped_ = false;
  jump_m_ = 0.0F;
  if (!started_) {
    origin_odometry_ = state.odometry;  // the robot stands at the start now
    last_odometry_ = state.odometry;
    started_ = true;
  }
  dead_reckoned_ = core::compose(start_, core::relative(origin_odometry_, state.odometry));
  const core::Pose2 delta = core::relative(last_odometry_, state.odometry);
  last_odometry_ = state.odometry;
  if (!localizing_) return;
  const core::Pose2 predicted = core::compose(estimate_.pose, delta);
  core::LocalizerBase& filter = *mem_.localizer;
  filter.predict(delta);
  std::array<core::RangeBeam, core::kMaxSonars> beams{};
  std::size_t n = 0;
  const std::size_t count = std::min<std::size_t>(state.sonar_count, ring.count);
  for (std::size_t i = 0; i < count; ++i) {
    const hal::SonarSample& s = state.sonars[i];
    if (!s.fresh || !ring.present[i]) continue;
    // An echo from where the sonars found an obstacle the known map lacks says nothing of the
    // pose in the map.
    const core::Pose2 sensor = core::compose(estimate_.pose, ring.units[i].pose());
    const core::Vec2 end_m = sensor.position + s.range_m * core::direction(sensor.heading);
    const core::CellXY end = frame_.cell_of(end_m);
    if (mem_.occupancy.state(end) == core::CellState::occupied && !mem_.field->lethal(end)) continue;
    if (profile_->localizer_skips_doubt_zones && sensed.in_doubt(end_m, SensedMap::kNoRange) && mem_.field->distance_m(end_m) > profile_->known_echo_tolerance_m) continue;
    beams[n++] = core::RangeBeam{ring.units[i].pose(), s.range_m};
  }
  (void)filter.correct(std::span<const core::RangeBeam>(beams.data(), n), *mem_.field);
  estimate_ = filter.estimate();
  jump_m_ = (estimate_.pose.position - predicted.position).norm();
  jumped_ = jump_m_ > profile_->relocalize_jump_m;
}

}  // namespace fastnav::nav::detail
