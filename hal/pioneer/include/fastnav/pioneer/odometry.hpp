#pragma once
// Turns the robot's 15-bit odometry counters into a continuous pose, and a SIP into the HAL's
// RobotState. Pure functions of their inputs: no I/O, no heap; every call is O(sonars).
#include <cstdint>

#include "fastnav/hal/robot_base.hpp"
#include "fastnav/pioneer/robot_params.hpp"
#include "fastnav/pioneer/sip.hpp"

namespace fastnav::pioneer {

/// Unwraps XPOS/YPOS: each SIP's counter is taken as the previous position plus the shortest
/// step modulo 0x8000, so a robot driving across the counter's end keeps a continuous pose (a
/// step of more than half the range, 13.7 m at 0.84 mm, between two SIPs cannot happen).
class OdometryUnwrapper {
 public:
  /// Forgets the history: the next counter is taken as a position in [-0x4000, 0x4000).
  void reset() noexcept { started_ = false; }
  /// The unwrapped position in counter units. O(1).
  std::int64_t update(std::uint16_t counter) noexcept;

 private:
  bool started_ = false;
  std::uint16_t last_ = 0;
  std::int64_t position_ = 0;
};

/// Holds what a client keeps between SIPs: unwrapped odometry and the last range of each sonar.
class SipInterpreter {
 public:
  SipInterpreter() noexcept = default;
  /// The factors and the sonar count every later SIP is read with. O(1).
  void set_params(const RobotParams& params) noexcept { params_ = params; }
  /// Starts over (after a reconnect or SETO): odometry restarts from the next SIP's counters.
  void reset() noexcept;
  /// Applies one decoded SIP that arrived at `now_us` to `state`: pose, wheel speeds, flags,
  /// bumpers, battery, and the sonars it lists (marked fresh; the others keep their range and
  /// lose their freshness), every value in the robot's own units. Sonar numbers beyond the
  /// robot's ring (or with no transducer) are ignored and counted.
  /// O(sip.sonar_count); allocates nothing.
  void apply(const Sip& sip, hal::Micros now_us, hal::RobotState& state) noexcept;
  std::uint32_t foreign_sonars() const noexcept { return foreign_sonars_; }

 private:
  RobotParams params_{};
  OdometryUnwrapper x_, y_;
  std::uint32_t foreign_sonars_ = 0;
};

}  // namespace fastnav::pioneer
