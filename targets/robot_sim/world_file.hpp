#pragma once
// fastnav-robot-sim's --world: any map app/maps reads (Moving AI, ROS map_server, image, ARIA)
// as the simulator's ground truth, in the map's own frame (maps::to_core_grid), with the map's
// named points for --start dock|home. Here, in the composition root, and not in host_sim: the
// simulator's model needs only a core grid, never the file loaders.
#include <optional>
#include <string>
#include <vector>

#include "fastnav/host_sim/model/world.hpp"
#include "fastnav/hal/result.hpp"
#include "fastnav/maps/load.hpp"

namespace fastnav::robot_sim {

/// A world file read: the ground-truth world and the map's named points.
struct WorldFile {
  host_sim::World world;
  std::vector<maps::MapPoint> points;  ///< the map's goals, docks and homes (ARIA maps)
};

/// Reads `path` with maps::load_map (`resolution_m` > 0: metres per cell for maps that carry
/// none, and ARIA's raster) into a World whose frame is the map's: the same metres mean the same
/// place as in `fastnav run --map path`. Errors (unreadable or malformed file, a turned ROS map,
/// more than kMaxWorldSide cells a side, a bad resolution) are values. O(file size + cells).
hal::Result<WorldFile> load_world_file(const std::string& path, float resolution_m);

}  // namespace fastnav::robot_sim
