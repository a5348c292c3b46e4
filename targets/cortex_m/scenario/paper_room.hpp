#pragma once
// The paper's online room (Table 3) as constant tables: 6 m x 8 m at 10 cm cells (60 x 80),
// the outermost ring of cells a wall, start R = (1, 1) m facing +y, goal D = (5, 7) m, and the
// two boxes the robot's map lacks, O1 = [2.2, 2.8] x [3.0, 3.6] m and O2 = [3.3, 3.9] x
// [4.6, 5.2] m. The same cells as app/scenarios' paper_room() draws (a host test compares
// them cell by cell), but generated at compile time, so on a microcontroller both maps are
// const data in flash and cost no RAM. Padded layout with a lethal border, as core::Grid keeps.
#include <array>
#include <cstddef>
#include <cstdint>

#include "fastnav/core/geometry.hpp"
#include "fastnav/core/grid.hpp"

namespace fastnav::cortex_m {

inline constexpr std::int32_t kRoomWidth = 60;   // cells along x (6 m)
inline constexpr std::int32_t kRoomHeight = 80;  // cells along y (8 m)
inline constexpr float kCellM = 0.1F;
inline constexpr std::size_t kPaddedCells = static_cast<std::size_t>(kRoomWidth + 2) * (kRoomHeight + 2);

/// An inclusive range of cells.
struct CellBox {
  std::int32_t x0, y0, x1, y1;
  constexpr bool contains(core::CellXY c) const noexcept { return c.x >= x0 && c.x <= x1 && c.y >= y0 && c.y <= y1; }
};
/// The cells of O1 and O2 (a box covers the cells its inside overlaps).
inline constexpr CellBox kO1{22, 30, 27, 35};
inline constexpr CellBox kO2{33, 46, 38, 51};

inline constexpr core::CellXY kStartCell{10, 10};  // R = (1, 1) m
inline constexpr core::CellXY kGoalCell{50, 70};   // D = (5, 7) m
inline constexpr float kStartHeadingRad = core::deg_to_rad(90.0F);
/// R and D in metres (the cells above hold them; the controller is given the points).
inline constexpr float kStartXM = 1.0F, kStartYM = 1.0F;
inline constexpr float kGoalXM = 5.0F, kGoalYM = 7.0F;

using PaddedMap = std::array<core::Cost, kPaddedCells>;

/// The room with `obstacles` of the unknown boxes (0: the robot's map, 2: the truth).
constexpr PaddedMap make_paper_room(int obstacles) noexcept {
  PaddedMap m{};
  const core::GridView v{nullptr, kRoomWidth, kRoomHeight};
  for (std::int32_t y = -1; y <= kRoomHeight; ++y) {
    for (std::int32_t x = -1; x <= kRoomWidth; ++x) {
      const core::CellXY c{x, y};
      const bool wall = x <= 0 || y <= 0 || x >= kRoomWidth - 1 || y >= kRoomHeight - 1;  // border and outer ring
      const bool box = (obstacles >= 1 && kO1.contains(c)) || (obstacles >= 2 && kO2.contains(c));
      m[v.index(c)] = wall || box ? core::cost::lethal : core::cost::free_space;
    }
  }
  return m;
}

inline constexpr PaddedMap kKnownRoom = make_paper_room(0);
inline constexpr PaddedMap kTruthRoom = make_paper_room(2);

constexpr core::GridView view_of(const PaddedMap& m) noexcept { return {m.data(), kRoomWidth, kRoomHeight}; }

}  // namespace fastnav::cortex_m
