// Fuzz target: the same bytes go to both Moving AI parsers. Beyond "no crash, no UB" it checks
// the invariants callers rely on, and aborts if one breaks so the fuzzer keeps the input.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "fastnav/maps/movingai.hpp"

namespace {

void check(bool ok) {
  if (!ok) std::abort();
}

void fuzz_map(std::string_view text) {
  namespace core = fastnav::core;
  const auto r = fastnav::maps::parse_movingai_map(text);
  check(r.value.has_value() == r.error.empty());
  if (!r) return;
  const auto& m = *r.value;
  check(m.width >= 1 && m.height >= 1);
  check(m.cells.size() == static_cast<std::size_t>(m.width) * static_cast<std::size_t>(m.height));
  for (const core::Cost c : m.cells) check(c == core::cost::free_space || c == core::cost::lethal);
  check(m.at(-1, 0) == core::cost::lethal && m.at(m.width, m.height - 1) == core::cost::lethal);
  // Small maps fit, larger ones must be refused without touching the grid.
  static core::Grid<16, 16> grid;
  const auto status = fastnav::maps::copy_to_grid(m, grid);
  if (m.width <= 16 && m.height <= 16) {
    check(status == core::GridStatus::ok);
    for (std::int32_t y = 0; y < m.height; ++y) {
      for (std::int32_t x = 0; x < m.width; ++x) check(grid.at({x, y}) == m.at(x, y));
    }
  } else {
    check(status == core::GridStatus::too_large);
  }
}

void fuzz_scen(std::string_view text) {
  const auto r = fastnav::maps::parse_movingai_scen(text);
  check(r.value.has_value() == r.error.empty());
  if (!r) return;
  for (const auto& q : r.value->queries) {
    check(q.start.x >= 0 && q.start.x < q.map_width && q.start.y >= 0 && q.start.y < q.map_height);
    check(q.goal.x >= 0 && q.goal.x < q.map_width && q.goal.y >= 0 && q.goal.y < q.map_height);
    check(q.optimal >= 0 && q.decimals >= 0 && !q.map_name.empty());
    const double t = fastnav::maps::scen_tolerance(q);
    check(t > 0 && t <= 0.5 + 1e-5 * q.optimal + 1e-9);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  fuzz_map(text);
  fuzz_scen(text);
  return 0;
}
