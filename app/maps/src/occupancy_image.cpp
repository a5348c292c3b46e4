// map_server's pixel rule (see occupancy_image.hpp), computed in double exactly as map_server
// does, so that threshold edge cases land on the same side.
#include "fastnav/maps/occupancy_image.hpp"

#include <string>

#include "file_bytes.hpp"

namespace fastnav::maps {

const char* to_string(RosMode m) noexcept {
  switch (m) {
    case RosMode::trinary:
      return "trinary";
    case RosMode::scale:
      return "scale";
    case RosMode::raw:
      return "raw";
  }
  return "?";
}

int ros_value(const std::uint8_t* samples, int channels, const OccupancyRule& rule) noexcept {
  // Grey + alpha reaches map_server as RGBA with R = G = B.
  const bool has_alpha = channels == 2 || channels == 4;
  const int colour_channels = channels == 2 ? 3 : has_alpha ? channels - 1 : channels;
  const int alpha = has_alpha ? samples[channels - 1] : 255;
  int colour_sum = 0;
  if (channels == 2) {
    colour_sum = 3 * samples[0];
  } else {
    for (int k = 0; k < colour_channels; ++k) colour_sum += samples[k];
  }
  // Trinary mode averages alpha in with the colours, as map_server does.
  const bool average_alpha = has_alpha && rule.mode == RosMode::trinary;
  const double colour_avg = average_alpha ? static_cast<double>(colour_sum + alpha) / (colour_channels + 1)
                                          : static_cast<double>(colour_sum) / colour_channels;
  const double value = rule.negate ? 255.0 - colour_avg : colour_avg;
  if (rule.mode == RosMode::raw) {
    // map_server stores the mean into a signed byte: 255 reads as -1 (unknown).
    const int v = static_cast<int>(value);
    return v > 127 ? v - 256 : v;
  }
  const double occ = (255.0 - value) / 255.0;
  if (occ > rule.occupied_thresh) return 100;
  if (occ < rule.free_thresh) return 0;
  if (rule.mode == RosMode::trinary || alpha < 1) return -1;
  double ratio = (occ - rule.free_thresh) / (rule.occupied_thresh - rule.free_thresh);
  // Only thresholds that occupancy_from_image refuses can take it out of [0, 1] (or make it NaN).
  if (!(ratio >= 0.0)) ratio = 0.0;
  if (ratio > 1.0) ratio = 1.0;
  return static_cast<int>(1.0 + 98.0 * ratio);
}

std::string check_thresholds(const OccupancyRule& rule) {
  const double f = rule.free_thresh;
  const double o = rule.occupied_thresh;
  if (!(f >= 0.0 && o <= 1.0 && f < o)) {
    return "thresholds must satisfy 0 <= free_thresh < occupied_thresh <= 1, got free_thresh " + std::to_string(f) +
           " and occupied_thresh " + std::to_string(o);
  }
  return {};
}

bool cost_of_ros_value(int value, core::Cost& out) noexcept {
  if (value == 0) {
    out = core::cost::free_space;
  } else if (value == 100) {
    out = core::cost::lethal;
  } else if (value == -1) {
    out = core::cost::unknown;
  } else if (value >= 1 && value <= 99) {
    // 98 ROS steps spread over the 251 steps from level 1 to level 252, rounded.
    constexpr int ros_steps = 98;
    constexpr int level_steps = core::cost::max_level - 1;
    out = static_cast<core::Cost>(1 + ((value - 1) * level_steps + ros_steps / 2) / ros_steps);
  } else {
    return false;
  }
  return true;
}

hal::Result<GridMap> occupancy_from_image(const PixelImage& image, const OccupancyRule& rule) noexcept {
  return detail::guard<GridMap>([&]() -> hal::Result<GridMap> {
    const auto channels = static_cast<std::size_t>(image.channels);
    const std::size_t pixels = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
    if (image.width <= 0 || image.height <= 0 || image.channels < 1 || image.channels > 4 ||
        image.samples.size() != pixels * channels) {
      return detail::fail<GridMap>("the image's samples do not match its size");
    }
    if (std::string why = check_thresholds(rule); !why.empty()) return detail::fail<GridMap>(why);
    GridMap m;
    m.width = image.width;
    m.height = image.height;
    m.cells.assign(pixels, core::cost::free_space);
    for (std::size_t i = 0; i < pixels; ++i) {
      const int v = ros_value(image.samples.data() + i * channels, image.channels, rule);
      if (!cost_of_ros_value(v, m.cells[i])) {
        const auto w = static_cast<std::size_t>(image.width);
        return detail::fail<GridMap>("pixel (" + std::to_string(i % w) + ", " + std::to_string(i / w) + "): raw value " +
                                     std::to_string(v < 0 ? v + 256 : v) +
                                     " is not an occupancy value (0..100, or 255 for unknown)");
      }
    }
    return detail::success(std::move(m));
  });
}

}  // namespace fastnav::maps
