#include "known_map.hpp"

namespace fastnav::cli {

hal::Result<maps::LoadedMap> load_known_map(const std::string& path, const maps::LoadOptions& options) {
  return maps::load_map(path, options);
}

const char* known_map_help() { return "the known map: Moving AI .map, ROS map_server .yaml, PNG/PGM image, ARIA .map"; }

}  // namespace fastnav::cli
