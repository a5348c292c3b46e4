#pragma once
// The Pioneer 2DX's parameters (ARIA's p2dx.p) and the conversions between protocol units
// and SI units. Both sides of the link use them, so a round trip is exact to the unit.
#include <cstdint>

namespace fastnav::pioneer {

struct RobotParams {
  double dist_conv_mm = 0.84;       ///< XPOS/YPOS unit (DistConvFactor)
  double vel_conv_mm_s = 1.0;       ///< wheel velocity unit (VelConvFactor)
  double range_conv_mm = 0.268;     ///< sonar RANGE unit (RangeConvFactor)
  double angle_conv_rad = 0.001534; ///< THPOS unit: 4096 per turn (AngleConvFactor)
  double diff_conv = 0.0056;        ///< DiffConvFactor (wheel speed difference to rad/s)
  int vel2_divisor_mm_s = 20;       ///< VEL2 unit
  double radius_m = 0.250;
  double width_m = 0.425;
  double length_m = 0.511;
  double axle_to_front_m = 0.210;
  double max_speed_m_s = 2.2;
  double max_turn_rate_deg_s = 500.0;
  double sonar_max_range_m = 5.0;
  int sonar_count = 8;              ///< the front ring: numbers 0..7
};

inline constexpr RobotParams kPioneer2dx{};

/// THPOS has 4096 units per turn: 2 pi / 4096 rad (0.0015339808). ARIA's p2dx.p rounds the
/// factor to 0.001534; encoding with the exact unit keeps a full turn at 4096.
inline constexpr double kAngleUnitRad = 6.283185307179586 / 4096.0;

/// Odometry counters are 15 bits wide on the robot.
inline constexpr std::int32_t kPositionModulo = 0x8000;

// Conversions between protocol units and SI units. All are constexpr, O(1), allocate nothing;
// the integer results round to nearest and saturate to the wire type's range.
namespace units_detail {
constexpr std::int64_t round_to_int(double x) noexcept {
  return static_cast<std::int64_t>(x < 0 ? x - 0.5 : x + 0.5);
}
constexpr std::int32_t clamp_int(double x, std::int32_t lo, std::int32_t hi) noexcept {
  if (!(x == x)) return 0;  // NaN
  if (x <= lo) return lo;
  if (x >= hi) return hi;
  return static_cast<std::int32_t>(round_to_int(x));
}
}  // namespace units_detail

/// Odometry counter units to millimetres (DistConvFactor).
constexpr double counts_to_mm(std::int32_t counts, const RobotParams& p = kPioneer2dx) noexcept {
  return counts * p.dist_conv_mm;
}
/// Millimetres to odometry counter units, rounded (not wrapped: see wrap_position).
constexpr std::int32_t mm_to_counts(double mm, const RobotParams& p = kPioneer2dx) noexcept {
  return units_detail::clamp_int(mm / p.dist_conv_mm, INT32_MIN, INT32_MAX);
}
/// A counter value as the robot sends it: modulo 0x8000, in 0..0x7FFF.
constexpr std::uint16_t wrap_position(std::int32_t counts) noexcept {
  return static_cast<std::uint16_t>(((counts % kPositionModulo) + kPositionModulo) % kPositionModulo);
}
/// The signed movement between two 15-bit counter readings, across the 0x8000 wrap: the
/// representative of (now - previous) mod 0x8000 in -0x4000..0x3FFF. Exact while the robot
/// moves less than 0x4000 units (13.7 m on a 2DX) between two SIPs. Bits above 15 are ignored.
constexpr std::int32_t position_delta(std::uint16_t previous, std::uint16_t now) noexcept {
  const std::int32_t d = (std::int32_t{now} - std::int32_t{previous}) & (kPositionModulo - 1);
  return d >= kPositionModulo / 2 ? d - kPositionModulo : d;
}

/// THPOS units (4096 per turn) to radians.
constexpr double heading_to_rad(std::int32_t units) noexcept { return units * kAngleUnitRad; }
/// Radians to THPOS units, normalised to -2048..2047.
constexpr std::int16_t rad_to_heading(double rad) noexcept {
  const double turns = rad / 6.283185307179586;
  const double frac = turns - static_cast<double>(units_detail::round_to_int(turns));  // -0.5..0.5
  std::int32_t u = units_detail::clamp_int(frac * 4096.0, -2048, 2048);
  if (u >= 2048) u -= 4096;
  return static_cast<std::int16_t>(u);
}

/// Wheel velocity units to mm/s and back (VelConvFactor).
constexpr double vel_to_mm_s(std::int32_t units, const RobotParams& p = kPioneer2dx) noexcept {
  return units * p.vel_conv_mm_s;
}
constexpr std::int16_t mm_s_to_vel(double mm_s, const RobotParams& p = kPioneer2dx) noexcept {
  return static_cast<std::int16_t>(units_detail::clamp_int(mm_s / p.vel_conv_mm_s, INT16_MIN, INT16_MAX));
}
/// Sonar RANGE units to mm and back (RangeConvFactor).
constexpr double range_to_mm(std::uint16_t units, const RobotParams& p = kPioneer2dx) noexcept {
  return units * p.range_conv_mm;
}
constexpr std::uint16_t mm_to_range(double mm, const RobotParams& p = kPioneer2dx) noexcept {
  return static_cast<std::uint16_t>(units_detail::clamp_int(mm / p.range_conv_mm, 0, UINT16_MAX));
}

}  // namespace fastnav::pioneer
