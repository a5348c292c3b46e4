#include "known_map.hpp"

namespace fastnav::cli {

hal::Result<maps::LoadedMap> load_known_map(const std::string& path, const maps::LoadOptions& options) {
  return maps::load_text_map(path, options);
}

const char* known_map_help() { return "the known map: a Moving AI .map or an ARIA/MobileSim .map file"; }

}  // namespace fastnav::cli
