#pragma once
// Boost.Graph's astar_search on fastnav's grid graph: one vertex per map cell, one edge per
// allowed move (4 or 8 neighbours, no corner cutting) weighted with the core's integer cost
// of entering the target cell. Used as a typical user would: the standard astar_search call
// with its default initialisation, stopped by a visitor exception at the goal.
#include <memory>

#include "fastnav/core/cost.hpp"
#include "fastnav/core/grid.hpp"
#include "fastnav/core/planner.hpp"
#include "fastnav/peers/result.hpp"

namespace fastnav::peers {

class BoostAStar {
 public:
  /// Builds the graph of `grid` once; later changes to the grid are not seen. Callers do not
  /// time this. Time O(cells); memory O(cells + edges): a compressed sparse row graph (12 bytes
  /// an edge, 8 a vertex) plus distance, rank and predecessor maps (24 bytes a cell), about
  /// 130 bytes a cell on an open 8-connected map.
  explicit BoostAStar(const core::GridView& grid, core::Connectivity connectivity = core::Connectivity::eight,
                      core::Cost unknown_as = core::cost::lethal);
  ~BoostAStar();
  BoostAStar(BoostAStar&&) noexcept;
  BoostAStar& operator=(BoostAStar&&) noexcept;
  BoostAStar(const BoostAStar&) = delete;
  BoostAStar& operator=(const BoostAStar&) = delete;

  /// Plans from `start` to `goal` with the core's heuristic in step units, weighted by the
  /// core's rule (floor(w * 256) / 256). found = false when no path exists, start or goal is
  /// outside the map or blocked, or the weight is invalid (negative, above 255, NaN).
  /// Time: O(cells) for astar_search's default initialisation, plus O(E log V) for E
  ///   expansions. Memory: astar_search allocates its colour map and heap index per call.
  /// Throws only std::bad_alloc; the goal-found exception never leaves this call.
  PeerResult plan(core::CellXY start, core::CellXY goal, core::Heuristic heuristic = core::Heuristic::octile,
                  double weight = 1.0);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fastnav::peers
