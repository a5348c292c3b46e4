// load_map: which format a file is (first bytes, then name), and the plain-image loader's
// frame. The formats' own loaders do the reading (Moving AI and ARIA through load_text.cpp).
#include "fastnav/maps/load.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <system_error>

#include "fastnav/maps/occupancy_image.hpp"
#include "fastnav/maps/pixel_image.hpp"
#include "fastnav/maps/ros_map.hpp"
#include "file_bytes.hpp"

namespace fastnav::maps {
namespace {

constexpr double default_resolution_m = kDefaultResolutionM;

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

std::optional<MapFormat> detect(const std::string& path, std::string_view head) {
  if (head.size() >= 4 && head.substr(0, 4) == "\x89PNG") return MapFormat::image;
  if (head.size() >= 3 && head[0] == 'P' && head[1] >= '1' && head[1] <= '6' &&
      std::isspace(static_cast<unsigned char>(head[2])) != 0) {
    return MapFormat::image;
  }
  const std::string_view token = detail::first_token(head);
  if (token.substr(0, 6) == "2D-Map") return MapFormat::aria;
  if (token == "type") return MapFormat::movingai;
  const std::string ext = lower_extension(path);
  if (ext == ".yaml" || ext == ".yml") return MapFormat::ros_yaml;
  if (ext == ".png" || ext == ".pgm" || ext == ".pbm" || ext == ".ppm" || ext == ".pnm") return MapFormat::image;
  return std::nullopt;
}

bool resolution_ok(double r) { return std::isfinite(r) && r >= 0.0; }

hal::Result<LoadedMap> load_image_as_map(const std::string& path, const LoadOptions& options) {
  auto image = load_image(path, DecodeLimits{options.max_cells});
  if (!image) return detail::fail<LoadedMap>(image.error);
  auto grid = occupancy_from_image(*image.value, OccupancyRule{});
  if (!grid) return detail::fail<LoadedMap>(path + ": " + grid.error);
  LoadedMap m;
  m.grid = std::move(*grid.value);
  m.frame.resolution_m = options.resolution_m > 0.0 ? options.resolution_m : default_resolution_m;
  m.format = MapFormat::image;
  return detail::success(std::move(m));
}

hal::Result<LoadedMap> load(const std::string& path, const LoadOptions& options) {
  if (!resolution_ok(options.resolution_m)) {
    return detail::fail<LoadedMap>(path + ": resolution must be finite and >= 0 (0: the format's default), got " +
                                   std::to_string(options.resolution_m));
  }
  std::optional<MapFormat> format = options.format;
  if (!format) {
    std::string head;
    std::string error;
    if (!detail::read_file_head(path, head, error)) return detail::fail<LoadedMap>(path + ": " + error);
    format = detect(path, head);
    if (!format) {
      return detail::fail<LoadedMap>(path +
                                     ": unknown map format: expected a Moving AI map ('type octile'), an ARIA map "
                                     "('2D-Map'), a ROS map_server .yaml, or a PNG/PGM image");
    }
  }
  switch (*format) {
    case MapFormat::movingai:
    case MapFormat::aria: {
      LoadOptions text = options;
      text.format = format;
      return load_text_map(path, text);
    }
    case MapFormat::ros_yaml:
      return load_ros_map(path, options);
    case MapFormat::image:
      return load_image_as_map(path, options);
  }
  return detail::fail<LoadedMap>(path + ": unknown map format");
}

}  // namespace

hal::Result<LoadedMap> load_map(const std::string& path, const LoadOptions& options) noexcept {
  return detail::guard_path<LoadedMap>(path, [&] { return load(path, options); });
}

hal::Result<LoadedMap> load_image_map(const std::string& path, const LoadOptions& options) noexcept {
  return detail::guard_path<LoadedMap>(path, [&] {
    if (!resolution_ok(options.resolution_m)) {
      return detail::fail<LoadedMap>(path + ": resolution must be finite and >= 0, got " + std::to_string(options.resolution_m));
    }
    return load_image_as_map(path, options);
  });
}

}  // namespace fastnav::maps
