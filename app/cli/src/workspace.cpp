#include "workspace.hpp"

#include <chrono>

namespace fastnav::cli {

std::string Workspace::load(const std::string& map_path, const std::string& scen_path) {
  auto m = maps::load_movingai_map(map_path);
  if (!m) return m.error;
  auto s = maps::load_movingai_scen(scen_path);
  if (!s) return s.error;
  map = std::move(*m.value);
  scenario = std::move(*s.value);
  if (map.width > kMaxMapSide || map.height > kMaxMapSide)
    return map_path + ": " + std::to_string(map.width) + "x" + std::to_string(map.height) +
           " is larger than this build's " + std::to_string(kMaxMapSide) + "x" + std::to_string(kMaxMapSide);
  for (std::size_t i = 0; i < scenario.queries.size(); ++i) {
    const auto& q = scenario.queries[i];
    if (q.map_width != map.width || q.map_height != map.height)
      return scen_path + ": query " + std::to_string(i + 1) + " is for a " + std::to_string(q.map_width) + "x" +
             std::to_string(q.map_height) + " map, but " + map_path + " is " + std::to_string(map.width) + "x" +
             std::to_string(map.height);
  }
  if (maps::copy_to_grid(map, *grid) != core::GridStatus::ok) return map_path + ": cannot copy into the grid";
  path_cells.assign(grid->view().padded_cells(), core::CellXY{});
  return {};
}

Workspace::Timed Workspace::plan(const maps::ScenarioQuery& q, const core::PlanOptions& options) {
  core::PathSpan span{path_cells.data(), static_cast<std::uint32_t>(path_cells.size()), 0};
  const core::GridView view = grid->view();
  const auto t0 = std::chrono::steady_clock::now();
  const core::PlanResult r = planner->plan(view, q.start, q.goal, options, span);
  const auto t1 = std::chrono::steady_clock::now();
  return {r, std::chrono::duration<double, std::micro>(t1 - t0).count()};
}

Guarantee guarantee_for(const core::PlanOptions& o) {
  if (o.weight == 0.0F) return Guarantee::exact;  // Dijkstra
  if (!core::is_admissible(o.heuristic, o.connectivity)) return Guarantee::lower_bound_only;
  return o.weight <= 1.0F ? Guarantee::exact : Guarantee::bounded;
}

bool cost_ok(const maps::ScenarioQuery& q, double cost, Guarantee g, double weight) {
  // The published rounding, plus the planner's own metric: its diagonal, 1393/985, is 2.6e-7
  // (relative) short of sqrt(2).
  const double tol = maps::scen_tolerance(q) + core::step::diagonal_relative_error * q.optimal;
  if (cost < q.optimal - tol) return false;
  switch (g) {
    case Guarantee::exact: return cost <= q.optimal + tol;
    case Guarantee::bounded: return cost <= weight * q.optimal + tol;
    case Guarantee::lower_bound_only: return true;
  }
  return false;
}

}  // namespace fastnav::cli
