#pragma once
// Whether a disc (the robot's footprint) overlaps a lethal cell of a grid, and where the
// nearest such cell is: the simulator's collision test and the scenarios' clearance test, on
// the same cells. Cells are squares of the frame's resolution; out-of-map cells count as
// lethal. Pure, header-only; allocates nothing.
#include <cstdint>
#include <limits>

#include "fastnav/core/cost.hpp"
#include "fastnav/core/geometry.hpp"
#include "fastnav/core/grid.hpp"

namespace fastnav::core {

/// The nearest obstacle to a footprint, if any cell overlaps it.
struct DiscContact {
  bool hit = false;               ///< some lethal cell (or the outside) overlaps
  Vec2 nearest = Vec2::Zero();    ///< nearest point of the nearest overlapping cell
};

/// Whether a disc of `radius_m` at `centre` overlaps a lethal cell of `grid` or leaves it,
/// and where the nearest such cell is (a cell overlaps when its square comes nearer than the
/// radius). A non-finite centre or a negative radius is a hit at the centre.
/// O((2 r / resolution)^2): 36 cells for the 250 mm robot at 10 cm. Allocates nothing.
inline DiscContact disc_contact(const GridView& grid, const GridFrame& frame, const Vec2& centre,
                                float radius_m) noexcept {
  if (!centre.allFinite() || !(radius_m >= 0.0F)) return {true, centre};
  const float res = frame.resolution_m;
  const CellXY lo = frame.cell_of(centre - Vec2{radius_m, radius_m});
  const CellXY hi = frame.cell_of(centre + Vec2{radius_m, radius_m});
  // Far outside the map the box would be huge: one cell of it outside is enough to know.
  if (lo.x < -1 || lo.y < -1 || hi.x > grid.width || hi.y > grid.height) return {true, centre};
  DiscContact best;
  float best_d2 = std::numeric_limits<float>::max();
  const float r2 = radius_m * radius_m;
  for (std::int32_t y = lo.y; y <= hi.y; ++y) {
    for (std::int32_t x = lo.x; x <= hi.x; ++x) {
      if (grid.at({x, y}) != cost::lethal) continue;
      const Vec2 corner = frame.origin_m + res * Vec2{static_cast<float>(x), static_cast<float>(y)};
      const Vec2 nearest = centre.cwiseMax(corner).cwiseMin(corner + Vec2{res, res});
      const float d2 = (nearest - centre).squaredNorm();
      if (d2 < r2 && d2 < best_d2) {
        best_d2 = d2;
        best = {true, nearest};
      }
    }
  }
  return best;
}

/// No lethal cell (and nothing outside the map) overlaps the disc. Same cost as disc_contact.
inline bool disc_free(const GridView& grid, const GridFrame& frame, const Vec2& centre, float radius_m) noexcept {
  return !disc_contact(grid, frame, centre, radius_m).hit;
}

}  // namespace fastnav::core
