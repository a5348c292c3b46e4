#pragma once
// What a peer planner reports: the same integer cost units as fastnav's core, so answers
// compare exactly.
#include <cstddef>
#include <cstdint>

namespace fastnav::peers {

struct PeerResult {
  bool found = false;
  /// Path cost in core step units: the sum of step::enter_cost along the path (found only).
  std::uint64_t cost_units = 0;
  /// Path cost in cells: cost_units / core::step::units_per_cell (a straight free step costs 1).
  double cost = 0;
  /// Nodes taken off the open list and expanded, the goal included.
  std::uint64_t expansions = 0;
  /// Cells on the path, start and goal included (found only).
  std::size_t path_cells = 0;
};

}  // namespace fastnav::peers
