#pragma once
// A telemetry sink: where a producer that knows its own pose and state (the controller)
// hands its newest record, for a host to read (the bridge's CAN telemetry channel implements
// it: hal/bridge/telemetry_publisher.hpp). The producer never waits on the sink's I/O and a
// sink that fails only counts the failure, so telemetry cannot stop the controller.
#include <cstdint>

#include "fastnav/core/geometry.hpp"
#include "fastnav/hal/robot_base.hpp"

namespace fastnav::hal {

/// The navigator's states as telemetry carries them (app/navigator's NavState, same numbers),
/// and unknown for a producer that does not know them (a bridge that only sees the robot link).
enum class NavigatorState : std::uint8_t {
  idle = 0, plan, follow, replan, recover, arrived, unreachable, fault,
  unknown = 0xFF,
};

struct TelemetryRecord {
  core::Pose2 pose{};   ///< the producer's pose estimate (map frame for the controller)
  RobotState robot{};   ///< the newest robot state: motion, flags, battery, its stamp
  NavigatorState state = NavigatorState::unknown;
  bool has_goal = false;
  core::Vec2 goal = core::Vec2::Zero();
};

class TelemetrySink {
 public:
  virtual ~TelemetrySink() = default;
  /// Hands over the newest record; returns at once (the sink sends it in the background, at
  /// its own rate or once per record). O(1), no I/O on the caller's thread.
  virtual void publish(const TelemetryRecord& record) noexcept = 0;
  /// Sends what is still pending (bounded: well under a second), then stops; publish() after
  /// close() is ignored. The destructor closes too.
  virtual void close() noexcept = 0;
  virtual std::uint64_t records() const noexcept = 0;  ///< records sent completely
  virtual std::uint64_t errors() const noexcept = 0;   ///< records not sent (I/O failed)
};

}  // namespace fastnav::hal
