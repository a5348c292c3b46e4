#pragma once
// The navigation controller: drives a hal::RobotBase from a start to a goal on a partially
// known grid map. Every control cycle (one robot state, 100 ms on a Pioneer) it integrates the
// sonars into the occupancy grid and the costmap, replans when the changes touch the path (and
// periodically, with hysteresis), follows the path, limits speed near obstacles, and recovers
// when the robot stalls or is boxed in, until it arrives or shows the goal cannot be reached.
// It talks to the robot through hal::RobotBase only: a real Pioneer and the simulator are alike.
// Under the core's rules (it is flashed): no heap, no exceptions, no OS; its memory is a
// NavigatorStorage the composition root owns, its time a hal::Clock and the robot's stamps.
#include <cstdint>
#include <optional>
#include <span>

#include "fastnav/core/geometry.hpp"
#include "fastnav/core/grid.hpp"
#include "fastnav/core/robot.hpp"
#include "fastnav/hal/robot_base.hpp"
#include "fastnav/hal/time.hpp"
#include "fastnav/navigator/capacity.hpp"
#include "fastnav/navigator/detail/closer_look.hpp"
#include "fastnav/navigator/detail/control.hpp"
#include "fastnav/navigator/detail/cycle.hpp"
#include "fastnav/navigator/detail/pose_belief.hpp"
#include "fastnav/navigator/detail/progress.hpp"
#include "fastnav/navigator/detail/recovery.hpp"
#include "fastnav/navigator/detail/route.hpp"
#include "fastnav/navigator/detail/sensed_map.hpp"
#include "fastnav/navigator/detail/trail.hpp"
#include "fastnav/navigator/events.hpp"
#include "fastnav/navigator/profile.hpp"
#include "fastnav/navigator/storage.hpp"

namespace fastnav::nav {

/// What the run did, bounded: counters, the end and the compute-time extremes. The long report
/// (every cycle, every path) is the host's, built from the observer's calls (app/nav_host).
struct NavReport {
  NavState state = NavState::idle;
  EndReason end{};                      ///< for unreachable and fault
  double time_s = 0.0;                  ///< robot time from start to the end (state stamps)
  double path_length_m = 0.0;           ///< distance driven (odometry)
  std::uint32_t replans = 0;            ///< paths adopted after the first
  std::uint32_t recoveries = 0;
  std::uint32_t cycles = 0;
  std::uint32_t plans = 0;              ///< plan calls
  std::uint32_t paths = 0;              ///< paths adopted
  /// Profile values lowered to the robot's own limits at the start.
  ProfileClamps profile_clamped;
  hal::Micros last_cycle_us = 0, max_cycle_us = 0;  ///< compute time of a cycle (sense, costmap, plan, follow)
  hal::Micros max_plan_us = 0;                      ///< the longest plan call
};

struct NavigatorSetup {
  /// The map the controller is given: it must stay valid and unchanged until the run ends (the
  /// navigator plans on it, and a storage's compact costmaps keep a view of it, not a copy).
  const core::GridView* known_map = nullptr;
  core::GridFrame frame{};                    ///< its metric frame
  core::Pose2 start{};                        ///< where the robot stands in the map at odometry 0
  core::Vec2 goal = core::Vec2::Zero();
  Profile profile{};
  /// Told of every event and cycle (for logs and long reports); may be null.
  NavObserver* observer = nullptr;
};

class Navigator {
 public:
  /// The robot must be connected. `storage` (the maps, planners and buffers: up to its
  /// max_side a side) and `clock` (compute times, the link's silence) must outlive the
  /// navigator; one navigator uses a storage at a time. O(1); allocates nothing.
  Navigator(hal::RobotBase& robot, NavigatorStorageBase& storage, const hal::Clock& clock) noexcept;
  Navigator(const Navigator&) = delete;
  Navigator& operator=(const Navigator&) = delete;

