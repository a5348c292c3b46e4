#pragma once
// Loaders for the Moving AI Lab grid benchmarks: .map files (octile grids) and .scen files
// (queries with their optimal lengths). Errors are values: nothing here throws, and any input,
// however malformed, gives either a value or a message naming the line.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fastnav/core/cost.hpp"
#include "fastnav/core/grid.hpp"
#include "fastnav/hal/result.hpp"  // the readers' results: the value, or "path: line N: message"

namespace fastnav::maps {

/// A loaded map: row-major cells (index y * width + x), each core::cost::free_space or lethal.
struct GridMap {
  std::int32_t width = 0;
  std::int32_t height = 0;
  std::vector<core::Cost> cells;
  /// Cost at (x, y); lethal outside the map (or if `cells` does not match the size).
  core::Cost at(std::int32_t x, std::int32_t y) const noexcept;
};

/// One line of a .scen file.
struct ScenarioQuery {
  std::int32_t bucket = 0;
  std::string map_name;  ///< as written in the file, e.g. "maps/dao/arena.map"
  std::int32_t map_width = 0;
  std::int32_t map_height = 0;
  core::CellXY start;
  core::CellXY goal;
  double optimal = 0;
  int decimals = 0;  ///< digits after the decimal point as printed, for the comparison tolerance
};

struct Scenario {
  int version_major = 1;
  int version_minor = 0;
  std::vector<ScenarioQuery> queries;
};


/// Parses .map text. Errors read "line N: ..." (no file name).
hal::Result<GridMap> parse_movingai_map(std::string_view text) noexcept;
/// Reads and parses a .map file. Errors read "path: line N: ..." or "path: ...".
hal::Result<GridMap> load_movingai_map(const std::string& path) noexcept;
/// Parses .scen text ("version 1" tab-separated or "version 1.0" space-separated).
hal::Result<Scenario> parse_movingai_scen(std::string_view text) noexcept;
hal::Result<Scenario> load_movingai_scen(const std::string& path) noexcept;

/// How far a computed length may be from q.optimal: max(1e-5 * optimal, half a unit of the
/// last printed decimal when the value has decimals), plus 1e-9 for the comparison itself.
double scen_tolerance(const ScenarioQuery& q) noexcept;

/// Resizes `g` to the map and copies the cells. too_large if the map exceeds the capacity,
/// empty if it has no cells (or `cells` does not match its size); on an error `g` is unchanged.
template <std::int32_t W, std::int32_t H>
core::GridStatus copy_to_grid(const GridMap& m, core::Grid<W, H>& g) noexcept {
  if (m.width <= 0 || m.height <= 0) return core::GridStatus::empty;
  if (m.width > W || m.height > H) return core::GridStatus::too_large;
  const auto w = static_cast<std::size_t>(m.width);
  if (m.cells.size() != w * static_cast<std::size_t>(m.height)) return core::GridStatus::empty;
  const core::GridStatus status = g.resize(m.width, m.height);
  if (status != core::GridStatus::ok) return status;
  for (std::int32_t y = 0; y < m.height; ++y) {
    for (std::int32_t x = 0; x < m.width; ++x) {
      g.set({x, y}, m.cells[static_cast<std::size_t>(y) * w + static_cast<std::size_t>(x)]);
    }
  }
  return core::GridStatus::ok;
}

}  // namespace fastnav::maps
