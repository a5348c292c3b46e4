#include "world_file.hpp"

#include <cmath>
#include <memory>

#include "fastnav/maps/core_grid.hpp"

namespace fastnav::robot_sim {

hal::Result<WorldFile> load_world_file(const std::string& path, float resolution_m) {
  using R = hal::Result<WorldFile>;
  if (!(resolution_m > 0.0F) || !std::isfinite(resolution_m))
    return R::failure(path + ": the resolution must be a positive number of metres", hal::Failure::bad_input);
  maps::LoadOptions options;
  options.resolution_m = static_cast<double>(resolution_m);
  hal::Result<maps::LoadedMap> loaded = maps::load_map(path, options);
  if (!loaded) return R::failure(loaded.error, loaded.kind);
  auto grid = std::make_unique<host_sim::WorldGrid>();
  core::GridFrame frame;
  if (const std::string error = maps::to_core_grid(*loaded.value, *grid, frame); !error.empty())
    return R::failure(path + ": " + error, hal::Failure::bad_input);
  return R::success(WorldFile{host_sim::World(std::move(grid), frame), std::move(loaded.value->points)});
}

}  // namespace fastnav::robot_sim
