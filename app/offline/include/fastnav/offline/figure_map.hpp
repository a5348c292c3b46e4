#pragma once
// The map of the paper's offline experiment (its Figure "The 2D map used to test the A* and the
// fast A* algorithms", Tables 1 and 2), rebuilt: rectangular obstacles, each surrounded by
// borders of grey cost levels that are darker, and dearer to cross, nearer the obstacle; the
// start in the upper-left corner and the goal near the centre.
//
// What the paper gives: the start is "always the upper left corner", the goal "around the
// center of the map"; obstacles are rectangles "filled or having orange border", avoided
// together with "several borders depicted with different levels of grey color", darker
// meaning "as forbidden"; the figure is a 531 x 425 pixel screenshot, so the map is 5 : 4.
// What it does not give, and is chosen here: the number of cells -- 200 x 160, the size at which
// the textbook A*'s Dijkstra run takes about a second on a 2-core machine (the paper's took
// 10-30 s on its own), so that the default sweep stays well under a minute; the cell size,
// 10 cm, taken from the paper's online map; the obstacles' places (below); and three border
// rings at levels 96, 48 and 16 (entering costs 7x, 4x and 2x a free cell), one cell thick at
// 100 x 80 and thicker in proportion.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "fastnav/core/grid.hpp"
#include "fastnav/maps/load.hpp"

namespace fastnav::offline {

/// An inclusive cell rectangle [x0, x1] x [y0, y1].
struct CellRect {
  std::int32_t x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool contains(core::CellXY c) const noexcept { return c.x >= x0 && c.x <= x1 && c.y >= y0 && c.y <= y1; }
  friend constexpr bool operator==(const CellRect&, const CellRect&) noexcept = default;
};

struct FigureMapSpec {
  std::int32_t width = 200;   ///< cells; the layout scales with the size
  std::int32_t height = 160;
  /// Cost level of each border ring, nearest the obstacle first (1..252; darker first).
  std::vector<core::Cost> ring_levels{96, 48, 16};
  double resolution_m = 0.1;  ///< the paper's 10 cm squares
};

struct FigureMap {
  maps::LoadedMap map;               ///< cells: free, lethal obstacles, and the ring levels
  core::CellXY start;                ///< the upper-left corner
  core::CellXY goal;                 ///< near the centre, free and outside every border ring
  std::vector<CellRect> obstacles;   ///< the lethal rectangles, as placed
};

/// Cells per border ring: the rings scale with the map as the obstacles do, one cell each at
/// 100 x 80 (min(width / 100, height / 80), rounded, at least 1). O(1).
std::int32_t ring_thickness(std::int32_t width, std::int32_t height) noexcept;

/// Why `spec` cannot be built (a side under 20 cells or over 1024, no ring, a ring level
/// outside 1..252), or empty.
std::string check(const FigureMapSpec& spec);

/// Builds the map. The same spec gives the same map, cell for cell (no randomness: the layout
/// is a fixed list of rectangles in fractions of the size). A cell at Chebyshev distance d
/// (1 <= d <= rings x thickness) from an obstacle takes ring (d - 1) / thickness's level; where
/// rings of two obstacles meet, the darker one. Start and goal are free space. Precondition: check(spec) is empty
/// (otherwise the map is empty). O(width * height * obstacles).
FigureMap figure_map(const FigureMapSpec& spec = {});

}  // namespace fastnav::offline
