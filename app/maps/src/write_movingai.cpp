// A map as Moving AI text: "type octile", height, width, "map", then one character a cell.
#include <cerrno>
#include <fstream>
#include <system_error>

#include "fastnav/maps/map_writers.hpp"
#include "file_bytes.hpp"

namespace fastnav::maps {

std::string write_movingai_map(const std::string& path, const GridMap& grid) noexcept {
  return detail::guard_write(path, [&]() -> std::string {
    const auto w = static_cast<std::size_t>(grid.width);
    if (grid.width <= 0 || grid.height <= 0 || grid.cells.size() != w * static_cast<std::size_t>(grid.height)) {
      return "cannot write " + path + ": the grid is empty or its cells do not match its size";
    }
    std::string text = "type octile\nheight " + std::to_string(grid.height) + "\nwidth " + std::to_string(grid.width) + "\nmap\n";
    text.reserve(text.size() + grid.cells.size() + static_cast<std::size_t>(grid.height));
    for (std::size_t i = 0; i < grid.cells.size(); ++i) {
      const core::Cost c = grid.cells[i];
      if (c == core::cost::free_space) {
        text += '.';
      } else if (c == core::cost::lethal || c == core::cost::inscribed) {
        text += '@';
      } else {
        return "cannot write " + path + ": cell (" + std::to_string(i % w) + ", " + std::to_string(i / w) + ") is " +
               (c == core::cost::unknown ? std::string{"unknown"} : "cost level " + std::to_string(c)) +
               ", and a Moving AI map holds only free and blocked cells";
      }
      if (i % w == w - 1) text += '\n';
    }
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out) return "cannot write " + path + ": " + std::generic_category().message(errno);
    return {};
  });
}

}  // namespace fastnav::maps
