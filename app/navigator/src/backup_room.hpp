#pragma once
// How far the robot may back up. The rear is where a Pioneer 2DX has no sonars: it backs up
// only where the rear sonars (when it has them) hear free room, or over ground it has just
// covered, or at the start over the known map's free room.
#include "fastnav/navigator/detail/cycle.hpp"

namespace fastnav::nav::detail {

/// Along the heading's reverse while every point stays off untraversable cells and, with rear
/// sonars, within what they hear free; without them within kRetraceToleranceM of the
/// trajectory (at the start: where the known map leaves the disc free); at most the profile's
/// backup distance. O(samples x trajectory length).
float safe_backup_m(const Cycle& cycle);
/// How far the rear sonars' current readings leave the body free to back up (0 when none has
/// reported within kRearReadingAge). O(ring).
float rear_free_m(const Cycle& cycle);

inline constexpr float kRetraceToleranceM = 0.03F;  ///< a backup keeps this close to where the robot has been
inline constexpr hal::Micros kRearReadingAge = 1 * hal::kMicrosPerSecond;  ///< an older rear reading says nothing

}  // namespace fastnav::nav::detail
