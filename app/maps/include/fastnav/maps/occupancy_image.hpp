#pragma once
// What a map image's pixels mean: ROS map_server's rule (ROS 1 map_server image_loader), made
// into core::Cost cells. For each pixel, with v the mean of its channels (see below):
//   negate: v = 255 - v;  p = (255 - v) / 255
//   p > occupied_thresh -> lethal;  p < free_thresh -> free;  otherwise
//   trinary: unknown;  scale: unknown if alpha == 0, else the ROS value 1 + 98 (p - free) / (occ - free)
//   (truncated to 1..99), as a cost level 1..252;  raw: v itself is the ROS value (0 free,
//   100 lethal, 1..99 levels, 255 unknown; anything else is an error).
// Channels as SDL_image hands them to map_server: grey is one channel (opaque); grey + alpha is
// RGBA with R = G = B; in trinary mode alpha is averaged in with the colour channels (map_server
// keeps that old behaviour), in scale and raw modes only the colour channels are averaged.
// Two map_server accidents are not copied: a palette pixel is its colour (map_server reads
// the palette index), and RGB without alpha is opaque (map_server's scale mode takes the blue
// channel for alpha there).
#include <cstdint>
#include <string>

#include "fastnav/core/cost.hpp"
#include "fastnav/maps/movingai.hpp"
#include "fastnav/maps/pixel_image.hpp"

namespace fastnav::maps {

enum class RosMode : std::uint8_t { trinary, scale, raw };

/// "trinary", "scale", "raw". O(1), static strings.
const char* to_string(RosMode m) noexcept;

struct OccupancyRule {
  RosMode mode = RosMode::trinary;
  bool negate = false;
  double occupied_thresh = 0.65;  ///< ROS's defaults, also used for plain images
  double free_thresh = 0.196;
};

/// ROS's value of one pixel: 0 free, 100 occupied, -1 unknown, 1..99 (scale), or in raw mode
/// whatever the pixel holds as a signed byte (may be outside those). `samples` points at the
/// pixel's `channels` samples. O(channels).
int ros_value(const std::uint8_t* samples, int channels, const OccupancyRule& rule) noexcept;

/// Empty if 0 <= free_thresh < occupied_thresh <= 1 (NaN fails), else why not. O(1).
std::string check_thresholds(const OccupancyRule& rule);

/// A ROS value as a cost: 0 free, 100 lethal, -1 unknown, 1..99 the levels 1..252 (rounded,
/// monotonic, 1 -> 1 and 99 -> 252); false for any other value. O(1).
bool cost_of_ros_value(int value, core::Cost& out) noexcept;

/// The cells of an image under `rule`: cell (x, y) is pixel (x, y), top row first. Errors for
/// thresholds check_thresholds refuses, in raw mode ("pixel (x, y): raw value V is not ..."), or for an image whose sample count
/// does not match its size. Time and memory O(pixels).
hal::Result<GridMap> occupancy_from_image(const PixelImage& image, const OccupancyRule& rule) noexcept;

}  // namespace fastnav::maps
