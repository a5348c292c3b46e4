#pragma once
// What the host link asks of the firmware's controller: start a run, stop it, say how it goes.
// The composition root implements it over the navigator; the host link's service (and its
// tests) see only this. Allocates nothing.
#include <optional>

#include "fastnav/core/geometry.hpp"
#include "fastnav/core/grid.hpp"
#include "fastnav/host_link/messages.hpp"

namespace fastnav::firmware {

class BoardControl {
 public:
  virtual ~BoardControl() = default;
  /// Whether a run is going (a new map or start is refused then). O(1).
  virtual bool running() const noexcept = 0;
  /// Starts a run on `map` (the frame places it) to `goal`, from `start`, or (nullopt) from
  /// where the last run on this map left the robot: nullopt when it started, else why not.
  /// The map stays unchanged until the run ends.
  virtual std::optional<host_link::ErrorCode> start_run(const core::GridView& map, const core::GridFrame& frame,
                                                        const std::optional<core::Pose2>& start,
                                                        const core::Vec2& goal) noexcept = 0;
  /// Stops the run (the robot is commanded to stop); nothing if none is going.
  virtual void stop() noexcept = 0;
  /// The controller's state, pose, goal and counters. O(1).
  virtual host_link::Status status() const noexcept = 0;
};

}  // namespace fastnav::firmware
