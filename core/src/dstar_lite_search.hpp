#pragma once
// The algorithm of D* Lite (the optimised version, Koenig & Likhachev 2005, Fig. 4) over the
// storage of a DStarLiteBase: vertex state, UpdateVertex, ComputeShortestPath and the path
// walk. One object per replan() call; the state it works on lives in the planner.
//
// The search runs backward: g(s) and rhs(s) estimate the cost from s to the goal, and
//   rhs(s) = min over successors s' of c(s, s') + g(s'),   rhs(goal) = 0,
// where c(s, s') is the cost of entering s' (straight or diagonal). A blocked cell has no edges.
// Predecessors and successors are the same cells (passability and the corner rule are
// symmetric); only the costs differ: c(s, u) is u's entry cost.
#include <cstdint>

#include "dstar_lite_queue.hpp"
#include "fastnav/core/dstar_lite.hpp"

namespace fastnav::core {

inline constexpr std::uint32_t kDStarInf = 0xFFFFFFFFU;

template <bool Eight>
class DStarLiteBase::Search {
  using DStarKey = detail::DStarKey;
  using DStarQueue = detail::DStarQueue;

 public:
  Search(DStarLiteBase& p, const GridView& grid, std::uint32_t start, std::uint32_t goal) noexcept
      : p_(p),
        cells_(grid.cells),
        stride_(static_cast<std::uint32_t>(grid.stride())),
        queue_(p.queue_, p.pos_, p.queue_capacity_, p.queue_size_),
        start_(start),
        goal_(goal),
        start_x_(start % stride_),
        start_y_(start / stride_) {}

  /// Makes the goal the only inconsistent vertex (a fresh search; the caller bumped the generation).
  void seed_goal() noexcept {
    touch(goal_);
    p_.rhs_[goal_] = 0;
    update_vertex(goal_);
  }

  /// A changed cell alters the edges into it, out of it, and (as a corner) the diagonals
  /// between its orthogonal neighbours: every tail of those edges is the cell or one of its
  /// 8 neighbours, so their rhs are recomputed from the current grid.
  void cell_changed(std::uint32_t c) noexcept {
    const std::uint32_t s = stride_;
    const std::uint32_t around[9] = {c, c - s, c + s, c - 1, c + 1, c - s - 1, c - s + 1, c + s - 1, c + s + 1};
    for (const std::uint32_t u : around) {
      if (u == goal_) continue;
      touch(u);
      const std::uint32_t r = compute_rhs(u);
      ++p_.stats_.changed_vertices;
      if (r == p_.rhs_[u] && p_.g_[u] == p_.rhs_[u]) continue;  // still consistent: nothing to queue
      p_.rhs_[u] = r;
      update_vertex(u);
    }
  }

  /// ComputeShortestPath. Returns found (the start's distance is final), budget_exhausted,
  /// open_list_full or cost_overflow; `expansions` counts the vertices expanded.
  PlanStatus compute_shortest_path(std::uint32_t budget) noexcept {
    DStarLiteStats& stats = p_.stats_;
    for (;;) {
      if (queue_full_) return PlanStatus::open_list_full;
      if (overflow_) return PlanStatus::cost_overflow;
      if (queue_.empty()) return PlanStatus::found;
      const DStarKey top = queue_.top_key();
      if (!(top < key(start_)) && !(rhs_of(start_) > g_of(start_))) return PlanStatus::found;
      if (stats.expansions == budget) return PlanStatus::budget_exhausted;
      const std::uint32_t u = queue_.top();
      const DStarKey fresh = key(u);
      if (top < fresh) {  // km or the start moved since u was queued: re-queue, not an expansion
        queue_.update(u, fresh);
        ++stats.key_updates;
        continue;
      }
      ++stats.expansions;
      if (p_.g_[u] > p_.rhs_[u]) {
        lower(u);
      } else {
        raise(u);
      }
    }
  }

