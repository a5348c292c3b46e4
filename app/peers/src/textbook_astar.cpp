#include "fastnav/peers/textbook_astar.hpp"

#include <algorithm>

#include "fastnav/peers/heuristic.hpp"

namespace fastnav::peers {
namespace {

struct Move {
  std::int32_t dx;
  std::int32_t dy;
};
// The core's order: N, S, W, E, then NW, NE, SW, SE (order only breaks ties between equal paths).
constexpr Move kMoves[8] = {{0, -1}, {0, 1}, {-1, 0}, {1, 0}, {-1, -1}, {1, -1}, {-1, 1}, {1, 1}};

}  // namespace

TextbookAStar::TextbookAStar(const core::GridView& grid) : grid_(grid) {}

PeerResult TextbookAStar::plan(core::CellXY start, core::CellXY goal, const core::PlanOptions& options) {
  PeerResult r;
  const std::optional<std::uint32_t> wq = weight_q8(static_cast<double>(options.weight));
  if (!wq || !grid_.contains(start) || !grid_.contains(goal)) return r;
  auto enter = [&](core::CellXY c, std::uint32_t base) {
    return core::step::enter_cost(base, grid_.at(c), options.unknown_as);
  };
  if (enter(start, 1) == core::step::blocked || enter(goal, 1) == core::step::blocked) return r;
  auto h = [&](core::CellXY c) {
    return weighted(heuristic_units(options.heuristic, abs_diff(c.x, goal.x), abs_diff(c.y, goal.y)), *wq);
  };
  const int moves = options.connectivity == core::Connectivity::eight ? 8 : 4;

  // initialize the open and closed lists; the start node is its own parent.
  open_.clear();
  closed_.clear();
  open_.push_back(Node{start, 0, h(start), start});
  while (!open_.empty()) {
    // get node n from the open list with the lowest f(n); ties toward larger g, like fastnav.
    std::size_t best = 0;
    for (std::size_t i = 1; i < open_.size(); ++i) {
      const Node& a = open_[i];
      const Node& b = open_[best];
      if (a.f < b.f || (a.f == b.f && a.g > b.g)) best = i;
    }
    if (options.max_expansions != 0 && r.expansions == options.max_expansions) return r;
    const Node n = open_[best];
    open_[best] = open_.back();
    open_.pop_back();
    // add n to the closed list
    closed_.push_back(n);
    ++r.expansions;
    if (n.cell == goal) {
      // return solution: walk the parents back to the start by searching the lists. A parent
      // is on the closed list unless it was reopened since (w > 1 or an inconsistent
      // heuristic); then its better copy is on the open list. Parents' g strictly decreases
      // along the walk, so it ends at the start.
      auto find = [&](core::CellXY c) -> const Node* {
        for (const Node& m : closed_)
          if (m.cell == c) return &m;
        for (const Node& m : open_)
          if (m.cell == c) return &m;
        return nullptr;
      };
      std::size_t cells = 1;
      for (const Node* m = &closed_.back(); m != nullptr && !(m->cell == start); m = find(m->parent)) ++cells;
      r.found = true;
      r.cost_units = n.g;
      r.cost = static_cast<double>(n.g) / core::step::units_per_cell;
      r.path_cells = cells;
      return r;
    }
    // generate each successor n' of n (no corner cutting: a diagonal needs both orthogonals).
    for (int d = 0; d < moves; ++d) {
      const Move mv = kMoves[d];
      const core::CellXY next{n.cell.x + mv.dx, n.cell.y + mv.dy};
      const bool diagonal = mv.dx != 0 && mv.dy != 0;
      const std::uint32_t step = enter(next, diagonal ? core::step::diagonal : core::step::straight);
      if (step == core::step::blocked) continue;
      if (diagonal && (enter({n.cell.x + mv.dx, n.cell.y}, 1) == core::step::blocked ||
                       enter({n.cell.x, n.cell.y + mv.dy}, 1) == core::step::blocked))
        continue;
      Node s{next, n.g + step, 0, n.cell};
      s.f = s.g + h(next);
      auto same_and_as_good = [&](const Node& m) { return m.cell == s.cell && m.f <= s.f; };
      // if n' is contained in open (then closed) and the existing node is as good or better, discard n'
      if (std::any_of(open_.begin(), open_.end(), same_and_as_good)) continue;
      if (std::any_of(closed_.begin(), closed_.end(), same_and_as_good)) continue;
      // remove all occurrences of n' from open and closed and add n' to the open list
      auto same = [&](const Node& m) { return m.cell == s.cell; };
      std::erase_if(open_, same);
      std::erase_if(closed_, same);
      open_.push_back(s);
    }
  }
  // we searched all reachable nodes and still have not found a solution
  return r;
}

}  // namespace fastnav::peers
