#include "fastnav/offline/figure_map.hpp"

#include <algorithm>
#include <cmath>

#include "fastnav/navigator/capacity.hpp"

namespace fastnav::offline {
namespace {

constexpr std::int32_t kRefWidth = 100, kRefHeight = 80;
constexpr std::int32_t kMinWidth = 50, kMinHeight = 40;
constexpr std::int32_t kMaxSide = nav::kMaxMapSide;  // a figure map the controller and the tools take

// The obstacles at the reference size 100 x 80, scaled to the spec's size. A bar across the
// diagonal from the start and a wall beside the goal make the straight line useless; the wall
// and the lid above the goal form a pocket open to the south and east, where a greedy search
// (high weights) runs in and must back out; the rest fill the map as the figure's do.
constexpr std::array<CellRect, 11> kLayout{{
    {8, 10, 36, 13},   // across the start's diagonal
    {15, 24, 18, 46},  // left, vertical
    {40, 18, 43, 52},  // west wall of the goal's pocket
    {44, 30, 62, 33},  // its lid
    {60, 40, 63, 46},  // east of the goal
    {70, 10, 90, 14},  // top right
    {86, 28, 92, 36},  // right
    {76, 46, 79, 72},  // bottom right, vertical
    {52, 58, 66, 68},  // bottom, a block
    {10, 57, 32, 61},  // bottom left
    {26, 70, 36, 76},  // bottom left, low
}};

std::int32_t scaled(std::int32_t v, std::int32_t ref, std::int32_t size) {
  return static_cast<std::int32_t>(std::lround(static_cast<double>(v) * size / ref));
}

std::int32_t chebyshev_distance(const CellRect& r, core::CellXY c) {
  const std::int32_t dx = std::max({r.x0 - c.x, 0, c.x - r.x1});
  const std::int32_t dy = std::max({r.y0 - c.y, 0, c.y - r.y1});
  return std::max(dx, dy);
}

}  // namespace

std::int32_t ring_thickness(std::int32_t width, std::int32_t height) noexcept {
  const double scale = std::min(static_cast<double>(width) / kRefWidth, static_cast<double>(height) / kRefHeight);
  return std::max(std::int32_t{1}, static_cast<std::int32_t>(std::lround(scale)));
}

std::string check(const FigureMapSpec& spec) {
  if (spec.width < kMinWidth || spec.height < kMinHeight || spec.width > kMaxSide || spec.height > kMaxSide)
    return "the figure map must be " + std::to_string(kMinWidth) + ".." + std::to_string(kMaxSide) + " x " +
           std::to_string(kMinHeight) + ".." + std::to_string(kMaxSide) + " cells, not " + std::to_string(spec.width) +
           "x" + std::to_string(spec.height);
  if (spec.ring_levels.empty()) return "the figure map needs at least one border ring";
  for (const core::Cost level : spec.ring_levels)
    if (level == core::cost::free_space || !core::cost::is_level(level))
      return "a border ring's level must be 1.." + std::to_string(core::cost::max_level) + ", not " + std::to_string(level);
  if (!(spec.resolution_m > 0.0 && std::isfinite(spec.resolution_m))) return "the cell size must be a positive number";
  return {};
}

FigureMap figure_map(const FigureMapSpec& spec) {
  FigureMap fm;
  if (!check(spec).empty()) return fm;
  const std::int32_t w = spec.width, h = spec.height;
  for (const CellRect& r : kLayout)
    fm.obstacles.push_back({scaled(r.x0, kRefWidth, w), scaled(r.y0, kRefHeight, h), scaled(r.x1, kRefWidth, w),
                            scaled(r.y1, kRefHeight, h)});

  maps::GridMap& g = fm.map.grid;
  g.width = w;
  g.height = h;
  g.cells.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), core::cost::free_space);
  const auto rings = static_cast<std::int32_t>(spec.ring_levels.size());
  const std::int32_t thickness = ring_thickness(w, h);
  for (std::int32_t y = 0; y < h; ++y) {
    for (std::int32_t x = 0; x < w; ++x) {
      core::Cost c = core::cost::free_space;
      for (const CellRect& r : fm.obstacles) {
        const std::int32_t d = chebyshev_distance(r, {x, y});
        if (d == 0) {
          c = core::cost::lethal;
          break;
        }
        // Levels are numbers where higher is dearer, so "the darker one" is the larger.
        if (d <= rings * thickness) c = std::max(c, spec.ring_levels[static_cast<std::size_t>((d - 1) / thickness)]);
      }
      g.cells[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)] = c;
    }
  }

  fm.map.frame.resolution_m = spec.resolution_m;
  fm.map.format = maps::MapFormat::movingai;  // a grid of cells, as a Moving AI map is
  fm.start = {0, 0};
  // The free cell nearest the centre (Chebyshev rings outward, row-major within a ring), so a
  // scaled layout can never put the goal on an obstacle or a border.
  const core::CellXY centre{w / 2, h / 2};
  fm.goal = centre;
  for (std::int32_t k = 0; k < std::max(w, h); ++k) {
    for (std::int32_t y = centre.y - k; y <= centre.y + k; ++y) {
      for (std::int32_t x = centre.x - k; x <= centre.x + k; ++x) {
        if (std::max(std::abs(x - centre.x), std::abs(y - centre.y)) != k) continue;
        if (g.at(x, y) == core::cost::free_space) {
          fm.goal = {x, y};
          return fm;
        }
      }
    }
  }
  return fm;
}

}  // namespace fastnav::offline
