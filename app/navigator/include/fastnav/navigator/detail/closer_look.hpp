#pragma once
// The closer look: when the sensed map has no path but the known map alone has one, only
// sensed obstacles block the way, and a sonar map can close a way the world leaves open. It
// forgets what was sensed at every place that blocks the known map's way (and at the goal, if
// that is blocked), makes those places doubt zones, and lets the robot drive there and look.
// A bounded number of times: a real wall is sensed again each time.
#include "fastnav/core/costmap.hpp"
#include "fastnav/core/grid.hpp"
#include "fastnav/navigator/detail/route.hpp"
#include "fastnav/navigator/detail/sensed_map.hpp"

namespace fastnav::nav::detail {

class CloserLook {
 public:
  /// A new run: no looks yet; the known costmap is made again (on the first look) for the new
  /// map. O(1).
  void reset() noexcept {
    count_ = 0;
    known_costmap_ready_ = false;
  }
  /// Plans on the known map alone from `start` (with `route`'s A*; the route is empty after)
  /// and forgets the sensed obstacles on that way. False when the looks are used up
  /// (`max_looks`), the known map has no way either, or nothing sensed blocks it. The known
  /// map's costmap is built in `known_costmap` on the first look of a run.
  /// O(a search on the known map + forgotten places x their discs); allocates nothing.
  bool look(Route& route, SensedMap& sensed, core::CostmapInterface& known_costmap, const core::GridView& known,
            const core::GridFrame& frame, const core::CostmapParams& costs, core::CellXY start, core::CellXY goal,
            const core::Vec2& goal_m, float clear_radius_m, int max_looks);
  int count() const noexcept { return count_; }

 private:
  bool known_costmap_ready_ = false;
  int count_ = 0;
};

}  // namespace fastnav::nav::detail
