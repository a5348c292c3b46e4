#pragma once
// The way out of a start that lies in the inflated zone (a robot at its dock, beside a wall):
// where the robot stands is free by definition. The planner starts from the nearest cell below
// the inscribed cost that the robot can reach from where it stands: through cells of rising or
// falling cost (inscribed or in the cost band), never through a lethal cell the robot does not
// already cover. Fixed memory, no heap; O((2 max + 1)^2).
#include <array>
#include <cstdint>

#include "fastnav/core/grid.hpp"

namespace fastnav::nav::detail {

inline constexpr std::int32_t kMaxEscapeCells = 15;  ///< how far the search looks (cells from the start)

struct Escape {
  bool found = false;
  core::CellXY exit{};                       ///< the nearest cell below the inscribed cost
  std::array<core::CellXY, 64> way{};        ///< start excluded, exit last
  std::uint32_t size = 0;
};

/// Breadth-first (8-connected, no corner cutting: a diagonal step needs both orthogonal
/// neighbours passable) from `start` over `costs`, within `max_cells` (clamped to
/// kMaxEscapeCells) of it. A cell is passable when it is not lethal, or when its centre lies
/// within `footprint_cells` of the start's centre (the robot covers it). found is false when no
/// cell below core::cost::inscribed is reachable (or the way is longer than `way` holds).
/// O((2 max + 1)^2), about 10 KB of stack; allocates nothing.
Escape find_escape(const core::GridView& costs, core::CellXY start, float footprint_cells, std::int32_t max_cells) noexcept;

}  // namespace fastnav::nav::detail
