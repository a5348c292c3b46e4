#include "fastnav/pioneer/odometry.hpp"

#include <algorithm>
#include <cmath>

namespace fastnav::pioneer {

std::int64_t OdometryUnwrapper::update(std::uint16_t counter) noexcept {
  const std::int32_t raw = counter & (kPositionModulo - 1);
  if (!started_) {
    started_ = true;
    position_ = raw >= kPositionModulo / 2 ? raw - kPositionModulo : raw;
  } else {
    std::int32_t step = (raw - last_) & (kPositionModulo - 1);  // in [0, 0x8000)
    if (step >= kPositionModulo / 2) step -= kPositionModulo;    // shortest way round
    position_ += step;
  }
  last_ = static_cast<std::uint16_t>(raw);
  return position_;
}

void SipInterpreter::reset() noexcept {
  x_.reset();
  y_.reset();
}

void SipInterpreter::apply(const Sip& sip, hal::Micros now_us, hal::RobotState& state) noexcept {
  const double mm_to_m = params_.dist_conv_mm / 1000.0;
  state.odometry.position = core::Vec2{static_cast<float>(static_cast<double>(x_.update(sip.xpos)) * mm_to_m),
                                       static_cast<float>(static_cast<double>(y_.update(sip.ypos)) * mm_to_m)};
  state.odometry.heading = core::wrap_angle(static_cast<float>(heading_to_rad(sip.thpos, params_)));
  state.left_wheel_mps = static_cast<float>(vel_to_mm_s(sip.left_vel, params_) / 1000.0);
  state.right_wheel_mps = static_cast<float>(vel_to_mm_s(sip.right_vel, params_) / 1000.0);
  state.turn_rate_radps = static_cast<float>(
      turn_rate_radps(vel_to_mm_s(sip.left_vel, params_), vel_to_mm_s(sip.right_vel, params_), params_));
  state.left_stall = (sip.stall_bumpers & Sip::kLeftStall) != 0;
  state.right_stall = (sip.stall_bumpers & Sip::kRightStall) != 0;
  state.front_bumpers = sip.front_bumpers();
  state.rear_bumpers = sip.rear_bumpers();
  state.motors_enabled = (sip.flags & Sip::kMotorsEnabled) != 0;
  state.emergency_stopped = (sip.flags & Sip::kEstop) != 0;
  state.moving = sip.moving;
  // BATTERYX10 (tail field 6) is the finer reading when the robot sends it.
  state.battery_v = sip.tail_fields >= 6 && sip.tail.battery_x10 != 0 ? sip.tail.battery_x10 / 10.0F
                                                                     : sip.battery / 10.0F;
  const core::SonarRing& ring = params_.robot.sonars;
  const std::size_t count = std::min<std::size_t>(ring.count, hal::kMaxSonars);
  state.sonar_count = static_cast<std::uint8_t>(count);
  for (auto& s : state.sonars) s.fresh = false;
  for (std::size_t i = 0; i < sip.sonar_count && i < sip.sonars.size(); ++i) {
    const SonarField& f = sip.sonars[i];
    if (f.number >= count || !ring.present[f.number]) {
      ++foreign_sonars_;  // a ring the robot does not have (a known field problem): not used
      continue;
    }
    hal::SonarSample& s = state.sonars[f.number];
    s.range_m = static_cast<float>(range_to_mm(f.range, params_) / 1000.0);
    s.stamp_us = now_us;
    s.fresh = true;
  }
  state.stamp_us = now_us;
  ++state.sequence;
}

}  // namespace fastnav::pioneer
