#pragma once
// The controller's fixed capacity: the largest map it takes. Its one home: the navigator's
// grids and planners are sized by it, and the host tools check a map against it.
#include <cstdint>

namespace fastnav::nav {

/// Cells a side: maps up to kMaxMapSide x kMaxMapSide (10 cm cells: a 102 m square).
inline constexpr std::int32_t kMaxMapSide = 1024;

}  // namespace fastnav::nav
