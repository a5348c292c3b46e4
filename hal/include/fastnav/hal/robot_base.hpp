#pragma once
// The robot base the controller drives: a differential-drive Pioneer-class robot with a sonar
// ring. The Pioneer protocol client and the in-process simulator implement it; the controller
// cannot tell them apart. Units are SI: metres, seconds, radians.
#include <array>
#include <cstdint>

#include "fastnav/core/geometry.hpp"
#include "fastnav/core/robot.hpp"
#include "fastnav/hal/time.hpp"

namespace fastnav::hal {

enum class BaseStatus : std::uint8_t {
  ok,
  timeout,          ///< nothing new within the time asked for (poll), or the robot did not answer
  not_connected,    ///< connect() has not succeeded, or the link was closed
  link_fault,       ///< the robot went silent or the transport broke; the backend reconnects
  handshake_failed, ///< the robot answered, but not as a Pioneer should (after every retry)
  refused,          ///< the robot was reached and refused us (wrong class/subclass, no parameters)
  io_error,         ///< the transport failed (device gone, connection refused)
};

constexpr const char* to_string(BaseStatus s) noexcept {
  switch (s) {
    case BaseStatus::ok: return "ok";
    case BaseStatus::timeout: return "timeout";
    case BaseStatus::not_connected: return "not connected";
    case BaseStatus::link_fault: return "link fault";
    case BaseStatus::handshake_failed: return "handshake failed";
    case BaseStatus::refused: return "refused";
    case BaseStatus::io_error: return "i/o error";
  }
  return "?";
}

/// What the robot said of itself in the handshake (NUL-terminated, truncated to fit).
struct RobotIdentity {
  std::array<char, 32> name{};
  std::array<char, 32> robot_class{};
  std::array<char, 32> subclass{};
};

/// Every sonar a robot of the family can have (a PeopleBot's three rings).
inline constexpr std::size_t kMaxSonars = core::kMaxSonars;

struct SonarSample {
  float range_m = 0.0F;
  Micros stamp_us = -1;  ///< when this range arrived (-1: never)
  bool fresh = false;    ///< it arrived in the newest state update
};

struct RobotState {
  Micros stamp_us = -1;        ///< host time the state arrived (-1: never)
  std::uint32_t sequence = 0;  ///< counts state updates (SIPs) since connect
  /// Odometry pose, continuous across the encoder counters' wrap-around (it never jumps by
  /// the counter range); heading wrapped to [-pi, pi).
  core::Pose2 odometry{};
  float left_wheel_mps = 0.0F;
  float right_wheel_mps = 0.0F;
  /// Turn rate (rad/s, + counter-clockwise) from the wheel speeds with the robot's own
  /// DiffConvFactor (its effective wheel track).
  float turn_rate_radps = 0.0F;
  std::array<SonarSample, kMaxSonars> sonars{};
  std::uint8_t sonar_count = 0;   ///< sonar numbers the robot has (its ring's count)
  bool left_stall = false;
  bool right_stall = false;
  std::uint8_t front_bumpers = 0;  ///< one bit per bumper segment
  std::uint8_t rear_bumpers = 0;
  bool motors_enabled = false;
  bool emergency_stopped = false;
  float battery_v = 0.0F;
  bool moving = false;  ///< the robot reports that it is moving
};

class RobotBase {
 public:
  virtual ~RobotBase() = default;

  /// Opens the link and completes the robot's handshake, waiting at most `timeout_us`.
  virtual BaseStatus connect(Micros timeout_us) = 0;
  /// Turns the motors on or off (a stopped robot with motors off cannot be pushed into motion).
  virtual BaseStatus enable_motors(bool on) = 0;
  /// Commands translational (m/s, + forward) and rotational (rad/s, + counter-clockwise)
  /// velocity. The backend clamps to the robot's limits. A command is good for a bounded time
  /// only: the backend stops the robot if no command follows within its command time-out.
  virtual BaseStatus set_velocity(float v_mps, float w_radps) = 0;
  /// Decelerates to a stop at the robot's normal deceleration.
  virtual BaseStatus stop() = 0;
  /// Stops at once, at the robot's maximum deceleration, and disables the motors.
  virtual BaseStatus emergency_stop() = 0;
  /// Services the link and copies out the newest state, waiting at most `wait_us` for an
  /// update newer than the last one returned. ok: `state` holds a new update; timeout: no new
  /// update (state still holds the newest known); link_fault/not_connected: see BaseStatus.
  virtual BaseStatus poll(RobotState& state, Micros wait_us) = 0;
  /// What the robot said of itself; empty before connect().
  virtual RobotIdentity identity() const = 0;
  /// The robot's body, sonar ring and motion limits (its model's, bounded by what the robot
  /// reported of its own limits). Meaningful after connect().
  virtual core::RobotDescription description() const = 0;
  /// Ends the session cleanly (stop, motors off, CLOSE) and closes the link.
  virtual void disconnect() = 0;
};

}  // namespace fastnav::hal