  /// Walks from the start along the successor of least c + g and writes the cells into `path`.
  /// Call after compute_shortest_path() returned found.
  PlanResult extract_path(const GridView& grid, PathSpan& path) noexcept {
    PlanResult r;
    if (rhs_of(start_) == kDStarInf) return r.status = PlanStatus::no_path, r;
    std::uint64_t cost = 0;
    std::uint32_t cells = 1;
    if (path.capacity > 0) path.data[0] = grid.cell(start_);
    // Each step lowers g strictly (costs are positive), so the walk ends within the map's cells.
    const auto limit = static_cast<std::uint32_t>(grid.padded_cells());
    for (std::uint32_t s = start_; s != goal_;) {
      std::uint64_t best = kDStarInf;
      std::uint32_t next = s;
      std::uint32_t step = 0;
      for_each_neighbour(s, [&](std::uint32_t v, const std::uint32_t* table) noexcept {
        const std::uint32_t gv = g_of(v);
        if (gv == kDStarInf) return;
        const std::uint64_t through = std::uint64_t{table[cells_[v]]} + gv;
        if (through < best) {
          best = through;
          next = v;
          step = table[cells_[v]];
        }
      });
      if (next == s || cells == limit) return r.status = PlanStatus::no_path, r;  // unreachable by the theorem
      cost += step;
      if (path.capacity > cells) path.data[cells] = grid.cell(next);
      ++cells;
      s = next;
    }
    if (cost >= kDStarInf) return r.status = PlanStatus::cost_overflow, r;
    r.cost_units = static_cast<std::uint32_t>(cost);
    r.path_cells = cells;
    if (cells > path.capacity) return r.status = PlanStatus::path_buffer_too_small, r;
    path.size = cells;
    r.status = PlanStatus::found;
    return r;
  }

 private:
  bool passable(std::uint32_t i) const noexcept { return p_.straight_[cells_[i]] != 0; }

  // Per-cell state is valid only when written in this generation: older state reads as
  // g = rhs = infinity, not queued, so a start-over never clears the arrays.
  void touch(std::uint32_t i) noexcept {
    if (p_.mark_[i] == p_.generation_) return;
    p_.mark_[i] = p_.generation_;
    p_.g_[i] = kDStarInf;
    p_.rhs_[i] = kDStarInf;
    p_.pos_[i] = DStarQueue::absent;
  }
  std::uint32_t g_of(std::uint32_t i) const noexcept { return p_.mark_[i] == p_.generation_ ? p_.g_[i] : kDStarInf; }
  std::uint32_t rhs_of(std::uint32_t i) const noexcept {
    return p_.mark_[i] == p_.generation_ ? p_.rhs_[i] : kDStarInf;
  }

  // step + g, infinite when g is; a finite sum that no longer fits is flagged as an overflow.
  std::uint32_t add(std::uint32_t step, std::uint32_t g) noexcept {
    if (g == kDStarInf) return kDStarInf;
    const std::uint64_t sum = std::uint64_t{step} + g;
    if (sum >= kDStarInf) {
      overflow_ = true;
      return kDStarInf;
    }
    return static_cast<std::uint32_t>(sum);
  }

  // The key. Its first part is D* Lite's k1 = min(g, rhs) + h(start, s) + km. Ties on k1 are
  // broken in two steps (the lowest bit of k1, then k2):
  //  - underconsistent vertices (g < rhs) first, by smaller g: this is all that correctness asks
  //    of D* Lite's secondary key: a stale, too-low g must be raised before an overconsistent
  //    vertex takes a value that went through it (see the proof sketch in dstar_lite.hpp);
  //  - then the others by larger rhs, i.e. nearer the robot: as FastAStar prefers larger g, the
  //    search dives along one of the many equal-cost octile paths instead of widening over all.
  // The bit and k2 are refreshed whenever g or rhs change; only k1 goes stale (a lower bound).
  DStarKey key(std::uint32_t i) const noexcept {
    const std::uint32_t g = g_of(i);
    const std::uint32_t rhs = rhs_of(i);
    const bool under = g < rhs;
    const std::uint32_t m = under ? g : rhs;
    if (m == kDStarInf) return DStarKey{~std::uint64_t{0}, kDStarInf};
    const std::uint32_t x = i % stride_;
    const std::uint32_t y = i / stride_;
    const std::uint32_t dx = x > start_x_ ? x - start_x_ : start_x_ - x;
    const std::uint32_t dy = y > start_y_ ? y - start_y_ : start_y_ - y;
    const std::uint64_t k1 = m + heuristic::Octile::h(dx, dy) + p_.km_;
    return DStarKey{(k1 << 1) | (under ? 0U : 1U), under ? g : kDStarInf - rhs};
  }

