#pragma once
// A loaded map as the navigator and the simulator use it: a core::Grid with a core::GridFrame
// in the map's own frame (metres, x right, y up). The file's cells have row 0 at the top; the
// core's cell y grows with metric y, so core cell (x, j) is file cell (x, height - 1 - j) and
// the frame's origin is the map's (the lower-left corner of the bottom-left cell). This is the
// one place that flip is made: `fastnav run`, `fastnav plan --metres` (through cell_at_m, which
// agrees with it) and fastnav-robot-sim's world all put the same numbers at the same place.
#include <cstdint>
#include <string>

#include "fastnav/core/geometry.hpp"
#include "fastnav/core/grid.hpp"
#include "fastnav/maps/load.hpp"

namespace fastnav::maps {

/// Empty if the navigator's axis-aligned grid can hold a map of `frame`, else why not: a
/// resolution that is not finite and > 0, an origin that is not finite, or a turned map (ROS's
/// yaw != 0, which an axis-aligned grid cannot honour). O(1).
std::string check_core_frame(const MapFrame& frame);

/// The core frame of a map of `frame` (same resolution and origin). O(1).
core::GridFrame core_frame(const MapFrame& frame) noexcept;

/// The file frame of a core frame (same resolution and origin, no yaw). O(1).
MapFrame map_frame(const core::GridFrame& frame) noexcept;

/// A core grid's cells as a file's grid (top row first), for the map writers: the inverse of
/// to_core_grid. O(cells); allocates the cells.
GridMap to_grid_map(const core::GridView& grid);

/// File cell <-> core cell of a map `map_height` rows high (the same function both ways). O(1).
constexpr core::CellXY core_cell(std::int32_t map_height, core::CellXY cell) noexcept {
  return {cell.x, map_height - 1 - cell.y};
}

/// Fills `grid` with `map`'s cells, bottom row first (core cell y up), and `frame` with its core
/// frame. Empty on success, else why not (check_core_frame's reasons, "the map has no cells",
/// "the map is W x H cells, larger than this build's W x H"); on an error nothing is changed.
/// Time O(cells); allocates nothing beyond the message.
template <std::int32_t W, std::int32_t H>
std::string to_core_grid(const LoadedMap& map, core::Grid<W, H>& grid, core::GridFrame& frame) {
  if (std::string error = check_core_frame(map.frame); !error.empty()) return error;
  const GridMap& m = map.grid;
  const auto w = static_cast<std::size_t>(m.width);
  if (m.width <= 0 || m.height <= 0 || m.cells.size() != w * static_cast<std::size_t>(m.height))
    return "the map has no cells";
  if (m.width > W || m.height > H) {
    return "the map is " + std::to_string(m.width) + " x " + std::to_string(m.height) + " cells, larger than this build's " +
           std::to_string(W) + " x " + std::to_string(H);
  }
  if (grid.resize(m.width, m.height) != core::GridStatus::ok) return "the map does not fit the grid";
  for (std::int32_t row = 0; row < m.height; ++row) {
    for (std::int32_t x = 0; x < m.width; ++x) {
      grid.set(core_cell(m.height, {x, row}), m.cells[static_cast<std::size_t>(row) * w + static_cast<std::size_t>(x)]);
    }
  }
  frame = core_frame(map.frame);
  return {};
}

}  // namespace fastnav::maps
