#pragma once
// The fast A* with narrow indices, for a microcontroller's RAM: the same search as FastAStar
// (planner.hpp) -- the same open list, keys, tie-break, marker arrays, reopening and statuses,
// so it returns the same status, cost, expansions and path for every query -- over storage of
// 8 bytes per padded cell instead of 10 and 10 bytes per open slot instead of 12: the heap slot
// of each cell and the cell of each heap slot are 16-bit. Maps up to 65,535 padded cells
// (e.g. 253 x 253), which is what fits a microcontroller anyway. tests/core/test_compact_planner.cpp
// checks it against FastAStar query by query.
#include <array>
#include <cstddef>
#include <cstdint>

#include "fastnav/core/grid.hpp"
#include "fastnav/core/planner.hpp"

namespace fastnav::core {

/// The algorithm, over storage that a CompactFastAStar owns. Not templated on the capacity.
class CompactPlannerBase {
 public:
  CompactPlannerBase(const CompactPlannerBase&) = delete;
  CompactPlannerBase& operator=(const CompactPlannerBase&) = delete;

  /// As PlannerBase::plan: the same answer for the same arguments, in the same time bounds
  /// (O(E log n) for E expansions and n open cells; O(1) set-up, markers cleared once every
  /// 4095 calls). Allocates nothing, never throws; all-or-nothing on `path`.
  PlanResult plan(const GridView& grid, CellXY start, CellXY goal, const PlanOptions& options,
                  PathSpan& path) noexcept;

  /// Padded cells this planner can search.
  std::size_t capacity_cells() const noexcept { return capacity_; }
  /// Cells that may be open at once (the heap's slots; one more fits in the front slot).
  std::size_t open_capacity() const noexcept { return open_capacity_; }
  /// Bytes per padded cell: g (4), marker (2), heap slot of the cell (2).
  static constexpr std::size_t bytes_per_cell = sizeof(std::uint32_t) + sizeof(std::uint16_t) + sizeof(std::uint16_t);
  /// Bytes per open-list slot: key (8), cell (2).
  static constexpr std::size_t bytes_per_open_slot = sizeof(std::uint64_t) + sizeof(std::uint16_t);
  /// The most padded cells a compact planner can index (0xFFFF is the open list's front mark).
  static constexpr std::size_t max_cells = 0xFFFF;

 protected:
  CompactPlannerBase(std::uint32_t* g, std::uint16_t* mark, std::uint64_t* keys, std::uint16_t* slots,
                     std::uint16_t* pos, std::size_t capacity, std::size_t open_capacity) noexcept
      : g_(g), mark_(mark), keys_(keys), slots_(slots), pos_(pos), capacity_(capacity), open_capacity_(open_capacity) {}
  ~CompactPlannerBase() = default;

 private:
  template <class H, bool Eight>
  PlanResult search(const GridView& grid, std::uint32_t start, std::uint32_t goal, const PlanOptions& options,
                    PathSpan& path) noexcept;
  std::uint16_t next_search_id() noexcept;

  std::uint32_t* g_;
  std::uint16_t* mark_;   // (search id << 4) | closed << 3 | direction from the parent
  std::uint64_t* keys_;   // open list: key of each heap slot
  std::uint16_t* slots_;  // open list: cell of each heap slot
  std::uint16_t* pos_;    // open list: heap slot of each open cell
  std::size_t capacity_;
  std::size_t open_capacity_;
  std::uint16_t search_id_ = 0;
  Cost unknown_as_ = cost::lethal;
  bool tables_ready_ = false;
  std::array<std::uint32_t, 256> straight_{};  // step cost by cell value, 0 = blocked
  std::array<std::uint32_t, 256> diagonal_{};
};

namespace detail {
template <std::size_t Cells, std::size_t OpenSlots>
struct CompactPlannerStorage {  // widest first, so no padding between the arrays
  std::array<std::uint64_t, OpenSlots> keys{};
  std::array<std::uint32_t, Cells> g{};
  std::array<std::uint16_t, Cells> mark{};
  std::array<std::uint16_t, Cells> pos{};
  std::array<std::uint16_t, OpenSlots> slots{};
};
}  // namespace detail

/// CompactFastAStar<MaxWidth, MaxHeight, OpenCapacity>: FastAStar's search in
/// bytes_per_cell (8) per padded cell plus bytes_per_open_slot (10) per open slot, inside the
/// object. OpenCapacity defaults to every cell; a smaller one makes plan() answer
/// open_list_full when more cells are open at once, exactly where FastAStar with the same
/// OpenCapacity would. Put it in static storage.
template <std::int32_t MaxWidth, std::int32_t MaxHeight,
          std::size_t OpenCapacity = Grid<MaxWidth, MaxHeight>::capacity_padded>
class CompactFastAStar final
    : private detail::CompactPlannerStorage<Grid<MaxWidth, MaxHeight>::capacity_padded, OpenCapacity>,
      public CompactPlannerBase {
  using Storage = detail::CompactPlannerStorage<Grid<MaxWidth, MaxHeight>::capacity_padded, OpenCapacity>;
  static_assert(OpenCapacity >= 1, "the open list needs a slot");
  static_assert(Grid<MaxWidth, MaxHeight>::capacity_padded <= max_cells,
                "a compact planner indexes cells in 16 bits: use FastAStar for larger maps");
  static_assert(OpenCapacity < 0xFFFF, "heap slots are 16-bit and 0xFFFF marks the front slot");

 public:
  static constexpr std::size_t capacity = Grid<MaxWidth, MaxHeight>::capacity_padded;
  static constexpr std::size_t open_slots = OpenCapacity;
  /// The whole planner's arrays, in bytes.
  static constexpr std::size_t storage_bytes = capacity * bytes_per_cell + open_slots * bytes_per_open_slot;
  static_assert(sizeof(Storage) - storage_bytes < alignof(Storage), "the byte counts must describe the storage");
  /// O(capacity): zero-fills the storage. Allocates nothing.
  CompactFastAStar() noexcept
      : Storage(),
        CompactPlannerBase(Storage::g.data(), Storage::mark.data(), Storage::keys.data(), Storage::slots.data(),
                           Storage::pos.data(), capacity, OpenCapacity) {}
};

}  // namespace fastnav::core
