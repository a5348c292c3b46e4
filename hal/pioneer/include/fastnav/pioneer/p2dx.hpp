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

}  // namespace fastnav::pioneer
