#pragma once
// What the controller must know of the robot it drives: its body, its sonar ring and its
// motion limits. Every model of the family has its own (the Pioneer robot table in
// hal/pioneer fills them in); the core only describes them. Fixed capacity, no heap; every
// call is O(ring size) at most.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "fastnav/core/geometry.hpp"

namespace fastnav::core {

/// The most sonars a robot of the family has (a PeopleBot's three rings: 32).
inline constexpr std::size_t kMaxSonars = 32;

/// A robot's sonars, numbered as the robot numbers them (SIP sonar numbers 0..count-1).
/// A number with no transducer behind it (a placeholder in a parameter file) is not present.
struct SonarRing {
  std::array<SonarMount, kMaxSonars> units{};
  std::array<bool, kMaxSonars> present{};
  std::uint8_t count = 0;  ///< numbers 0..count-1 exist on the robot (<= kMaxSonars)

  std::span<const SonarMount> mounts() const noexcept { return {units.data(), count}; }
  /// A sonar that looks backwards (heading beyond +-90 degrees): the robot can see behind it.
  bool has_rear() const noexcept {
    for (std::size_t i = 0; i < count; ++i)
      if (present[i] && std::fabs(units[i].heading_rad) > deg_to_rad(91.0F)) return true;
    return false;
  }
  /// How many numbers have a transducer. O(count).
  std::size_t present_count() const noexcept {
    std::size_t n = 0;
    for (std::size_t i = 0; i < count; ++i) n += present[i] ? 1U : 0U;
    return n;
  }
};

/// The robot's body, robot frame (+x forward from the centre of rotation). The radius is the
/// disc the planner and the collision monitor keep clear (ARIA's RobotRadius); the lengths and
/// the width are the box that bounds the body.
struct RobotBody {
  float radius_m = 0.0F;
  float width_m = 0.0F;
  float length_front_m = 0.0F;  ///< centre of rotation to the front
  float length_rear_m = 0.0F;   ///< centre of rotation to the rear
  /// Turn rate from the wheel speeds: (right - left) / wheel_track (2 / DiffConvFactor).
  float wheel_track_m = 0.0F;
};

/// The most the robot does. An acceleration of 0 is not known (the firmware's own applies).
struct MotionLimits {
  float max_speed_mps = 0.0F;
  float max_turn_rate_deg_s = 0.0F;
  float trans_accel_mps2 = 0.0F;
  float trans_decel_mps2 = 0.0F;
  float rot_accel_deg_s2 = 0.0F;
  float rot_decel_deg_s2 = 0.0F;
};

/// Everything about the robot the controller uses.
struct RobotDescription {
  RobotBody body{};
  SonarRing sonars{};
  MotionLimits limits{};
};

}  // namespace fastnav::core
