#pragma once
// D* Lite (Koenig & Likhachev, "Fast Replanning for Navigation in Unknown Terrain", 2005, the
// optimised version of its Fig. 4): an incremental planner behind core::Replanner. It searches
// backward, from the goal toward the robot, and keeps its g / rhs values between calls, so a
// change near the robot repairs only the vertices whose distance to the goal it changed.
//  - the same graph and integer costs as FastAStar (core/cost.hpp): entering a cell costs
//    step::enter_cost(straight or diagonal, cell, unknown_as); lethal, inscribed and (by default)
//    unknown cells are impassable; a diagonal step needs both orthogonal neighbours passable;
//  - exactly optimal: the octile heuristic at weight 1 is consistent on this graph (every step
//    costs at least its free-space cost), which D* Lite needs. Other heuristics and weights
//    are refused with PlanStatus::bad_options; both connectivities are supported;
//  - fixed memory inside the object (DStarLite<W, H>), no allocation, no exceptions.
// The caller's contract: between two calls, the grid differs only in the cells listed in
// `changed` (an overflowed span means "anything may have changed" and starts over).
//
// One departure from the paper: ties on k1 are not broken by smaller min(g, rhs) alone, but
// underconsistent vertices (g < rhs) first, then the others by larger rhs (toward the robot,
// as FastAStar prefers larger g; the paper's rule widens over every equal-cost octile path).
// Why this keeps the paper's guarantees: its secondary key is needed only where k1 ties
// between an overconsistent u whose rhs went through a stale, too-low g and the underconsistent
// vertex x at the end of that chain (k1(x) <= k1(u) by consistency of h); "underconsistent
// first" orders x before u as the paper's rule does. Every other case of the proof (an
// overconsistent vertex expanded with a too-high rhs; the termination test; following the
// least c + g successors from the start) rests on strict k1 inequalities or the same ordering
// of underconsistent vertices before the start's key, so the expanded g values, the stopping
// point and the extracted path are exact. The property tests check it against FastAStar.
#include <array>
#include <cstddef>
#include <cstdint>

#include "fastnav/core/replanner.hpp"

namespace fastnav::core {

namespace detail {
/// One slot of D* Lite's priority queue: the key (k1, k2) and the vertex, 16 bytes. k1 is
/// 64-bit because it adds the heuristic and the key modifier km to a 32-bit cost.
struct DStarQueueEntry {
  std::uint64_t k1;
  std::uint32_t k2;
  std::uint32_t cell;
};
}  // namespace detail

/// What the last replan() did, beyond PlanResult (for tests and benchmarks).
struct DStarLiteStats {
  std::uint32_t expansions = 0;        ///< vertices popped and made consistent (= PlanResult::expansions)
  std::uint32_t key_updates = 0;       ///< popped vertices only re-queued with a fresher key (not expanded)
  std::uint32_t changed_vertices = 0;  ///< vertices whose rhs was recomputed for the `changed` cells
  bool started_over = false;           ///< the call initialised and searched from scratch
};

/// The algorithm, over storage that a DStarLite<W, H> owns. Not templated on the capacity.
class DStarLiteBase : public Replanner {
 public:
  /// Plans from `start` to `goal`. Starts over (O(1) set-up: per-cell state is invalidated
  /// lazily by a generation marker; O(cells) once every 65535 start-overs) on the first call,
  /// after an error, for a new goal, a new connectivity or unknown_as, a grid of another size
  /// or an overflowed `changed`. Otherwise it moves the start (km += h(last start, start)),
  /// recomputes rhs for each changed cell and its 8 neighbours, and repairs.
  /// Time: O(9 C + (E + K) log Q) for C changed cells, E vertices expanded (each at most twice
  ///   per call: once raised, once lowered, so E <= 2 x map cells), K <= Q key refreshes (each
  ///   vertex queued when the call began at most once), at most Q queued; path extraction
  ///   O(8 L) for L cells. A repair's E is usually far below a fresh search's (see
  ///   `fastnav replan-bench`); a start-over's is like A*'s.
  /// Memory: none beyond the object; allocates nothing, never throws.
  /// Status as PlannerBase::plan: bad_options unless heuristic octile and weight 1 (as FastAStar
  ///   rounds it: floor(256 w) = 256); budget_exhausted after options.max_expansions vertices
  ///   (the search state stays valid: the next call goes on repairing); open_list_full when more
  ///   than queue_capacity() vertices are queued; cost_overflow past 2^32 - 2 units.
  /// All-or-nothing: `path.size` is the path length on `found`, else 0. The path follows, from
  ///   the start, the successor of least step cost + g (ties: N, S, W, E, NW, NE, SW, SE first);
  ///   cost_units is its exact cost, which is the optimum.
  PlanResult plan(const GridView& grid, CellXY start, CellXY goal, const CellSpan& changed, const PlanOptions& options,
                  PathSpan& path) noexcept;
  /// Replanner's call: plan(). Inline on purpose: with no out-of-line virtual function, the
  /// vtable is emitted where the planner is built, so code compiled with RTTI (tests, the app)
  /// gets its type info even though the core is compiled without.
  PlanResult replan(const GridView& grid, CellXY start, CellXY goal, const CellSpan& changed,
                    const PlanOptions& options, PathSpan& path) noexcept override {
    return plan(grid, start, goal, changed, options, path);
  }
  const char* name() const noexcept override { return "dstar-lite"; }

