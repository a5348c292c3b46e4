#pragma once
// The controller's memory: every grid, planner and buffer the navigator works on, sized in the
// type and held in the object, as the core's planners are. The composition root owns it (a
// static object on a microcontroller, one allocation of the storage object on a host) and hands
// it to the Navigator, which works through the size-erased NavigatorStorageBase, so the
// navigator's code is not templated on the capacity.
#include <algorithm>
#include <array>
#include <cstdint>
#include <span>

#include "fastnav/core/costmap.hpp"
#include "fastnav/core/dstar_lite.hpp"
#include "fastnav/core/geometry.hpp"
#include "fastnav/core/grid.hpp"
#include "fastnav/core/occupancy.hpp"
#include "fastnav/core/planner.hpp"

namespace fastnav::nav {

/// References to the storage's parts; nothing owned. Copying it would alias the storage.
class NavigatorStorageBase {
 public:
  NavigatorStorageBase(const NavigatorStorageBase&) = delete;
  NavigatorStorageBase& operator=(const NavigatorStorageBase&) = delete;

  std::int32_t max_side;                    ///< maps up to max_side x max_side cells
  core::OccupancyGridBase& occupancy;       ///< what the sonars and bumpers found
  core::CostmapBase& costmap;               ///< known map and sensed obstacles, inflated
  core::CostmapBase& known_costmap;         ///< the known map alone, inflated (the closer look)
  core::PlannerBase& astar;                 ///< the fast A* (from scratch, and one-off searches)
  core::DStarLiteBase& dstar;               ///< D* Lite (repairs its last search)
  std::span<core::CellXY> occupancy_changes;  ///< one sensing's occupancy changes
  std::span<core::CellXY> cost_changes;       ///< one fold's cost changes
  std::span<core::CellXY> pending;            ///< cost changes since the last plan
  std::span<core::CellXY> path_cells;         ///< the route in cells
  std::span<core::CellXY> kept_cells;         ///< the route before a periodic replan
  std::span<core::Vec2> path_m;               ///< the route in map metres (from the robot, escape way, cells)
  std::span<core::Vec2> trail;                ///< where the robot has been, one position a cycle
  std::span<core::CellXY> contacts;           ///< cells a bumper found occupied

 protected:
  NavigatorStorageBase(std::int32_t side, core::OccupancyGridBase& occ, core::CostmapBase& costs,
                       core::CostmapBase& known_costs, core::PlannerBase& fast_astar, core::DStarLiteBase& dstar_lite,
                       std::span<core::CellXY> occ_changes, std::span<core::CellXY> cost_changes_,
                       std::span<core::CellXY> pending_, std::span<core::CellXY> path, std::span<core::CellXY> kept,
                       std::span<core::Vec2> metres, std::span<core::Vec2> trail_,
                       std::span<core::CellXY> contacts_) noexcept
      : max_side(side), occupancy(occ), costmap(costs), known_costmap(known_costs), astar(fast_astar),
        dstar(dstar_lite),
        occupancy_changes(occ_changes), cost_changes(cost_changes_), pending(pending_), path_cells(path),
        kept_cells(kept), path_m(metres), trail(trail_), contacts(contacts_) {}
  ~NavigatorStorageBase() = default;
};

namespace detail {

/// The buffers' sizes for maps up to MaxSide a side: a list holds at most every cell (and
/// never more than the host's 2^16, 2^14 for one sensing).
template <std::int32_t MaxSide>
struct StorageSizes {
  static constexpr std::uint32_t cells = static_cast<std::uint32_t>(MaxSide) * static_cast<std::uint32_t>(MaxSide);
  static constexpr std::uint32_t change_list = std::min<std::uint32_t>(cells, 1U << 16);
  static constexpr std::uint32_t sensing_list = std::min<std::uint32_t>(cells, 1U << 14);
  static constexpr std::uint32_t path = std::min<std::uint32_t>(cells, 1U << 16);
  /// The robot, the escape's way (at most 64 cells) and the path's cells.
  static constexpr std::uint32_t path_points = path + 66;
};

template <std::int32_t MaxSide, std::uint32_t TrailCapacity, std::uint32_t ContactCapacity>
struct NavigatorArrays {
  using Sizes = StorageSizes<MaxSide>;
  core::OccupancyGrid<MaxSide, MaxSide> occupancy_store;
  core::Costmap<MaxSide, MaxSide> costmap_store;
  core::Costmap<MaxSide, MaxSide> known_costmap_store;
  core::FastAStar<MaxSide, MaxSide> astar_store;
  core::DStarLite<MaxSide, MaxSide> dstar_store;
  std::array<core::CellXY, Sizes::sensing_list> occupancy_changes_store;
  std::array<core::CellXY, Sizes::change_list> cost_changes_store;
  std::array<core::CellXY, Sizes::change_list> pending_store;
  std::array<core::CellXY, Sizes::path> path_cells_store;
  std::array<core::CellXY, Sizes::path> kept_cells_store;
  std::array<core::Vec2, Sizes::path_points> path_m_store;
  std::array<core::Vec2, TrailCapacity> trail_store;
  std::array<core::CellXY, ContactCapacity> contacts_store;
};

}  // namespace detail

/// Cycles of trail kept by default: 819 s at the Pioneer's 100 ms, above the default run's
/// 600 s limit, so a host run keeps all of it; a longer run keeps the newer half when full.
inline constexpr std::uint32_t kDefaultTrailCycles = 8192;
/// Distinct bumper contact cells kept (each contact marks at most 18).
inline constexpr std::uint32_t kDefaultContactCells = 1024;

/// Storage for maps up to MaxSide x MaxSide cells, TrailCapacity cycles of trail and
/// ContactCapacity contact cells. Construction zero-fills it: O(MaxSide^2); allocates nothing.
/// Large (about 70 bytes a cell): put it in static storage, or allocate the object on a host.
template <std::int32_t MaxSide, std::uint32_t TrailCapacity = kDefaultTrailCycles,
          std::uint32_t ContactCapacity = kDefaultContactCells>
class NavigatorStorage final : private detail::NavigatorArrays<MaxSide, TrailCapacity, ContactCapacity>,
                               public NavigatorStorageBase {
  using A = detail::NavigatorArrays<MaxSide, TrailCapacity, ContactCapacity>;
  static_assert(MaxSide >= 1, "a map has a cell");
  static_assert(TrailCapacity >= 2 && ContactCapacity >= 18, "a trail has a segment and a contact its arc");

 public:
  NavigatorStorage() noexcept
      : A(),
        NavigatorStorageBase(MaxSide, A::occupancy_store, A::costmap_store, A::known_costmap_store, A::astar_store,
                             A::dstar_store, A::occupancy_changes_store, A::cost_changes_store, A::pending_store,
                             A::path_cells_store, A::kept_cells_store, A::path_m_store, A::trail_store,
                             A::contacts_store) {}
};

}  // namespace fastnav::nav
