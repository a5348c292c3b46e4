#pragma once
// The navigator's link to the core's follower and action limiters: one place that turns a
// profile into their parameters and their answers into a velocity command.
#include <span>

#include "fastnav/core/geometry.hpp"
#include "fastnav/core/robot.hpp"
#include "fastnav/hal/robot_base.hpp"
#include "fastnav/navigator/profile.hpp"

namespace fastnav::nav::detail {

struct Command {
  float v_mps = 0.0F;
  float w_radps = 0.0F;
  bool arrived = false;
  float path_distance_m = 0.0F;  ///< along the path from the robot's place on it to the goal
};

class Control {
 public:
  /// `robot`: the body (wheel track, width and radius for the limiters) and the sonar ring.
  Control(const Profile& profile, const core::RobotDescription& robot);
  /// Forgets the progress along the old path (a new path was adopted).
  void reset_path();
  /// Pure pursuit along `path` (map frame, metres) from `pose`, limited by the profile's
  /// speed and acceleration limits relative to the current wheel speeds over `dt_s`. With
  /// `starting`, the robot turns on the spot until it faces the path within the profile's
  /// start_align_deg, so the front ring has swept the way before the first metre is driven.
  Command follow(const core::Pose2& pose, std::span<const core::Vec2> path, const hal::RobotState& state, float dt_s,
                 bool starting = false);
  /// The action limiters (when the profile has them on): forward speed limited by the echoes
  /// in front, a turn away from a near obstacle. `state` holds the latest sonar ranges.
  /// Near the goal (`distance_to_goal_m` within the slow distance) the stop distance shrinks:
  /// a goal may lie closer to a wall than ARIA's 250 mm cruising margin.
  Command limit(const Command& wanted, const hal::RobotState& state, hal::Micros now_us, float distance_to_goal_m);

 private:
  Profile profile_;
  core::RobotDescription robot_;
  std::size_t progress_ = 0;
  std::int8_t avoid_turn_ = 0;  ///< the side avoid_front turned to last cycle (ARIA keeps it)
};

}  // namespace fastnav::nav::detail
