#pragma once
// An independent reachability check for the tests: inflate by plain Euclidean distance between
// cell centres (doubles), then breadth-first search with 8-connectivity and no corner cutting.
#include <cstdint>
#include <deque>
#include <vector>

#include "fastnav/core/geometry.hpp"

namespace fastnav::scenarios::test {

inline bool bfs_reachable(const core::GridView& world, const core::GridFrame& frame, const core::Vec2& start,
                          const core::Vec2& goal, double radius_m) {
  const std::int32_t w = world.width, h = world.height;
  const double res = frame.resolution_m;
  const auto reach = static_cast<std::int32_t>(radius_m / res) + 1;
  std::vector<char> blocked(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 0);
  auto at = [&](std::int32_t x, std::int32_t y) -> char& {
    return blocked[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)];
  };
  for (std::int32_t y = 0; y < h; ++y)
    for (std::int32_t x = 0; x < w; ++x)
      for (std::int32_t dy = -reach; dy <= reach; ++dy)
        for (std::int32_t dx = -reach; dx <= reach; ++dx)
          if (res * res * (dx * dx + dy * dy) <= radius_m * radius_m + 1e-9 &&
              world.at({x + dx, y + dy}) == core::cost::lethal)
            at(x, y) = 1;
  auto free_cell = [&](std::int32_t x, std::int32_t y) { return x >= 0 && y >= 0 && x < w && y < h && !at(x, y); };
  const core::CellXY s = frame.cell_of(start), g = frame.cell_of(goal);
  if (!free_cell(s.x, s.y) || !free_cell(g.x, g.y)) return false;
  std::vector<char> seen(blocked.size(), 0);
  std::deque<core::CellXY> queue{s};
  seen[static_cast<std::size_t>(s.y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(s.x)] = 1;
  while (!queue.empty()) {
    const core::CellXY c = queue.front();
    queue.pop_front();
    if (c == g) return true;
    for (std::int32_t dy = -1; dy <= 1; ++dy) {
      for (std::int32_t dx = -1; dx <= 1; ++dx) {
        const std::int32_t nx = c.x + dx, ny = c.y + dy;
        if ((dx == 0 && dy == 0) || !free_cell(nx, ny)) continue;
        if (dx != 0 && dy != 0 && (!free_cell(c.x + dx, c.y) || !free_cell(c.x, c.y + dy))) continue;
        char& mark = seen[static_cast<std::size_t>(ny) * static_cast<std::size_t>(w) + static_cast<std::size_t>(nx)];
        if (mark) continue;
        mark = 1;
        queue.push_back({nx, ny});
      }
    }
  }
  return false;
}

/// Number of cells where the two views differ (sizes must match).
inline std::size_t cells_differing(const core::GridView& a, const core::GridView& b) {
  std::size_t n = 0;
  for (std::int32_t y = 0; y < a.height; ++y)
    for (std::int32_t x = 0; x < a.width; ++x) n += a.at({x, y}) != b.at({x, y}) ? 1U : 0U;
  return n;
}

}  // namespace fastnav::scenarios::test
