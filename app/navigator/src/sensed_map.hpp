#pragma once
// What the controller knows of the world: the known map folded with what the sonars and the
// bumpers found, as an occupancy grid and the costmap planned on, with the cost changes the
// next plan must take in. One job: keep these maps true to the readings.
#include <cstdint>
#include <memory>
#include <vector>

#include "fastnav/core/costmap.hpp"
#include "fastnav/core/geometry.hpp"
#include "fastnav/core/grid.hpp"
#include "fastnav/core/occupancy.hpp"
#include "fastnav/core/robot.hpp"
#include "fastnav/hal/robot_base.hpp"
#include "fastnav/navigator/profile.hpp"

namespace fastnav::nav::detail {

/// The grids, sized for the largest map the controller takes (capacity.hpp).
struct MapStorage;

class SensedMap {
 public:
  SensedMap();
  ~SensedMap();
  SensedMap(const SensedMap&) = delete;
  SensedMap& operator=(const SensedMap&) = delete;

  /// Starts from the known map alone: nothing sensed, no contacts, no doubt zones, and the next
  /// plan from scratch. `profile` must outlive the map's use. False when the costmap cannot
  /// take this map and these radii. O(cells x inflation area).
  bool reset(const core::GridView& known, const core::GridFrame& frame, const core::CostmapParams& costs,
             const Profile& profile);

  /// Folds this cycle's fresh sonar readings (from `pose`, the ring's mounts) into the grids,
  /// then frees the cells under the body (where the robot stands is free by definition).
  /// Returns the costmap cells whose cost changed. O(readings x cone cells + changes x
  /// inflation area).
  core::CellSpan sense(const core::Pose2& pose, const hal::RobotState& state, const core::RobotDescription& robot);
  /// A bumper was pressed (or the wheels stalled): marks the arc on the pressed side, one cell
  /// deep past the body's edge, and keeps those cells as contacts (no sonar clears them).
  void mark_contact(const core::Pose2& pose, const hal::RobotState& state, float radius_m);
  /// Forgets what the sonars found within `radius_m` of `centre` (contacts stay).
  void forget_around(const core::Vec2& centre, float radius_m);

  /// A place where a closer look forgot what was sensed: only echoes from within the profile's
  /// closer_look_range_m may mark there again, so a far oblique echo cannot close the way
  /// before the robot has come to look.
  void add_doubt_zone(const core::Vec2& centre, float radius_m) { doubt_zones_.push_back({centre, radius_m}); }
  void clear_doubt_zones() { doubt_zones_.clear(); }
  std::size_t doubt_zones() const { return doubt_zones_.size(); }
  /// An echo at `point` from `range_m` away falls in a doubt zone and is too far to mark
  /// there (pass kNoRange to ask about a place). O(zones).
  bool in_doubt(const core::Vec2& point, float range_m) const;
  static constexpr float kNoRange = 1e30F;

  /// The cost changes since the last plan (D* Lite repairs from them); overflowed: plan from
  /// scratch. `plan_taken()` empties them once a plan used them.
  core::CellSpan& pending() noexcept { return pending_; }
  void plan_taken() noexcept;

  core::GridView costmap() const noexcept;
  const core::OccupancyGridBase& occupancy() const noexcept;

 private:
  /// Folds occupancy changes into the costmap and keeps the cost changes for the next plan;
  /// returns them. O(changes * inflation area).
  core::CellSpan fold(const core::CellSpan& occupancy_changes);

  struct DoubtZone {
    core::Vec2 centre;
    float radius_m;
  };
  std::unique_ptr<MapStorage> maps_;
  const Profile* profile_ = nullptr;
  core::GridFrame frame_{};
  core::CellSpan pending_{};
  std::vector<core::CellXY> contacts_;  ///< cells a bumper found occupied
  std::vector<DoubtZone> doubt_zones_;
};

}  // namespace fastnav::nav::detail
