#pragma once
// The model's SI values as they appear on the wire (pioneer/p2dx.hpp units), and back: what
// a client sees after the protocol has rounded them. Shared by the emulator's SIPs and the
// in-process backend, so both report the same numbers. All pure and O(1).
#include <cstdint>

#include "fastnav/pioneer/p2dx.hpp"

namespace fastnav::host_sim {

/// Metres to odometry counter units (DistConvFactor), rounded, not wrapped.
inline std::int32_t position_counts(float metres) noexcept {
  return pioneer::mm_to_counts(static_cast<double>(metres) * 1000.0);
}
/// Metres as the client reads them back from the counters.
inline float quantised_position_m(float metres) noexcept {
  return static_cast<float>(pioneer::counts_to_mm(position_counts(metres)) / 1000.0);
}
/// Radians to THPOS units (-2048..2047).
inline std::int16_t heading_units(float rad) noexcept { return pioneer::rad_to_heading(static_cast<double>(rad)); }
inline float quantised_heading_rad(float rad) noexcept {
  return static_cast<float>(pioneer::heading_to_rad(heading_units(rad)));
}
/// m/s to wheel velocity units (VelConvFactor mm/s).
inline std::int16_t velocity_units(float mps) noexcept { return pioneer::mm_s_to_vel(static_cast<double>(mps) * 1000.0); }
inline float quantised_velocity_mps(float mps) noexcept {
  return static_cast<float>(pioneer::vel_to_mm_s(velocity_units(mps)) / 1000.0);
}
/// Metres to sonar RANGE units (RangeConvFactor).
inline std::uint16_t range_units(float metres) noexcept { return pioneer::mm_to_range(static_cast<double>(metres) * 1000.0); }
inline float quantised_range_m(float metres) noexcept {
  return static_cast<float>(pioneer::range_to_mm(range_units(metres)) / 1000.0);
}
/// Volts to tenths of a volt, saturated to 0..255.
inline std::uint8_t battery_decivolts(float volts) noexcept {
  const float d = volts * 10.0F + 0.5F;
  if (!(d > 0.0F)) return 0;
  return d >= 255.0F ? std::uint8_t{255} : static_cast<std::uint8_t>(d);
}

}  // namespace fastnav::host_sim
