#pragma once
// Whether the goal can be reached in the ground truth, decided exactly: the fast A* on the
// world inflated by the robot's radius (its body's, as the caller gives it). Host code: the
// planner's storage (~25 MB) is on the heap.
#include <cstdint>
#include <memory>

#include "fastnav/core/geometry.hpp"
#include "fastnav/core/planner.hpp"
#include "fastnav/scenarios/box.hpp"

namespace fastnav::scenarios {

/// Writes into `out` (resized to `in`'s size) a grid where a cell is lethal when the centre of
/// some lethal cell of `in` (or of a cell outside it: the outside counts as lethal) lies within
/// `radius_m` (distance <= radius) of its centre, and free otherwise. O(cells * (r / res)^2).
void inflate(const core::GridView& in, const core::GridFrame& frame, float radius_m, MapGrid& out) noexcept;

struct TruthPath {
  core::PlanStatus status = core::PlanStatus::no_path;
  bool reachable = false;  ///< a path exists (status found, or found but longer than the buffer)
  double length_m = 0.0;   ///< its octile length when reachable, else 0
};

/// Plans in the inflated truth from the cell of `start` to the cell of `goal` (8-connectivity,
/// no corner cutting, octile heuristic, w = 1, so the length is optimal). Reuses its storage
/// across calls; one instance is not safe to share between threads.
class TruthPlanner {
 public:
  TruthPlanner();  ///< allocates the planner and the inflated grid (~27 MB together)
  ~TruthPlanner();
  TruthPlanner(const TruthPlanner&) = delete;
  TruthPlanner& operator=(const TruthPlanner&) = delete;

  /// O(cells * (r / res)^2) for the inflation plus one A* search.
  TruthPath plan(const core::GridView& world, const core::GridFrame& frame, const core::Vec2& start,
                 const core::Vec2& goal, float radius_m);

  /// Whether a disc of `margin_radius_m` gets through everywhere except within `near_m` of the
  /// start and the goal, where a disc of `radius_m` is enough (a start or goal may stand nearer
  /// a wall than the margin). O(cells * (margin / res)^2) plus one A* search.
  TruthPath plan_with_margin(const core::GridView& world, const core::GridFrame& frame, const core::Vec2& start,
                             const core::Vec2& goal, float radius_m, float margin_radius_m, float near_m);

 private:
  TruthPath search(const core::GridFrame& frame, const core::Vec2& start, const core::Vec2& goal);
  struct Storage;
  std::unique_ptr<Storage> storage_;
};

/// One-shot form of TruthPlanner::plan (allocates and frees the storage).
TruthPath plan_in_truth(const core::GridView& world, const core::GridFrame& frame, const core::Vec2& start,
                        const core::Vec2& goal, float radius_m);

}  // namespace fastnav::scenarios