  /// Forgets the search: the next replan() starts over. O(1).
  void reset() noexcept { valid_ = false; }
  /// What the last replan() did. O(1).
  const DStarLiteStats& last_stats() const noexcept { return stats_; }
  /// Padded cells (map cells plus a one-cell border) this planner can search.
  std::size_t capacity_cells() const noexcept { return capacity_; }
  /// Vertices that may be queued at once.
  std::size_t queue_capacity() const noexcept { return queue_capacity_; }
  /// Bytes per padded cell: g (4), rhs (4), queue slot of the cell (4), generation marker (2).
  static constexpr std::size_t bytes_per_cell = 3 * sizeof(std::uint32_t) + sizeof(std::uint16_t);
  /// Bytes per queue slot: k1 (8), k2 (4), cell (4).
  static constexpr std::size_t bytes_per_queue_slot = sizeof(detail::DStarQueueEntry);

 protected:
  DStarLiteBase(std::uint32_t* g, std::uint32_t* rhs, std::uint32_t* pos, std::uint16_t* mark,
                detail::DStarQueueEntry* queue, std::size_t capacity, std::size_t queue_capacity) noexcept
      : g_(g), rhs_(rhs), pos_(pos), mark_(mark), queue_(queue), capacity_(capacity), queue_capacity_(queue_capacity) {}
  ~DStarLiteBase() = default;

 private:
  template <bool Eight>
  class Search;  // the algorithm proper (core/src/dstar_lite_search.hpp)

  template <bool Eight>
  PlanResult search(const GridView& grid, std::uint32_t start, std::uint32_t goal, bool repair,
                    const CellSpan& changed, const PlanOptions& options, PathSpan& path) noexcept;
  void set_step_tables(Cost unknown_as) noexcept;
  void start_over(const GridView& grid, std::uint32_t start, std::uint32_t goal, const PlanOptions& options) noexcept;

  std::uint32_t* g_;
  std::uint32_t* rhs_;
  std::uint32_t* pos_;   // queue slot of each queued vertex
  std::uint16_t* mark_;  // generation in which the cell's g, rhs and pos were last written
  detail::DStarQueueEntry* queue_;
  std::size_t capacity_;
  std::size_t queue_capacity_;
  std::size_t queue_size_ = 0;

  // The search being repaired: valid_ says whether the next call may repair it.
  bool valid_ = false;
  std::uint16_t generation_ = 0;
  std::uint32_t goal_ = 0;        // padded index
  std::uint32_t last_start_ = 0;  // padded index of the start the keys were computed for
  std::uint64_t km_ = 0;          // D* Lite's key modifier: the heuristic distance the start moved
  std::int32_t width_ = 0;
  std::int32_t height_ = 0;
  Connectivity connectivity_ = Connectivity::eight;
  Cost unknown_as_ = cost::lethal;
  bool tables_ready_ = false;
  std::array<std::uint32_t, 256> straight_{};  // step cost by cell value, 0 = blocked
  std::array<std::uint32_t, 256> diagonal_{};
  DStarLiteStats stats_{};
};

namespace detail {
// Storage comes first among DStarLite's bases, so it exists before DStarLiteBase points at it.
template <std::size_t Cells, std::size_t QueueSlots>
struct DStarLiteStorage {  // widest first, so no padding between the arrays
  std::array<DStarQueueEntry, QueueSlots> queue{};
  std::array<std::uint32_t, Cells> g{};
  std::array<std::uint32_t, Cells> rhs{};
  std::array<std::uint32_t, Cells> pos{};
  std::array<std::uint16_t, Cells> mark{};
};
}  // namespace detail

/// DStarLite<MaxWidth, MaxHeight, QueueCapacity>: D* Lite for maps up to that size, storage
/// inside the object: bytes_per_cell per padded cell plus bytes_per_queue_slot per queue slot
/// (30 bytes per cell with the default queue of every cell, which can never fill; a smaller
/// one makes replan() answer open_list_full when more vertices are queued at once).
/// Put large planners in static storage.
template <std::int32_t MaxWidth, std::int32_t MaxHeight,
          std::size_t QueueCapacity = Grid<MaxWidth, MaxHeight>::capacity_padded>
class DStarLite final : private detail::DStarLiteStorage<Grid<MaxWidth, MaxHeight>::capacity_padded, QueueCapacity>,
                        public DStarLiteBase {
  using Storage = detail::DStarLiteStorage<Grid<MaxWidth, MaxHeight>::capacity_padded, QueueCapacity>;
  static_assert(QueueCapacity >= 1, "the queue needs a slot");

 public:
  static constexpr std::size_t capacity = Grid<MaxWidth, MaxHeight>::capacity_padded;
  static constexpr std::size_t queue_slots = QueueCapacity;
  /// The whole planner's arrays, in bytes.
  static constexpr std::size_t storage_bytes = capacity * bytes_per_cell + queue_slots * bytes_per_queue_slot;
  static_assert(sizeof(Storage) - storage_bytes < alignof(Storage), "the byte counts must describe the storage");
  /// O(capacity): zero-fills the storage. Allocates nothing.
  DStarLite() noexcept
      : Storage(),
        DStarLiteBase(Storage::g.data(), Storage::rhs.data(), Storage::pos.data(), Storage::mark.data(),
                      Storage::queue.data(), capacity, QueueCapacity) {}
};

}  // namespace fastnav::core
