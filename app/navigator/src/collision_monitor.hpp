#pragma once
// The collision monitor (when the profile has it on): every command's arc swept by the
// robot's disc on the costmap, the speed capped so it still stops before any lethal cell.
#include "fastnav/navigator/detail/cycle.hpp"

namespace fastnav::nav::detail {

/// (v, w) as the monitor lets it through: the speed capped so the disc stops before any lethal
/// cell on its arc (and before the recent echoes, and `monitor_suspect_margin_m` short of cells
/// the sonars have some evidence of: profile.hpp), the turn kept unless it swings the present
/// motion into one (then straight on, the present turn rate or half the turn, whichever leaves
/// most room). Off in the profile: (v, w) unchanged. `may_creep`: the robot has stood still for the monitor for
/// monitor_creep_after_s; inside the margin it may creep to the stop margin (profile.hpp).
/// `held` (if given): the margin alone would hold a wanted speed still (below kHeldSpeedMps),
/// creeping or not. O(arc samples x (window cells + 64 suspect cells)); allocates nothing.
Motion monitored(const Cycle& cycle, float v, float w, bool may_creep = false, bool* held = nullptr);

/// A wanted speed the monitor caps below this is one it holds still.
inline constexpr float kHeldSpeedMps = 0.01F;

}  // namespace fastnav::nav::detail
