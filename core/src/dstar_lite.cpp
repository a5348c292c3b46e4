// D* Lite's entry point: checks the query, decides between repairing the last search and
// starting over, and runs the algorithm of dstar_lite_search.hpp.
#include "fastnav/core/dstar_lite.hpp"

#include "dstar_lite_search.hpp"

namespace fastnav::core {
namespace {

// D* Lite needs a consistent heuristic: octile at weight 1 (FastAStar's rounding, floor(256 w)).
bool supported(const PlanOptions& o) noexcept {
  return o.heuristic == Heuristic::octile && o.weight >= 1.0F && o.weight <= 255.0F && weight_q8(o.weight) == 256;
}

std::uint64_t octile_between(const GridView& grid, std::uint32_t a, std::uint32_t b) noexcept {
  const CellXY p = grid.cell(a);
  const CellXY q = grid.cell(b);
  return heuristic::Octile::h(abs_diff(p.x, q.x), abs_diff(p.y, q.y));
}

}  // namespace

void DStarLiteBase::set_step_tables(Cost unknown_as) noexcept {
  if (tables_ready_ && unknown_as_ == unknown_as) return;
  for (unsigned c = 0; c < 256; ++c) {
    straight_[c] = step::enter_cost(step::straight, static_cast<Cost>(c), unknown_as);
    diagonal_[c] = step::enter_cost(step::diagonal, static_cast<Cost>(c), unknown_as);
  }
  unknown_as_ = unknown_as;
  tables_ready_ = true;
}

void DStarLiteBase::start_over(const GridView& grid, std::uint32_t start, std::uint32_t goal,
                               const PlanOptions& options) noexcept {
  if (generation_ == 0xFFFF) {  // the marker wraps: clear it once, so no stale cell reads as current
    for (std::size_t i = 0; i < capacity_; ++i) mark_[i] = 0;
    generation_ = 0;
  }
  ++generation_;
  queue_size_ = 0;
  km_ = 0;
  goal_ = goal;
  last_start_ = start;
  width_ = grid.width;
  height_ = grid.height;
  connectivity_ = options.connectivity;
  stats_.started_over = true;
}

PlanResult DStarLiteBase::plan(const GridView& grid, CellXY start, CellXY goal, const CellSpan& changed,
                               const PlanOptions& options, PathSpan& path) noexcept {
  path.size = 0;
  stats_ = DStarLiteStats{};
  PlanResult r;
  // An early answer leaves `changed` unapplied, so until this call has searched, the next
  // call must start over.
  const bool may_repair = valid_;
  valid_ = false;
  if (!supported(options)) return r.status = PlanStatus::bad_options, r;
  if (grid.cells == nullptr || grid.padded_cells() > capacity_) return r.status = PlanStatus::map_too_large, r;
  if (!grid.contains(start)) return r.status = PlanStatus::start_outside, r;
  if (!grid.contains(goal)) return r.status = PlanStatus::goal_outside, r;
  const bool same_costs = tables_ready_ && unknown_as_ == options.unknown_as;
  set_step_tables(options.unknown_as);
  if (straight_[grid.at(start)] == step::blocked) return r.status = PlanStatus::start_blocked, r;
  if (straight_[grid.at(goal)] == step::blocked) return r.status = PlanStatus::goal_blocked, r;

  const std::uint32_t s = grid.index(start);
  const std::uint32_t t = grid.index(goal);
  const bool repair = may_repair && same_costs && !changed.overflow && t == goal_ &&
                      options.connectivity == connectivity_ && grid.width == width_ && grid.height == height_;
  if (options.connectivity == Connectivity::eight) return search<true>(grid, s, t, repair, changed, options, path);
  return search<false>(grid, s, t, repair, changed, options, path);
}

template <bool Eight>
PlanResult DStarLiteBase::search(const GridView& grid, std::uint32_t start, std::uint32_t goal, bool repair,
                                 const CellSpan& changed, const PlanOptions& options, PathSpan& path) noexcept {
  if (repair && start != last_start_) {  // the robot moved: old keys stay lower bounds
    km_ += octile_between(grid, last_start_, start);
    last_start_ = start;
  }
  if (!repair) start_over(grid, start, goal, options);
  Search<Eight> s(*this, grid, start, goal);
  if (repair) {
    for (std::uint32_t i = 0; i < changed.size; ++i) {
      if (grid.contains(changed.data[i])) s.cell_changed(grid.index(changed.data[i]));
    }
  } else {
    s.seed_goal();
  }
  const std::uint32_t budget = options.max_expansions != 0 ? options.max_expansions : 0xFFFFFFFFU;
  const PlanStatus status = s.compute_shortest_path(budget);
  PlanResult r;
  if (status == PlanStatus::found) r = s.extract_path(grid, path);
  else r.status = status;
  r.expansions = stats_.expansions;
  // An interrupted repair leaves a consistent state (the queue holds every inconsistent
  // vertex), so the next call may go on; a full queue or an overflow does not.
  valid_ = status == PlanStatus::found || status == PlanStatus::budget_exhausted;
  return r;
}

}  // namespace fastnav::core
