#pragma once
// The model's SI values as they go on the wire, in the units of the robot's own parameters
// (pioneer/robot_params.hpp): what the emulator's SIPs and the in-process backend both send,
// so both report the same numbers. All pure and O(1).
#include <cstdint>

#include "fastnav/pioneer/robot_params.hpp"

namespace fastnav::host_sim {

/// Metres to odometry counter units (DistConvFactor), rounded, not wrapped.
inline std::int32_t position_counts(float metres, const pioneer::RobotParams& p) noexcept {
  return pioneer::mm_to_counts(static_cast<double>(metres) * 1000.0, p);
}
/// Radians to THPOS units.
inline std::int16_t heading_units(float rad, const pioneer::RobotParams& p) noexcept {
  return pioneer::rad_to_heading(static_cast<double>(rad), p);
}
/// m/s to wheel velocity units (VelConvFactor mm/s).
inline std::int16_t velocity_units(float mps, const pioneer::RobotParams& p) noexcept {
  return pioneer::mm_s_to_vel(static_cast<double>(mps) * 1000.0, p);
}
/// Metres to sonar RANGE units (RangeConvFactor).
inline std::uint16_t range_units(float metres, const pioneer::RobotParams& p) noexcept {
  return pioneer::mm_to_range(static_cast<double>(metres) * 1000.0, p);
}
/// Volts to tenths of a volt, saturated to 0..255.
inline std::uint8_t battery_decivolts(float volts) noexcept {
  const float d = volts * 10.0F + 0.5F;
  if (!(d > 0.0F)) return 0;
  return d >= 255.0F ? std::uint8_t{255} : static_cast<std::uint8_t>(d);
}

}  // namespace fastnav::host_sim
