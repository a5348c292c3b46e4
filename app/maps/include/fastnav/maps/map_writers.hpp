#pragma once
// Writers for the formats load_map reads back: a ROS map_server map (YAML + PGM or PNG), a
// plain PNG picture of a map, and a Moving AI .map. Each returns an empty string on success,
// else a message naming the file ("cannot write PATH: why"); none throws. Time O(cells).
#include <cstdint>
#include <string>

#include "fastnav/maps/load.hpp"

namespace fastnav::maps {

enum class RosImageFormat : std::uint8_t { pgm, png };

struct RosWriteOptions {
  RosImageFormat image = RosImageFormat::pgm;
};

/// Writes `grid` as `yaml_path` plus an image beside it with the same stem (.pgm: binary P5
/// through libnetpbm; .png: 8-bit grey through render's encoder), named in the YAML relative
/// to it. A grid of free, lethal and unknown cells is written as map_saver writes maps:
/// trinary, free 254, lethal 0, unknown 205, occupied_thresh 0.65, free_thresh 0.196, so it
/// loads back cell for cell. A grid with cost levels is written in raw mode (the pixel is
/// ROS's value: free 0, lethal 100, unknown 255, levels 1..99): ROS has 99 values for 252
/// levels, so a level loads back as the nearest of the 99 (exact for the levels
/// cost_of_ros_value gives). Inscribed cells are written as lethal. The frame's resolution and
/// origin (with yaw) go into the YAML.
std::string write_ros_map(const std::string& yaml_path, const GridMap& grid, const MapFrame& frame,
                          const RosWriteOptions& options = {}) noexcept;

/// The 8-bit grey value write_png_map gives a cell: free 255, lethal and inscribed 0, unknown
/// 205, level L (1..252) 254 - L (darker is costlier). O(1).
std::uint8_t map_grey(core::Cost c) noexcept;

/// Writes `grid` as an 8-bit grey PNG with map_grey's values. Loaded back as a plain image
/// (ROS's default thresholds) free, lethal and unknown cells come back as they were; levels
/// become free, unknown or lethal by their grey.
std::string write_png_map(const std::string& path, const GridMap& grid) noexcept;

/// Writes `grid` as a Moving AI map: free '.', lethal and inscribed '@'. A grid with unknown
/// cells or cost levels is refused (the format has neither), naming the first such cell.
std::string write_movingai_map(const std::string& path, const GridMap& grid) noexcept;

}  // namespace fastnav::maps
