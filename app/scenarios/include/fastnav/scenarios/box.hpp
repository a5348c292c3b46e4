#pragma once
// Axis-aligned boxes in metres: walls, doorways and the obstacles a known map lacks.
#include <cstdint>
#include <memory>

#include "fastnav/core/geometry.hpp"
#include "fastnav/core/grid.hpp"
#include "fastnav/navigator/capacity.hpp"

namespace fastnav::scenarios {

/// The scenarios' grids (the known map and the truth), on the heap: up to the controller's
/// capacity (~1 MB; its one home: navigator/capacity.hpp).
using nav::kMaxMapSide;
using MapGrid = core::Grid<kMaxMapSide, kMaxMapSide>;

/// [x0, x1] x [y0, y1] in metres, x0 <= x1 and y0 <= y1.
struct Box {
  float x0 = 0.0F, y0 = 0.0F, x1 = 0.0F, y1 = 0.0F;
  core::Vec2 centre() const noexcept { return {0.5F * (x0 + x1), 0.5F * (y0 + y1)}; }
  bool contains(const core::Vec2& p) const noexcept { return p.x() >= x0 && p.x() <= x1 && p.y() >= y0 && p.y() <= y1; }
  friend constexpr bool operator==(const Box&, const Box&) noexcept = default;
};

/// The inclusive cell range a box covers: the cells whose inside it overlaps by more than 1 mm,
/// so a box whose edges lie on cell boundaries covers exactly the cells between them.
struct CellRange {
  core::CellXY lo, hi;
};
CellRange cells_of(const Box& box, const core::GridFrame& frame) noexcept;

/// Sets every in-map cell of `box` to `value`; cells outside the map are skipped.
/// O(cells of the box). Allocates nothing.
void paint(MapGrid& grid, const core::GridFrame& frame, const Box& box, core::Cost value) noexcept;

/// A closed rectangular room of `width_m` x `height_m` at `frame`'s origin: the outermost ring
/// of cells lethal, the rest free. Sizes are rounded to whole cells (at least 3) and capped at
/// kMaxMapSide. Allocates the grid (~1 MB); O(cells).
std::unique_ptr<MapGrid> closed_room(float width_m, float height_m, const core::GridFrame& frame);

}  // namespace fastnav::scenarios
