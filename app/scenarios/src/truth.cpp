#include "fastnav/scenarios/truth.hpp"

#include <cmath>
#include <vector>

namespace fastnav::scenarios {

void inflate(const core::GridView& in, const core::GridFrame& frame, float radius_m, MapGrid& out) noexcept {
  out.resize(in.width, in.height, core::cost::free_space);
  const float r_cells = radius_m > 0.0F ? radius_m / frame.resolution_m : 0.0F;
  const auto reach = static_cast<std::int32_t>(std::floor(r_cells));
  // Compare squared cell distances with a small tolerance, so a radius of exactly k cells counts.
  const float limit = r_cells * r_cells + 1e-4F;
  for (std::int32_t y = 0; y < in.height; ++y) {
    for (std::int32_t x = 0; x < in.width; ++x) {
      bool blocked = false;
      for (std::int32_t dy = -reach; dy <= reach && !blocked; ++dy) {
        for (std::int32_t dx = -reach; dx <= reach; ++dx) {
          if (static_cast<float>(dx * dx + dy * dy) > limit) continue;
          if (in.at({x + dx, y + dy}) == core::cost::lethal) {
            blocked = true;
            break;
          }
        }
      }
      if (blocked) out.set({x, y}, core::cost::lethal);
    }
  }
}

struct TruthPlanner::Storage {
  core::FastAStar<kMaxMapSide, kMaxMapSide> planner;
  MapGrid inflated;
  MapGrid wide;  ///< plan_with_margin's grid inflated by the margin
  // Long enough for any path a scenario has; a longer one still reports that it exists.
  std::vector<core::CellXY> path = std::vector<core::CellXY>(1U << 18);
};

TruthPlanner::TruthPlanner() : storage_(std::make_unique<Storage>()) {}
TruthPlanner::~TruthPlanner() = default;

TruthPath TruthPlanner::plan(const core::GridView& world, const core::GridFrame& frame, const core::Vec2& start,
                             const core::Vec2& goal, float radius_m) {
  inflate(world, frame, radius_m, storage_->inflated);
  return search(frame, start, goal);
}

TruthPath TruthPlanner::search(const core::GridFrame& frame, const core::Vec2& start, const core::Vec2& goal) {
  core::PlanOptions options;
  options.connectivity = core::Connectivity::eight;
  options.heuristic = core::Heuristic::octile;
  options.weight = 1.0F;
  options.unknown_as = core::cost::lethal;
  core::PathSpan span{storage_->path.data(), static_cast<std::uint32_t>(storage_->path.size()), 0};
  const core::PlanResult r =
      storage_->planner.plan(storage_->inflated.view(), frame.cell_of(start), frame.cell_of(goal), options, span);
  TruthPath out;
  out.status = r.status;
  out.reachable = r.status == core::PlanStatus::found || r.status == core::PlanStatus::path_buffer_too_small;
  if (out.reachable) out.length_m = r.cost() * static_cast<double>(frame.resolution_m);
  return out;
}

TruthPath TruthPlanner::plan_with_margin(const core::GridView& world, const core::GridFrame& frame,
                                         const core::Vec2& start, const core::Vec2& goal, float radius_m,
                                         float margin_radius_m, float near_m) {
  inflate(world, frame, margin_radius_m, storage_->wide);
  inflate(world, frame, radius_m, storage_->inflated);
  MapGrid& grid = storage_->inflated;
  for (std::int32_t y = 0; y < grid.height(); ++y) {
    for (std::int32_t x = 0; x < grid.width(); ++x) {
      const core::Vec2 c = frame.center_of({x, y});
      if ((c - start).norm() > near_m && (c - goal).norm() > near_m) grid.set({x, y}, storage_->wide.view().at({x, y}));
    }
  }
  return search(frame, start, goal);
}

TruthPath plan_in_truth(const core::GridView& world, const core::GridFrame& frame, const core::Vec2& start,
                        const core::Vec2& goal, float radius_m) {
  TruthPlanner planner;
  return planner.plan(world, frame, start, goal, radius_m);
}

}  // namespace fastnav::scenarios
