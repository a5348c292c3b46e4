#pragma once
// ROS map_server maps: a YAML file naming an image and how to read it, e.g.
//   image: office.pgm
//   resolution: 0.05
//   origin: [-10.0, -5.0, 0.0]
//   negate: 0
//   occupied_thresh: 0.65
//   free_thresh: 0.196
//   mode: trinary          # optional: trinary (default), scale, raw
// The image path is relative to the YAML file's folder unless absolute. All six keys are
// required, as map_server requires them; other keys are ignored. Pixels are read with
// map_server's rule (occupancy_image.hpp). yaml-cpp parses the text; its exceptions stop here.
#include <string>
#include <string_view>

#include "fastnav/maps/load.hpp"
#include "fastnav/maps/occupancy_image.hpp"

namespace fastnav::maps {

struct RosMapInfo {
  std::string image;       ///< as written in the YAML
  std::string image_path;  ///< resolved against the YAML file's folder
  MapFrame frame;          ///< resolution and origin [x, y, yaw]
  OccupancyRule rule;      ///< negate, thresholds, mode
};

/// Parses and checks the YAML text of a map whose file is `yaml_path` (used only to resolve
/// the image). Errors read "line N: key 'resolution': must be > 0, got '-1'", "missing key
/// 'origin'", or yaml-cpp's syntax error with its line and column. Looks at no file.
/// Time O(text size).
hal::Result<RosMapInfo> parse_ros_map_yaml(std::string_view text, const std::string& yaml_path) noexcept;

/// Reads the YAML and its image; errors name the YAML file, and the image file when the image
/// is at fault. options.format and options.resolution_m are not used (the YAML says them);
/// options.max_cells bounds the image. Time and memory O(file sizes + cells).
hal::Result<LoadedMap> load_ros_map(const std::string& yaml_path, const LoadOptions& options = {}) noexcept;

}  // namespace fastnav::maps
