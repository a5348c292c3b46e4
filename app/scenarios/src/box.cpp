#include "fastnav/scenarios/box.hpp"

#include <algorithm>

namespace fastnav::scenarios {

CellRange cells_of(const Box& box, const core::GridFrame& frame) noexcept {
  // The 1 mm inset keeps a box edge that lies on a cell boundary from claiming the next cell.
  constexpr float inset = 0.001F;
  return {frame.cell_of({box.x0 + inset, box.y0 + inset}), frame.cell_of({box.x1 - inset, box.y1 - inset})};
}

void paint(host_sim::WorldGrid& grid, const core::GridFrame& frame, const Box& box, core::Cost value) noexcept {
  const CellRange r = cells_of(box, frame);
  // Clamped to the map, so a box far outside costs nothing.
  const std::int32_t x_lo = std::max(r.lo.x, 0), x_hi = std::min(r.hi.x, grid.width() - 1);
  const std::int32_t y_lo = std::max(r.lo.y, 0), y_hi = std::min(r.hi.y, grid.height() - 1);
  for (std::int32_t y = y_lo; y <= y_hi; ++y)
    for (std::int32_t x = x_lo; x <= x_hi; ++x) grid.set({x, y}, value);
}

}  // namespace fastnav::scenarios
