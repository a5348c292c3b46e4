#pragma once
// What one control cycle knows, handed to the parts that decide on it (the collision
// monitor, the backup room, the recovery): read-only views, nothing owned.
#include <span>

#include "fastnav/core/geometry.hpp"
#include "fastnav/core/grid.hpp"
#include "fastnav/core/occupancy.hpp"
#include "fastnav/core/robot.hpp"
#include "fastnav/hal/robot_base.hpp"
#include "fastnav/navigator/profile.hpp"

namespace fastnav::nav::detail {

struct Cycle {
  const Profile& profile;
  const core::RobotDescription& robot;
  const core::GridFrame& frame;
  const core::GridView& known_map;   ///< the map the controller was given
  core::GridView costmap;            ///< known map and sensed obstacles, inflated
  const core::Pose2& pose;           ///< in the map frame
  const hal::RobotState& state;      ///< this cycle's robot state
  double driven_m;                   ///< odometry distance since the start
  std::span<const core::Vec2> trajectory;  ///< map-frame positions, one per cycle so far
  const core::OccupancyGridBase* occupancy = nullptr;  ///< the sensed evidence (map frame), if any
  hal::Micros now() const noexcept { return state.stamp_us; }
  /// Until the robot has driven kStartMoveM it is starting (no covered ground behind it).
  bool starting() const noexcept;
};

inline constexpr float kStartMoveM = 0.05F;
inline bool Cycle::starting() const noexcept { return driven_m < static_cast<double>(kStartMoveM); }

struct Motion {
  float v_mps, w_radps;
};

}  // namespace fastnav::nav::detail
