#pragma once
// The firmware's BoardControl: runs the one navigator (app/navigator) on the map the host link
// holds, one control cycle per turn of the main loop, and says how the run goes as the host
// link's Status. Under the core's rules: no heap, no exceptions, no OS.
#include <optional>

#include "fastnav/core/geometry.hpp"
#include "fastnav/core/grid.hpp"
#include "fastnav/firmware/board_control.hpp"
#include "fastnav/firmware/cycle_times.hpp"
#include "fastnav/hal/robot_base.hpp"
#include "fastnav/host_link/messages.hpp"
#include "fastnav/navigator/navigator.hpp"
#include "fastnav/navigator/profile.hpp"

namespace fastnav::firmware {

class NavigatorControl final : public BoardControl {
 public:
  /// `navigator` drives `robot`; both must outlive the control. O(1), allocates nothing.
  NavigatorControl(nav::Navigator& navigator, hal::RobotBase& robot, const nav::Profile& profile) noexcept;

  bool running() const noexcept override { return running_; }
  /// Navigator::start on `map` (which must stay unchanged while the run goes: the host link's
  /// store refuses uploads then); a nullopt start goes on from the pose the last run ended at.
  /// busy while a run goes; no_robot unless the robot's link is open (the robot is told STOP
  /// first); map_too_large, outside_map or malformed for what start() refuses.
  /// O(cells x inflation area) for the costmap; allocates nothing.
  std::optional<host_link::ErrorCode> start_run(const core::GridView& map, const core::GridFrame& frame,
                                                const std::optional<core::Pose2>& start,
                                                const core::Vec2& goal) noexcept override;
  /// Stops the run going and commands the robot to stop; the state reads idle, with the
  /// reason "stopped by the host". O(1).
  void stop() noexcept override;
  /// The navigator's state, believed pose, goal and counters. O(1).
  host_link::Status status() const noexcept override;

  /// One control cycle of the run going (Navigator::step: waits for the robot's next state,
  /// at most ~2 SIP periods); false, doing nothing, when no run goes. A terminal state ends
  /// the run. Allocates nothing.
  bool step() noexcept;
  /// Every control cycle's compute time since construction (every run), and the longest plan
  /// call of the last run. O(1).
  const CycleTimes& cycle_times() const noexcept { return cycle_times_; }
  hal::Micros max_plan_us() const noexcept { return navigator_.report().max_plan_us; }

 private:
  nav::Navigator& navigator_;
  hal::RobotBase& robot_;
  nav::Profile profile_;
  core::GridView map_{};  ///< the run's known map (Navigator keeps a pointer to it)
  core::Vec2 goal_ = core::Vec2::Zero();
  bool running_ = false;
  bool stopped_ = false;  ///< the last run was stopped by the host
  std::uint32_t cycles_seen_ = 0;  ///< of this run, in cycle_times_
  CycleTimes cycle_times_;
};

}  // namespace fastnav::firmware