  /// Takes the map, the start and the goal; StartError::none on success, else why not (a map
  /// larger than the storage, a start or goal outside it, a profile asking for D* Lite of a
  /// storage without one). Enables the motors. Starts the run
  /// at state `plan`. O(cells x inflation area) for the costmap; allocates nothing.
  StartError start(const NavigatorSetup& setup);
  /// One control cycle: waits for the robot's next state (at most ~2 SIP periods), then
  /// senses, plans and commands. Returns the state after the cycle. O(sensing + a plan's
  /// search + the path); allocates nothing.
  NavState step();
  /// Steps until a terminal state; the robot is stopped at the end. Allocates nothing.
  NavState run();

  NavState state() const noexcept { return report_.state; }
  const NavReport& report() const noexcept { return report_; }
  /// The controller's sensed occupancy (for pictures), and its current costmap. O(1).
  const core::OccupancyGridBase& occupancy() const noexcept { return sensed_.occupancy(); }
  core::GridView costmap() const noexcept { return sensed_.costmap(); }
  /// The robot's pose in the map, as the controller believes it. O(1).
  core::Pose2 pose() const noexcept { return pose_; }
  /// The start pose composed with the odometry alone (the belief without localization). O(1).
  core::Pose2 dead_reckoned_pose() const noexcept { return belief_.dead_reckoned(); }
  /// The localizer's estimate with its spread (the dead-reckoned pose without one). O(1).
  const core::PoseEstimate& localization() const noexcept { return belief_.estimate(); }
  /// The path being followed, in map metres (empty before the first). O(1).
  std::span<const core::Vec2> path() const noexcept { return route_.metres(); }

 private:
  detail::Cycle cycle() const {
    return detail::Cycle{setup_.profile, robot_model_, setup_.frame, *setup_.known_map, sensed_.costmap(),
                         pose_, state_, report_.path_length_m, trail_.positions(), &sensed_.occupancy()};
  }
  void sense();
  void relocalized();
  void plan(bool periodic);
  void follow();
  void start_recovery(RecoveryKind kind);
  bool look_closer(core::CellXY start);
  void recover();
  void finish(NavState s, const EndReason& reason);
  core::CostmapParams costmap_params() const { return setup_.profile.costmap_for(robot_model_.body.radius_m); }
  float distance_to_goal() const { return (setup_.goal - pose_.position).norm(); }
  hal::Micros now() const { return state_.stamp_us; }
  void command(float v, float w) { (void)robot_.set_velocity(v, w); }
  void command(const detail::Motion& m) { command(m.v_mps, m.w_radps); }
  /// An event of `kind` at this cycle's time and place, for the caller to fill in and emit().
  NavEvent event(NavEventKind kind) const;
  void emit(const NavEvent& e) {
    if (setup_.observer != nullptr) setup_.observer->on_event(e);
  }

  hal::RobotBase& robot_;
  NavigatorStorageBase& storage_;
  const hal::Clock& clock_;
  detail::SensedMap sensed_;
  detail::Route route_;
  detail::CloserLook closer_look_;
  detail::Trail trail_;
  detail::PoseBelief belief_;
  NavigatorSetup setup_{};
  core::RobotDescription robot_model_{};  ///< the robot's body, ring and limits, from the base
  std::optional<detail::Control> control_;
  NavReport report_{};
  core::CellXY goal_cell_{};
  core::Pose2 pose_{};
  hal::RobotState state_{};
  hal::Micros first_stamp_ = -1, last_stamp_ = -1, last_plan_us_ = 0;
  hal::Micros last_ok_poll_ = 0;   ///< on clock_
  detail::Progress progress_;
  hal::Micros monitor_held_since_ = -1;  ///< since when the monitor has stood the robot still (-1: it has not)
  detail::Recovery recovery_;
  bool no_path_recovered_ = false;
  NavState ending_ = NavState::idle;  ///< a terminal state waiting for the robot to stop
  EndReason ending_reason_{};
  hal::Micros ending_since_ = 0;
};

}  // namespace fastnav::nav
