#pragma once
// One search drawn as the paper's figure draws it: the map's cost levels as grey shades (darker
// is dearer), obstacles filled dark with an orange border, the cells the search expanded
// tinted, the path as blue tiles, the start and the goal as squares of marker_side() pixels
// centred on their cells. Row 0 of the map is the top row of
// the picture (as in a Moving AI file and the paper's figure), one cell `scale` pixels square.
#include <cstdint>
#include <string>
#include <vector>

#include "fastnav/core/grid.hpp"
#include "fastnav/render/image.hpp"

namespace fastnav::offline {

namespace search_palette {
inline constexpr render::Rgb free_space{255, 255, 255};
inline constexpr render::Rgb lightest_level{235, 235, 235};  ///< level 1; level 252 is darkest_level
inline constexpr render::Rgb darkest_level{90, 90, 90};
inline constexpr render::Rgb obstacle{40, 40, 40};
inline constexpr render::Rgb obstacle_border{255, 140, 0};  ///< an obstacle cell beside a passable one
inline constexpr render::Rgb unknown{185, 185, 215};
inline constexpr render::Rgb expanded_tint{255, 215, 60};  ///< mixed half and half into the cell's colour
inline constexpr render::Rgb path{30, 90, 255};
inline constexpr render::Rgb start{0, 170, 0};
inline constexpr render::Rgb goal{220, 0, 0};
}  // namespace search_palette

/// The colour of a cell of cost `c` before the search is drawn over it (obstacle cells take
/// obstacle or obstacle_border by their neighbours, see draw_search). O(1).
render::Rgb level_colour(core::Cost c) noexcept;

struct SearchPicture {
  core::GridView grid;
  std::vector<bool> expanded;      ///< row-major (y * width + x); empty: none drawn
  std::vector<core::CellXY> path;  ///< start first; may be empty
  core::CellXY start, goal;
  std::int32_t scale = 4;  ///< pixels per cell
};

/// Side in pixels of the start and goal markers: a cell, and at least 9 pixels. O(1).
std::int32_t marker_side(std::int32_t scale) noexcept;

/// A scale that makes the larger side about 800 pixels: 800 / max(width, height), within 1..16.
std::int32_t default_scale(std::int32_t width, std::int32_t height) noexcept;

/// Why `p` cannot be drawn (scale outside 1..64, no cells, more than 1e8 pixels, `expanded`
/// of the wrong size), or empty.
std::string check(const SearchPicture& p);

/// The picture: width * scale x height * scale pixels. An empty image when check() fails.
/// O(pixels).
render::Image draw_search(const SearchPicture& p);

}  // namespace fastnav::offline
