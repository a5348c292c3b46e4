#pragma once
// The planner interface the navigator replans through: the same call whether the planner
// searches from scratch every time (the paper's approach, the baseline) or repairs its last
// search incrementally (D* Lite). Size-erased; allocates nothing; never throws.
#include "fastnav/core/occupancy.hpp"
#include "fastnav/core/planner.hpp"

namespace fastnav::core {

class Replanner {
 public:
  Replanner() = default;
  Replanner(const Replanner&) = delete;
  Replanner& operator=(const Replanner&) = delete;

  /// Plans from `start` to `goal` on `grid`. `changed` lists the cells whose cost changed
  /// since the previous call (an overflowed span means "anything may have changed"); a new
  /// goal, new options or a grid of another size start over. Writes the path, start first,
  /// into `path`. Bounds and status as PlannerBase::plan.
  virtual PlanResult replan(const GridView& grid, CellXY start, CellXY goal, const CellSpan& changed,
                            const PlanOptions& options, PathSpan& path) noexcept = 0;
  /// Short name for reports ("fast-astar", "dstar-lite").
  virtual const char* name() const noexcept = 0;

 protected:
  ~Replanner() = default;
};

/// The baseline: a fresh fast A* search on every call (changes are not needed), with any
/// Planner: FastAStar or CompactFastAStar.
class FromScratchReplanner final : public Replanner {
 public:
  explicit FromScratchReplanner(Planner& planner) noexcept : planner_(planner) {}
  PlanResult replan(const GridView& grid, CellXY start, CellXY goal, const CellSpan&, const PlanOptions& options,
                    PathSpan& path) noexcept override {
    return planner_.plan(grid, start, goal, options, path);
  }
  const char* name() const noexcept override { return "fast-astar"; }

 private:
  Planner& planner_;
};

}  // namespace fastnav::core
