#pragma once
// The closer look: when the sensed map has no path but the known map alone has one, only
// sensed obstacles block the way, and a sonar map can close a way the world leaves open. It
// forgets what was sensed at every place that blocks the known map's way (and at the goal, if
// that is blocked), makes those places doubt zones, and lets the robot drive there and look.
// A bounded number of times: a real wall is sensed again each time.
#include <cstddef>
#include <memory>

#include "fastnav/core/costmap.hpp"
#include "fastnav/core/grid.hpp"
#include "fastnav/navigator/capacity.hpp"
#include "route.hpp"
#include "sensed_map.hpp"

namespace fastnav::nav::detail {

class CloserLook {
 public:
  /// Places a closer look forgets along the known way (the goal comes on top).
  static constexpr std::size_t kMaxDoubtZones = 8;

  CloserLook();
  ~CloserLook();
  CloserLook(const CloserLook&) = delete;
  CloserLook& operator=(const CloserLook&) = delete;

  /// A new run: no looks yet; the known costmap is made again for the new map.
  void reset() noexcept {
    count_ = 0;
    known_costmap_.reset();
  }
  /// Plans on the known map alone from `start` (with `route`'s A*; the route is empty after)
  /// and forgets the sensed obstacles on that way. False when the looks are used up
  /// (`max_looks`), the known map has no way either, or nothing sensed blocks it.
  /// O(a search on the known map + forgotten places x their discs).
  bool look(Route& route, SensedMap& sensed, const core::GridView& known, const core::GridFrame& frame,
            const core::CostmapParams& costs, core::CellXY start, core::CellXY goal, const core::Vec2& goal_m,
            float clear_radius_m, int max_looks);
  int count() const noexcept { return count_; }

 private:
  /// The known map alone, inflated: made on the first look (it is as large as the costmap).
  std::unique_ptr<core::Costmap<kMaxMapSide, kMaxMapSide>> known_costmap_;
  int count_ = 0;
};

}  // namespace fastnav::nav::detail
