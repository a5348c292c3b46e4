#pragma once
// The map reader of `fastnav run`, chosen at link time: every format app/maps reads in the host
// tool (known_map.cpp: maps::load_map), the text formats Moving AI and ARIA in fastnav-arm
// (known_map_text.cpp: maps::load_text_map), which builds no image or YAML library.
#include <string>

#include "fastnav/maps/load.hpp"

namespace fastnav::cli {

/// Reads `path` as the known map. Never throws; errors name the file.
hal::Result<maps::LoadedMap> load_known_map(const std::string& path, const maps::LoadOptions& options);
/// `run --map`'s help: the formats load_known_map reads.
const char* known_map_help();

}  // namespace fastnav::cli
