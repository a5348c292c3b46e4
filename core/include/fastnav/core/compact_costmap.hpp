#pragma once
// The costmap (costmap.hpp) in about 1.1 bytes per map cell instead of 7, for a
// microcontroller's RAM: the same costs for the same known map, occupancy and parameters
// after every call (tests/core/test_compact_costmap.cpp checks it against Costmap), found
// another way:
//  - it keeps a view of the known map instead of a copy: the caller keeps that map alive and
//    unchanged while the costmap uses it (on a microcontroller, a const table in flash);
//  - it keeps no per-cell obstacle counts: a cell's cost is found by looking for obstacles
//    within the inflation radius around it, so an obstacle flip re-derives the k^2 cells
//    around it at k^2 looks each, O(k^4) (k the inflation radius in cells: 4 at 10 cm for the
//    Pioneer's 0.45 m, about 6,500 looks per flip) where Costmap does O(k^2);
//  - the sensed obstacle flags are bits.
// Storage: the padded planning grid (1 byte per padded cell) and 1 bit per map cell.
#include <array>
#include <cstddef>
#include <cstdint>

#include "fastnav/core/costmap.hpp"
#include "fastnav/core/geometry.hpp"
#include "fastnav/core/grid.hpp"
#include "fastnav/core/occupancy.hpp"

namespace fastnav::core {

/// The algorithm over storage a CompactCostmap<W, H> owns. Not templated on the capacity.
/// Serves wherever a CostmapInterface& is taken (the navigator's storage).
class CompactCostmapBase : public CostmapInterface {
 public:
  CompactCostmapBase(const CompactCostmapBase&) = delete;
  CompactCostmapBase& operator=(const CompactCostmapBase&) = delete;

  /// As CostmapBase::reset (the same statuses for the same arguments), but `known` is kept as
  /// a view, not copied: its cells must stay valid and unchanged until the next reset.
  /// O(cells * k^2). All-or-nothing. Allocates nothing.
  /// (Inline, as every virtual of this class: with no out-of-line virtual function the vtable
  /// and type info are emitted where the costmap is built, so code compiled with RTTI gets
  /// them although the core is compiled without.)
  CostmapStatus reset(const GridView& known, const GridFrame& frame, const CostmapParams& params) noexcept final {
    return reset_costs(known, frame, params);
  }

  /// As CostmapBase::update: folds in the listed occupancy changes (the whole map when the
  /// list overflowed), appends every cell whose cost changed to `cost_changes` (each at most
  /// once per obstacle flip) and returns the number of obstacle flips. O(flips * k^4).
  /// Allocates nothing.
  std::uint32_t update(const OccupancyGridBase& occupancy, const CellSpan& occupancy_changes,
                       CellSpan& cost_changes) noexcept final {
    return update_costs(occupancy, occupancy_changes, cost_changes);
  }

  /// The planner's view: padded, lethal border. O(1).
  GridView view() const noexcept final { return GridView{planning_, width_, height_}; }
  std::int32_t width() const noexcept { return width_; }
  std::int32_t height() const noexcept { return height_; }
  /// O(1); lethal outside the map.
  Cost at(CellXY c) const noexcept { return view().at(c); }

 protected:
  CompactCostmapBase(Cost* planning, std::uint8_t* sensed_bits, std::int32_t max_width, std::int32_t max_height) noexcept
      : planning_(planning), sensed_(sensed_bits), max_width_(max_width), max_height_(max_height) {}
  ~CompactCostmapBase() = default;

 private:
  CostmapStatus reset_costs(const GridView& known, const GridFrame& frame, const CostmapParams& params) noexcept;
  std::uint32_t update_costs(const OccupancyGridBase& occupancy, const CellSpan& occupancy_changes,
                             CellSpan& cost_changes) noexcept;
  std::size_t flat(CellXY c) const noexcept {
    return static_cast<std::size_t>(c.y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(c.x);
  }
  bool sensed(std::size_t i) const noexcept {
    const unsigned byte = sensed_[i >> 3];
    return ((byte >> static_cast<unsigned>(i & 7U)) & 1U) != 0U;
  }
  void set_sensed(std::size_t i, bool on) noexcept;
  bool obstacle(CellXY c) const noexcept { return known_.at(c) == cost::lethal || sensed(flat(c)); }
  Cost cost_of(CellXY c) const noexcept;
  void refresh(CellXY c, CellSpan* changes) noexcept;

  Cost* planning_;        // padded (width + 2) x (height + 2)
  std::uint8_t* sensed_;  // 1 bit per map cell: the occupancy grid said occupied
  std::int32_t max_width_;
  std::int32_t max_height_;
  GridView known_{};
  std::int32_t width_ = 0;
  std::int32_t height_ = 0;
  std::int32_t reach_cells_ = 0;  // the inflation radius, in whole cells
  float inscribed2_ = 0.0F;       // squared radii, in cells^2
  float inflated2_ = 0.0F;
  Cost inflated_level_ = 48;
};

namespace detail {
template <std::int32_t MaxWidth, std::int32_t MaxHeight>
struct CompactCostmapStorage {
  static constexpr std::size_t cells = static_cast<std::size_t>(MaxWidth) * MaxHeight;
  std::array<Cost, Grid<MaxWidth, MaxHeight>::capacity_padded> planning{};
  std::array<std::uint8_t, (cells + 7) / 8> sensed{};
};
}  // namespace detail

/// CompactCostmap<MaxWidth, MaxHeight>: (MaxWidth+2)(MaxHeight+2) + MaxWidth*MaxHeight/8 bytes
/// inside the object (5,684 for 60 x 80). Allocates nothing.
template <std::int32_t MaxWidth, std::int32_t MaxHeight>
class CompactCostmap final : private detail::CompactCostmapStorage<MaxWidth, MaxHeight>, public CompactCostmapBase {
  using S = detail::CompactCostmapStorage<MaxWidth, MaxHeight>;

 public:
  static constexpr std::size_t storage_bytes = sizeof(S);
  CompactCostmap() noexcept : S(), CompactCostmapBase(S::planning.data(), S::sensed.data(), MaxWidth, MaxHeight) {}
};

}  // namespace fastnav::core
