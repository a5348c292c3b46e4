#pragma once
// Supercover line rasterisation: every cell a segment passes through, in order, so a wall drawn
// with it has no diagonal gaps. Where the segment crosses exactly through a cell corner, both
// cells beside the corner are visited too, so consecutive cells always share an edge.
// Cells are unit squares [i, i+1) x [j, j+1) in the segment's coordinates. Internal to app/maps.
#include <cmath>
#include <cstdint>
#include <cstdlib>

namespace fastnav::maps::detail {

/// Calls visit(i, j) (int64 cell indices) for each cell the segment (x0, y0)-(x1, y1) crosses,
/// start cell first, end cell last. Time O(|i1 - i0| + |j1 - j0| + 1): the loop counts the
/// cell boundaries to cross, so rounding can never make it run on. Finite inputs only.
template <class Visit>
void supercover_line(double x0, double y0, double x1, double y1, Visit&& visit) {
  std::int64_t i = static_cast<std::int64_t>(std::floor(x0));
  std::int64_t j = static_cast<std::int64_t>(std::floor(y0));
  const auto i_end = static_cast<std::int64_t>(std::floor(x1));
  const auto j_end = static_cast<std::int64_t>(std::floor(y1));
  const std::int64_t steps_x = std::llabs(i_end - i);
  const std::int64_t steps_y = std::llabs(j_end - j);
  const std::int64_t si = i_end > i ? 1 : -1;
  const std::int64_t sj = j_end > j ? 1 : -1;
  const double dx = x1 - x0;
  const double dy = y1 - y0;
  // Parameter t in [0, 1] along the segment at which it leaves the current column / row,
  // computed afresh from the boundary each time (no accumulated error).
  const auto t_leave_x = [&] { return (static_cast<double>(si > 0 ? i + 1 : i) - x0) / dx; };
  const auto t_leave_y = [&] { return (static_cast<double>(sj > 0 ? j + 1 : j) - y0) / dy; };
  // Crossings closer than this in t count as one through a corner: both side cells are then
  // visited, so a segment through a corner in exact arithmetic never leaves a diagonal gap.
  constexpr double same_t = 1e-9;

  visit(i, j);
  std::int64_t done_x = 0;
  std::int64_t done_y = 0;
  while (done_x < steps_x || done_y < steps_y) {
    const bool x_left = done_x < steps_x;
    const bool y_left = done_y < steps_y;
    const double t_x = x_left ? t_leave_x() : 2.0;
    const double t_y = y_left ? t_leave_y() : 2.0;
    if (x_left && y_left && std::fabs(t_x - t_y) <= same_t) {
      visit(i + si, j);
      visit(i, j + sj);
      i += si;
      j += sj;
      ++done_x;
      ++done_y;
    } else if (x_left && (!y_left || t_x < t_y)) {
      i += si;
      ++done_x;
    } else {
      j += sj;
      ++done_y;
    }
    visit(i, j);
  }
}

}  // namespace fastnav::maps::detail
