#include "world_file.hpp"

#include <cmath>
#include <memory>

#include "fastnav/maps/core_grid.hpp"

namespace fastnav::robot_sim {

WorldLoad load_world_file(const std::string& path, float resolution_m) {
  WorldLoad out;
  if (!(resolution_m > 0.0F) || !std::isfinite(resolution_m)) {
    out.error = path + ": the resolution must be a positive number of metres";
    return out;
  }
  maps::LoadOptions options;
  options.resolution_m = static_cast<double>(resolution_m);
  hal::Result<maps::LoadedMap> loaded = maps::load_map(path, options);
  if (!loaded) {
    out.error = loaded.error;
    return out;
  }
  auto grid = std::make_unique<host_sim::WorldGrid>();
  core::GridFrame frame;
  if (const std::string error = maps::to_core_grid(*loaded.value, *grid, frame); !error.empty()) {
    out.error = path + ": " + error;
    return out;
  }
  out.world.emplace(std::move(grid), frame);
  out.points = std::move(loaded.value->points);
  return out;
}

}  // namespace fastnav::robot_sim
