#include "route.hpp"

#include <algorithm>
#include <chrono>

#include "fastnav/core/cost.hpp"
#include "planners.hpp"

namespace fastnav::nav::detail {

struct PathStorage {
  core::PathBuffer<1U << 16> path;
};

Route::Route() : planners_(std::make_unique<Planners>()), path_(std::make_unique<PathStorage>()) {}
Route::~Route() = default;

void Route::reset(bool incremental, const core::GridFrame& frame) {
  replanner_ = incremental ? planners_->incremental() : planners_->from_scratch();
  frame_ = frame;
  clear();
  path_m_.clear();
  index_ = 0;
}

void Route::clear() noexcept { path_->path.size = 0; }

Route::Outcome Route::plan(const core::GridView& costs, core::CellXY start, core::CellXY goal, const core::CellSpan& pending,
                           const Escape& escape, const core::Vec2& from, const core::Vec2& goal_m, bool periodic,
                           float keep_fraction) {
  core::PathBuffer<1U << 16>& buffer = path_->path;
  core::PlanOptions options;
  options.unknown_as = core::cost::free_space;
  core::PathSpan span{buffer.cells.data(), static_cast<std::uint32_t>(buffer.cells.size()), 0};
  // A periodic replan must not lose the current path if the new one is not adopted.
  const bool had_path = buffer.size > 0;
  const std::uint64_t current_cost = had_path ? remaining_cost(costs) : UINT64_MAX;
  if (periodic) kept_.assign(buffer.cells.begin(), buffer.cells.begin() + buffer.size);
  Outcome out;
  const auto t0 = std::chrono::steady_clock::now();
  out.result = replanner_->replan(costs, start, goal, pending, options, span);
  out.micros = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  const core::PlanResult& r = out.result;
  if (r.status != core::PlanStatus::found) {
    buffer.size = 0;
    return out;
  }
  if (periodic && had_path && static_cast<double>(r.cost_units) >= static_cast<double>(keep_fraction) * static_cast<double>(current_cost)) {
    std::copy(kept_.begin(), kept_.end(), buffer.cells.begin());  // keep the route we are on
    buffer.size = static_cast<std::uint32_t>(kept_.size());
    return out;
  }
  out.adopted = true;
  buffer.size = span.size;
  index_ = 0;
  path_m_.clear();
  path_m_.push_back(from);
  for (std::uint32_t i = 0; escape.found && i + 1 < escape.size; ++i) path_m_.push_back(frame_.center_of(escape.way[i]));
  if (escape.found) path_m_.push_back(frame_.center_of(escape.exit));
  for (std::uint32_t i = 1; i < span.size; ++i) path_m_.push_back(frame_.center_of(buffer.cells[i]));
  if (span.size <= 1) path_m_.push_back(goal_m);
  else path_m_.back() = goal_m;
  return out;
}

std::span<const core::CellXY> Route::plan_once(const core::GridView& costs, core::CellXY start, core::CellXY goal,
                                                core::PlanResult& result) {
  core::PathBuffer<1U << 16>& buffer = path_->path;
  core::PlanOptions options;
  options.unknown_as = core::cost::free_space;
  core::PathSpan span{buffer.cells.data(), static_cast<std::uint32_t>(buffer.cells.size()), 0};
  result = planners_->astar().plan(costs, start, goal, options, span);
  buffer.size = 0;
  if (result.status != core::PlanStatus::found) return {};
  return {span.data, span.size};
}

float Route::length_m() const noexcept {
  float length = 0.0F;
  for (std::size_t i = 1; i < path_m_.size(); ++i) length += (path_m_[i] - path_m_[i - 1]).norm();
  return length;
}

void Route::locate(const core::Vec2& position) {
  const core::PathBuffer<1U << 16>& buffer = path_->path;
  std::size_t best = 0;
  float best_d = 1e30F;
  for (std::uint32_t i = 0; i < buffer.size; ++i) {
    const float d = (frame_.center_of(buffer.cells[i]) - position).squaredNorm();
    if (d < best_d) {
      best_d = d;
      best = i;
    }
  }
  index_ = best;
}

bool Route::blocked(const core::GridView& costs) const {
  const core::PathBuffer<1U << 16>& buffer = path_->path;
  for (std::uint32_t i = static_cast<std::uint32_t>(index_) + 1; i < buffer.size; ++i) {
    const core::Cost c = costs.at(buffer.cells[i]);
    if (c == core::cost::lethal || c == core::cost::inscribed) return true;
  }
  return false;
}

bool Route::touched_by(const core::CellSpan& changes, float corridor_m) const {
  if (changes.overflow) return true;
  const core::PathBuffer<1U << 16>& buffer = path_->path;
  const float r_cells = corridor_m / frame_.resolution_m;
  for (std::uint32_t k = 0; k < changes.size; ++k) {
    const core::CellXY c = changes.data[k];
    for (std::uint32_t i = static_cast<std::uint32_t>(index_); i < buffer.size; ++i) {
      const core::CellXY p = buffer.cells[i];
      const float dx = static_cast<float>(p.x - c.x), dy = static_cast<float>(p.y - c.y);
      if (dx * dx + dy * dy <= r_cells * r_cells) return true;
    }
  }
  return false;
}

std::uint64_t Route::remaining_cost(const core::GridView& costs) const {
  const core::PathBuffer<1U << 16>& buffer = path_->path;
  std::uint64_t units = 0;
  for (std::uint32_t i = static_cast<std::uint32_t>(index_) + 1; i < buffer.size; ++i) {
    const core::CellXY a = buffer.cells[i - 1], b = buffer.cells[i];
    const std::uint32_t base = (a.x != b.x && a.y != b.y) ? core::step::diagonal : core::step::straight;
    const std::uint32_t e = core::step::enter_cost(base, costs.at(b), core::cost::free_space);
    if (e == core::step::blocked) return UINT64_MAX;
    units += e;
  }
  return units;
}

}  // namespace fastnav::nav::detail
