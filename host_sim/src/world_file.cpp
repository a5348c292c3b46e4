#include "fastnav/host_sim/world_file.hpp"

#include <cmath>

#include "fastnav/maps/movingai.hpp"

namespace fastnav::host_sim {

WorldLoad load_world_file(const std::string& path, float resolution_m) {
  WorldLoad out;
  if (!(resolution_m > 0.0F) || !std::isfinite(resolution_m)) {
    out.error = path + ": the resolution must be a positive number of metres";
    return out;
  }
  maps::Loaded<maps::GridMap> loaded = maps::load_movingai_map(path);
  if (!loaded) {
    out.error = loaded.error;
    return out;
  }
  auto grid = std::make_unique<WorldGrid>();
  switch (maps::copy_to_grid(*loaded.value, *grid)) {
    case core::GridStatus::ok: break;
    case core::GridStatus::too_large:
      out.error = path + ": the map is larger than " + std::to_string(kMaxWorldSide) + " x " +
                  std::to_string(kMaxWorldSide) + " cells";
      return out;
    case core::GridStatus::empty:
      out.error = path + ": the map has no cells";
      return out;
  }
  core::GridFrame frame;
  frame.resolution_m = resolution_m;
  out.world.emplace(std::move(grid), frame);
  return out;
}

}  // namespace fastnav::host_sim
