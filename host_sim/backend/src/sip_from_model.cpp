#include "sip_from_model.hpp"

#include <cmath>

#include "fastnav/host_sim/protocol_units.hpp"

namespace fastnav::host_sim {

namespace {
// FLAGS bits 1-4: one per sonar array (bank of eight numbers) the robot has, while sonar is on.
constexpr unsigned kFirstSonarArrayBit = 1;
constexpr std::uint8_t kDigitalIdle = 0xFF;          // AMRISim: no input triggered, outputs high
constexpr std::uint8_t kNoTemperature = 0x81;        // -127: no temperature sensor

std::int16_t rot_vel_decidegrees(float w_radps) noexcept {
  const float d = std::round(w_radps * (1800.0F / core::kPi));
  return static_cast<std::int16_t>(std::fmax(-32768.0F, std::fmin(32767.0F, d)));
}
}  // namespace

pioneer::Sip sip_from_model(const PioneerModel& model, std::span<const SonarShot> shots,
                            const pioneer::RobotParams& params) noexcept {
  pioneer::Sip sip;
  const core::Pose2& odo = model.odometry();
  sip.moving = model.moving();
  sip.xpos = pioneer::wrap_position(position_counts(odo.position.x(), params));
  sip.ypos = pioneer::wrap_position(position_counts(odo.position.y(), params));
  sip.thpos = heading_units(odo.heading, params);
  sip.left_vel = velocity_units(model.left_wheel_mps(), params);
  sip.right_vel = velocity_units(model.right_wheel_mps(), params);
  sip.battery = battery_decivolts(model.battery_v());
  std::uint16_t stall = 0;
  if (model.left_stall()) stall |= pioneer::Sip::kLeftStall;
  if (model.right_stall()) stall |= pioneer::Sip::kRightStall;
  stall = static_cast<std::uint16_t>(stall | ((model.rear_bumpers() & 0x7FU) << 1) | ((model.front_bumpers() & 0x7FU) << 9));
  sip.stall_bumpers = stall;
  sip.control = heading_units(model.rotation_mode() == RotationMode::heading ? model.heading_setpoint_rad() : odo.heading, params);
  std::uint16_t flags = 0;
  if (model.motors_enabled()) flags |= pioneer::Sip::kMotorsEnabled;
  if (model.sonar_enabled()) {
    const std::size_t banks = (model.params().robot.sonars.count + 7U) / 8U;
    for (std::size_t b = 0; b < banks && b < 4; ++b) flags = static_cast<std::uint16_t>(flags | (1U << (kFirstSonarArrayBit + b)));
  }
  if (model.emergency_stopped()) flags |= pioneer::Sip::kEstop;
  sip.flags = flags;
  std::size_t n = 0;
  for (const SonarShot& shot : shots) {
    if (n == sip.sonars.size()) break;
    sip.sonars[n++] = pioneer::SonarField{shot.number, range_units(shot.reading.range_m, params)};
  }
  sip.sonar_count = static_cast<std::uint8_t>(n);

  sip.tail_fields = pioneer::kSipTailFieldCount;
  sip.tail.digin = kDigitalIdle;
  sip.tail.digout = kDigitalIdle;
  sip.tail.battery_x10 = sip.battery;
  sip.tail.rot_vel = rot_vel_decidegrees(model.rot_velocity_radps());
  // After FAULTFLAGS AMRISim sends lateral velocity (s16, 0 here), temperature, state of charge.
  sip.tail_extra_size = 4;
  sip.tail_extra[0] = 0;
  sip.tail_extra[1] = 0;
  sip.tail_extra[2] = kNoTemperature;
  sip.tail_extra[3] = 0;
  return sip;
}

}  // namespace fastnav::host_sim
