// A map_server map: the YAML (ros_yaml.cpp), then its image (pixel_image.hpp) read with
// map_server's rule (occupancy_image.hpp).
#include "fastnav/maps/ros_map.hpp"

#include "file_bytes.hpp"

namespace fastnav::maps {
namespace {

// A map_server YAML is a few lines; this only keeps a wrong path (an image, /dev/zero) cheap.
constexpr std::size_t max_yaml_bytes = std::size_t{1} << 20;

hal::Result<LoadedMap> load(const std::string& yaml_path, const LoadOptions& options) {
  std::string text;
  std::string error;
  if (!detail::read_file_bytes(yaml_path, text, error, max_yaml_bytes)) return detail::fail<LoadedMap>(yaml_path + ": " + error);
  auto info = parse_ros_map_yaml(text, yaml_path);
  if (!info) return detail::fail<LoadedMap>(yaml_path + ": " + info.error);

  const DecodeLimits limits{options.max_cells};
  auto image = load_image(info.value->image_path, limits);
  // The image's own error starts with its path; say which YAML key led there.
  if (!image) return detail::fail<LoadedMap>(yaml_path + ": image " + detail::quote(info.value->image) + ": " + image.error);
  auto grid = occupancy_from_image(*image.value, info.value->rule);
  if (!grid) return detail::fail<LoadedMap>(yaml_path + ": image " + info.value->image_path + ": " + grid.error);

  LoadedMap map;
  map.grid = std::move(*grid.value);
  map.frame = info.value->frame;
  map.format = MapFormat::ros_yaml;
  return detail::success(std::move(map));
}

}  // namespace

hal::Result<LoadedMap> load_ros_map(const std::string& yaml_path, const LoadOptions& options) noexcept {
  return detail::guard_path<LoadedMap>(yaml_path, [&] { return load(yaml_path, options); });
}

}  // namespace fastnav::maps
