// The map frame as the core's GridFrame; the grid copy itself is the header's template.
#include "fastnav/maps/core_grid.hpp"

#include <cmath>

namespace fastnav::maps {

std::string check_core_frame(const MapFrame& frame) {
  if (!std::isfinite(frame.resolution_m) || !(frame.resolution_m > 0.0))
    return "the map's resolution must be finite and > 0, got " + std::to_string(frame.resolution_m);
  if (!std::isfinite(frame.origin_x_m) || !std::isfinite(frame.origin_y_m)) return "the map's origin is not finite";
  if (frame.origin_yaw_rad != 0.0) {
    return "the map is turned (origin yaw " + std::to_string(frame.origin_yaw_rad) +
           " rad): the navigator's grid is axis-aligned, so only maps with yaw 0 can be driven on";
  }
  return {};
}

core::GridFrame core_frame(const MapFrame& frame) noexcept {
  core::GridFrame f;
  f.resolution_m = static_cast<float>(frame.resolution_m);
  f.origin_m = core::Vec2{static_cast<float>(frame.origin_x_m), static_cast<float>(frame.origin_y_m)};
  return f;
}

MapFrame map_frame(const core::GridFrame& frame) noexcept {
  MapFrame f;
  f.resolution_m = static_cast<double>(frame.resolution_m);
  f.origin_x_m = static_cast<double>(frame.origin_m.x());
  f.origin_y_m = static_cast<double>(frame.origin_m.y());
  return f;
}

GridMap to_grid_map(const core::GridView& grid) {
  GridMap m;
  m.width = grid.width;
  m.height = grid.height;
  m.cells.resize(static_cast<std::size_t>(grid.width) * static_cast<std::size_t>(grid.height));
  for (std::int32_t row = 0; row < grid.height; ++row)
    for (std::int32_t x = 0; x < grid.width; ++x)
      m.cells[static_cast<std::size_t>(row) * static_cast<std::size_t>(grid.width) + static_cast<std::size_t>(x)] =
          grid.at(core_cell(grid.height, {x, row}));
  return m;
}

}  // namespace fastnav::maps
