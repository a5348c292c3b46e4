#pragma once
// The fast A* with narrow indices, for a microcontroller's RAM: FastAStar's search itself
// (BasicPlanner in planner.hpp, instantiated at uint16_t), so it returns the same status, cost,
// expansions and path for every query, over storage of 6 bytes per padded cell (as FastAStar)
// and 10 bytes per open slot instead of 12: the cell of each heap slot is 16-bit. Maps up to 65,535 padded cells (e.g. 253 x 253), which is what fits a
// microcontroller anyway. It serves wherever a Planner& is taken (FromScratchReplanner, the
// navigator). tests/core/test_compact_planner.cpp checks it against FastAStar query by query.
#include <cstddef>
#include <cstdint>

#include "fastnav/core/grid.hpp"
#include "fastnav/core/planner.hpp"

namespace fastnav::core {

/// CompactFastAStar<MaxWidth, MaxHeight, OpenCapacity>: FastAStar's search in
/// bytes_per_cell (6) per padded cell plus bytes_per_open_slot (10) per open slot, inside the
/// object. OpenCapacity defaults to every cell; a smaller one makes plan() answer
/// open_list_full when more cells are open at once, exactly where FastAStar with the same
/// OpenCapacity would. Put it in static storage.
template <std::int32_t MaxWidth, std::int32_t MaxHeight,
          std::size_t OpenCapacity = Grid<MaxWidth, MaxHeight>::capacity_padded>
using CompactFastAStar = BasicFastAStar<std::uint16_t, MaxWidth, MaxHeight, OpenCapacity>;

}  // namespace fastnav::core
