// A map as a grey PNG picture, through app/png's encoder (the project's only one).
#include "fastnav/maps/map_writers.hpp"
#include "fastnav/png/png_pixels.hpp"
#include "file_bytes.hpp"

namespace fastnav::maps {

std::uint8_t map_grey(core::Cost c) noexcept {
  if (c == core::cost::free_space) return 255;
  if (c == core::cost::unknown) return 205;
  if (c == core::cost::lethal || c == core::cost::inscribed) return 0;
  return static_cast<std::uint8_t>(254 - c);
}

std::string write_png_map(const std::string& path, const GridMap& grid) noexcept {
  return detail::guard_write(path, [&]() -> std::string {
    if (grid.width <= 0 || grid.height <= 0 ||
        grid.cells.size() != static_cast<std::size_t>(grid.width) * static_cast<std::size_t>(grid.height)) {
      return "cannot write " + path + ": the grid is empty or its cells do not match its size";
    }
    std::vector<std::uint8_t> pixels(grid.cells.size());
    for (std::size_t i = 0; i < pixels.size(); ++i) pixels[i] = map_grey(grid.cells[i]);
    return png::write_png_pixels(path, grid.width, grid.height, png::PngPixels::grey, pixels);
  });
}

}  // namespace fastnav::maps
