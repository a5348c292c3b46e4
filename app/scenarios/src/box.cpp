#include "fastnav/scenarios/box.hpp"

#include <algorithm>
#include <cmath>

namespace fastnav::scenarios {

CellRange cells_of(const Box& box, const core::GridFrame& frame) noexcept {
  // The 1 mm inset keeps a box edge that lies on a cell boundary from claiming the next cell.
  constexpr float inset = 0.001F;
  return {frame.cell_of({box.x0 + inset, box.y0 + inset}), frame.cell_of({box.x1 - inset, box.y1 - inset})};
}

void paint(MapGrid& grid, const core::GridFrame& frame, const Box& box, core::Cost value) noexcept {
  const CellRange r = cells_of(box, frame);
  // Clamped to the map, so a box far outside costs nothing.
  const std::int32_t x_lo = std::max(r.lo.x, 0), x_hi = std::min(r.hi.x, grid.width() - 1);
  const std::int32_t y_lo = std::max(r.lo.y, 0), y_hi = std::min(r.hi.y, grid.height() - 1);
  for (std::int32_t y = y_lo; y <= y_hi; ++y)
    for (std::int32_t x = x_lo; x <= x_hi; ++x) grid.set({x, y}, value);
}

namespace {
/// Whole cells for `metres`, rounded, 3 to kMaxMapSide.
std::int32_t cells_for(float metres, float resolution_m) {
  const float n = std::round(metres / resolution_m);
  if (!(n >= 3.0F)) return 3;
  return n >= static_cast<float>(kMaxMapSide) ? kMaxMapSide : static_cast<std::int32_t>(n);
}
}  // namespace

std::unique_ptr<MapGrid> closed_room(float width_m, float height_m, const core::GridFrame& frame) {
  auto room = std::make_unique<MapGrid>();
  const float res = frame.resolution_m;
  room->resize(cells_for(width_m, res), cells_for(height_m, res), core::cost::free_space);
  // The outer ring of cells is wall: four boxes one cell deep along the edges.
  const core::Vec2 lo = frame.origin_m;
  const core::Vec2 hi = lo + res * core::Vec2{static_cast<float>(room->width()), static_cast<float>(room->height())};
  for (const Box& b : {Box{lo.x(), lo.y(), hi.x(), lo.y() + res}, Box{lo.x(), hi.y() - res, hi.x(), hi.y()},
                       Box{lo.x(), lo.y(), lo.x() + res, hi.y()}, Box{hi.x() - res, lo.y(), hi.x(), hi.y()}})
    paint(*room, frame, b, core::cost::lethal);
  return room;
}

}  // namespace fastnav::scenarios
