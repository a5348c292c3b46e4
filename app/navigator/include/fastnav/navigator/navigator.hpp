#pragma once
// The navigation controller: drives a hal::RobotBase from a start to a goal on a partially
// known grid map. Every control cycle (one robot state, 100 ms on a Pioneer) it integrates the
// sonars into the occupancy grid and the costmap, replans when the changes touch the path (and
// periodically, with hysteresis), follows the path, limits speed near obstacles, and recovers
// when the robot stalls or is boxed in, until it arrives or shows the goal cannot be reached.
// It talks to the robot through hal::RobotBase only: a real Pioneer and the simulator are alike.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "fastnav/core/geometry.hpp"
#include "fastnav/core/grid.hpp"
#include "fastnav/hal/robot_base.hpp"
#include "fastnav/navigator/capacity.hpp"
#include "fastnav/navigator/profile.hpp"

namespace fastnav::nav {

enum class NavState : std::uint8_t {
  idle,         ///< not started
  plan,         ///< planning the first path
  follow,       ///< following the path
  replan,       ///< the path is being replaced (a change touched it, or periodically)
  recover,      ///< backing up, turning to look around, clearing the local map
  arrived,      ///< within the goal tolerance, stopped (terminal)
  unreachable,  ///< the goal cannot be reached; `report().reason` says why (terminal)
  fault,        ///< the robot link failed or the run timed out; the robot was stopped (terminal)
};
const char* to_string(NavState s) noexcept;
constexpr bool is_terminal(NavState s) noexcept {
  return s == NavState::arrived || s == NavState::unreachable || s == NavState::fault;
}

/// What the run did, for tables, JSON and pictures.
struct NavReport {
  NavState state = NavState::idle;
  std::string reason;                   ///< for unreachable and fault
  double time_s = 0.0;                  ///< robot time from start to the end (state stamps)
  double path_length_m = 0.0;           ///< distance driven (odometry)
  std::uint32_t replans = 0;            ///< plans after the first
  std::uint32_t recoveries = 0;
  std::uint32_t cycles = 0;
  /// Profile values lowered to the robot's own limits at the start.
  ProfileClamps profile_clamped;
  std::vector<double> cycle_us;          ///< compute time of each cycle (sense, costmap, plan, follow)
  std::vector<double> replan_us;         ///< time of each plan call
  std::vector<std::uint32_t> replan_expansions;
  std::vector<core::Vec2> trajectory;    ///< map-frame positions, one per cycle
  std::vector<std::vector<core::Vec2>> paths;  ///< every path adopted, in map coordinates
};

struct NavigatorSetup {
  const core::GridView* known_map = nullptr;  ///< the map the controller is given
  core::GridFrame frame{};                    ///< its metric frame
  core::Pose2 start{};                        ///< where the robot stands in the map at odometry 0
  core::Vec2 goal = core::Vec2::Zero();
  Profile profile{};
  /// Called with one line per event (plans, recoveries, the end), for logs; may be empty.
  std::function<void(const std::string&)> trace;
};

class NavigatorImpl;

class Navigator {
 public:
  /// The robot must be connected. Allocates its maps here (up to kMaxMapSide a side).
  explicit Navigator(hal::RobotBase& robot);
  ~Navigator();
  Navigator(const Navigator&) = delete;
  Navigator& operator=(const Navigator&) = delete;

  /// Takes the map, the start and the goal; empty string on success, else why not (a map too
  /// large, a start or goal outside it). Enables the motors. Starts the run at state `plan`.
  std::string start(const NavigatorSetup& setup);
  /// One control cycle: waits for the robot's next state (at most ~2 SIP periods), then
  /// senses, plans and commands. Returns the state after the cycle.
  NavState step();
  /// Steps until a terminal state; the robot is stopped at the end.
  NavState run();

  NavState state() const noexcept;
  const NavReport& report() const noexcept;
  /// The controller's sensed occupancy (for pictures), and its current costmap.
  const core::OccupancyGridBase& occupancy() const noexcept;
  core::GridView costmap() const noexcept;
  /// The robot's pose in the map, as the controller believes it.
  core::Pose2 pose() const noexcept;

 private:
  std::unique_ptr<NavigatorImpl> impl_;
};

}  // namespace fastnav::nav
