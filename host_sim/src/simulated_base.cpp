#include "fastnav/host_sim/simulated_base.hpp"

#include <algorithm>
#include <array>

#include "fastnav/host_sim/protocol_units.hpp"

namespace fastnav::host_sim {

namespace {
void copy_name(std::array<char, 32>& out, const char* text) noexcept {
  out.fill('\0');
  for (std::size_t i = 0; i + 1 < out.size() && text[i] != '\0'; ++i) out[i] = text[i];
}
}  // namespace

SimulatedBase::SimulatedBase(const World& world, const core::Pose2& start, const SimulatedBaseOptions& options)
    : model_(world, start, options.model), options_(options) {
  if (options_.substep_us <= 0) options_.substep_us = 10 * hal::kMicrosPerMilli;
  if (options_.sip_period_us < options_.substep_us) options_.sip_period_us = options_.substep_us;
  state_.sonar_count = static_cast<std::uint8_t>(kRingSonars);
}

hal::BaseStatus SimulatedBase::connect(hal::Micros /*timeout_us*/) {
  connected_ = true;
  state_.sequence = 0;
  last_command_us_ = clock_.now_us();
  watchdog_tripped_ = false;
  model_.set_motors_enabled(true);  // as ARIA's handshake does: OPEN ... ENABLE 1
  return hal::BaseStatus::ok;
}

hal::BaseStatus SimulatedBase::enable_motors(bool on) {
  if (!connected_) return hal::BaseStatus::not_connected;
  model_.set_motors_enabled(on);
  return hal::BaseStatus::ok;
}

hal::BaseStatus SimulatedBase::set_velocity(float v_mps, float w_radps) {
  if (!connected_) return hal::BaseStatus::not_connected;
  model_.command_velocity(v_mps);
  model_.command_rot_velocity(w_radps);
  last_command_us_ = clock_.now_us();
  watchdog_tripped_ = false;
  return hal::BaseStatus::ok;
}

hal::BaseStatus SimulatedBase::stop() {
  if (!connected_) return hal::BaseStatus::not_connected;
  model_.stop();
  last_command_us_ = clock_.now_us();
  watchdog_tripped_ = false;
  return hal::BaseStatus::ok;
}

hal::BaseStatus SimulatedBase::emergency_stop() {
  if (!connected_) return hal::BaseStatus::not_connected;
  model_.emergency_stop();
  model_.set_motors_enabled(false);
  return hal::BaseStatus::ok;
}

void SimulatedBase::check_command_watchdog() noexcept {
  if (watchdog_tripped_ || clock_.now_us() - last_command_us_ < options_.command_timeout_us) return;
  watchdog_tripped_ = true;
  // Only a robot that was told to move needs stopping; an idle one is not a trip.
  if (model_.moving() || model_.velocity_setpoint_mps() != 0.0F || model_.rotation_mode() == RotationMode::heading) {
    model_.stop();
    ++watchdog_trips_;
  }
}

hal::BaseStatus SimulatedBase::poll(hal::RobotState& state, hal::Micros /*wait_us*/) {
  if (!connected_) return hal::BaseStatus::not_connected;
  const hal::Micros end = clock_.now_us() + options_.sip_period_us;
  while (model_.time_us() + options_.substep_us <= end) {
    model_.step(options_.substep_us);
    clock_.advance_to(model_.time_us());
    check_command_watchdog();
  }
  clock_.advance_to(end);
  publish();
  state = state_;
  return hal::BaseStatus::ok;
}

void SimulatedBase::publish() noexcept {
  const hal::Micros now = clock_.now_us();
  hal::RobotState& s = state_;
  s.stamp_us = now;
  ++s.sequence;
  const core::Pose2& odo = model_.odometry();
  s.odometry.position = {quantised_position_m(odo.position.x()), quantised_position_m(odo.position.y())};
  s.odometry.heading = core::wrap_angle(quantised_heading_rad(odo.heading));
  s.left_wheel_mps = quantised_velocity_mps(model_.left_wheel_mps());
  s.right_wheel_mps = quantised_velocity_mps(model_.right_wheel_mps());
  for (hal::SonarSample& sample : s.sonars) sample.fresh = false;
  std::array<SonarShot, kRingSonars> shots{};
  const std::size_t n = model_.take_sonar(shots);
  for (std::size_t i = 0; i < n; ++i) {
    hal::SonarSample& sample = s.sonars[shots[i].number];
    sample.range_m = quantised_range_m(shots[i].reading.range_m);
    sample.stamp_us = now;
    sample.fresh = true;
  }
  s.sonar_count = static_cast<std::uint8_t>(kRingSonars);
  s.left_stall = model_.left_stall();
  s.right_stall = model_.right_stall();
  s.front_bumpers = model_.front_bumpers();
  s.rear_bumpers = model_.rear_bumpers();
  s.motors_enabled = model_.motors_enabled();
  s.emergency_stopped = model_.emergency_stopped();
  s.battery_v = static_cast<float>(battery_decivolts(model_.battery_v())) / 10.0F;
  s.moving = model_.moving();
}

hal::RobotIdentity SimulatedBase::identity() const {
  hal::RobotIdentity id;
  if (!connected_ && state_.sequence == 0) return id;
  copy_name(id.name, options_.name.c_str());
  copy_name(id.robot_class, "Pioneer");
  copy_name(id.subclass, "p2dx");
  return id;
}

void SimulatedBase::disconnect() {
  if (!connected_) return;
  model_.stop();
  model_.set_motors_enabled(false);
  connected_ = false;
}

}  // namespace fastnav::host_sim
