#pragma once
// Loading a World from a Moving AI .map file (walls and obstacles lethal, the rest free).
// Kept apart from World so the model needs only a core grid, not the file loaders.
#include <optional>
#include <string>

#include "fastnav/host_sim/world.hpp"

namespace fastnav::host_sim {

struct WorldLoad {
  std::optional<World> world;
  std::string error;  ///< "path: ..." when world is empty
  explicit operator bool() const noexcept { return world.has_value(); }
};

/// Reads a Moving AI .map file into a World with cells of `resolution_m` (> 0), origin (0, 0).
/// Errors (unreadable file, bad syntax, larger than kMaxWorldSide, bad resolution) are values.
/// O(file size).
WorldLoad load_world_file(const std::string& path, float resolution_m);

}  // namespace fastnav::host_sim
