// Fuzz target: ARIA "2D-Map" text through parse_aria_map (header, LINES, DATA, counts, bounds,
// rasterisation). Aborts if an accepted map breaks what callers rely on.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "fastnav/core/cost.hpp"
#include "fastnav/maps/aria_map.hpp"

namespace {

void check(bool ok) {
  if (!ok) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace maps = fastnav::maps;
  namespace cost = fastnav::core::cost;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  maps::LoadOptions options;
  // Small grids keep every input fast: the rasteriser's work is bounded by cells per segment.
  options.max_cells = std::int64_t{1} << 14;
  options.resolution_m = size % 2 == 0 ? 0.1 : 0.25;
  const auto r = maps::parse_aria_map(text, options);
  check(r.value.has_value() == r.error.empty());
  check(r.error.size() < 1024);
  if (!r) return 0;
  const maps::LoadedMap& m = *r.value;
  check(m.format == maps::MapFormat::aria && m.frame.resolution_m == options.resolution_m);
  check(m.grid.width >= 1 && m.grid.height >= 1);
  const std::size_t cells = static_cast<std::size_t>(m.grid.width) * static_cast<std::size_t>(m.grid.height);
  check(cells <= static_cast<std::size_t>(options.max_cells) && m.grid.cells.size() == cells);
  for (const fastnav::core::Cost c : m.grid.cells) check(c == cost::free_space || c == cost::lethal);
  // Cell centres map back to their cells.
  for (const fastnav::core::CellXY c :
       {fastnav::core::CellXY{0, 0}, fastnav::core::CellXY{m.grid.width - 1, m.grid.height - 1}}) {
    check(maps::cell_at_m(m.frame, m.grid.height, maps::cell_centre_m(m.frame, m.grid.height, c)) == c);
  }
  return 0;
}
