#pragma once
// The objects the Cortex-M image keeps in RAM for the scenario, and its RAM budget: the
// paper room's 60 x 80 map in 64 KiB of data + bss + stack, less the fault record a reset
// keeps (the linker script, targets/cortex_m/mps2_an386.ld, holds the same three numbers and
// fails the link beyond them).
#include <cstddef>

#include "fastnav/core/compact_costmap.hpp"
#include "fastnav/core/compact_planner.hpp"
#include "fastnav/core/occupancy.hpp"
#include "fastnav/core/planner.hpp"
#include "paper_room.hpp"

namespace fastnav::cortex_m {

inline constexpr std::size_t kImageRamBytes = 64 * 1024;
inline constexpr std::size_t kImageStackBytes = 4 * 1024;
/// hal/mcu's fault record (src/cortex_m/fault.cpp kPersistentBytes), at the top of the budget.
inline constexpr std::size_t kImageFaultRecordBytes = 64;

/// Open slots: the paper room's first search (Euclidean, an empty room) needs between 193 and
/// 256; 384 leave a margin for detours. Too few and the scenario's plans answer open_list_full,
/// which its tests (run with these very types) would report.
inline constexpr std::size_t kImageOpenSlots = 384;
using ImagePlanner = core::CompactFastAStar<kRoomWidth, kRoomHeight, kImageOpenSlots>;
using ImageCostmap = core::CompactCostmap<kRoomWidth, kRoomHeight>;
using ImagePath = core::PathBuffer<160>;  // the walk's paths are 34-61 cells
using ImageChangeList = core::CellList<64>;

}  // namespace fastnav::cortex_m
