#pragma once
// One robot model's parameters as ARIA's parameter files (`<subclass>.p`) give them: its
// conversion factors between protocol units and SI units, its body, limits, bumpers and sonar
// ring; and the conversions themselves. Both sides of the link use them, so a round trip is
// exact to the unit. Constexpr, no heap: the controller can carry them on any target.
#include <array>
#include <cmath>
#include <cstdint>
#include <string_view>

#include "fastnav/core/robot.hpp"

namespace fastnav::pioneer {

/// A short name held in the object (class and subclass names), NUL-terminated.
struct ModelName {
  static constexpr std::size_t kCapacity = 32;
  std::array<char, kCapacity> text{};

  constexpr ModelName() = default;
  constexpr ModelName(std::string_view s) noexcept {  // NOLINT: implicit from literals on purpose
    for (std::size_t i = 0; i < s.size() && i + 1 < kCapacity; ++i) text[i] = s[i];
  }
  constexpr std::string_view view() const noexcept {
    std::size_t n = 0;
    while (n < kCapacity && text[n] != '\0') ++n;
    return {text.data(), n};
  }
  constexpr bool empty() const noexcept { return text[0] == '\0'; }
};

/// Defaults are neutral (SH firmware units: 1.0, 4096 headings a turn); every real model comes
/// from the robot table or a parameter file.
struct RobotParams {
  ModelName robot_class{};
  ModelName subclass{};
  double dist_conv_mm = 1.0;         ///< XPOS/YPOS unit in mm (DistConvFactor)
  double vel_conv_mm_s = 1.0;        ///< L VEL/R VEL unit in mm/s, and VEL's (VelConvFactor)
  double range_conv_mm = 1.0;        ///< sonar RANGE unit in mm (RangeConvFactor)
  double angle_conv_rad = 0.00153;   ///< THPOS unit as the file gives it (AngleConvFactor)
  double diff_conv = 0.0056;         ///< DiffConvFactor: turn rate = (R - L) / 2 x this (rad/s, mm/s)
  int vel2_divisor_mm_s = 20;        ///< VEL2 unit (Vel2Divisor)
  std::uint8_t front_bumpers = 0;    ///< segments (0: none)
  std::uint8_t rear_bumpers = 0;
  /// Body, sonar ring and the file's MaxVelocity / MaxRVelocity (accelerations 0 = firmware's).
  core::RobotDescription robot{};

  /// THPOS units per turn: the power of two nearest 2 pi / AngleConvFactor (the files round
  /// the factor: 0.00153 stands for 2 pi / 4096, 0.00614 for 2 pi / 1024). O(1).
  constexpr std::int32_t heading_units_per_turn() const noexcept {
    const double per_turn = 6.283185307179586 / angle_conv_rad;
    std::int32_t best = 1;
    for (std::int32_t p = 1; p <= (1 << 16); p *= 2) {
      const double d = per_turn > p ? per_turn - p : p - per_turn;
      const double e = per_turn > best ? per_turn - best : best - per_turn;
      if (d < e) best = p;
    }
    return best;
  }
  /// The exact THPOS unit in radians. O(1).
  constexpr double heading_unit_rad() const noexcept { return 6.283185307179586 / heading_units_per_turn(); }
};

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
constexpr double counts_to_mm(std::int32_t counts, const RobotParams& p) noexcept { return counts * p.dist_conv_mm; }
/// Millimetres to odometry counter units, rounded (not wrapped: see wrap_position).
constexpr std::int32_t mm_to_counts(double mm, const RobotParams& p) noexcept {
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

/// THPOS units to radians.
constexpr double heading_to_rad(std::int32_t units, const RobotParams& p) noexcept { return units * p.heading_unit_rad(); }
/// Radians to THPOS units, normalised to [-units_per_turn / 2, units_per_turn / 2).
constexpr std::int16_t rad_to_heading(double rad, const RobotParams& p) noexcept {
  const std::int32_t per_turn = p.heading_units_per_turn();
  const double turns = rad / 6.283185307179586;
  const double frac = turns - static_cast<double>(units_detail::round_to_int(turns));  // -0.5..0.5
  std::int32_t u = units_detail::clamp_int(frac * per_turn, -per_turn / 2, per_turn / 2);
  if (u >= per_turn / 2) u -= per_turn;
  return static_cast<std::int16_t>(u);
}

/// Wheel velocity units to mm/s and back (VelConvFactor); VEL commands use the same unit.
constexpr double vel_to_mm_s(std::int32_t units, const RobotParams& p) noexcept { return units * p.vel_conv_mm_s; }
constexpr std::int16_t mm_s_to_vel(double mm_s, const RobotParams& p) noexcept {
  return static_cast<std::int16_t>(units_detail::clamp_int(mm_s / p.vel_conv_mm_s, INT16_MIN, INT16_MAX));
}
/// Sonar RANGE units to mm and back (RangeConvFactor).
constexpr double range_to_mm(std::uint16_t units, const RobotParams& p) noexcept { return units * p.range_conv_mm; }
constexpr std::uint16_t mm_to_range(double mm, const RobotParams& p) noexcept {
  return static_cast<std::uint16_t>(units_detail::clamp_int(mm / p.range_conv_mm, 0, UINT16_MAX));
}
/// VEL2's wheel byte (signed, Vel2Divisor mm/s a unit) and back.
constexpr std::int8_t mm_s_to_vel2(double mm_s, const RobotParams& p) noexcept {
  return static_cast<std::int8_t>(units_detail::clamp_int(mm_s / p.vel2_divisor_mm_s, -128, 127));
}
constexpr double vel2_to_mm_s(std::int8_t units, const RobotParams& p) noexcept { return units * p.vel2_divisor_mm_s; }
/// The turn rate (rad/s) of wheel speeds in mm/s, as ARIA derives it: (R - L) / 2 x
/// DiffConvFactor, i.e. a wheel track of 2 / DiffConvFactor. O(1).
constexpr double turn_rate_radps(double left_mm_s, double right_mm_s, const RobotParams& p) noexcept {
  return (right_mm_s - left_mm_s) * 0.5 * p.diff_conv;
}
/// The wheel track the turn rate implies, in metres (2 / DiffConvFactor mm). O(1).
constexpr double wheel_track_m(const RobotParams& p) noexcept { return 2.0 / p.diff_conv / 1000.0; }

}  // namespace fastnav::pioneer
