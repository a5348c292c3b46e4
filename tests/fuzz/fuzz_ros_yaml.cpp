// Fuzz target: map_server YAML text through parse_ros_map_yaml (yaml-cpp and the key checks).
// The image it names is never opened: the point is the YAML and its validation. Aborts if an
// accepted map breaks what load_ros_map relies on, so the fuzzer keeps the input.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "fastnav/maps/ros_map.hpp"

namespace {

void check(bool ok) {
  if (!ok) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace maps = fastnav::maps;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto r = maps::parse_ros_map_yaml(text, "maps/fuzz.yaml");
  check(r.value.has_value() == r.error.empty());
  check(r.error.size() < 1024);  // messages quote fields cut short
  if (!r) return 0;
  const maps::RosMapInfo& info = *r.value;
  check(!info.image.empty() && !info.image_path.empty());
  check(std::isfinite(info.frame.resolution_m) && info.frame.resolution_m > 0.0);
  check(std::isfinite(info.frame.origin_x_m) && std::isfinite(info.frame.origin_y_m) && std::isfinite(info.frame.origin_yaw_rad));
  check(maps::check_thresholds(info.rule).empty());
  // A relative image is looked up beside the YAML.
  if (info.image.front() != '/') check(info.image_path == "maps/" + info.image);
  return 0;
}
