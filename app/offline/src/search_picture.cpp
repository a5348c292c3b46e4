#include "fastnav/offline/search_picture.hpp"

#include <algorithm>
#include <cmath>

namespace fastnav::offline {
namespace {

constexpr std::int32_t kMaxScale = 64;
constexpr std::int64_t kMaxPixels = 100'000'000;

std::uint8_t mix(std::uint8_t a, std::uint8_t b) { return static_cast<std::uint8_t>((a + b + 1) / 2); }
render::Rgb mix(render::Rgb a, render::Rgb b) { return {mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b)}; }

bool passable(core::Cost c) { return core::cost::is_level(c) || c == core::cost::unknown; }

void fill_cell(render::Image& img, core::CellXY c, std::int32_t scale, render::Rgb colour) {
  for (std::int32_t y = 0; y < scale; ++y)
    for (std::int32_t x = 0; x < scale; ++x) img.set(c.x * scale + x, c.y * scale + y, colour);
}

// A square of marker_side() pixels centred on the cell, so the ends show at any scale.
void marker(render::Image& img, core::CellXY c, std::int32_t scale, render::Rgb colour) {
  const std::int32_t side = marker_side(scale);
  const std::int32_t x0 = c.x * scale + scale / 2 - side / 2, y0 = c.y * scale + scale / 2 - side / 2;
  for (std::int32_t y = 0; y < side; ++y)
    for (std::int32_t x = 0; x < side; ++x) img.set(x0 + x, y0 + y, colour);
}

}  // namespace

std::int32_t marker_side(std::int32_t scale) noexcept { return std::max(scale, std::int32_t{9}); }

render::Rgb level_colour(core::Cost c) noexcept {
  if (c == core::cost::free_space) return search_palette::free_space;
  if (c == core::cost::unknown) return search_palette::unknown;
  if (!core::cost::is_level(c)) return search_palette::obstacle;
  // Linear from the lightest grey at level 1 to the darkest at the highest level.
  const double t = static_cast<double>(c - 1) / (core::cost::max_level - 1);
  const auto shade = [t](std::uint8_t lo, std::uint8_t hi) {
    return static_cast<std::uint8_t>(std::lround(lo + t * (hi - lo)));
  };
  const render::Rgb a = search_palette::lightest_level, b = search_palette::darkest_level;
  return {shade(a.r, b.r), shade(a.g, b.g), shade(a.b, b.b)};
}

std::int32_t default_scale(std::int32_t width, std::int32_t height) noexcept {
  const std::int32_t side = std::max({width, height, std::int32_t{1}});
  return std::clamp(800 / side, std::int32_t{1}, std::int32_t{16});
}

std::string check(const SearchPicture& p) {
  if (p.scale < 1 || p.scale > kMaxScale)
    return "scale " + std::to_string(p.scale) + " is outside 1.." + std::to_string(kMaxScale);
  if (p.grid.cells == nullptr || p.grid.width <= 0 || p.grid.height <= 0) return "no map to draw";
  const std::int64_t pixels = std::int64_t{p.grid.width} * p.scale * p.grid.height * p.scale;
  if (pixels > kMaxPixels) return "the picture would have " + std::to_string(pixels) + " pixels";
  const auto cells = static_cast<std::size_t>(p.grid.width) * static_cast<std::size_t>(p.grid.height);
  if (!p.expanded.empty() && p.expanded.size() != cells)
    return "the expanded cells are for a map of " + std::to_string(p.expanded.size()) + " cells, not " +
           std::to_string(cells);
  return {};
}

render::Image draw_search(const SearchPicture& p) {
  if (!check(p).empty()) return {};
  const core::GridView& g = p.grid;
  render::Image img(g.width * p.scale, g.height * p.scale, search_palette::free_space);
  for (std::int32_t y = 0; y < g.height; ++y) {
    for (std::int32_t x = 0; x < g.width; ++x) {
      const core::Cost c = g.at({x, y});
      render::Rgb colour = level_colour(c);
      if (!passable(c)) {
        // The obstacle's outline: an obstacle cell with a passable cell beside it.
        const bool edge = passable(g.at({x - 1, y})) || passable(g.at({x + 1, y})) || passable(g.at({x, y - 1})) ||
                          passable(g.at({x, y + 1}));
        colour = edge ? search_palette::obstacle_border : search_palette::obstacle;
      } else if (!p.expanded.empty() &&
                 p.expanded[static_cast<std::size_t>(y) * static_cast<std::size_t>(g.width) + static_cast<std::size_t>(x)]) {
        colour = mix(colour, search_palette::expanded_tint);
      }
      fill_cell(img, {x, y}, p.scale, colour);
    }
  }
  for (const core::CellXY c : p.path) fill_cell(img, c, p.scale, search_palette::path);
  marker(img, p.start, p.scale, search_palette::start);
  marker(img, p.goal, p.scale, search_palette::goal);
  return img;
}

}  // namespace fastnav::offline
