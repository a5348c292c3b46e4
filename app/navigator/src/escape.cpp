#include "fastnav/navigator/detail/escape.hpp"

#include <algorithm>

#include "fastnav/core/cost.hpp"

namespace fastnav::nav::detail {

namespace {
constexpr std::int32_t kSide = 2 * kMaxEscapeCells + 1;
constexpr std::int16_t kUnseen = -1;
}  // namespace

Escape find_escape(const core::GridView& costs, core::CellXY start, float footprint_cells, std::int32_t max_cells) noexcept {
  Escape out;
  const std::int32_t r = std::clamp<std::int32_t>(max_cells, 0, kMaxEscapeCells);
  const float covered2 = footprint_cells * footprint_cells;
  auto local = [&](core::CellXY c) { return (c.y - start.y + kMaxEscapeCells) * kSide + (c.x - start.x + kMaxEscapeCells); };
  auto passable = [&](core::CellXY c) {
    if (c.x < 0 || c.y < 0 || c.x >= costs.width || c.y >= costs.height) return false;
    if (std::abs(c.x - start.x) > r || std::abs(c.y - start.y) > r) return false;
    if (costs.at(c) != core::cost::lethal) return true;
    const float dx = static_cast<float>(c.x - start.x), dy = static_cast<float>(c.y - start.y);
    return dx * dx + dy * dy <= covered2;
  };
  auto cell_at = [&](std::int32_t i) { return core::CellXY{start.x + i % kSide - kMaxEscapeCells, start.y + i / kSide - kMaxEscapeCells}; };
  // Both by local index (2 bytes a cell, not a CellXY's 8: on a microcontroller's stack).
  std::array<std::int16_t, kSide * kSide> parent;  // local index of the cell it was reached from
  parent.fill(kUnseen);
  std::array<std::int16_t, kSide * kSide> queue{};
  std::size_t head = 0, tail = 0;
  queue[tail++] = static_cast<std::int16_t>(local(start));
  parent[static_cast<std::size_t>(local(start))] = static_cast<std::int16_t>(local(start));
  static constexpr std::int32_t kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  static constexpr std::int32_t kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  while (head < tail) {
    const core::CellXY c = cell_at(queue[head++]);
    if (costs.at(c) < core::cost::inscribed && (c.x != start.x || c.y != start.y)) {
      out.found = true;
      out.exit = c;
      break;
    }
    for (int k = 0; k < 8; ++k) {
      const core::CellXY n{c.x + kDx[k], c.y + kDy[k]};
      if (!passable(n) || parent[static_cast<std::size_t>(local(n))] != kUnseen) continue;
      if (k >= 4 && (!passable({c.x + kDx[k], c.y}) || !passable({c.x, c.y + kDy[k]}))) continue;
      parent[static_cast<std::size_t>(local(n))] = static_cast<std::int16_t>(local(c));
      queue[tail++] = static_cast<std::int16_t>(local(n));
    }
  }
  if (!out.found) return out;
  // Walk back from the exit to the start, then reverse: start excluded, exit last.
  std::uint32_t n = 0;
  for (core::CellXY c = out.exit; (c.x != start.x || c.y != start.y) && n < out.way.size();) {
    out.way[n++] = c;
    c = cell_at(parent[static_cast<std::size_t>(local(c))]);
  }
  const bool whole = n < out.way.size() || (n == out.way.size() && parent[static_cast<std::size_t>(local(out.way[n - 1]))] == local(start));
  if (!whole) {
    out.found = false;
    return out;
  }
  std::reverse(out.way.begin(), out.way.begin() + n);
  out.size = n;
  return out;
}

}  // namespace fastnav::nav::detail
