#pragma once
// The planner's grid: the known map, plus the obstacles the sonars found, inflated by the
// robot's radius. Kept up to date incrementally: an occupancy change touches only the cells
// within the inflation radius of the cells whose obstacle state flipped, never the whole map.
//
// The known map is authoritative for its own obstacles: sensed free space never clears a
// known wall, so a sonar beam that grazes a wall (specular reflection, no echo) cannot erase
// it. Sensed obstacles come and go with the occupancy grid.
#include <array>
#include <cstdint>

#include "fastnav/core/geometry.hpp"
#include "fastnav/core/grid.hpp"
#include "fastnav/core/occupancy.hpp"
#include "fastnav/core/robot.hpp"

namespace fastnav::core {

struct CostmapParams {
  /// Inscribed at the body's radius, the band `band_m` wider. O(1).
  static CostmapParams for_body(const RobotBody& body, float band_m = 0.2F) noexcept {
    CostmapParams p;
    p.inscribed_radius_m = body.radius_m;
    p.inflation_radius_m = body.radius_m + band_m;
    return p;
  }
  // The radii come from the robot's body (for_body, or the navigator's profile): no robot has
  // a default. Zero: no inflation.
  float inscribed_radius_m = 0.0F;   ///< the centre cannot come closer to an obstacle
  float inflation_radius_m = 0.0F;   ///< up to here a cost band keeps paths off the obstacles
  Cost inflated_level = 48;          ///< the band's cost level (entering costs 4x)
};

enum class CostmapStatus : std::uint8_t { ok, too_large, empty, bad_params };

/// What a costmap answers to, whatever its storage: CostmapBase (per-cell obstacle counts,
/// O(k^2) a flip, about 7 bytes a cell) and CompactCostmapBase (compact_costmap.hpp: the same
/// costs in about 1.1 bytes a cell, O(k^4) a flip, and a view of the known map instead of a
/// copy). The navigator holds its costmaps by it. Size-erased; allocates nothing, never throws.
class CostmapInterface {
 public:
  CostmapInterface(const CostmapInterface&) = delete;
  CostmapInterface& operator=(const CostmapInterface&) = delete;

  /// Takes the known map and builds every cost from scratch (see the implementation for
  /// whether `known` is copied or must stay unchanged until the next reset). All-or-nothing.
  virtual CostmapStatus reset(const GridView& known, const GridFrame& frame, const CostmapParams& params) noexcept = 0;
  /// Folds in the listed occupancy changes (the whole map when the list overflowed) and
  /// appends the cells whose cost changed to `cost_changes`; returns the obstacle flips.
  virtual std::uint32_t update(const OccupancyGridBase& occupancy, const CellSpan& occupancy_changes,
                               CellSpan& cost_changes) noexcept = 0;
  /// The planner's view: padded, lethal border. O(1).
  virtual GridView view() const noexcept = 0;

 protected:
  CostmapInterface() = default;
  ~CostmapInterface() = default;
};

/// The algorithm over storage a Costmap<W, H> owns. Not templated on the capacity.
class CostmapBase : public CostmapInterface {
 public:
  CostmapBase(const CostmapBase&) = delete;
  CostmapBase& operator=(const CostmapBase&) = delete;

  /// Takes the known map (its size becomes the costmap's) and builds every cost from scratch:
  /// O(cells * k^2), k the inflation radius in cells. All-or-nothing. Allocates nothing.
  /// (Inline, as every virtual of this class: with no out-of-line virtual function the vtable
  /// and type info are emitted where the costmap is built, so code compiled with RTTI gets
  /// them although the core is compiled without.)
  CostmapStatus reset(const GridView& known, const GridFrame& frame, const CostmapParams& params) noexcept final {
    return reset_costs(known, frame, params);
  }

  /// Folds in the occupancy cells listed in `occupancy_changes` (the grid must have the
  /// costmap's size) and appends every costmap cell whose cost changed to `cost_changes` (a
  /// cell that changed and changed back within the call may be listed too, and more than once).
  /// Time: O(changes * k^2). Allocates nothing. Returns the number of obstacle flips.
  /// An overflowed change list cannot say which cells changed: pass it and the whole map is
  /// re-read from `occupancy` (O(cells), still incremental in its cost updates).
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
  struct Storage {
    Cost* planning;            // padded (width + 2) x (height + 2)
    Cost* known;               // width x height
    std::uint8_t* sensed;      // 1 where the occupancy grid says occupied
    std::uint16_t* inscribed;  // obstacle cells within the inscribed radius
    std::uint16_t* inflated;   // obstacle cells within the inflation radius
    std::size_t capacity;      // map cells
    std::int32_t max_width;
    std::int32_t max_height;
  };
  explicit CostmapBase(const Storage& s) noexcept : s_(s), planning_(s.planning) {}
  ~CostmapBase() = default;

 private:
  CostmapStatus reset_costs(const GridView& known, const GridFrame& frame, const CostmapParams& params) noexcept;
  std::uint32_t update_costs(const OccupancyGridBase& occupancy, const CellSpan& occupancy_changes,
                             CellSpan& cost_changes) noexcept;
  std::size_t flat(CellXY c) const noexcept {
    return static_cast<std::size_t>(c.y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(c.x);
  }
  bool obstacle(std::size_t i) const noexcept { return s_.known[i] == cost::lethal || s_.sensed[i] != 0; }
  Cost cost_of(std::size_t i) const noexcept;
  // Adds (+1) or removes (-1) the obstacle at c from its neighbours' counts and refreshes them.
  void spread(CellXY c, int sign, CellSpan* changes) noexcept;
  void refresh(CellXY c, CellSpan* changes) noexcept;

  Storage s_;
  Cost* planning_;
  std::int32_t width_ = 0;
  std::int32_t height_ = 0;
  std::int32_t reach_cells_ = 0;       // the inflation radius, in whole cells
  float inscribed2_ = 0.0F;            // squared radii, in cells^2
  float inflated2_ = 0.0F;
  Cost inflated_level_ = 48;
};

namespace detail {
// Storage comes first among Costmap's bases, so it exists before CostmapBase points at it.
template <std::int32_t MaxWidth, std::int32_t MaxHeight>
struct CostmapStorage {
  static constexpr std::size_t cells = static_cast<std::size_t>(MaxWidth) * MaxHeight;
  std::array<std::uint16_t, cells> inscribed{};
  std::array<std::uint16_t, cells> inflated{};
  std::array<Cost, Grid<MaxWidth, MaxHeight>::capacity_padded> planning{};
  std::array<Cost, cells> known{};
  std::array<std::uint8_t, cells> sensed{};
};
}  // namespace detail

/// Costmap<MaxWidth, MaxHeight>: about 7 bytes per map cell inside the object (the padded
/// planning grid 1, the known map 1, the sensed flags 1, two counts 2 + 2). Allocates nothing.
template <std::int32_t MaxWidth, std::int32_t MaxHeight>
class Costmap final : private detail::CostmapStorage<MaxWidth, MaxHeight>, public CostmapBase {
  using S = detail::CostmapStorage<MaxWidth, MaxHeight>;

 public:
  Costmap() noexcept
      : S(), CostmapBase(Storage{S::planning.data(), S::known.data(), S::sensed.data(), S::inscribed.data(),
                                 S::inflated.data(), S::cells, MaxWidth, MaxHeight}) {}
};

}  // namespace fastnav::core