  // Calls f(v, table) for every cell v that a passable u can step to (and that can step to u),
  // in the fixed order N, S, W, E, NW, NE, SW, SE; table[cells[x]] is the cost of entering x.
  template <class F>
  void for_each_neighbour(std::uint32_t u, F&& f) const noexcept {
    if (!passable(u)) return;
    const std::uint32_t* straight = p_.straight_.data();
    const std::uint32_t n = u - stride_, s = u + stride_, w = u - 1, e = u + 1;
    const bool pn = passable(n), ps = passable(s), pw = passable(w), pe = passable(e);
    if (pn) f(n, straight);
    if (ps) f(s, straight);
    if (pw) f(w, straight);
    if (pe) f(e, straight);
    if constexpr (Eight) {
      const std::uint32_t* diagonal = p_.diagonal_.data();
      if (pn && pw && passable(n - 1)) f(n - 1, diagonal);
      if (pn && pe && passable(n + 1)) f(n + 1, diagonal);
      if (ps && pw && passable(s - 1)) f(s - 1, diagonal);
      if (ps && pe && passable(s + 1)) f(s + 1, diagonal);
    }
  }

  std::uint32_t compute_rhs(std::uint32_t u) noexcept {
    std::uint32_t best = kDStarInf;
    for_each_neighbour(u, [&](std::uint32_t v, const std::uint32_t* table) noexcept {
      const std::uint32_t through = add(table[cells_[v]], g_of(v));
      best = through < best ? through : best;
    });
    return best;
  }

  // UpdateVertex for a touched u: queued exactly when inconsistent, with a fresh key.
  void update_vertex(std::uint32_t u) noexcept {
    const bool queued = queue_.contains(u);
    if (p_.g_[u] != p_.rhs_[u]) {
      if (queued) {
        queue_.update(u, key(u));
      } else if (queue_.full()) {
        queue_full_ = true;
      } else {
        queue_.insert(u, key(u));
      }
    } else if (queued) {
      queue_.remove(u);
    }
  }

  // An overconsistent u (g > rhs) takes its rhs; predecessors may now go through it.
  void lower(std::uint32_t u) noexcept {
    const std::uint32_t gu = p_.rhs_[u];
    p_.g_[u] = gu;
    queue_.remove(u);
    for_each_neighbour(u, [&](std::uint32_t s, const std::uint32_t* table) noexcept {
      if (s == goal_) return;
      const std::uint32_t through = add(table[cells_[u]], gu);
      touch(s);
      if (through < p_.rhs_[s]) {
        p_.rhs_[s] = through;
        update_vertex(s);
      }
    });
  }

  // An underconsistent u (g < rhs) becomes infinite; predecessors whose rhs came through it,
  // and u itself, recompute theirs.
  void raise(std::uint32_t u) noexcept {
    const std::uint32_t g_old = p_.g_[u];
    p_.g_[u] = kDStarInf;
    for_each_neighbour(u, [&](std::uint32_t s, const std::uint32_t* table) noexcept {
      if (s == goal_) return;
      touch(s);
      if (p_.rhs_[s] == add(table[cells_[u]], g_old)) {
        p_.rhs_[s] = compute_rhs(s);
        update_vertex(s);
      }
    });
    if (u != goal_) p_.rhs_[u] = compute_rhs(u);
    update_vertex(u);
  }

  DStarLiteBase& p_;
  const Cost* cells_;
  std::uint32_t stride_;
  DStarQueue queue_;
  std::uint32_t start_;
  std::uint32_t goal_;
  std::uint32_t start_x_;  // padded coordinates of the start, for the heuristic
  std::uint32_t start_y_;
  bool overflow_ = false;
  bool queue_full_ = false;
};

}  // namespace fastnav::core
