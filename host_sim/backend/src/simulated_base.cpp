#include "fastnav/host_sim/simulated_base.hpp"

#include <algorithm>
#include <array>

#include "fastnav/host_sim/protocol_units.hpp"
#include "sip_from_model.hpp"

namespace fastnav::host_sim {

namespace {
void copy_name(std::array<char, 32>& out, const char* text) noexcept {
  out.fill('\0');
  for (std::size_t i = 0; i + 1 < out.size() && text[i] != '\0'; ++i) out[i] = text[i];
}
}  // namespace

namespace {
ModelParams with_robot(ModelParams m, const pioneer::RobotParams& robot) noexcept {
  const ModelParams own = model_params_for(robot.robot);
  m.robot = own.robot;
  m.limits.max_speed_mps = own.limits.max_speed_mps;
  m.limits.max_turn_rate_radps = own.limits.max_turn_rate_radps;
  m.max_speed_mps = std::min(m.max_speed_mps > 0.0F ? m.max_speed_mps : own.max_speed_mps, own.max_speed_mps);
  m.max_turn_rate_radps = std::min(m.max_turn_rate_radps > 0.0F ? m.max_turn_rate_radps : own.max_turn_rate_radps, own.max_turn_rate_radps);
  return m;
}
}  // namespace

SimulatedBase::SimulatedBase(const World& world, const core::Pose2& start, const SimulatedBaseOptions& options)
    : model_(world, start, with_robot(options.model, options.robot)), options_(options) {
  options_.model = model_.params();
  if (options_.substep_us <= 0) options_.substep_us = 10 * hal::kMicrosPerMilli;
  if (options_.sip_period_us < options_.substep_us) options_.sip_period_us = options_.substep_us;
  interpreter_.set_params(options_.robot);
}

hal::BaseStatus SimulatedBase::connect(hal::Micros /*timeout_us*/) {
  connected_ = true;
  state_ = hal::RobotState{};
  interpreter_.reset();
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
  std::array<SonarShot, kRingSonars> shots{};
  const std::size_t n = model_.take_sonar(shots);
  const pioneer::Sip sent = sip_from_model(model_, std::span<const SonarShot>{shots.data(), n}, options_.robot);
  // Through the wire format and back, as a client reads it.
  const pioneer::Frame frame = pioneer::encode_sip(sent);
  pioneer::Sip sip{};
  if (frame.empty() || pioneer::decode_sip(frame.payload(), sip) != pioneer::SipError::ok) return;
  interpreter_.apply(sip, clock_.now_us(), state_);
}

hal::RobotIdentity SimulatedBase::identity() const {
  hal::RobotIdentity id;
  if (!connected_ && state_.sequence == 0) return id;
  copy_name(id.name, options_.name.c_str());
  copy_name(id.robot_class, options_.robot.robot_class.view().data());
  copy_name(id.subclass, options_.robot.subclass.view().data());
  return id;
}

void SimulatedBase::disconnect() {
  if (!connected_) return;
  model_.stop();
  model_.set_motors_enabled(false);
  connected_ = false;
}

}  // namespace fastnav::host_sim
