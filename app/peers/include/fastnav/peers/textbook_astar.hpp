#pragma once
// The paper's "textbook" A* (Listing 1 of the fast A* paper), written literally: open and
// closed lists are plain vectors of nodes, searched linearly; there are no per-cell marker
// arrays. It is the baseline fastnav's fast A* is measured against, so it is deliberately
// O(n^2): use it on short queries only.
#include <cstdint>
#include <vector>

#include "fastnav/core/grid.hpp"
#include "fastnav/core/planner.hpp"
#include "fastnav/peers/result.hpp"

namespace fastnav::peers {

class TextbookAStar {
 public:
  /// Plans on `grid`, which must outlive this object (the view is kept, not copied). O(1).
  explicit TextbookAStar(const core::GridView& grid);

  /// Plans from `start` to `goal` with the core's moves, costs, heuristics and weight rule
  /// (options.connectivity, heuristic, weight, unknown_as, max_expansions).
  /// found = false when no path exists, start or goal is outside the map or blocked, the
  /// weight is invalid, or max_expansions ran out.
  /// Time: O(E * N) for E expansions and N nodes on the open and closed lists (every pick and
  ///   every membership test is a linear scan), i.e. O(n^2) in the cells searched.
  /// Memory: O(N) nodes; the lists keep their capacity between calls.
  PeerResult plan(core::CellXY start, core::CellXY goal, const core::PlanOptions& options);

 private:
  struct Node {
    core::CellXY cell;
    std::uint64_t g = 0;
    std::uint64_t f = 0;
    core::CellXY parent;
  };

  core::GridView grid_;
  std::vector<Node> open_;
  std::vector<Node> closed_;
};

}  // namespace fastnav::peers
